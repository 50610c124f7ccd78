// The foldable net: the dome's panels unfolded into pieces that overlap nothing, each seam
// with a glue tab a modeller can use (see layout.hpp, unfoldNet).
//
// How a piece grows: breadth-first from the highest face left, across each fold. A face
// joins only where it overlaps no face or tab of the piece and the piece still fits the
// sheet. With tabs, every edge the face shares with a face unfolded before (in this piece
// or an earlier one) is a seam from now on, and it must get a tab of at least minTabHeight
// on one of its two sides, now: on the new face, else on the old one. A face whose seam
// has no room either way stays out: that is how a slit (two faces of one piece touching
// without a fold, with no room between them) never happens. A face no piece takes starts
// one of its own, and a lone face's tabs always fit: each lies in the wedge its edge's
// corners leave outside the face, and the wedges of a convex face are apart.
#include "core/error.hpp"
#include "core/measure.hpp"
#include "detail/occupied.hpp"
#include "layout.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <string>

namespace geodome {

Polygon2 faceShape(const Polyhedron& p, std::uint32_t f) {
    const auto c = p.face(f);
    const Vec3 n = faceNormal(p, f);
    const Vec3 o = p.positions[c[0]];
    const Vec3 x = normalized(p.positions[c[1]] - o), y = cross(n, x);
    Polygon2 out;
    for (std::uint32_t v : c) {
        out.push_back({dot(p.positions[v] - o, x), dot(p.positions[v] - o, y)});
    }
    return out;
}

namespace {

using detail::Occupied;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxSlant = kPi / 4; // a tab's slanted side, from its edge
constexpr double kTopShare = 0.1;     // a tab's outer side is at least this share of its edge

Polygon2 moved(const Polygon2& p, Vec2 by) {
    return transformed(p, 0, by);
}

// The rigid motion (no mirror) taking a0 -> b0 and a1 -> b1 (|a1 - a0| = |b1 - b0|).
Polygon2 alignEdge(const Polygon2& shape, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
    const double angle =
        std::atan2((b1 - b0).y, (b1 - b0).x) - std::atan2((a1 - a0).y, (a1 - a0).x);
    const Polygon2 turned = transformed(shape, angle, {});
    const Polygon2 at = transformed({a0}, angle, {});
    return moved(turned, b0 - at[0]);
}

std::size_t cornerOf(const Polyhedron& p, std::uint32_t f, std::uint32_t v) {
    const auto c = p.face(f);
    return static_cast<std::size_t>(std::find(c.begin(), c.end(), v) - c.begin());
}

// Face f's interior angle at its corner v.
double cornerAngle(const Polyhedron& p, std::uint32_t f, std::uint32_t v) {
    const auto c = p.face(f);
    const std::size_t k = c.size(), i = cornerOf(p, f, v);
    const Vec3 q = p.positions[v];
    const Vec3 a = p.positions[c[(i + 1) % k]] - q, b = p.positions[c[(i + k - 1) % k]] - q;
    return std::atan2(norm(cross(a, b)), dot(a, b));
}

Box2 unite(Box2 a, const Box2& b) {
    a.min = {std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y)};
    a.max = {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y)};
    return a;
}

class Unfolder {
  public:
    Unfolder(const Dome& d, const NetOptions& o)
        : d_(d), o_(o), p_(d.sphere), adj_(d.adjacency), lift_(1e-6 * p_.radius),
          faceTol_(1e-7 * p_.radius), pieceOf_(p_.faceCount(), -1), indexOf_(p_.faceCount(), 0),
          folded_(adj_.edgeVertices.size(), 0) {
        const double reserve = o.tabs ? o.tabHeight : 0;
        roomW_ = o.sheet.width - 2 * o.sheet.margin - 2 * reserve;
        roomH_ = o.sheet.height - 2 * o.sheet.margin - 2 * reserve;
    }

    Net run() {
        std::size_t remaining = d_.panels.size();
        while (remaining > 0) {
            remaining -= startPiece(highestUnplaced());
        }
        numberCuts();
        orderPieces();
        placeOnSheets();
        return std::move(net_);
    }

  private:
    std::uint32_t edgeAt(std::uint32_t f, std::size_t side) const {
        const auto c = p_.face(f);
        return adj_.edgeBetween(c[side], c[(side + 1) % c.size()]);
    }
    // The kept face across edge e from f, or -1.
    std::int64_t across(std::uint32_t f, std::uint32_t e) const {
        const auto faces = adj_.edgeFaces[e];
        const std::uint32_t g = faces[0] == f ? faces[1] : faces[0];
        return d_.panelKept[g] ? static_cast<std::int64_t>(g) : std::int64_t{-1};
    }
    const Polygon2& outlineOf(std::uint32_t f) const {
        return net_.pieces[static_cast<std::size_t>(pieceOf_[f])].faces[indexOf_[f]].outline;
    }

    std::uint32_t highestUnplaced() const {
        std::uint32_t seed = 0;
        double top = -INFINITY;
        for (std::uint32_t f : d_.panels) {
            if (pieceOf_[f] < 0) {
                Vec3 c{};
                for (std::uint32_t v : p_.face(f)) {
                    c = c + p_.positions[v];
                }
                if (c.z > top + 1e-9 * p_.radius) {
                    top = c.z;
                    seed = f;
                }
            }
        }
        return seed;
    }

    // The tab that face f, at `outline` on the sheet, would carry on its side `side`,
    // glued under face `mate`, at height h; and the tallest height that shape allows.
    struct TabShape {
        Vec2 a, t, n; // the base's start (off the edge), along the edge, out of the face
        double length = 0, cotA = 1, cotB = 1;
        double tallest() const { return (1 - kTopShare) * length / (cotA + cotB); }
        Polygon2 at(double h) const {
            const Vec2 b = a + length * t;
            return {a, a + h * n + (h * cotA) * t, b + h * n - (h * cotB) * t, b};
        }
    };
    TabShape tabShape(std::uint32_t f, const Polygon2& outline, std::size_t side,
                      std::uint32_t mate) const {
        const auto c = p_.face(f);
        const std::size_t k = c.size();
        const Vec2 a = outline[side], b = outline[(side + 1) % k];
        TabShape s;
        s.length = norm(b - a);
        s.t = (1 / s.length) * (b - a);
        s.n = {s.t.y, -s.t.x}; // a face is counter-clockwise: outside is to the right
        s.cotA = 1 / std::tan(std::min(kMaxSlant, cornerAngle(p_, mate, c[side]) / 2));
        s.cotB = 1 / std::tan(std::min(kMaxSlant, cornerAngle(p_, mate, c[(side + 1) % k]) / 2));
        // Lifted off the edge, and each slant crossing the edge's line a lift inside the
        // corner: the tab lies strictly inside the wedge its corner leaves, so the tabs of
        // two faces at one corner never meet where their lifted corners would cross.
        s.a = a + lift_ * s.n + (lift_ * (s.cotA + 1)) * s.t;
        s.length -= lift_ * (s.cotA + s.cotB + 2);
        return s;
    }

    // The zone kept free beyond face f's side: its tab at the least height (or its edge's
    // tallest, if that is lower).
    Polygon2 zoneShape(std::uint32_t f, const Polygon2& outline, std::size_t side,
                       std::uint32_t mate) const {
        const TabShape s = tabShape(f, outline, side, mate);
        return s.at(std::min(o_.minTabHeight, s.tallest()));
    }
    static std::uint64_t zoneKey(std::uint32_t f, std::size_t side) {
        return std::uint64_t{f} * 16 + side;
    }
    std::size_t zoneId(std::uint32_t f, std::size_t side) const {
        const auto it = zoneOf_.find(zoneKey(f, side));
        return it == zoneOf_.end() ? SIZE_MAX : it->second;
    }
    void dropZone(std::uint32_t f, std::size_t side) {
        const auto it = zoneOf_.find(zoneKey(f, side));
        if (it != zoneOf_.end()) {
            zones_[static_cast<std::size_t>(pieceOf_[f])].remove(it->second);
            zoneOf_.erase(it);
        }
    }

    // Is p clear of piece pi's faces (by tol), tabs and zones (but zone `skip`)?
    bool clear(std::size_t pi, const Polygon2& p, double faceTol, std::size_t skip) const {
        return !faces_[pi].hits(p, faceTol) && !tabs_[pi].hits(p, 0.0) &&
               !zones_[pi].hits(p, 0.0, skip);
    }

    // The kept faces across each side of g, but the fold's.
    std::vector<std::pair<std::size_t, std::uint32_t>> seamSides(std::uint32_t g,
                                                                 std::uint32_t foldEdge) const {
        std::vector<std::pair<std::size_t, std::uint32_t>> out;
        const std::size_t k = p_.face(g).size();
        for (std::size_t side = 0; side < k; ++side) {
            const std::uint32_t e = edgeAt(g, side);
            const std::int64_t h = across(g, e);
            if (e != foldEdge && h >= 0) {
                out.push_back({side, static_cast<std::uint32_t>(h)});
            }
        }
        return out;
    }

    // May g join piece pi at `shape`, folding from f's side fSide? It must be clear of the
    // piece, and so must the zone beyond each of its sides that is not the fold.
    bool mayJoin(std::size_t pi, std::uint32_t f, std::size_t fSide, std::uint32_t g,
                 const Polygon2& shape, std::uint32_t foldEdge) const {
        const std::size_t foldZone = zoneId(f, fSide);
        if (!clear(pi, shape, faceTol_, foldZone)) {
            return false;
        }
        if (!o_.tabs) {
            return true;
        }
        for (const auto& [side, h] : seamSides(g, foldEdge)) {
            if (!clear(pi, zoneShape(g, shape, side, h), 0.0, foldZone)) {
                return false;
            }
        }
        return true;
    }

    // The tallest tab face f can carry on its side, from the wish down to its zone, clear
    // of everything in its piece but its own zone; its zone is always clear.
    NetTab tallestTab(std::uint32_t f, std::size_t side, std::uint32_t mate) const {
        const auto pi = static_cast<std::size_t>(pieceOf_[f]);
        const TabShape s = tabShape(f, outlineOf(f), side, mate);
        const double least = std::min(o_.minTabHeight, s.tallest());
        const std::size_t own = zoneId(f, side);
        double h = std::min(o_.tabHeight, s.tallest());
        for (; h > least; h = std::max(least, 0.85 * h)) {
            if (clear(pi, s.at(h), 0.0, own)) {
                break;
            }
        }
        return NetTab{indexOf_[f], edgeAt(f, side), s.at(h), h};
    }

    // g has joined piece pi: keep a zone beyond each side of it that is not a fold, and
    // give each seam to a face unfolded before its tab, on the side where it is taller.
    void seamsOf(std::size_t pi, std::uint32_t g, std::uint32_t foldEdge) {
        if (!o_.tabs) {
            return;
        }
        const auto sides = seamSides(g, foldEdge);
        for (const auto& [side, h] : sides) {
            zoneOf_[zoneKey(g, side)] = zones_[pi].add(zoneShape(g, outlineOf(g), side, h));
        }
        for (const auto& [side, h] : sides) {
            if (pieceOf_[h] < 0) {
                continue;
            }
            const std::size_t hSide = cornerOf(p_, h, p_.face(g)[(side + 1) % p_.face(g).size()]);
            NetTab mine = tallestTab(g, side, h), theirs = tallestTab(h, hSide, g);
            const bool onMine = mine.height >= theirs.height;
            const std::uint32_t host = onMine ? g : h;
            NetTab& tab = onMine ? mine : theirs;
            shortCount_ += tab.height < o_.minTabHeight ? 1 : 0;
            dropZone(g, side);
            dropZone(h, hSide);
            const auto hp = static_cast<std::size_t>(pieceOf_[host]);
            tabs_[hp].add(tab.outline);
            net_.pieces[hp].tabs.push_back(std::move(tab));
        }
    }

    void addFace(std::size_t pi, std::uint32_t f, const Polygon2& shape, int parent) {
        NetPiece& piece = net_.pieces[pi];
        pieceOf_[f] = static_cast<std::int64_t>(pi);
        indexOf_[f] = piece.faces.size();
        piece.faces.push_back({f, shape, parent});
        faces_[pi].add(shape);
        box_[pi] = unite(box_[pi], bounds(shape));
    }

    // A new piece of one face, grown; returns how many faces it took.
    std::size_t startPiece(std::uint32_t seed) {
        const std::size_t pi = net_.pieces.size();
        net_.pieces.emplace_back();
        faces_.emplace_back();
        tabs_.emplace_back();
        zones_.emplace_back();
        box_.emplace_back();
        const Polygon2 first = faceShape(p_, seed);
        const Box2 fb = bounds(first);
        if (fb.max.x - fb.min.x > roomW_ || fb.max.y - fb.min.y > roomH_) {
            throw Error(ErrorCode::InvalidInput, "the sheet is smaller than a panel of the net");
        }
        addFace(pi, seed, first, -1); // alone, its zones are clear
        seamsOf(pi, seed, UINT32_MAX);
        return 1 + grow(pi, {seed});
    }

    // Folds g out from f's side fSide into piece pi, if it may join there.
    bool tryJoin(std::size_t pi, std::uint32_t f, std::size_t fSide, std::uint32_t g) {
        const Polygon2 here = outlineOf(f);
        const std::size_t k = here.size();
        const auto fc = p_.face(f);
        const std::uint32_t e = edgeAt(f, fSide);
        // In g the shared edge runs the other way: from f's corner fSide+1 to fSide.
        const std::uint32_t u = fc[fSide], v = fc[(fSide + 1) % k];
        const Polygon2 local = faceShape(p_, g);
        const Polygon2 shape =
            alignEdge(local, local[cornerOf(p_, g, v)], local[cornerOf(p_, g, u)],
                      here[(fSide + 1) % k], here[fSide]);
        const Box2 grown = unite(box_[pi], bounds(shape));
        if (grown.max.x - grown.min.x > roomW_ || grown.max.y - grown.min.y > roomH_ ||
            !mayJoin(pi, f, fSide, g, shape, e)) {
            return false;
        }
        const std::size_t parent = indexOf_[f];
        dropZone(f, fSide);
        addFace(pi, g, shape, static_cast<int>(parent));
        seamsOf(pi, g, e);
        net_.pieces[pi].folds.push_back(
            {parent, indexOf_[g], e, here[fSide], here[(fSide + 1) % k]});
        folded_[e] = 1;
        return true;
    }

    // Grows piece pi breadth-first from the faces in `from`; returns how many it took.
    std::size_t grow(std::size_t pi, std::deque<std::uint32_t> queue) {
        std::size_t taken = 0;
        while (!queue.empty()) {
            const std::uint32_t f = queue.front();
            queue.pop_front();
            const std::size_t k = p_.face(f).size();
            for (std::size_t side = 0; side < k; ++side) {
                const std::int64_t g = across(f, edgeAt(f, side));
                if (g < 0 || pieceOf_[static_cast<std::size_t>(g)] >= 0) {
                    continue;
                }
                const auto gf = static_cast<std::uint32_t>(g);
                if (tryJoin(pi, f, side, gf)) {
                    queue.push_back(gf);
                    ++taken;
                }
            }
        }
        return taken;
    }

    // Cut edges, numbered the same on both sides; the base edges carry 0.
    void numberCuts() {
        std::vector<int> number(adj_.edgeVertices.size(), 0);
        int next = 0;
        for (std::uint32_t e : d_.struts) {
            if (!folded_[e] && d_.panelsOn(e) == 2) {
                number[e] = ++next;
            }
        }
        net_.gluedPairs = static_cast<std::size_t>(next);
        net_.tabsShort = shortCount_;
        for (NetPiece& piece : net_.pieces) {
            for (std::size_t i = 0; i < piece.faces.size(); ++i) {
                const std::size_t k = piece.faces[i].outline.size();
                for (std::size_t side = 0; side < k; ++side) {
                    const std::uint32_t e = edgeAt(piece.faces[i].face, side);
                    if (!folded_[e]) {
                        piece.cuts.push_back({i, side, e, number[e]});
                    }
                }
            }
        }
    }

    // Glue order: the largest piece first, then each time the piece with the most seams to
    // those before it (ties: the larger, then the first made). Pieces are renumbered so.
    void orderPieces() {
        const std::size_t n = net_.pieces.size();
        std::vector<std::map<std::size_t, std::size_t>> seams(n); // piece -> piece -> count
        for (std::size_t pi = 0; pi < n; ++pi) {
            for (const NetEdge& c : net_.pieces[pi].cuts) {
                if (c.number == 0) {
                    continue;
                }
                const std::int64_t g = across(net_.pieces[pi].faces[c.face].face, c.edge);
                const auto pj = static_cast<std::size_t>(pieceOf_[static_cast<std::size_t>(g)]);
                if (pj != pi) {
                    ++seams[pi][pj];
                }
            }
        }
        std::vector<std::size_t> order, score(n, 0);
        std::vector<std::uint8_t> taken(n, 0);
        for (std::size_t step = 0; step < n; ++step) {
            std::size_t best = n;
            for (std::size_t i = 0; i < n; ++i) {
                if (taken[i]) {
                    continue;
                }
                if (best == n || score[i] > score[best] ||
                    (score[i] == score[best] &&
                     net_.pieces[i].faces.size() > net_.pieces[best].faces.size())) {
                    best = i;
                }
            }
            taken[best] = 1;
            order.push_back(best);
            for (const auto& [j, count] : seams[best]) {
                score[j] += count;
            }
        }
        std::vector<std::size_t> numberOf(n);
        for (std::size_t i = 0; i < n; ++i) {
            numberOf[order[i]] = i + 1;
        }
        std::vector<NetPiece> pieces;
        for (std::size_t i : order) {
            NetPiece piece = std::move(net_.pieces[i]);
            piece.number = numberOf[i];
            for (const auto& [j, count] : seams[i]) {
                if (numberOf[j] < piece.number) {
                    piece.joins.push_back(numberOf[j]);
                }
            }
            std::sort(piece.joins.begin(), piece.joins.end());
            pieces.push_back(std::move(piece));
        }
        net_.pieces = std::move(pieces);
    }

    // Pieces onto sheets in gluing order (issue 24): each sheet takes the next pieces by
    // number, as many as fit it when packed shelf by shelf, tallest first. So piece n is
    // never on a later sheet than piece n + 1.
    void placeOnSheets() {
        const std::size_t n = net_.pieces.size();
        std::vector<Box2> boxes(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (const NetFace& f : net_.pieces[i].faces) {
                boxes[i] = unite(boxes[i], bounds(f.outline));
            }
            for (const NetTab& t : net_.pieces[i].tabs) {
                boxes[i] = unite(boxes[i], bounds(t.outline));
            }
        }
        const double m = o_.sheet.margin, gap = std::max(o_.sheet.gap, o_.tabs ? 2.0 : 0.0);
        // Pieces [from, to) on one sheet, tallest first: each one's shift, or none when they
        // do not all fit.
        std::vector<std::size_t> order;
        std::vector<Vec2> shift(n);
        auto pack = [&](std::size_t from, std::size_t to) {
            order.clear();
            for (std::size_t i = from; i < to; ++i) {
                order.push_back(i);
            }
            std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
                return boxes[a].max.y - boxes[a].min.y > boxes[b].max.y - boxes[b].min.y;
            });
            double x = m, shelfTop = o_.sheet.height - m, shelfHeight = 0;
            for (std::size_t i : order) {
                const double w = boxes[i].max.x - boxes[i].min.x,
                             h = boxes[i].max.y - boxes[i].min.y;
                if (x + w > o_.sheet.width - m && x > m) { // next shelf
                    x = m;
                    shelfTop -= shelfHeight + gap;
                    shelfHeight = 0;
                }
                if (shelfTop - h < m && shelfTop < o_.sheet.height - m) {
                    return false;
                }
                shift[i] = {x - boxes[i].min.x, shelfTop - boxes[i].max.y};
                x += w + gap;
                shelfHeight = std::max(shelfHeight, h);
            }
            return true;
        };
        std::size_t sheet = 0;
        for (std::size_t from = 0; from < n; ++sheet) {
            std::size_t to = from + 1; // a piece always fits a sheet of its own
            while (to < n && pack(from, to + 1)) {
                ++to;
            }
            pack(from, to);
            for (std::size_t i = from; i < to; ++i) {
                NetPiece& piece = net_.pieces[i];
                piece.sheet = sheet;
                for (NetFace& f : piece.faces) {
                    f.outline = moved(f.outline, shift[i]);
                }
                for (NetTab& t : piece.tabs) {
                    t.outline = moved(t.outline, shift[i]);
                }
                for (NetFold& f : piece.folds) {
                    f.p = f.p + shift[i];
                    f.q = f.q + shift[i];
                }
            }
            from = to;
        }
        net_.sheetCount = sheet;
    }

    const Dome& d_;
    const NetOptions& o_;
    const Polyhedron& p_;
    const Adjacency& adj_;
    double lift_, faceTol_, roomW_ = 0, roomH_ = 0;
    Net net_;
    // Per piece, its faces (which touch along folds: a face is tested against them with a
    // tolerance) and its tabs (a micron off every face: tested exactly).
    std::vector<Occupied> faces_, tabs_;
    // Per piece, the zones kept free beyond the sides that may still need a tab: a tab of
    // the least height always fits there. zoneOf_: zoneKey(face, side) -> id in zones_.
    std::vector<Occupied> zones_;
    std::map<std::uint64_t, std::size_t> zoneOf_;
    std::vector<Box2> box_;             // per piece: its faces' bounds
    std::vector<std::int64_t> pieceOf_; // per sphere face: its piece, -1 before it has one
    std::vector<std::size_t> indexOf_;  // per sphere face: its index in the piece
    std::vector<std::uint8_t> folded_;  // per edge
    std::size_t shortCount_ = 0;
};

} // namespace

Net unfoldNet(const Dome& d, const NetOptions& o) {
    checkSheetOptions(o.sheet);
    return Unfolder(d, o).run();
}

} // namespace geodome
