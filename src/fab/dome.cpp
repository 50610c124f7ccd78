// Dome placement and cut. A dome is cut at a ring of hubs: of the levels (heights of hubs
// for GD, of panel centres for GP) whose base is clean, the one whose kept height fraction
// is nearest the request. Clean (GD): every hub keeps at least four struts and every strut
// at least one panel, so no strut hangs below the base and no base hub is a spike; the dome
// is a disk. Clean (GP): whole panels, each joined to at least two others; a disk. This
// convention reproduces every published count in ../shared/reference/.
#include "dome.hpp"

#include "core/error.hpp"
#include "core/icosahedron_net.hpp"
#include "core/measure.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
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
    bool clean = false;
    double lowest = 0;
};

Selection select(const Polyhedron& p, const Adjacency& adj, const std::vector<double>& panelZ,
                 double level, double tol, int minStruts) {
    const bool gd = p.kind == PolyhedronKind::Geodesic;
    Selection s;
    s.hub.assign(p.vertexCount(), 0);
    s.strut.assign(adj.edgeVertices.size(), 0);
    s.panel.assign(p.faceCount(), 0);
    if (gd) {
        for (std::size_t v = 0; v < p.vertexCount(); ++v) {
            s.hub[v] = p.positions[v].z >= level - tol;
        }
        // Drop spikes until none is left: a hub with fewer than minStruts struts goes, and
        // so does a strut with no panel.
        std::vector<int> struts(p.vertexCount());
        for (bool dropped = true; dropped;) {
            dropped = false;
            for (std::size_t f = 0; f < p.faceCount(); ++f) {
                const auto c = p.face(f);
                s.panel[f] =
                    std::all_of(c.begin(), c.end(), [&](std::uint32_t v) { return s.hub[v] != 0; });
            }
            std::fill(struts.begin(), struts.end(), 0);
            for (std::size_t e = 0; e < s.strut.size(); ++e) {
                const auto [a, b] = adj.edgeVertices[e];
                s.strut[e] = s.hub[a] && s.hub[b] &&
                             (s.panel[adj.edgeFaces[e][0]] || s.panel[adj.edgeFaces[e][1]]);
                struts[a] += s.strut[e];
                struts[b] += s.strut[e];
            }
            for (std::size_t v = 0; v < p.vertexCount(); ++v) {
                if (s.hub[v] && struts[v] < minStruts) {
                    s.hub[v] = 0;
                    dropped = true;
                }
            }
        }
    } else {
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
    std::int64_t nv = 0, ne = 0, nf = 0;
    s.lowest = INFINITY;
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
        if (s.hub[v]) {
            ++nv;
            s.lowest = std::min(s.lowest, p.positions[v].z);
        }
    }
    for (auto k : s.strut) {
        ne += k;
    }
    for (auto k : s.panel) {
        nf += k;
    }
    const bool whole = nf == static_cast<std::int64_t>(p.faceCount());
    if (nf == 0) {
        return s;
    }
    bool clean = whole || nv - ne + nf == 1;
    for (std::size_t e = 0; e < s.strut.size() && clean; ++e) {
        const int panels = s.panel[adj.edgeFaces[e][0]] + s.panel[adj.edgeFaces[e][1]];
        clean = !s.strut[e] || panels > 0;
    }
    if (gd) {
        std::vector<int> struts(p.vertexCount(), 0);
        for (std::size_t e = 0; e < s.strut.size(); ++e) {
            if (s.strut[e]) {
                ++struts[adj.edgeVertices[e][0]];
                ++struts[adj.edgeVertices[e][1]];
            }
        }
        for (std::size_t v = 0; v < p.vertexCount() && clean; ++v) {
            clean = !s.hub[v] || struts[v] >= minStruts;
        }
    } else if (nf > 1) {
        std::vector<int> joined(p.faceCount(), 0);
        for (std::size_t e = 0; e < s.strut.size(); ++e) {
            const auto [f0, f1] = adj.edgeFaces[e];
            if (s.panel[f0] && s.panel[f1]) {
                ++joined[f0];
                ++joined[f1];
            }
        }
        for (std::size_t f = 0; f < p.faceCount() && clean; ++f) {
            clean = !s.panel[f] || joined[f] >= 2;
        }
    }
    s.clean = clean;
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

Vec3 upDirection(Up up) {
    const IcosahedronNet& net = icosahedronNet();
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

Dome makeDome(const Polyhedron& p, const DomeOptions& options) {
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

    Dome d;
    d.up = options.up;
    d.sphere = p;
    const Mat3 rot = rotationToTop(upDirection(options.up));
    for (Vec3& v : d.sphere.positions) {
        v = rot(v);
    }
    d.adjacency = computeAdjacency(d.sphere);
    const Polyhedron& s = d.sphere;
    const Adjacency& adj = d.adjacency;
    const double r = s.radius, tol = 1e-9 * r;

    std::vector<double> panelZ(s.faceCount());
    for (std::size_t f = 0; f < s.faceCount(); ++f) {
        panelZ[f] = r * faceNormal(s, f).z;
    }
    // Candidate levels, top down: hub heights (GD) or panel-centre heights (GP).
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

    // The whole sphere, then the nearest clean cut: the guides' rule (four struts at every
    // hub) when it lands within 1/16 of the height asked for; otherwise, as Class II and III
    // lattices run askew to every horizontal ring, a zigzag base whose valleys have three.
    Selection chosen = select(s, adj, panelZ, distinct.back(), tol, 4);
    d.baseRule = 4;
    if (options.cut) {
        const double want = *options.cut;
        auto nearest = [&](int minStruts) {
            std::optional<Selection> best;
            double bestGap = INFINITY;
            for (double level : distinct) {
                Selection sel = select(s, adj, panelZ, level, tol, minStruts);
                const double gap = std::abs((r - sel.lowest) / (2 * r) - want);
                if (sel.clean && gap < bestGap - 1e-12) {
                    bestGap = gap;
                    best = std::move(sel);
                }
            }
            return std::pair{std::move(best), bestGap};
        };
        auto [strict, strictGap] = nearest(4);
        if (strict) {
            chosen = std::move(*strict);
        }
        if (s.kind == PolyhedronKind::Geodesic && strictGap > 1.0 / 16) {
            auto [zigzag, zigzagGap] = nearest(3);
            if (zigzag && zigzagGap < strictGap) {
                chosen = std::move(*zigzag);
                d.baseRule = 3;
            }
        }
    }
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
            lo = hi = chosen.lowest;
        }
        if (options.flatBase) {
            for (std::uint32_t v : d.hubs) {
                if (d.baseHub[v]) {
                    Vec3& q = d.sphere.positions[v];
                    const double len = norm(q), h = std::hypot(q.x, q.y);
                    const double h2 = std::sqrt(len * len - lo * lo);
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
        c.kept = (r - lo) / (2 * r);
        c.baseHeight = lo;
        c.baseSpread = hi - lo;
        c.baseRadius = c.baseHubs ? radial / static_cast<double>(c.baseHubs) : 0.0;
        c.flatBase = options.flatBase;
        c.minBaseStruts = s.kind == PolyhedronKind::Geodesic ? d.baseRule : 2;
        d.cut = c;
    }
    return d;
}

} // namespace geodome
