// Dome placement and cut. A dome is cut at a ring of hubs: of the levels (heights of hubs
// for GD, of panel centres for GP) whose base is clean, the one whose kept height fraction
// is nearest the request. Clean (GD): every hub keeps at least four struts and every strut
// at least one panel, so no strut hangs below the base and no base hub is a spike; the dome
// is a disk. Clean (GP): whole panels, each joined to at least two others; a disk. This
// convention reproduces every published count in ../shared/reference/.
#include "dome.hpp"

#include "core/base_net.hpp"
#include "core/error.hpp"
#include "core/measure.hpp"
#include "detail/shelter.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>

namespace geodome {
namespace {

// The shortest text that reads back as x.
std::string shortest(double x) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

struct Mat3 {
    double a[3][3];
    Vec3 operator()(Vec3 v) const {
        return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z,
                a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
                a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
    }
};

// The rotation taking unit vector d to +z about the axis d x z (Rodrigues).
Mat3 rotationToTop(Vec3 d) {
    const Vec3 z{0, 0, 1};
    const Vec3 axis = cross(d, z);
    const double s = norm(axis), c = dot(d, z);
    if (s < 1e-15) {
        return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    }
    const Vec3 k = axis / s;
    const double t = 1 - c;
    return {{{c + k.x * k.x * t, k.x * k.y * t - k.z * s, k.x * k.z * t + k.y * s},
             {k.y * k.x * t + k.z * s, c + k.y * k.y * t, k.y * k.z * t - k.x * s},
             {k.z * k.x * t - k.y * s, k.z * k.y * t + k.x * s, c + k.z * k.z * t}}};
}

struct Selection {
    std::vector<std::uint8_t> hub, strut, panel;
    double lowest = 0;
};

// GD: of the hubs it has not dropped, the largest set in which every hub keeps at least
// minStruts struts (all of its own if it has fewer: a tetrahedron's 3, issue 27), a strut
// being kept while both its hubs are and a panel on it is, and a
// panel while all its corners are. Starting from the whole sphere, dropHub removes a hub
// and peels at once whatever that leaves short, so that raising the cut level from the
// bottom up drops each hub, strut and panel once over all levels: linear time in all. The
// set reached is the greatest one within the hubs left, whatever the order of drops.
class Peeler {
  public:
    Peeler(const Polyhedron& p, const Adjacency& adj, int minStruts)
        : hub(p.vertexCount(), 1), strut(adj.edgeVertices.size(), 1), panel(p.faceCount(), 1),
          hubs(static_cast<std::int64_t>(p.vertexCount())),
          strutCount(static_cast<std::int64_t>(adj.edgeVertices.size())),
          panelCount(static_cast<std::int64_t>(p.faceCount())), p_(p), adj_(adj),
          minStruts_(minStruts), struts_(p.vertexCount()), panelsOn_(adj.edgeVertices.size(), 2) {
        for (std::uint32_t v = 0; v < p.vertexCount(); ++v) {
            struts_[v] = static_cast<int>(adj.valence(v));
        }
    }

    void dropHub(std::uint32_t v) {
        if (!hub[v]) {
            return;
        }
        hub[v] = 0;
        --hubs;
        stack_.push_back(v);
        while (!stack_.empty()) {
            const std::uint32_t h = stack_.back();
            stack_.pop_back();
            for (std::uint32_t f : adj_.ringOfFaces(h)) {
                if (panel[f]) {
                    dropPanel(f);
                }
            }
            for (std::size_t i = 0; i < adj_.valence(h); ++i) {
                const std::uint32_t e = adj_.ringEdge(h, i);
                if (strut[e]) {
                    dropStrut(e);
                }
            }
        }
    }

    std::vector<std::uint8_t> hub, strut, panel;
    std::int64_t hubs, strutCount, panelCount;

  private:
    void dropPanel(std::uint32_t f) {
        panel[f] = 0;
        --panelCount;
        const auto c = p_.face(f);
        for (std::size_t i = 0; i < c.size(); ++i) {
            const std::uint32_t e = adj_.edgeBetween(c[i], c[(i + 1) % c.size()]);
            if (--panelsOn_[e] == 0 && strut[e]) {
                dropStrut(e);
            }
        }
    }
    void dropStrut(std::uint32_t e) {
        strut[e] = 0;
        --strutCount;
        for (std::uint32_t a : adj_.edgeVertices[e]) {
            if (--struts_[a] < std::min(minStruts_, static_cast<int>(adj_.valence(a))) && hub[a]) {
                hub[a] = 0;
                --hubs;
                stack_.push_back(a);
            }
        }
    }

    const Polyhedron& p_;
    const Adjacency& adj_;
    int minStruts_;
    std::vector<int> struts_;   // kept struts at each hub
    std::vector<int> panelsOn_; // kept panels on each edge
    std::vector<std::uint32_t> stack_;
};

// Indices 0..n-1 ordered by key, ascending; ties by index.
std::vector<std::uint32_t> orderBy(const std::vector<double>& key) {
    std::vector<std::uint32_t> order(key.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return key[a] < key[b] || (key[a] == key[b] && a < b);
    });
    return order;
}

// How a cut at each candidate level turns out: is it clean, and how low is its lowest hub.
struct LevelResult {
    bool clean = false;
    double lowest = 0;
};

// GD, every level (descending) at once, bottom up: see Peeler. A clean dome is a disk
// (V - E + F = 1) or the whole sphere; the peeling already gives every hub minStruts and
// every strut a panel.
std::vector<LevelResult> sweepGeodesic(const Polyhedron& p, const Adjacency& adj,
                                       const std::vector<double>& levels, double tol,
                                       int minStruts) {
    std::vector<double> z(p.vertexCount());
    for (std::uint32_t v = 0; v < p.vertexCount(); ++v) {
        z[v] = p.positions[v].z;
    }
    const std::vector<std::uint32_t> up = orderBy(z);
    Peeler peel(p, adj, minStruts);
    std::vector<LevelResult> out(levels.size());
    std::size_t below = 0, lowest = 0;
    for (std::size_t li = levels.size(); li-- > 0;) {
        while (below < up.size() && z[up[below]] < levels[li] - tol) {
            peel.dropHub(up[below++]);
        }
        while (lowest < up.size() && !peel.hub[up[lowest]]) {
            ++lowest;
        }
        const bool whole = peel.panelCount == static_cast<std::int64_t>(p.faceCount());
        out[li].clean =
            peel.panelCount > 0 && (whole || peel.hubs - peel.strutCount + peel.panelCount == 1);
        out[li].lowest = lowest < up.size() ? z[up[lowest]] : INFINITY;
    }
    return out;
}

// GP, every level (descending) at once, top down: a level keeps the panels whose centres
// are at or above it, so each level adds panels and nothing leaves. Clean: a disk (or the
// whole sphere) whose panels each join two others.
std::vector<LevelResult> sweepGoldberg(const Polyhedron& p, const Adjacency& adj,
                                       const std::vector<double>& panelZ,
                                       const std::vector<double>& levels, double tol) {
    std::vector<double> negated(panelZ.size());
    for (std::size_t f = 0; f < panelZ.size(); ++f) {
        negated[f] = -panelZ[f];
    }
    const std::vector<std::uint32_t> down = orderBy(negated);
    std::vector<std::uint8_t> panel(p.faceCount(), 0);
    std::vector<int> hubRefs(p.vertexCount(), 0), joined(p.faceCount(), 0);
    std::int64_t nv = 0, ne = 0, nf = 0, lonely = 0; // lonely: kept panels joined to < 2
    double lowest = INFINITY;
    std::vector<LevelResult> out(levels.size());
    std::size_t next = 0;
    for (std::size_t li = 0; li < levels.size(); ++li) {
        while (next < down.size() && panelZ[down[next]] >= levels[li] - tol) {
            const std::uint32_t f = down[next++];
            panel[f] = 1;
            ++nf;
            const auto c = p.face(f);
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (hubRefs[c[i]]++ == 0) {
                    ++nv;
                    lowest = std::min(lowest, p.positions[c[i]].z);
                }
                const auto faces = adj.edgeFaces[adj.edgeBetween(c[i], c[(i + 1) % c.size()])];
                const std::uint32_t g = faces[0] == f ? faces[1] : faces[0];
                if (!panel[g]) {
                    ++ne; // a new strut
                    continue;
                }
                ++joined[f];
                if (++joined[g] == 2) {
                    --lonely;
                }
            }
            lonely += joined[f] < 2;
        }
        const bool whole = nf == static_cast<std::int64_t>(p.faceCount());
        out[li].clean = nf > 0 && (whole || (nv - ne + nf == 1 && (nf == 1 || lonely == 0)));
        out[li].lowest = lowest;
    }
    return out;
}

// The dome cut at one level, as masks.
Selection select(const Polyhedron& p, const Adjacency& adj, const std::vector<double>& panelZ,
                 double level, double tol, int minStruts) {
    Selection s;
    if (p.kind == PolyhedronKind::Geodesic) {
        Peeler peel(p, adj, minStruts);
        for (std::uint32_t v = 0; v < p.vertexCount(); ++v) {
            if (p.positions[v].z < level - tol) {
                peel.dropHub(v);
            }
        }
        s.hub = std::move(peel.hub);
        s.strut = std::move(peel.strut);
        s.panel = std::move(peel.panel);
    } else {
        s.hub.assign(p.vertexCount(), 0);
        s.strut.assign(adj.edgeVertices.size(), 0);
        s.panel.assign(p.faceCount(), 0);
        for (std::size_t f = 0; f < p.faceCount(); ++f) {
            s.panel[f] = panelZ[f] >= level - tol;
            if (s.panel[f]) {
                for (std::uint32_t v : p.face(f)) {
                    s.hub[v] = 1;
                }
            }
        }
        for (std::size_t e = 0; e < s.strut.size(); ++e) {
            s.strut[e] = s.panel[adj.edgeFaces[e][0]] || s.panel[adj.edgeFaces[e][1]];
        }
    }
    s.lowest = INFINITY;
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
        if (s.hub[v]) {
            s.lowest = std::min(s.lowest, p.positions[v].z);
        }
    }
    return s;
}

std::vector<std::uint32_t> indicesOf(const std::vector<std::uint8_t>& mask) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (mask[i]) {
            out.push_back(static_cast<std::uint32_t>(i));
        }
    }
    return out;
}

} // namespace

Vec3 upDirection(Up up, Base base) {
    const BaseNet& net = baseNet(base);
    const Vec3 o = net.position(net.vertexAt(0, Corner::O));
    const Vec3 a = net.position(net.vertexAt(0, Corner::A));
    const Vec3 b = net.position(net.vertexAt(0, Corner::B));
    switch (up) {
    case Up::Vertex:
        return b;
    case Up::Face:
        return normalized(o + a + b);
    case Up::Edge:
        return normalized(o + b);
    }
    return b;
}

double azimuthDegrees(Vec3 q) {
    double a = std::atan2(q.y, q.x) * 180.0 / 3.14159265358979323846;
    if (a < 0) {
        a += 360.0;
    }
    return a >= 360.0 ? a - 360.0 : a;
}

namespace {

// The dome options a polyhedron can take, checked before any work.
void checkDomeOptions(const Polyhedron& p, const DomeOptions& options) {
    if (options.cut && !(*options.cut > 0.0 && *options.cut <= 1.0)) {
        throw Error(ErrorCode::InvalidInput,
                    "--cut must be a fraction of the height in (0, 1], like 5/8 or 0.6: got " +
                        shortest(*options.cut));
    }
    if (options.flatBase && p.kind == PolyhedronKind::Goldberg) {
        throw Error(
            ErrorCode::InvalidInput,
            "--flat-base moves hubs, which would bend GP panels out of flat; it is for GD domes");
    }
    if (options.flatBase && !options.cut) {
        throw Error(ErrorCode::InvalidInput,
                    "--flat-base needs a --cut: a whole sphere has no base");
    }
    if (!(options.stretch >= 0.25 && options.stretch <= 4)) {
        throw Error(ErrorCode::InvalidInput,
                    "--stretch must be a ratio of height to width in [0.25, 4], like 1.25, 0.8 "
                    "or 5/4: got " +
                        shortest(options.stretch));
    }
    detail::checkShelterOptions(p, options);
}

// The sphere turned so that --up is on top, and on a spheroid, with its adjacency.
Dome placedSphere(const Polyhedron& p, const DomeOptions& options) {
    Dome d;
    d.up = options.up;
    d.sphere = p;
    const Mat3 rot = rotationToTop(upDirection(options.up, p.base));
    for (Vec3& v : d.sphere.positions) {
        v = rot(v);
    }
    // The spheroid (issue 27): along its ray, a point at distance a on the sphere goes to
    // a / sqrt(sin^2 + cos^2 / k^2) of the polar angle, and every other point (a planar GP's
    // corners, outside the sphere) by the same factor.
    const double k = options.stretch;
    if (k != 1.0) {
        d.sphere.stretch = k;
        for (Vec3& v : d.sphere.positions) {
            const double uz = v.z / norm(v);
            v = v / std::sqrt(1 - uz * uz + uz * uz / (k * k));
        }
    }
    d.adjacency = computeAdjacency(d.sphere);
    return d;
}

// Each face's height (see below), for the cut and for GP levels.
std::vector<double> panelHeights(const Polyhedron& s, double k) {
    const double r = s.radius;
    // A panel's height: where it touches the sphere (a planar GP's tangent point; a GD
    // face's normal through its middle), or on a spheroid its corners' mean.
    std::vector<double> panelZ(s.faceCount());
    for (std::size_t f = 0; f < s.faceCount(); ++f) {
        if (k == 1.0) {
            panelZ[f] = r * faceNormal(s, f).z;
        } else {
            double z = 0;
            for (std::uint32_t v : s.face(f)) {
                z += s.positions[v].z;
            }
            panelZ[f] = z / static_cast<double>(s.face(f).size());
        }
    }
    return panelZ;
}

// The candidate levels of a cut, top down and each once: hub heights (GD) or panel-centre
// heights (GP).
std::vector<double> cutLevels(const Polyhedron& s, const std::vector<double>& panelZ, double tol) {
    std::vector<double> levels;
    if (s.kind == PolyhedronKind::Geodesic) {
        for (const Vec3& v : s.positions) {
            levels.push_back(v.z);
        }
    } else {
        levels = panelZ;
    }
    std::sort(levels.begin(), levels.end(), std::greater<>());
    std::vector<double> distinct;
    for (double z : levels) {
        if (distinct.empty() || distinct.back() - z > tol) {
            distinct.push_back(z);
        }
    }

    return distinct;
}

// The level to cut at and its base rule (the struts a base hub keeps, 4 or 3).
struct CutChoice {
    double level = 0;
    int rule = 4;
};

CutChoice chooseCut(const Polyhedron& s, const Adjacency& adj, const DomeOptions& options,
                    const std::vector<double>& panelZ, const std::vector<double>& distinct,
                    double tol, double hz) {
    // The whole sphere, then the nearest clean cut: the guides' rule (four struts at every
    // hub) when it lands within 1/16 of the height asked for; otherwise, as Class II and III
    // lattices run askew to every horizontal ring, a zigzag base whose valleys have three.
    double chosenLevel = distinct.back();
    int chosenRule = 4;
    if (options.cut) {
        const double want = *options.cut;
        // The highest of the levels nearest the request, among the clean ones.
        auto nearest = [&](int minStruts) {
            const std::vector<LevelResult> results =
                s.kind == PolyhedronKind::Geodesic ? sweepGeodesic(s, adj, distinct, tol, minStruts)
                                                   : sweepGoldberg(s, adj, panelZ, distinct, tol);
            std::optional<double> best;
            double bestGap = INFINITY;
            for (std::size_t li = 0; li < distinct.size(); ++li) {
                const double gap = std::abs((hz - results[li].lowest) / (2 * hz) - want);
                if (results[li].clean && gap < bestGap - 1e-12) {
                    bestGap = gap;
                    best = distinct[li];
                }
            }
            return std::pair{best, bestGap};
        };
        const auto [strict, strictGap] = nearest(4);
        if (strict) {
            chosenLevel = *strict;
        }
        if (s.kind == PolyhedronKind::Geodesic && strictGap > 1.0 / 16) {
            const auto [zigzag, zigzagGap] = nearest(3);
            if (zigzag && zigzagGap < strictGap) {
                chosenLevel = *zigzag;
                chosenRule = 3;
            }
        }
    }
    return {chosenLevel, chosenRule};
}

// Fold angles, hub angles, bevels and panel tabs all take the surface to turn outward at
// every strut of the dome (issue 27: tetrahedral geodesics from 4V on do not, nor a
// sphere's triangulation stretched far onto a spheroid). Checked before --flat-base moves
// the base hubs, which can tip a panel by it inward by a hair (GD(5,2) --up face: three
// struts, 0.006% of the radius) and has always been built so.
void checkConvex(const Dome& d, double k) {
    if (const Dimples dim = findDimples(d.sphere, d.adjacency, &d.panelKept); dim.any()) {
        char pct[32];
        char* end =
            std::to_chars(pct, pct + sizeof pct, 100 * dim.deepest, std::chars_format::general, 2)
                .ptr;
        throw Error(ErrorCode::InvalidInput,
                    polyhedronName(d.sphere) + " is not a convex dome: " +
                        (dim.inward > 0
                             ? "it folds inward at " + std::to_string(dim.inward) +
                                   " struts (by up to " + std::string(pct, end) + "% of the radius)"
                             : std::to_string(dim.empty) + " of its struts have no length") +
                        ", and its struts, hubs and panels would be wrong; export it as a mesh, "
                        "or take a lower frequency, another --base" +
                        (k != 1.0 ? " or a --stretch nearer 1" : ""));
    }
}

// The cut's report, and with --flat-base its base hubs moved onto one level.
void reportCut(Dome& d, const DomeOptions& options, double lowest, double k) {
    const Polyhedron& s = d.sphere;
    const double r = s.radius, hz = k * r;
    if (options.cut) {
        CutReport c;
        c.requested = *options.cut;
        double lo = INFINITY, hi = -INFINITY, radial = 0;
        for (std::uint32_t v : d.hubs) {
            if (d.baseHub[v]) {
                const Vec3 q = s.positions[v];
                lo = std::min(lo, q.z);
                hi = std::max(hi, q.z);
                radial += std::hypot(q.x, q.y);
                ++c.baseHubs;
            }
        }
        if (c.baseHubs == 0) { // the whole sphere was the nearest clean cut
            lo = hi = lowest;
        }
        if (options.flatBase) {
            for (std::uint32_t v : d.hubs) {
                if (d.baseHub[v]) {
                    Vec3& q = d.sphere.positions[v];
                    const double len = norm(q), h = std::hypot(q.x, q.y);
                    // along its meridian: of the sphere, or of the spheroid
                    const double h2 = k == 1.0 ? std::sqrt(len * len - lo * lo)
                                               : r * std::sqrt(1 - lo * lo / (hz * hz));
                    q = {q.x * h2 / h, q.y * h2 / h, lo};
                }
            }
            radial = 0;
            for (std::uint32_t v : d.hubs) {
                if (d.baseHub[v]) {
                    radial += std::hypot(d.sphere.positions[v].x, d.sphere.positions[v].y);
                }
            }
            hi = lo;
        }
        c.kept = (hz - lo) / (2 * hz);
        c.baseHeight = lo;
        c.baseSpread = hi - lo;
        c.baseRadius = c.baseHubs ? radial / static_cast<double>(c.baseHubs) : 0.0;
        c.flatBase = options.flatBase;
        c.minBaseStruts = s.kind == PolyhedronKind::Geodesic ? d.baseRule : 2;
        d.cut = c;
    }
}

} // namespace

Dome makeDome(const Polyhedron& p, const DomeOptions& options) {
    checkDomeOptions(p, options);
    detail::checkShelterOptions(p, options);
    Dome d = placedSphere(p, options);
    const Polyhedron& s = d.sphere;
    const Adjacency& adj = d.adjacency;
    const double k = options.stretch;
    // r is the equator's radius; hz is the half height, the crown's and the floor's z.
    const double r = s.radius, tol = 1e-9 * r, hz = k * r;
    const std::vector<double> panelZ = panelHeights(s, k);
    const std::vector<double> distinct = cutLevels(s, panelZ, tol);
    const CutChoice cut = chooseCut(s, adj, options, panelZ, distinct, tol, hz);
    d.baseRule = cut.rule;
    Selection chosen = select(s, adj, panelZ, cut.level, tol, cut.rule);
    d.hubKept = std::move(chosen.hub);
    d.strutKept = std::move(chosen.strut);
    d.panelKept = std::move(chosen.panel);
    d.baseHub.assign(s.vertexCount(), 0);
    for (std::size_t e = 0; e < adj.edgeVertices.size(); ++e) {
        if (d.strutKept[e] && d.panelsOn(static_cast<std::uint32_t>(e)) == 1) {
            d.baseHub[adj.edgeVertices[e][0]] = 1;
            d.baseHub[adj.edgeVertices[e][1]] = 1;
        }
    }
    d.hubs = indicesOf(d.hubKept);
    d.struts = indicesOf(d.strutKept);
    d.panels = indicesOf(d.panelKept);

    checkConvex(d, k);
    reportCut(d, options, chosen.lowest, k);
    detail::finishShelter(d, options);
    return d;
}

} // namespace geodome
