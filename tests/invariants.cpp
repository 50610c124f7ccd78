#include "invariants.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <map>
#include <set>
#include <utility>

namespace geodome::test {

std::string name(const Polyhedron& p) {
    return std::string(p.kind == PolyhedronKind::Geodesic ? "GD(" : "GP(") + std::to_string(p.m) +
           "," + std::to_string(p.n) + ")" +
           (p.kind == PolyhedronKind::Goldberg && p.dual == DualMode::Centroid ? " centroid" : "") +
           (p.base != Base::Icosahedron ? std::string(" on the ") + baseName(p.base) : "") +
           (p.method == Subdivision::EqualArc ? " equal-arc" : "");
}

std::vector<double> sortedEdgeLengths(const Polyhedron& p) {
    std::vector<double> out;
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        const auto c = p.face(f);
        for (std::size_t i = 0; i < c.size(); ++i) {
            const std::uint32_t a = c[i], b = c[(i + 1) % c.size()];
            if (a < b) {
                out.push_back(norm(p.positions[b] - p.positions[a]));
            }
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

void checkInvariants(const Polyhedron& p) {
    INFO(name(p));
    const std::int64_t t = p.triangulationNumber();
    const bool gd = p.kind == PolyhedronKind::Geodesic;
    const auto V = static_cast<std::int64_t>(p.vertexCount());
    const auto F = static_cast<std::int64_t>(p.faceCount());
    // The base's faces, vertices and how many faces meet at each vertex: the
    // icosahedron 20, 12, 5; the octahedron 8, 6, 4; the tetrahedron 4, 4, 3. GD(m,n) has
    // faces * T triangles, faces/2 * T + 2 vertices and 3 faces/2 * T edges.
    const std::int64_t bf = p.base == Base::Octahedron ? 8 : p.base == Base::Tetrahedron ? 4 : 20;
    const std::int64_t bv = bf / 2 + 2, perVertex = 3 * bf / bv;
    CHECK(V == (gd ? bf / 2 * t + 2 : bf * t));
    CHECK(F == (gd ? bf * t : bf / 2 * t + 2));
    REQUIRE(p.faceStart.front() == 0);
    REQUIRE(p.faceStart.back() == p.faceVertices.size());

    // Each directed edge once; its reverse once: every edge in exactly two faces, in
    // opposite directions. Edges are counted from the faces, not from computeAdjacency.
    std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
    std::vector<int> valence(p.vertexCount(), 0);
    std::map<std::size_t, std::int64_t> sides;
    bool indicesOk = true, directedOnce = true;
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        const auto c = p.face(f);
        ++sides[c.size()];
        for (std::size_t i = 0; i < c.size(); ++i) {
            const std::uint32_t a = c[i], b = c[(i + 1) % c.size()];
            indicesOk = indicesOk && a < p.vertexCount() && a != b;
            directedOnce = directedOnce && directed.insert({a, b}).second;
            if (a < p.vertexCount()) {
                ++valence[a];
            }
        }
    }
    REQUIRE(indicesOk);
    CHECK(directedOnce);
    bool paired = true;
    for (const auto& [a, b] : directed) {
        paired = paired && directed.count({b, a}) == 1;
    }
    CHECK(paired);
    const auto E = static_cast<std::int64_t>(directed.size() / 2);
    CHECK(E == 3 * bf / 2 * t);
    CHECK(V - E + F == 2);

    std::map<int, std::int64_t> valences;
    for (int k : valence) {
        ++valences[k];
    }
    if (gd) {
        CHECK(sides == std::map<std::size_t, std::int64_t>{{3, bf * t}});
        CHECK(valences[static_cast<int>(perVertex)] == bv);
        CHECK(valences[6] == V - bv);
    } else {
        std::map<std::size_t, std::int64_t> want{{static_cast<std::size_t>(perVertex), bv}};
        if (t > 1) {
            want[6] = bf / 2 * (t - 1);
        }
        CHECK(sides == want);
        CHECK(valences[3] == V);
    }

    // Outward and convex: every face's Newell normal points away from the centre, and every
    // vertex lies on or behind every face's plane (a convex polyhedron around the centre).
    const double r = p.radius;
    const bool flatFaces = gd || p.dual == DualMode::Planar;
    bool outward = true, convex = true, planar = true;
    double worstPlanar = 0;
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        const auto c = p.face(f);
        Vec3 centre{}, normal{};
        for (std::size_t i = 0; i < c.size(); ++i) {
            centre = centre + p.positions[c[i]];
            normal = normal + cross(p.positions[c[i]], p.positions[c[(i + 1) % c.size()]]);
        }
        centre = centre / static_cast<double>(c.size());
        normal = normalized(normal);
        outward = outward && dot(normal, centre) > 0;
        worstPlanar = std::max(worstPlanar, faceDeviation(p, f));
    }
    CHECK(outward);
    if (flatFaces) {
        planar = worstPlanar <= 1e-9 * r;
        CHECK(planar);
    }
    // Convex: every vertex behind every face's plane (on the small meshes the tests make).
    // The centroid GP's faces are not planar; its vertices are on the sphere instead.
    if (flatFaces && p.faceCount() * p.vertexCount() <= 10'000'000) {
        for (std::size_t f = 0; f < p.faceCount() && convex; ++f) {
            const auto c = p.face(f);
            const Vec3 a = p.positions[c[0]];
            const Vec3 nrm = normalized(cross(p.positions[c[1]] - a, p.positions[c[2]] - a));
            for (const Vec3& q : p.positions) {
                convex = convex && dot(q - a, nrm) <= 1e-9 * r;
            }
        }
    }
    // A tetrahedral geodesic from 4V on dimples inward at a few edges, and GP(1,1) on it has
    // coincident vertices (two GD(1,1) faces are coplanar); Antiprism's own have the same
    // lengths. The fabrication layer refuses them (test_fab); the other bases are convex.
    if (p.base != Base::Tetrahedron) {
        CHECK(convex);
    }

    if (gd || p.dual == DualMode::Centroid) {
        double worst = 0;
        for (const Vec3& q : p.positions) {
            worst = std::max(worst, std::abs(norm(q) - r));
        }
        CHECK(worst <= 1e-12 * r);
    }

    // The adjacency the later layers use agrees with the faces.
    const Adjacency adj = computeAdjacency(p);
    CHECK(adj.edgeVertices.size() == static_cast<std::size_t>(E));
    bool ringsOk = true;
    for (std::uint32_t v = 0; v < p.vertexCount(); ++v) {
        ringsOk = ringsOk && adj.valence(v) == static_cast<std::size_t>(valence[v]);
        for (std::uint32_t i = 0; i < adj.valence(v); ++i) {
            const auto ends = adj.edgeVertices[adj.ringEdge(v, i)];
            const std::uint32_t w = adj.ring(v)[i];
            ringsOk = ringsOk && ends[0] == std::min(v, w) && ends[1] == std::max(v, w);
        }
    }
    bool edgesOk = true;
    for (std::size_t e = 0; e < adj.edgeVertices.size(); ++e) {
        const auto [a, b] = adj.edgeVertices[e];
        auto has = [&](std::uint32_t f, std::uint32_t from, std::uint32_t to) {
            const auto c = p.face(f);
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (c[i] == from && c[(i + 1) % c.size()] == to) {
                    return true;
                }
            }
            return false;
        };
        edgesOk =
            edgesOk && a < b && has(adj.edgeFaces[e][0], a, b) && has(adj.edgeFaces[e][1], b, a);
    }
    CHECK(ringsOk);
    CHECK(edgesOk);
}

} // namespace geodome::test
