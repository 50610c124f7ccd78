// GD(m,n) on the icosahedron, after the design in ../shared/design/ (and on the octahedron
// and tetrahedron the same way, with their own nets in base_net.hpp; issue 27):
//   section 2     the primary triangle O(0,0), A(m,n), B(-n,m+n) on the isometric grid;
//   section 4.1   exact rotations on the grid (isometric.hpp);
//   section 4.2   Table 1's net, and facets that cross a primary-triangle edge, matched by
//                 the 60-degree rotation S+ / S- about the corner Table 1 names (the
//                 tetrahedron also needs a half turn about an edge's midpoint);
//   section 4.3   labelling of the vertices inside, and the g - 1 shared edge positions;
//   sections 4.4 and 4.5  the Cartesian mapping onto each base face, then radial
//                 projection onto the sphere.
//
// Section 4.2 enumerates the crossing facets with its Table 2 (rotated row minima of three
// types). We take an equivalent route that is shorter to state and to check: every unit
// triangle of the grid whose centroid lies in the closed primary triangle of face F belongs
// to F; a centroid exactly on an edge (it happens in Class II, and in GD(4,1)) belongs to the
// lower-numbered of the two faces. A facet vertex outside F lies across exactly one edge of
// F, inside the neighbour that Table 1 unfolds there, and S-(p, X) or S+(p, X) takes it to
// that neighbour's own coordinates. Every step is integer arithmetic, so a vertex shared by
// two, three or five primary triangles gets one number, exactly.
#include "geodesic.hpp"

#include "base_net.hpp"
#include "error.hpp"
#include "primary_triangle.hpp"

#include <cassert>
#include <cmath>
#include <string>

namespace geodome {
namespace {

// Global vertex numbers: the base's vertices, then g - 1 per base edge counted from its
// lower-numbered end, then each face's interior points in row-major order.
class VertexNumbering {
  public:
    VertexNumbering(const PrimaryTriangle& t, const BaseNet& net)
        : t_(t), net_(net), perEdge_(t.hcf() - 1), perFace_(t.interiorCount()) {}

    std::int64_t edgeBase() const { return net_.vertexCount(); }
    std::int64_t faceBase() const { return edgeBase() + net_.edgeCount() * perEdge_; }
    std::int64_t total() const { return faceBase() + net_.faceCount() * perFace_; }

    std::uint32_t id(int face, Site s) const {
        switch (s.kind) {
        case Site::Kind::Corner:
            return static_cast<std::uint32_t>(net_.vertexAt(face, static_cast<Corner>(s.index)));
        case Site::Kind::Edge: {
            const auto e = static_cast<Edge>(s.index);
            const std::int64_t step = net_.edgeRunsUp(face, e) ? s.step : t_.hcf() - s.step;
            return static_cast<std::uint32_t>(edgeBase() + net_.edgeAt(face, e) * perEdge_ + step -
                                              1);
        }
        case Site::Kind::Interior:
            return static_cast<std::uint32_t>(faceBase() + face * perFace_ + s.index);
        case Site::Kind::Outside:
            break;
        }
        assert(false && "a facet vertex outside its face and its neighbours");
        return 0;
    }

    // The number of lattice point p given in face f's coordinates; p may lie across one edge.
    std::uint32_t idOf(int face, IsoVec p) const {
        const Site s = t_.classify(p);
        if (s.kind != Site::Kind::Outside) {
            return id(face, s);
        }
        for (int e = 0; e < 3; ++e) {
            if (t_.edgeSide(static_cast<Edge>(e), p) < 0) {
                const Neighbour& nb = net_.neighbour(face, static_cast<Edge>(e));
                return id(nb.face, t_.classify(nb.toNeighbour(p, t_)));
            }
        }
        return 0; // unreachable: classify said outside
    }

  private:
    const PrimaryTriangle& t_;
    const BaseNet& net_;
    std::int64_t perEdge_, perFace_;
};

Vec3 onSphere(Vec3 p, double radius) {
    return radius * normalized(p);
}

// Sections 4.4-4.5: lattice point x i + y j of face (O1, A1, B1) in 3D. With OA = m i + n j
// and OB = -n i + (m + n) j, x i + y j = (alpha OA + beta OB) / T where
// alpha = (m + n) x + n y and beta = m y - n x; T = l^2 is the design's common divisor.
Vec3 mapToFace(const PrimaryTriangle& t, IsoVec p, Vec3 o1, Vec3 a1, Vec3 b1) {
    const std::int64_t m = t.m(), n = t.n();
    const auto alpha = static_cast<double>((m + n) * p.x + n * p.y);
    const auto beta = static_cast<double>(m * p.y - n * p.x);
    const auto tn = static_cast<double>(t.triangulationNumber());
    return o1 + (alpha * (a1 - o1) + beta * (b1 - o1)) / tn;
}

// The point at fraction k / n of the great-circle arc from unit p to unit q (not opposite).
Vec3 alongArc(Vec3 p, Vec3 q, std::int64_t k, std::int64_t n) {
    const double w = std::atan2(norm(cross(p, q)), dot(p, q));
    const double t = static_cast<double>(k) / static_cast<double>(n);
    return (std::sin((1 - t) * w) * p + std::sin(t * w) * q) / std::sin(w);
}

// Equal-arc (issue 27): the point of face (o, a, b) (unit corners) with integer weights
// wo + wa + wb = n, all > 0. Through it run three great circles, each joining the points
// of two edges at the same weight of one corner; the pairwise crossings on this face's
// side, normalised and summed, give it. In Class I these are the classic Method 2's lines.
Vec3 equalArcPoint(Vec3 o, Vec3 a, Vec3 b, std::int64_t wo, std::int64_t wa, std::int64_t wb,
                   std::int64_t n) {
    // The circle of weight w at corner c, between its edges to d and e: its normal.
    auto circle = [n](Vec3 c, Vec3 d, Vec3 e, std::int64_t w) {
        return cross(alongArc(c, d, n - w, n), alongArc(c, e, n - w, n));
    };
    const Vec3 lines[3] = {circle(o, a, b, wo), circle(a, b, o, wa), circle(b, o, a, wb)};
    const Vec3 centre = o + a + b;
    Vec3 sum{};
    for (int k = 0; k < 3; ++k) {
        Vec3 x = normalized(cross(lines[k], lines[(k + 1) % 3]));
        sum = sum + (dot(x, centre) < 0 ? -1.0 : 1.0) * x;
    }
    return normalized(sum);
}

// Lattice point x i + y j of face (O1, A1, B1), equal-arc: its weights at A1 and B1 are
// mapToFace's alpha and beta, over T; all are multiples of the HCF g, so over T / g.
Vec3 equalArcAt(const PrimaryTriangle& t, IsoVec p, Vec3 o1, Vec3 a1, Vec3 b1) {
    const std::int64_t m = t.m(), n = t.n(), g = t.hcf();
    const std::int64_t alpha = (m + n) * p.x + n * p.y, beta = m * p.y - n * p.x;
    const std::int64_t tn = t.triangulationNumber();
    return equalArcPoint(normalized(o1), normalized(a1), normalized(b1), (tn - alpha - beta) / g,
                         alpha / g, beta / g, tn / g);
}

std::vector<Vec3> placeVertices(const PrimaryTriangle& t, const BaseNet& net,
                                const VertexNumbering& numbering, double radius,
                                Subdivision method) {
    const bool arcs = method == Subdivision::EqualArc;
    std::vector<Vec3> out(static_cast<std::size_t>(numbering.total()));
    for (int v = 0; v < net.vertexCount(); ++v) {
        out[static_cast<std::size_t>(v)] = onSphere(net.position(v), radius);
    }
    const std::int64_t g = t.hcf();
    for (int e = 0; e < net.edgeCount(); ++e) {
        const auto [u, v] = net.edgeVertices(e);
        for (std::int64_t k = 1; k < g; ++k) {
            const Vec3 p =
                arcs ? alongArc(normalized(net.position(u)), normalized(net.position(v)), k, g)
                     : (static_cast<double>(g - k) * net.position(u) +
                        static_cast<double>(k) * net.position(v)) /
                           static_cast<double>(g);
            out[static_cast<std::size_t>(numbering.edgeBase() + e * (g - 1) + k - 1)] =
                onSphere(p, radius);
        }
    }
    for (int f = 0; f < net.faceCount(); ++f) {
        const Vec3 o1 = net.position(net.vertexAt(f, Corner::O));
        const Vec3 a1 = net.position(net.vertexAt(f, Corner::A));
        const Vec3 b1 = net.position(net.vertexAt(f, Corner::B));
        for (std::int64_t y = 0; y <= t.m() + t.n(); ++y) {
            const auto row = t.closedRow(y);
            for (std::int64_t x = row.lo; x <= row.hi; ++x) {
                const Site s = t.classify({x, y});
                if (s.kind == Site::Kind::Interior) {
                    out[numbering.id(f, s)] = onSphere(arcs ? equalArcAt(t, {x, y}, o1, a1, b1)
                                                            : mapToFace(t, {x, y}, o1, a1, b1),
                                                       radius);
                }
            }
        }
    }
    return out;
}

// The sides of the centroid of a unit triangle with corners p, q, r, times 3 so they stay
// integers; the centroid is never on two edges (it is never a lattice point).
struct CentroidSides {
    std::int64_t side[3];
};
CentroidSides centroidSides(const PrimaryTriangle& t, IsoVec p, IsoVec q, IsoVec r) {
    CentroidSides c{};
    for (int e = 0; e < 3; ++e) {
        const auto edge = static_cast<Edge>(e);
        c.side[e] = t.edgeSide(edge, p) + t.edgeSide(edge, q) + t.edgeSide(edge, r);
    }
    return c;
}

void collectFacets(const PrimaryTriangle& t, const BaseNet& net, const VertexNumbering& numbering,
                   std::vector<std::uint32_t>& corners) {
    const std::int64_t m = t.m(), n = t.n();
    for (int f = 0; f < net.faceCount(); ++f) {
        auto owns = [&](IsoVec p, IsoVec q, IsoVec r) {
            const CentroidSides c = centroidSides(t, p, q, r);
            for (int e = 0; e < 3; ++e) {
                if (c.side[e] < 0) {
                    return false;
                }
                if (c.side[e] == 0 && net.neighbour(f, static_cast<Edge>(e)).face < f) {
                    return false;
                }
            }
            return true;
        };
        auto emit = [&](IsoVec p, IsoVec q, IsoVec r) {
            corners.push_back(numbering.idOf(f, p));
            corners.push_back(numbering.idOf(f, q));
            corners.push_back(numbering.idOf(f, r));
        };
        // Unit triangles, both counter-clockwise: up (x,y),(x+1,y),(x,y+1) and
        // down (x+1,y),(x+1,y+1),(x,y+1). Their centroids lie at rows y+1/3 and y+2/3.
        for (std::int64_t y = -1; y <= m + n; ++y) {
            for (std::int64_t x = -n - 1; x <= m + 1; ++x) {
                const IsoVec p{x, y}, px{x + 1, y}, py{x, y + 1}, pxy{x + 1, y + 1};
                if (owns(p, px, py)) {
                    emit(p, px, py);
                }
                if (owns(px, pxy, py)) {
                    emit(px, pxy, py);
                }
            }
        }
    }
}

} // namespace

void checkIndices(std::int64_t m, std::int64_t n) {
    if (m < 0 || n < 0 || (m == 0 && n == 0)) {
        throw Error(ErrorCode::InvalidInput,
                    "m and n must be whole numbers >= 0, not both 0: got m=" + std::to_string(m) +
                        " n=" + std::to_string(n));
    }
    // Compare before multiplying: m and n may be huge.
    if (m > kMaxTriangulationNumber || n > kMaxTriangulationNumber ||
        m * m + m * n + n * n > kMaxTriangulationNumber) {
        throw Error(ErrorCode::TooLarge, "GD(" + std::to_string(m) + "," + std::to_string(n) +
                                             ") is too large: T = m^2 + m*n + n^2 may be at most " +
                                             std::to_string(kMaxTriangulationNumber) +
                                             " (GD(2000,0), 80 million faces, a few GB of memory)");
    }
}

namespace {
void checkRadius(double radius) {
    if (!std::isfinite(radius) || radius <= 0.0) {
        throw Error(ErrorCode::InvalidInput,
                    "the radius must be a finite number > 0: got " + std::to_string(radius));
    }
}
} // namespace

Polyhedron buildGeodesic(int m, int n, const GeodesicOptions& options) {
    checkIndices(m, n);
    checkRadius(options.radius);
    const PrimaryTriangle t(m, n);
    const BaseNet& net = baseNet(options.base);
    const VertexNumbering numbering(t, net);

    Polyhedron p;
    p.kind = PolyhedronKind::Geodesic;
    p.m = m;
    p.n = n;
    p.radius = options.radius;
    p.method = options.method;
    p.base = options.base;
    p.positions = placeVertices(t, net, numbering, options.radius, options.method);
    const auto faces = static_cast<std::size_t>(net.faceCount() * t.triangulationNumber());
    p.faceVertices.reserve(3 * faces);
    collectFacets(t, net, numbering, p.faceVertices);
    assert(p.faceVertices.size() == 3 * faces);
    p.faceStart.resize(p.faceVertices.size() / 3 + 1);
    for (std::size_t f = 0; f < p.faceStart.size(); ++f) {
        p.faceStart[f] = static_cast<std::uint32_t>(3 * f);
    }
    return p;
}

Polyhedron goldbergFromGeodesic(const Polyhedron& gd, const Adjacency& adj, DualMode dual) {
    Polyhedron gp;
    gp.kind = PolyhedronKind::Goldberg;
    gp.m = gd.m;
    gp.n = gd.n;
    gp.radius = gd.radius;
    gp.dual = dual;
    gp.method = gd.method;
    gp.base = gd.base;
    gp.positions.resize(gd.faceCount());
    const double r = gd.radius;
    for (std::size_t f = 0; f < gd.faceCount(); ++f) {
        const auto c = gd.face(f);
        const Vec3 a = gd.positions[c[0]], b = gd.positions[c[1]], d = gd.positions[c[2]];
        if (dual == DualMode::Planar) {
            // The pole of the plane through a, b, d: the point x with x . a = x . b = x . d
            // = r^2, so x lies on the tangent planes at a, b and d.
            const Vec3 normal = cross(b - a, d - a);
            gp.positions[f] = (r * r / dot(normal, a)) * normal;
        } else {
            gp.positions[f] = onSphere(a + b + d, r);
        }
    }
    gp.faceStart = adj.ringStart;
    gp.faceVertices = adj.ringFaces;
    return gp;
}

Polyhedron buildGoldberg(int m, int n, const GoldbergOptions& options) {
    const Polyhedron gd = buildGeodesic(m, n, {options.radius, options.method, options.base});
    return goldbergFromGeodesic(gd, computeAdjacency(gd), options.dual);
}

} // namespace geodome
