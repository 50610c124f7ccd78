#include "layout.hpp"

#include "core/error.hpp"
#include "core/measure.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <string>

namespace geodome {
namespace {

constexpr double kPi = 3.14159265358979323846;

} // namespace

void checkSheetOptions(const SheetOptions& o) {
    auto check = [&o](double v, bool positive, const char* what) {
        if (!std::isfinite(v) || v < 0 || (positive && v == 0)) {
            throw Error(ErrorCode::InvalidInput, std::string(what) + " must be a length " +
                                                     (positive ? "> 0" : ">= 0") + ": got " +
                                                     formatLength(v, o.units));
        }
    };
    check(o.width, true, "--sheet width");
    check(o.height, true, "--sheet height");
    check(o.margin, false, "--margin");
    check(o.gap, false, "--gap");
    check(o.kerf, false, "--kerf");
    if (2 * o.margin >= std::min(o.width, o.height)) {
        throw Error(ErrorCode::InvalidInput, "--margin leaves no room on the sheet");
    }
}

namespace {

Polygon2 moved(const Polygon2& p, Vec2 by) {
    return transformed(p, 0, by);
}

// Placed shapes on one sheet, for collision checks.
struct Occupied {
    std::vector<Polygon2> shapes;
    std::vector<Box2> boxes;
    void add(const Polygon2& p) {
        shapes.push_back(p);
        boxes.push_back(bounds(p));
    }
    bool hits(const Polygon2& p, double tol) const {
        const Box2 b = bounds(p);
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            if (b.overlaps(boxes[i], tol) && convexOverlap(p, shapes[i], tol)) {
                return true;
            }
        }
        return false;
    }
    // How far p can travel along d (unit, axis-aligned here) before it touches anything.
    double travel(const Polygon2& p, Vec2 d) const {
        const Box2 b = bounds(p);
        double best = INFINITY;
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            const Box2& o = boxes[i];
            const bool inPath = d.y != 0 ? (o.min.x < b.max.x && b.min.x < o.max.x &&
                                            (d.y < 0 ? o.min.y < b.max.y : o.max.y > b.min.y))
                                         : (o.min.y < b.max.y && b.min.y < o.max.y &&
                                            (d.x < 0 ? o.min.x < b.max.x : o.max.x > b.min.x));
            if (inPath) {
                best = std::min(best, travelUntilContact(p, shapes[i], d));
            }
        }
        return best;
    }
};

struct Placement {
    bool found = false;
    double angle = 0;
    Vec2 shift;
    double score[2] = {INFINITY, INFINITY};
};

// Bottom-left fill: start high up at a few x positions, then drop and slide left in turn.
Placement placeOn(const Occupied& sheet, const Polygon2& outline, const SheetOptions& o) {
    Placement best;
    const double tol = 1e-9 * std::max(o.width, o.height);
    std::vector<double> angles;
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const Vec2 e = outline[(i + 1) % outline.size()] - outline[i];
        angles.push_back(-std::atan2(e.y, e.x));
        angles.push_back(-std::atan2(e.y, e.x) + kPi);
    }
    for (double angle : angles) {
        const Polygon2 cut = offsetConvex(transformed(outline, angle, {}), o.kerf / 2);
        const Polygon2 foot = o.gap > 0 ? offsetConvex(cut, o.gap / 2) : cut;
        const Box2 cb = bounds(cut);
        const double w = cb.max.x - cb.min.x, h = cb.max.y - cb.min.y;
        if (w > o.width - 2 * o.margin + tol || h > o.height - 2 * o.margin + tol) {
            continue;
        }
        constexpr int kStarts = 16;
        for (int j = 0; j <= kStarts; ++j) {
            Vec2 shift{o.margin + (o.width - 2 * o.margin - w) * j / kStarts - cb.min.x,
                       o.height - o.margin - cb.max.y};
            if (sheet.hits(moved(foot, shift), tol)) {
                continue;
            }
            for (int step = 0; step < 40; ++step) {
                const double down = std::min(cb.min.y + shift.y - o.margin,
                                             sheet.travel(moved(foot, shift), {0, -1}));
                shift.y -= std::max(0.0, down);
                const double left = std::min(cb.min.x + shift.x - o.margin,
                                             sheet.travel(moved(foot, shift), {-1, 0}));
                shift.x -= std::max(0.0, left);
                if (down < tol && left < tol) {
                    break;
                }
            }
            const double score[2] = {cb.max.y + shift.y, cb.min.x + shift.x};
            if (!sheet.hits(moved(foot, shift), tol) &&
                (score[0] < best.score[0] - tol ||
                 (score[0] < best.score[0] + tol && score[1] < best.score[1] - tol))) {
                best = {true, angle, shift, {score[0], score[1]}};
            }
        }
    }
    return best;
}

} // namespace

std::vector<std::size_t> panelSerials(const Dome& dome) {
    std::vector<std::size_t> serial(dome.sphere.faceCount(), 0);
    for (std::size_t i = 0; i < dome.panels.size(); ++i) {
        serial[dome.panels[i]] = i + 1;
    }
    return serial;
}

SheetLayout layOutPanels(const Dome& dome, const CutList& cl, const SheetOptions& o) {
    checkSheetOptions(o);
    const std::vector<std::size_t> serial = panelSerials(dome);
    std::vector<std::uint32_t> order(dome.panels.begin(), dome.panels.end());
    auto typeOf = [&](std::uint32_t f) { return static_cast<std::size_t>(cl.panelTypeOfFace[f]); };
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return cl.panels[typeOf(a)].area > cl.panels[typeOf(b)].area + 1e-12;
    });
    std::vector<Occupied> sheets;
    SheetLayout layout;
    layout.panels.resize(dome.panels.size());
    for (std::uint32_t f : order) {
        const PanelType& t = cl.panels[typeOf(f)];
        Polygon2 outline;
        for (const auto& c : t.outline) {
            outline.push_back({c[0], c[1]});
        }
        Placement pl;
        std::size_t s = 0;
        for (; s < sheets.size() && !pl.found; ++s) {
            pl = placeOn(sheets[s], outline, o);
        }
        if (!pl.found) {
            sheets.emplace_back();
            s = sheets.size();
            pl = placeOn(sheets.back(), outline, o);
            if (!pl.found) {
                const Box2 b = bounds(outline);
                throw Error(ErrorCode::InvalidInput,
                            "the sheet (" + formatLength(o.width, o.units) + " x " +
                                formatLength(o.height, o.units) + ", margin " +
                                formatLength(o.margin, o.units) + ") is smaller than panel " +
                                t.name + " (" + formatLength(b.max.x - b.min.x, o.units) + " x " +
                                formatLength(b.max.y - b.min.y, o.units) + ")");
            }
        }
        PlacedPanel& p = layout.panels[serial[f] - 1];
        p.face = f;
        p.type = typeOf(f);
        p.serial = serial[f];
        p.sheet = s - 1;
        p.outline = transformed(outline, pl.angle, pl.shift);
        p.cut = offsetConvex(p.outline, o.kerf / 2);
        sheets[p.sheet].add(o.gap > 0 ? offsetConvex(p.cut, o.gap / 2) : p.cut);
        layout.usedFraction += t.area;
    }
    layout.sheetCount = sheets.size();
    layout.usedFraction /=
        static_cast<double>(std::max<std::size_t>(1, sheets.size())) * o.width * o.height;
    return layout;
}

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

Box2 unite(Box2 a, const Box2& b) {
    a.min = {std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y)};
    a.max = {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y)};
    return a;
}

} // namespace

Net unfoldNet(const Dome& d, const NetOptions& o) {
    checkSheetOptions(o.sheet);
    const Polyhedron& p = d.sphere;
    const Adjacency& adj = d.adjacency;
    const double reserve = o.tabs ? o.tabHeight : 0;
    const double roomW = o.sheet.width - 2 * o.sheet.margin - 2 * reserve;
    const double roomH = o.sheet.height - 2 * o.sheet.margin - 2 * reserve;
    const double tol = 1e-9 * p.radius;

    // The edge across each face side, and the face beyond it (if kept).
    auto edgeAt = [&](std::uint32_t f, std::size_t side) {
        const auto c = p.face(f);
        return adj.edgeBetween(c[side], c[(side + 1) % c.size()]);
    };
    auto across = [&](std::uint32_t f, std::uint32_t e) {
        const auto faces = adj.edgeFaces[e];
        const std::uint32_t g = faces[0] == f ? faces[1] : faces[0];
        return d.panelKept[g] ? static_cast<std::int64_t>(g) : std::int64_t{-1};
    };

    std::vector<std::uint8_t> placed(p.faceCount(), 0);
    std::size_t remaining = d.panels.size();
    Net net;
    std::vector<std::uint8_t> folded(adj.edgeVertices.size(), 0);
    while (remaining > 0) {
        std::uint32_t seed = 0;
        double top = -INFINITY;
        for (std::uint32_t f : d.panels) {
            if (!placed[f]) {
                Vec3 c{};
                for (std::uint32_t v : p.face(f)) {
                    c = c + p.positions[v];
                }
                if (c.z > top + tol) {
                    top = c.z;
                    seed = f;
                }
            }
        }
        NetPiece piece;
        Occupied occupied;
        Box2 box;
        std::map<std::uint32_t, std::size_t> index; // face -> index in piece
        auto add = [&](std::uint32_t f, Polygon2 shape, int parent) {
            index[f] = piece.faces.size();
            piece.faces.push_back({f, shape, parent});
            occupied.add(shape);
            box = unite(box, bounds(shape));
            placed[f] = 1;
            --remaining;
        };
        const Polygon2 first = faceShape(p, seed);
        const Box2 fb = bounds(first);
        if (fb.max.x - fb.min.x > roomW || fb.max.y - fb.min.y > roomH) {
            throw Error(ErrorCode::InvalidInput, "the sheet is smaller than a panel of the net");
        }
        add(seed, first, -1);
        std::deque<std::uint32_t> queue{seed};
        while (!queue.empty()) {
            const std::uint32_t f = queue.front();
            queue.pop_front();
            const NetFace here = piece.faces[index[f]];
            const std::size_t k = here.outline.size();
            for (std::size_t side = 0; side < k; ++side) {
                const std::uint32_t e = edgeAt(f, side);
                const std::int64_t g = across(f, e);
                if (g < 0 || placed[static_cast<std::size_t>(g)]) {
                    continue;
                }
                const auto gf = static_cast<std::uint32_t>(g);
                // In g the shared edge runs the other way: from f's corner side+1 to side.
                const auto fc = p.face(f);
                const std::uint32_t u = fc[side], v = fc[(side + 1) % k];
                const Polygon2 local = faceShape(p, gf);
                const std::size_t gv = cornerOf(p, gf, v), gu = cornerOf(p, gf, u);
                const Polygon2 shape = alignEdge(local, local[gv], local[gu],
                                                 here.outline[(side + 1) % k], here.outline[side]);
                const Box2 grown = unite(box, bounds(shape));
                if (grown.max.x - grown.min.x > roomW || grown.max.y - grown.min.y > roomH) {
                    continue;
                }
                if (occupied.hits(shape, 1e-7 * p.radius)) {
                    continue;
                }
                add(gf, shape, static_cast<int>(index[f]));
                piece.folds.push_back(
                    {index[f], index[gf], e, here.outline[side], here.outline[(side + 1) % k]});
                folded[e] = 1;
                queue.push_back(gf);
            }
        }
        net.pieces.push_back(std::move(piece));
    }

    // Cut edges, numbered the same on both sides; the base edges carry 0.
    std::map<std::uint32_t, int> numbers;
    for (std::uint32_t e : d.struts) {
        if (!folded[e] && d.panelsOn(e) == 2) {
            numbers[e] = static_cast<int>(numbers.size()) + 1;
        }
    }
    for (NetPiece& piece : net.pieces) {
        for (std::size_t i = 0; i < piece.faces.size(); ++i) {
            const std::size_t k = piece.faces[i].outline.size();
            for (std::size_t side = 0; side < k; ++side) {
                const std::uint32_t e = edgeAt(piece.faces[i].face, side);
                if (!folded[e]) {
                    piece.cuts.push_back({i, side, e, numbers.count(e) ? numbers[e] : 0});
                }
            }
        }
    }

    // Tabs: on one side of each glued pair, the first side with room, shrinking to fit.
    if (o.tabs) {
        std::vector<Occupied> occupied(net.pieces.size());
        for (std::size_t pi = 0; pi < net.pieces.size(); ++pi) {
            for (const NetFace& f : net.pieces[pi].faces) {
                occupied[pi].add(f.outline);
            }
        }
        std::map<std::uint32_t, std::vector<std::pair<std::size_t, const NetEdge*>>> sides;
        for (std::size_t pi = 0; pi < net.pieces.size(); ++pi) {
            for (const NetEdge& c : net.pieces[pi].cuts) {
                if (c.number > 0) {
                    sides[c.edge].push_back({pi, &c});
                }
            }
        }
        std::vector<std::vector<NetTab>> tabs(net.pieces.size());
        for (const auto& [e, both] : sides) {
            bool done = false;
            for (const auto& [pi, c] : both) {
                const Polygon2& outline = net.pieces[pi].faces[c->face].outline;
                const Vec2 a = outline[c->side], b = outline[(c->side + 1) % outline.size()];
                const double len = norm(b - a);
                const Vec2 t = (1 / len) * (b - a), n{t.y, -t.x};
                // The whole edge first; then the end of it where a slit between two
                // petals of the net is widest; each as tall as fits.
                constexpr double kSpans[][2] = {{0, 1}, {0.35, 1}, {0, 0.65}, {0.55, 1}, {0, 0.45}};
                const double lift = 1e-6 * p.radius; // keeps a tab off every face, exactly
                for (const auto& span : kSpans) {
                    const Vec2 a0 = a + (span[0] * len) * t + lift * n,
                               b0 = a + (span[1] * len) * t + lift * n;
                    const double base = (span[1] - span[0]) * len;
                    for (double h = std::min(o.tabHeight, 0.45 * base * std::tan(kPi / 3));
                         h >= o.minTabHeight && !done; h *= 0.75) {
                        const double inset = h / std::tan(kPi / 3);
                        const Polygon2 tab = {a0, a0 + h * n + inset * t, b0 + h * n - inset * t,
                                              b0};
                        if (!occupied[pi].hits(tab, 0.0)) {
                            occupied[pi].add(tab);
                            tabs[pi].push_back({c->face, e, tab, span[0], span[1]});
                            done = true;
                        }
                    }
                    if (done) {
                        break;
                    }
                }
                if (done) {
                    break;
                }
            }
            net.tabsLeftOut += done ? 0 : 1;
        }
        for (std::size_t pi = 0; pi < net.pieces.size(); ++pi) {
            net.pieces[pi].tabs = std::move(tabs[pi]);
        }
    }

    // Pieces onto sheets, shelf by shelf, tallest first.
    std::vector<Box2> boxes;
    for (const NetPiece& piece : net.pieces) {
        Box2 b;
        for (const NetFace& f : piece.faces) {
            b = unite(b, bounds(f.outline));
        }
        for (const NetTab& t : piece.tabs) {
            b = unite(b, bounds(t.outline));
        }
        boxes.push_back(b);
    }
    std::vector<std::size_t> order(net.pieces.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return boxes[a].max.y - boxes[a].min.y > boxes[b].max.y - boxes[b].min.y;
    });
    const double m = o.sheet.margin, gap = std::max(o.sheet.gap, 2.0 * reserve);
    double x = m, shelfTop = o.sheet.height - m, shelfHeight = 0;
    std::size_t sheet = 0;
    for (std::size_t i : order) {
        const double w = boxes[i].max.x - boxes[i].min.x, h = boxes[i].max.y - boxes[i].min.y;
        if (x + w > o.sheet.width - m) { // next shelf
            x = m;
            shelfTop -= shelfHeight + gap;
            shelfHeight = 0;
        }
        if (shelfTop - h < m) { // next sheet
            ++sheet;
            x = m;
            shelfTop = o.sheet.height - m;
            shelfHeight = 0;
        }
        const Vec2 shift{x - boxes[i].min.x, shelfTop - boxes[i].max.y};
        NetPiece& piece = net.pieces[i];
        piece.sheet = sheet;
        for (NetFace& f : piece.faces) {
            f.outline = moved(f.outline, shift);
        }
        for (NetTab& t : piece.tabs) {
            t.outline = moved(t.outline, shift);
        }
        for (NetFold& f : piece.folds) {
            f.p = f.p + shift;
            f.q = f.q + shift;
        }
        x += w + gap;
        shelfHeight = std::max(shelfHeight, h);
    }
    net.sheetCount = net.pieces.empty() ? 0 : sheet + 1;
    return net;
}

} // namespace geodome
