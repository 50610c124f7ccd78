// The foldable net: the dome's panels unfolded into pieces that overlap nothing, each seam
// with a glue tab a modeller can use (see layout.hpp, unfoldNet).
//
// When a face may join a piece: across a fold, where it overlaps no face or tab of the
// piece, and the piece still fits the sheet at its tightest turn (its smallest box, so
// that pieces lie along a sheet and beside each other). With tabs, every edge the face
// shares with a face unfolded before (in this piece or an earlier one) is a seam from now
// on, and it must get a tab of at least minTabHeight on one of its two sides, now: on the
// new face, else on the old one. A face whose seam has no room either way stays out: that
// is how a slit or a V-notch (a vertex whose faces all join one piece, closed by a seam
// with no room for its tab) never happens. A lone face's tabs always fit: each lies in the
// wedge its edge's corners leave outside the face, and the wedges of a convex face are
// apart.
//
// Which faces are tried, and in what order (issue 24): a piece can only grow where its
// vertices stay on its boundary, so it grows as a band. Triangles: a straight strip along
// the row nearest the horizontal through its seed (the highest face left), both ways until
// the sheet or the pieces around stop it, then the faces beside the strip as teeth. The
// teeth take half of each neighbouring row, so a strip and its teeth cover two rows, and
// the next strip's teeth fill the gaps between them. Other faces (hexagons, pentagons): a
// comb, a spine that turns a sixth of a turn left and right in turn, with teeth. What is
// left joins a piece beside it where it may, and the rest grow breadth-first. A face left
// alone is tried again with a face beside it held back for it; and the whole is tried
// with the "highest" axis tilted a few ways, keeping the fewest lone faces, then pieces
// (a small net: of its three best, the one that nests on fewest sheets).
#include "net.hpp"

#include "core/error.hpp"
#include "core/measure.hpp"
#include "fab/layout/detail/occupied.hpp"
#include "fab/units.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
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

// How the pieces grow, one of the tries unfoldNet makes.
struct Growth {
    Vec3 up{0, 0, 1}; // "highest" is along this
    // 0: a band's seed has two unplaced neighbours; 2: a strip's seed has both along its
    // row, and a comb turns the other way first.
    int seedRule = 0;
    // Per sphere face: 1 to keep it out of the strips and of merging (it then starts or
    // joins a piece of the last pass, with the one-face piece beside it).
    std::vector<std::uint8_t> reserved;
};

class Unfolder {
  public:
    Unfolder(const Dome& d, const NetOptions& o, Growth g)
        : d_(d), o_(o), p_(d.sphere), adj_(d.adjacency), lift_(1e-6 * p_.radius),
          faceTol_(1e-7 * p_.radius), pieceOf_(p_.faceCount(), -1), indexOf_(p_.faceCount(), 0),
          folded_(adj_.edgeVertices.size(), 0), g_(std::move(g)) {
        const double reserve = o.tabs ? o.tabHeight : 0;
        roomW_ = o.sheet.width - 2 * o.sheet.margin - 2 * reserve;
        roomH_ = o.sheet.height - 2 * o.sheet.margin - 2 * reserve;
        g_.reserved.resize(p_.faceCount(), 0);
    }

    // Every kept face into a piece: first as bands (strips with teeth from a triangle,
    // else combs), then what is left joins a piece beside it, then the rest grow pieces
    // breadth-first.
    void growAll() {
        std::size_t remaining = d_.panels.size();
        for (std::int64_t seed = bandSeed(); seed >= 0; seed = bandSeed()) {
            const auto f = static_cast<std::uint32_t>(seed);
            remaining -= p_.face(f).size() == 3 ? startStrip(f) : startComb(f);
        }
        remaining -= mergeLeftovers();
        firstPass_ = false;
        while (remaining > 0) {
            remaining -= startPiece(highestUnplaced());
        }
    }
    std::size_t pieceCount() const { return net_.pieces.size(); }
    // The faces that are pieces of their own.
    std::vector<std::uint32_t> loneFaces() const {
        std::vector<std::uint32_t> out;
        for (const NetPiece& piece : net_.pieces) {
            if (piece.faces.size() == 1) {
                out.push_back(piece.faces[0].face);
            }
        }
        return out;
    }
    // A face beside lone face c for c to take: a leaf of the largest piece beside it if
    // there is one, else the face beside it in the largest piece; -1 when it has none.
    std::int64_t partnerOf(std::uint32_t c) const {
        std::int64_t best = -1;
        std::pair<bool, std::size_t> bestKey{false, 0};
        for (std::size_t side = 0; side < p_.face(c).size(); ++side) {
            const std::int64_t g = across(c, edgeAt(c, side));
            if (g < 0 || g_.reserved[static_cast<std::size_t>(g)]) {
                continue;
            }
            const auto gf = static_cast<std::uint32_t>(g);
            const NetPiece& piece = net_.pieces[static_cast<std::size_t>(pieceOf_[gf])];
            const bool leaf =
                std::none_of(piece.faces.begin(), piece.faces.end(), [&](const NetFace& f) {
                    return f.parent == static_cast<int>(indexOf_[gf]);
                });
            const std::pair<bool, std::size_t> key{leaf, piece.faces.size()};
            if (piece.faces.size() > 1 && (best < 0 || key > bestKey)) {
                best = g;
                bestKey = key;
            }
        }
        return best;
    }

    Net finish() {
        numberCuts();
        orderAndPlace();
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

    std::size_t sideOf(std::uint32_t f, std::uint32_t e) const {
        const std::size_t k = p_.face(f).size();
        for (std::size_t side = 0; side < k; ++side) {
            if (edgeAt(f, side) == e) {
                return side;
            }
        }
        return k;
    }
    double centroidZ(std::uint32_t f) const {
        double z = 0;
        for (std::uint32_t v : p_.face(f)) {
            z += dot(p_.positions[v], up_);
        }
        return z / static_cast<double>(p_.face(f).size());
    }
    bool unplacedAcross(std::uint32_t f, std::size_t side) const {
        const std::int64_t g = across(f, edgeAt(f, side));
        return g >= 0 && pieceOf_[static_cast<std::size_t>(g)] < 0;
    }
    std::size_t unplacedNeighbours(std::uint32_t f) const {
        std::size_t n = 0;
        for (std::size_t side = 0; side < p_.face(f).size(); ++side) {
            n += unplacedAcross(f, side);
        }
        return n;
    }
    // The side of triangle f on its row's edge: the one whose neighbour is highest.
    std::size_t rowSide(std::uint32_t f) const {
        const auto c = p_.face(f);
        std::size_t best = 0;
        double top = -INFINITY;
        for (std::size_t side = 0; side < 3; ++side) {
            const std::int64_t g = across(f, edgeAt(f, side));
            const double z =
                g >= 0 ? centroidZ(static_cast<std::uint32_t>(g))
                       : 0.5 * dot(p_.positions[c[side]] + p_.positions[c[(side + 1) % 3]], up_);
            if (z > top) {
                top = z;
                best = side;
            }
        }
        return best;
    }
    // The highest face that may start a band. A face that may not never may again (its
    // neighbours only fill up), so the search goes on from where it last stopped.
    std::int64_t bandSeed() {
        const auto& order = byHeight();
        for (; nextSeed_ < order.size(); ++nextSeed_) {
            const std::uint32_t f = order[nextSeed_];
            if (pieceOf_[f] >= 0 || g_.reserved[f]) {
                continue;
            }
            bool ok = unplacedNeighbours(f) >= 2;
            if (g_.seedRule > 0 && p_.face(f).size() == 3) { // rowSide is a triangle's
                const std::size_t r = rowSide(f);
                ok = unplacedAcross(f, (r + 1) % 3) + unplacedAcross(f, (r + 2) % 3) >= g_.seedRule;
            }
            if (ok) {
                return f;
            }
        }
        return -1;
    }
    // One end of a band as it grows: its last face, the edge out of it, and how the next
    // face's edge out is found (a strip's pivot corner; a comb's turn).
    struct BandEnd {
        std::uint32_t face, exit, pivot = 0;
        bool left = false;
    };

    // Grows a band from the seed both ways, a face at each end in turn, while faces join;
    // `next(end, g)` is the end once g has joined. Then each face beside the band that
    // may join does, as a tooth. Returns how many faces the piece took.
    template <class Next>
    std::size_t growBand(std::size_t pi, std::uint32_t seed, std::array<BandEnd, 2> ends,
                         Next next) {
        std::vector<std::uint32_t> band{seed};
        std::array<bool, 2> open{true, true};
        for (bool any = true; any;) {
            any = false;
            for (std::size_t i = 0; i < 2; ++i) {
                if (!open[i]) {
                    continue;
                }
                const BandEnd& end = ends[i];
                const std::int64_t g = across(end.face, end.exit);
                open[i] = g >= 0 && pieceOf_[static_cast<std::size_t>(g)] < 0 &&
                          tryJoin(pi, end.face, sideOf(end.face, end.exit),
                                  static_cast<std::uint32_t>(g));
                if (open[i]) {
                    band.push_back(static_cast<std::uint32_t>(g));
                    ends[i] = next(end, static_cast<std::uint32_t>(g));
                    any = true;
                }
            }
        }
        std::size_t taken = band.size();
        for (const std::uint32_t f : band) { // teeth
            for (std::size_t side = 0; side < p_.face(f).size(); ++side) {
                const std::int64_t g = across(f, edgeAt(f, side));
                if (g >= 0 && pieceOf_[static_cast<std::size_t>(g)] < 0 &&
                    tryJoin(pi, f, side, static_cast<std::uint32_t>(g))) {
                    ++taken;
                }
            }
        }
        return taken;
    }

    // A piece grown as a comb: a spine that turns a sixth of a turn left and right in turn
    // (a face between the last and the next would close a corner), then teeth beside it.
    std::size_t startComb(std::uint32_t seed) {
        const std::size_t pi = newPiece(seed);
        const std::size_t k = p_.face(seed).size();
        // The seed's two spine sides: two apart, their neighbours as level with it as may be.
        std::size_t sa = 0;
        double bestLevel = INFINITY;
        const double z0 = centroidZ(seed);
        auto offLevel = [&](std::size_t side) {
            const std::int64_t g = across(seed, edgeAt(seed, side));
            return g >= 0 ? std::abs(centroidZ(static_cast<std::uint32_t>(g)) - z0) : 1e9;
        };
        for (std::size_t a = 0; a < k; ++a) {
            const double level = offLevel(a) + offLevel((a + 2) % k);
            if (level < bestLevel) {
                bestLevel = level;
                sa = a;
            }
        }
        // Seed rule 2 turns the other way first.
        const bool left = g_.seedRule != 2;
        const std::array<BandEnd, 2> ends{BandEnd{seed, edgeAt(seed, sa), 0, left},
                                          BandEnd{seed, edgeAt(seed, (sa + 2) % k), 0, !left}};
        return growBand(pi, seed, ends, [&](const BandEnd& end, std::uint32_t g) {
            const std::size_t kg = p_.face(g).size(), in = sideOf(g, end.exit);
            return BandEnd{g, edgeAt(g, end.left ? (in + 2) % kg : (in + kg - 2) % kg), 0,
                           !end.left};
        });
    }

    // A piece grown as a straight triangle strip both ways from the seed, along the row
    // nearest the horizontal through it, then with the faces beside the strip as teeth.
    std::size_t startStrip(std::uint32_t seed) {
        const std::size_t pi = newPiece(seed);
        const auto c = p_.face(seed);
        const std::size_t row = rowSide(seed); // the side on the row's edge
        const std::uint32_t apex = c[(row + 2) % 3];
        const std::array<BandEnd, 2> ends{BandEnd{seed, edgeAt(seed, (row + 1) % 3), apex},
                                          BandEnd{seed, edgeAt(seed, (row + 2) % 3), apex}};
        return growBand(pi, seed, ends, [&](const BandEnd& end, std::uint32_t g) {
            // Out of g: the edge at the other end of the edge in from its pivot. A strip
            // ends at a face that is not a triangle (a riser's bay): its way out is its way
            // in, to a face already placed.
            const auto ev = adj_.edgeVertices[end.exit];
            const std::uint32_t q = ev[0] == end.pivot ? ev[1] : ev[0];
            if (p_.face(g).size() != 3) {
                return BandEnd{g, end.exit, q};
            }
            for (std::size_t side = 0; side < 3; ++side) {
                const std::uint32_t e = edgeAt(g, side);
                const auto v = adj_.edgeVertices[e];
                if (e != end.exit && (v[0] == q || v[1] == q)) {
                    return BandEnd{g, e, q};
                }
            }
            return BandEnd{g, end.exit, q}; // not reached: a triangle has two edges at q
        });
    }

    // Faces no band piece took join a piece beside them where they may; returns how many.
    std::size_t mergeLeftovers() {
        std::size_t taken = 0;
        for (bool changed = true; changed;) {
            changed = false;
            for (std::uint32_t g : d_.panels) {
                if (pieceOf_[g] >= 0) {
                    continue;
                }
                const std::size_t k = p_.face(g).size();
                for (std::size_t side = 0; side < k && pieceOf_[g] < 0; ++side) {
                    const std::uint32_t e = edgeAt(g, side);
                    const std::int64_t f = across(g, e);
                    if (f < 0 || pieceOf_[static_cast<std::size_t>(f)] < 0) {
                        continue;
                    }
                    const auto ff = static_cast<std::uint32_t>(f);
                    const std::size_t fSide = cornerOf(p_, ff, p_.face(g)[(side + 1) % k]);
                    const auto pi = static_cast<std::size_t>(pieceOf_[ff]);
                    if (tryJoin(pi, ff, fSide, g)) {
                        ++taken;
                        changed = true;
                        taken += grow(pi, {g});
                    }
                }
            }
        }
        return taken;
    }

    // The kept faces from the highest down (along up_), made once.
    const std::vector<std::uint32_t>& byHeight() {
        if (byHeight_.empty()) {
            byHeight_ = d_.panels;
            std::vector<double> z(p_.faceCount(), 0);
            for (std::uint32_t f : d_.panels) {
                z[f] = centroidZ(f);
            }
            std::stable_sort(byHeight_.begin(), byHeight_.end(),
                             [&](std::uint32_t a, std::uint32_t b) { return z[a] > z[b]; });
        }
        return byHeight_;
    }
    // Placed faces stay placed: the search goes on from where it last stopped.
    std::uint32_t highestUnplaced() {
        const auto& order = byHeight();
        while (pieceOf_[order[nextUnplaced_]] >= 0) {
            ++nextUnplaced_;
        }
        return order[nextUnplaced_];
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

    // Would piece pi with `shape` added still fit the room at some turn? `hull` gets the
    // grown piece's hull.
    bool fitsRoom(std::size_t pi, const Polygon2& shape, Polygon2& hull) const {
        std::vector<Vec2> pts = hull_[pi];
        pts.insert(pts.end(), shape.begin(), shape.end());
        hull = convexHull(std::move(pts), 0.0);
        // At its tightest turn (the smallest box, every 2 degrees over a quarter turn), so
        // that pieces lie along the sheet and beside each other, not across it.
        static const std::vector<Vec2> kTurns = [] {
            std::vector<Vec2> out;
            for (int i = 0; i < 45; ++i) {
                const double a = (kPi / 2) * i / 45;
                out.push_back({std::cos(a), std::sin(a)});
            }
            return out;
        }();
        double best = INFINITY, bw = 0, bh = 0;
        for (const Vec2& u : kTurns) {
            const Vec2 v{-u.y, u.x};
            double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
            for (const Vec2& q : hull) {
                lo[0] = std::min(lo[0], dot(q, u));
                hi[0] = std::max(hi[0], dot(q, u));
                lo[1] = std::min(lo[1], dot(q, v));
                hi[1] = std::max(hi[1], dot(q, v));
            }
            const double w = hi[0] - lo[0], h = hi[1] - lo[1];
            if (w * h < best) {
                best = w * h;
                bw = std::min(w, h);
                bh = std::max(w, h);
            }
        }
        return bw <= std::min(roomW_, roomH_) && bh <= std::max(roomW_, roomH_);
    }

    void addFace(std::size_t pi, std::uint32_t f, const Polygon2& shape, int parent) {
        NetPiece& piece = net_.pieces[pi];
        pieceOf_[f] = static_cast<std::int64_t>(pi);
        indexOf_[f] = piece.faces.size();
        piece.faces.push_back({f, shape, parent});
        faces_[pi].add(shape);
    }

    // A new piece of one face, grown; returns how many faces it took.
    std::size_t startPiece(std::uint32_t seed) {
        const std::size_t pi = newPiece(seed);
        return 1 + grow(pi, {seed});
    }
    std::size_t newPiece(std::uint32_t seed) {
        const std::size_t pi = net_.pieces.size();
        net_.pieces.emplace_back();
        faces_.emplace_back();
        tabs_.emplace_back();
        zones_.emplace_back();
        hull_.emplace_back();
        const Polygon2 first = faceShape(p_, seed);
        if (!fitsRoom(pi, first, hull_[pi])) {
            throw Error(ErrorCode::InvalidInput, "the sheet is smaller than a panel of the net");
        }
        addFace(pi, seed, first, -1); // alone, its zones are clear
        seamsOf(pi, seed, UINT32_MAX);
        return pi;
    }

    // Folds g out from f's side fSide into piece pi, if it may join there.
    bool tryJoin(std::size_t pi, std::uint32_t f, std::size_t fSide, std::uint32_t g) {
        if (firstPass_ && g_.reserved[g]) {
            return false;
        }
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
        Polygon2 hull;
        if (!fitsRoom(pi, shape, hull) || !mayJoin(pi, f, fSide, g, shape, e)) {
            return false;
        }
        hull_[pi] = std::move(hull);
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

    // A piece ready to nest: its faces and tabs, its hull, and the turns worth trying.
    struct Nestable {
        std::vector<Polygon2> shapes;
        Polygon2 hull;
        std::vector<double> turns;
        double area = 0; // of its faces and tabs
    };
    Nestable nestable(const NetPiece& piece, double roomW, double roomH, double tol) const {
        Nestable out;
        std::vector<Vec2> pts;
        for (const NetFace& f : piece.faces) {
            out.shapes.push_back(f.outline);
        }
        for (const NetTab& t : piece.tabs) {
            out.shapes.push_back(t.outline);
        }
        for (const Polygon2& q : out.shapes) {
            pts.insert(pts.end(), q.begin(), q.end());
            out.area += area(q);
        }
        out.hull = convexHull(std::move(pts), 0.0);
        // Every 2 degrees (the turns a piece was grown to fit at), those whose box fits the
        // room: the smallest box, then its quarter and half turns that fit too.
        constexpr int kTurns = 180;
        double best = INFINITY, at = 0;
        auto fits = [&](double a, double& boxArea) {
            const Box2 b = bounds(transformed(out.hull, a, {}));
            boxArea = (b.max.x - b.min.x) * (b.max.y - b.min.y);
            return b.max.x - b.min.x <= roomW + tol && b.max.y - b.min.y <= roomH + tol;
        };
        for (int i = 0; i < kTurns; ++i) {
            const double a = 2 * kPi * i / kTurns;
            double boxArea = 0;
            if (fits(a, boxArea) && boxArea < best) {
                best = boxArea;
                at = a;
            }
        }
        if (std::isfinite(best)) {
            for (int q = 0; q < 4; ++q) {
                double boxArea = 0;
                if (fits(at + q * kPi / 2, boxArea)) {
                    out.turns.push_back(at + q * kPi / 2);
                }
            }
        }
        return out;
    }

    // Bottom-left nesting of a piece among the shapes on a sheet: from the top at a row of
    // starts, dropped and slid left in turn; the placement lowest, then leftmost, wins.
    bool nest(const detail::Occupied& sheet, const Nestable& p, double gap, bool thorough,
              double& angle, Vec2& shift) const {
        const SheetOptions& so = o_.sheet;
        const double tol = 1e-9 * std::max(so.width, so.height);
        const double roomW = so.width - 2 * so.margin;
        double score[2] = {INFINITY, INFINITY};
        std::vector<double> turns = p.turns;
        if (thorough) { // and a few degrees either way of each
            for (const double a : p.turns) {
                for (const double by : {-4.0, -2.0, 2.0, 4.0}) {
                    const double b = a + by * kPi / 180;
                    const Box2 bb = bounds(transformed(p.hull, b, {}));
                    if (bb.max.x - bb.min.x <= roomW + tol &&
                        bb.max.y - bb.min.y <= so.height - 2 * so.margin + tol) {
                        turns.push_back(b);
                    }
                }
            }
        }
        for (const double a : turns) {
            std::vector<Polygon2> feet;
            for (const Polygon2& q : p.shapes) {
                feet.push_back(offsetConvex(transformed(q, a, {}), gap / 2));
            }
            const Box2 cb = bounds(transformed(p.hull, a, {}));
            const double w = cb.max.x - cb.min.x;
            auto hits = [&](Vec2 sh) {
                return std::any_of(feet.begin(), feet.end(), [&](const Polygon2& q) {
                    return sheet.hits(moved(q, sh), tol);
                });
            };
            auto travel = [&](Vec2 sh, Vec2 d) {
                double t = INFINITY;
                for (const Polygon2& q : feet) {
                    t = std::min(t, sheet.travel(moved(q, sh), d));
                }
                return t;
            };
            const int starts = thorough ? 64 : 16;
            for (int j = 0; j <= starts; ++j) {
                Vec2 sh{so.margin + std::max(0.0, roomW - w) * j / starts - cb.min.x,
                        so.height - so.margin - cb.max.y};
                if (hits(sh)) {
                    continue;
                }
                for (int step = 0; step < 20; ++step) {
                    const double down = std::min(cb.min.y + sh.y - so.margin, travel(sh, {0, -1}));
                    sh.y -= std::max(0.0, down);
                    const double left = std::min(cb.min.x + sh.x - so.margin, travel(sh, {-1, 0}));
                    sh.x -= std::max(0.0, left);
                    if (down < tol && left < tol) {
                        break;
                    }
                }
                const double sc[2] = {cb.max.y + sh.y, cb.min.x + sh.x};
                if ((sc[0] < score[0] - tol ||
                     (sc[0] < score[0] + tol && sc[1] < score[1] - tol)) &&
                    !hits(sh)) {
                    score[0] = sc[0];
                    score[1] = sc[1];
                    angle = a;
                    shift = sh;
                }
            }
        }
        return std::isfinite(score[0]);
    }

    // Glue order and sheets together (issue 24). The largest piece is glued first; then,
    // of the pieces glued to those before (the most seams to them first, then the larger,
    // then the first made), the first of the next few that fits the open sheet, nested as
    // its own faces and tabs; when none fits, a new sheet takes the first of them. Pieces
    // are renumbered in that order, so piece n is never on a later sheet than piece n + 1.
    // The pieces' seams to each other: piece -> piece -> how many.
    std::vector<std::map<std::size_t, std::size_t>> seamCounts() const {
        const std::size_t n = net_.pieces.size();
        std::vector<std::map<std::size_t, std::size_t>> seams(n);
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
        return seams;
    }

    // How the pieces are being placed: each one's turn, shift and sheet as decided, the open
    // sheet and what covers it, and each piece's outline ready to nest (made once, dropped
    // when its sheet closes).
    struct Placing {
        std::vector<double> angleOf;
        std::vector<Vec2> shiftOf;
        std::vector<std::size_t> sheetOf;
        std::map<std::size_t, Nestable> ready;
        detail::Occupied sheet;
        std::size_t sheetNo = 0;
        bool empty = true;
        double free = 0;                  // the open sheet's room not yet covered
        std::size_t thoroughLeft = 4000;  // thorough nests, at most, for a huge net
        std::vector<std::size_t> onSheet; // the open sheet's pieces
        double roomW = 0, roomH = 0, tol = 0, gap = 0;
    };

    const Nestable& prepared(Placing& pl, std::size_t i) const {
        auto it = pl.ready.find(i);
        if (it == pl.ready.end()) {
            it = pl.ready.emplace(i, nestable(net_.pieces[i], pl.roomW, pl.roomH, pl.tol)).first;
            if (it->second.turns.empty()) {
                throw Error(ErrorCode::InvalidInput,
                            "the sheet is smaller than a piece of the net");
            }
        }
        return it->second;
    }

    // The sheet's pieces nested afresh with rank[r] besides, the largest first (their order on
    // a sheet is not their gluing order): true, with the sheet and their places replaced, if
    // all fit.
    bool repackWith(Placing& pl, std::size_t candidate, double& angle, Vec2& shift) const {
        std::vector<std::size_t> set = pl.onSheet;
        set.push_back(candidate);
        std::stable_sort(set.begin(), set.end(), [&](std::size_t a, std::size_t b) {
            return prepared(pl, a).area > prepared(pl, b).area;
        });
        detail::Occupied trial;
        std::map<std::size_t, std::pair<double, Vec2>> at;
        for (const std::size_t i : set) {
            --pl.thoroughLeft;
            double a = 0;
            Vec2 sh;
            if (!nest(trial, prepared(pl, i), pl.gap, false, a, sh)) {
                return false;
            }
            at[i] = {a, sh};
            for (const Polygon2& q : prepared(pl, i).shapes) {
                trial.add(offsetConvex(transformed(q, a, sh), pl.gap / 2));
            }
        }
        pl.sheet = std::move(trial);
        for (const std::size_t i : pl.onSheet) {
            pl.angleOf[i] = at[i].first;
            pl.shiftOf[i] = at[i].second;
        }
        angle = at[candidate].first;
        shift = at[candidate].second;
        return true;
    }

    // The next piece for the open sheet, of those ranked: the next few, quickly; then, before
    // a sheet is left less than kFull covered, more of them, thoroughly; still under kLeast,
    // the sheet repacked with one more. n if none fits; `repacked` says the last happened.
    std::size_t nextOnSheet(Placing& pl, const std::vector<std::size_t>& rank,
                            const std::vector<std::size_t>& score, double& angle, Vec2& shift,
                            bool& repacked) const {
        const std::size_t n = net_.pieces.size();
        constexpr std::size_t kLook = 8; // candidates tried quickly on the open sheet
        constexpr double kFull = 0.45;   // a sheet covered less is tried thoroughly
        constexpr double kLeast = 0.40;  // and one covered less, with every candidate
        std::size_t chosen = n;
        for (const bool thorough : {false, true}) {
            if (pl.empty || chosen != n ||
                (thorough && pl.free < (1 - kFull) * pl.roomW * pl.roomH)) {
                break;
            }
            // Under kLeast covered, every candidate while the thorough budget lasts.
            const bool last = pl.free > (1 - kLeast) * pl.roomW * pl.roomH && pl.thoroughLeft > 0;
            const std::size_t look = !thorough ? kLook : last ? rank.size() : 4 * kLook;
            for (std::size_t r = 0; r < rank.size() && r < look; ++r) {
                if ((score[rank[r]] > 0 || score[rank[0]] == 0) &&
                    prepared(pl, rank[r]).area < pl.free) {
                    pl.thoroughLeft -= thorough && pl.thoroughLeft > 0 ? 1 : 0;
                    if (nest(pl.sheet, prepared(pl, rank[r]), pl.gap, thorough, angle, shift)) {
                        chosen = rank[r];
                        break;
                    }
                }
            }
        }
        for (std::size_t r = 0;
             chosen == n && !pl.empty && pl.free > (1 - kLeast) * pl.roomW * pl.roomH &&
             r < rank.size() && r < 4 * kLook && pl.thoroughLeft > 0;
             ++r) {
            if ((score[rank[r]] == 0 && score[rank[0]] > 0) ||
                prepared(pl, rank[r]).area >= pl.free) {
                continue;
            }
            if (repackWith(pl, rank[r], angle, shift)) {
                chosen = rank[r];
                repacked = true;
            }
        }
        return chosen;
    }

    // The pieces renumbered in gluing order, each moved to its place on its sheet, with the
    // numbers of the earlier pieces it joins.
    void renumber(const std::vector<std::size_t>& order, const Placing& pl,
                  const std::vector<std::map<std::size_t, std::size_t>>& seams) {
        const std::size_t n = net_.pieces.size();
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
            const double a = pl.angleOf[i];
            const Vec2 sh = pl.shiftOf[i];
            piece.sheet = pl.sheetOf[i];
            for (NetFace& f : piece.faces) {
                f.outline = transformed(f.outline, a, sh);
            }
            for (NetTab& t : piece.tabs) {
                t.outline = transformed(t.outline, a, sh);
            }
            for (NetFold& f : piece.folds) {
                f.p = transformed({f.p}, a, sh)[0];
                f.q = transformed({f.q}, a, sh)[0];
            }
            pieces.push_back(std::move(piece));
        }
        net_.pieces = std::move(pieces);
    }

    // Glue order and sheets together (issue 24). The largest piece is glued first; then,
    // of the pieces glued to those before (the most seams to them first, then the larger,
    // then the first made), the first of the next few that fits the open sheet, nested as
    // its own faces and tabs; when none fits, a new sheet takes the first of them. Pieces
    // are renumbered in that order, so piece n is never on a later sheet than piece n + 1.
    void orderAndPlace() {
        const std::size_t n = net_.pieces.size();
        const std::vector<std::map<std::size_t, std::size_t>> seams = seamCounts();
        const SheetOptions& so = o_.sheet;
        Placing pl;
        // Tabs: at least 2 mm between pieces, for the scissors.
        pl.gap = std::max(so.gap, o_.tabs ? 2 / millimetresPer(so.units) : 0.0);
        pl.tol = 1e-9 * std::max(so.width, so.height);
        pl.roomW = so.width - 2 * so.margin;
        pl.roomH = so.height - 2 * so.margin;
        pl.free = pl.roomW * pl.roomH;
        pl.angleOf.assign(n, 0);
        pl.shiftOf.assign(n, Vec2{});
        pl.sheetOf.assign(n, 0);
        std::vector<std::size_t> order, score(n, 0);
        std::vector<std::uint8_t> taken(n, 0);
        for (std::size_t step = 0; step < n; ++step) {
            std::vector<std::size_t> rank;
            for (std::size_t i = 0; i < n; ++i) {
                if (!taken[i]) {
                    rank.push_back(i);
                }
            }
            std::stable_sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) {
                if (score[a] != score[b]) {
                    return score[a] > score[b];
                }
                return net_.pieces[a].faces.size() > net_.pieces[b].faces.size();
            });
            double angle = 0;
            Vec2 shift;
            bool repacked = false;
            std::size_t chosen = nextOnSheet(pl, rank, score, angle, shift, repacked);
            if (chosen == n) {
                if (!pl.empty) {
                    pl.sheet = detail::Occupied();
                    ++pl.sheetNo;
                    pl.free = pl.roomW * pl.roomH;
                    for (const std::size_t i : pl.onSheet) {
                        pl.ready.erase(i);
                    }
                    pl.onSheet.clear();
                }
                chosen = rank[0];
                nest(pl.sheet, prepared(pl, chosen), pl.gap, false, angle, shift);
            }
            pl.empty = false;
            pl.free -= prepared(pl, chosen).area;
            if (!repacked) {
                for (const Polygon2& q : prepared(pl, chosen).shapes) {
                    pl.sheet.add(offsetConvex(transformed(q, angle, shift), pl.gap / 2));
                }
            }
            pl.onSheet.push_back(chosen);
            taken[chosen] = 1;
            order.push_back(chosen);
            pl.angleOf[chosen] = angle;
            pl.shiftOf[chosen] = shift;
            pl.sheetOf[chosen] = pl.sheetNo;
            for (const auto& [j, count] : seams[chosen]) {
                score[j] += count;
            }
        }
        net_.sheetCount = n == 0 ? 0 : pl.sheetNo + 1;
        renumber(order, pl, seams);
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
    std::vector<std::int64_t> pieceOf_; // per sphere face: its piece, -1 before it has one
    std::vector<std::size_t> indexOf_;  // per sphere face: its index in the piece
    std::vector<std::uint8_t> folded_;  // per edge
    std::size_t shortCount_ = 0;
    std::vector<Polygon2> hull_;
    Growth g_;
    const Vec3& up_ = g_.up;
    bool firstPass_ = true; // reserved faces wait for the last pass
    std::vector<std::uint32_t> byHeight_;
    std::size_t nextUnplaced_ = 0, nextSeed_ = 0;
};

} // namespace

Net unfoldNet(const Dome& d, const NetOptions& o) {
    checkSheetOptions(o.sheet);
    // The fewest pieces of a few tries, lone faces first: each "highest" axis (up, then
    // tilted ones around it) with each seed rule. The few best so far, best first:
    constexpr std::size_t kKept = 3;
    std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::unique_ptr<Unfolder>>> kept;
    // Each try is grown again while it leaves a face alone, each time with a face beside
    // each lone one held back for it. About 30,000 faces grown in all and at most 120
    // growths, so a big net has time for fewer; but always the upright try with its
    // retries (both seed rules).
    constexpr double kTilts[] = {0, 40, 70, 23, 55, 90, 10};
    constexpr int kRetries = 4;
    const std::size_t faces = std::max<std::size_t>(1, d.panels.size());
    std::size_t budget = std::clamp<std::size_t>(30000 / faces, 2 * (kRetries + 1), 120);
    // Then, while the budget lasts, more tilts spread by the golden angle.
    for (std::size_t i = 0; budget > 0 && i < 64; ++i) {
        const double tilt = i < std::size(kTilts) ? kTilts[i] : std::fmod(137.508 * i, 180.0);
        const double t = tilt * kPi / 180, azimuth = tilt * 2.39996; // the golden angle
        for (const int rule : {0, 2}) {
            Growth g;
            g.up = {std::sin(t) * std::cos(azimuth), std::sin(t) * std::sin(azimuth), std::cos(t)};
            g.seedRule = rule;
            g.reserved.assign(d.sphere.faceCount(), 0);
            for (int retry = 0; budget > 0; ++retry) {
                --budget;
                auto u = std::make_unique<Unfolder>(d, o, g);
                u->growAll();
                const auto lone = u->loneFaces();
                bool more = false;
                for (std::size_t j = 0; j < lone.size() && retry < kRetries; ++j) {
                    const std::int64_t partner = u->partnerOf(lone[j]);
                    if (partner >= 0 && !g.reserved[static_cast<std::size_t>(partner)]) {
                        g.reserved[static_cast<std::size_t>(partner)] = 1;
                        more = true;
                    }
                }
                const std::pair<std::size_t, std::size_t> key{lone.size(), u->pieceCount()};
                const auto at = std::find_if(kept.begin(), kept.end(),
                                             [&](const auto& k) { return key < k.first; });
                if (at - kept.begin() < static_cast<std::ptrdiff_t>(kKept)) {
                    kept.insert(at, {key, std::move(u)});
                    kept.resize(std::min(kept.size(), kKept));
                }
                if (!more) {
                    break;
                }
            }
        }
    }
    // A small net has time to nest each of them: the fewest sheets, then pieces, of those
    // with as few lone faces as the best.
    std::optional<Net> best;
    std::pair<std::size_t, std::size_t> bestSheets{SIZE_MAX, SIZE_MAX};
    const std::size_t nested = faces <= 2000 ? kept.size() : 1;
    for (std::size_t i = 0; i < nested && kept[i].first.first == kept[0].first.first; ++i) {
        Net net = kept[i].second->finish();
        const std::pair<std::size_t, std::size_t> key{net.sheetCount, net.pieces.size()};
        if (key < bestSheets) {
            bestSheets = key;
            best = std::move(net);
        }
    }
    return std::move(*best);
}

} // namespace geodome
