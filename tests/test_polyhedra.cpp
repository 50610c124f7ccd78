// GD(m,n) and GP(m,n) against the invariants, published numbers, metamorphic variants and
// an independent construction.
#include "core/core.hpp"
#include "invariants.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace geodome;
using geodome::test::checkInvariants;

namespace {

std::vector<std::pair<int, int>> smallIndices(int maxSum) {
    std::vector<std::pair<int, int>> out;
    for (int s = 1; s <= maxSum; ++s) {
        for (int m = 0; m <= s; ++m) {
            out.push_back({m, s - m});
        }
    }
    return out;
}

// Index of the vertex of q nearest to x, and its distance.
std::pair<std::size_t, double> nearest(const std::vector<Vec3>& q, Vec3 x) {
    std::size_t best = 0;
    double d = INFINITY;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const double di = norm(q[i] - x);
        if (di < d) {
            d = di;
            best = i;
        }
    }
    return {best, d};
}

// Faces as sets of vertex cycles, rotated to start at their smallest index.
std::set<std::vector<std::uint32_t>> faceCycles(const Polyhedron& p,
                                                const std::vector<std::uint32_t>& relabel) {
    std::set<std::vector<std::uint32_t>> out;
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        std::vector<std::uint32_t> c;
        for (std::uint32_t v : p.face(f)) {
            c.push_back(relabel.empty() ? v : relabel[v]);
        }
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        out.insert(c);
    }
    return out;
}

// Maps each vertex of a onto the coincident vertex of b (within tol), or returns empty.
std::vector<std::uint32_t> matchVertices(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                                         double tol) {
    std::vector<std::uint32_t> map;
    for (const Vec3& x : a) {
        const auto [i, d] = nearest(b, x);
        if (d > tol) {
            return {};
        }
        map.push_back(static_cast<std::uint32_t>(i));
    }
    return map;
}

Polyhedron mirrored(const Polyhedron& p) {
    Polyhedron q = p;
    for (Vec3& v : q.positions) {
        v.y = -v.y;
    }
    for (std::size_t f = 0; f < q.faceCount(); ++f) {
        std::reverse(q.faceVertices.begin() + q.faceStart[f],
                     q.faceVertices.begin() + q.faceStart[f + 1]);
    }
    return q;
}

} // namespace

TEST_CASE("invariants of GD(m,n) and GP(m,n) for every m + n <= 12") {
    for (const auto& mn : smallIndices(12)) {
        const int m = mn.first, n = mn.second;
        const Polyhedron gd = buildGeodesic(m, n);
        checkInvariants(gd);
        const Adjacency adj = computeAdjacency(gd);
        checkInvariants(goldbergFromGeodesic(gd, adj, DualMode::Planar));
        checkInvariants(goldbergFromGeodesic(gd, adj, DualMode::Centroid));
    }
}

TEST_CASE("published Class I chord factors and strut counts (radius 1)") {
    // ../shared/reference/class-I-published.md (desertdomes, simplydifferently, domerama).
    struct Row {
        int m;
        std::vector<LengthClass> want;
    };
    const Row rows[] = {
        {1, {{1.05146, 30}}},
        {2, {{0.54653, 60}, {0.61803, 60}}},
        {3, {{0.34862, 60}, {0.40355, 90}, {0.41241, 120}}},
    };
    for (const Row& row : rows) {
        const Polyhedron gd = buildGeodesic(row.m, 0);
        const auto got = lengthClasses(edgeLengths(gd, computeAdjacency(gd)), 1e-9);
        INFO("GD(" << row.m << ",0)");
        REQUIRE(got.size() == row.want.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            CHECK(std::abs(got[i].value - row.want[i].value) < 5e-6);
            CHECK(got[i].count == row.want[i].count);
        }
    }
    // Exact: the 1V chord is the icosahedron edge 1/sin(72 deg); the 2V long strut is
    // the chord between an icosahedron vertex and an edge midpoint, 1/phi = 0.6180339887.
    const Polyhedron gd2 = buildGeodesic(2, 0);
    const auto l2 = lengthClasses(edgeLengths(gd2, computeAdjacency(gd2)), 1e-9);
    CHECK(l2[1].value == doctest::Approx(2.0 / (1.0 + std::sqrt(5.0))).epsilon(1e-13));
}

TEST_CASE("equal-arc: the 3V sphere's published struts (issue 27)") {
    // Issue 27, from Antiprism's geodesic -M s -c 3,0 ico on the unit sphere.
    const Polyhedron gd = buildGeodesic(3, 0, {1.0, Subdivision::EqualArc});
    CHECK(gd.method == Subdivision::EqualArc);
    const auto got = lengthClasses(edgeLengths(gd, computeAdjacency(gd)), 1e-9);
    const std::vector<LengthClass> want{{0.366959, 90}, {0.404194, 120}, {0.424063, 60}};
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        CHECK(std::abs(got[i].value - want[i].value) < 5e-7);
        CHECK(got[i].count == want[i].count);
    }
    // Equal angles along each icosahedron edge: the edge-only struts of GD(3,0) all span
    // a third of the icosahedron's central angle, 2 sin(atan(2) / 6).
    CHECK(got[0].value == doctest::Approx(2 * std::sin(std::atan(2.0) / 6)).epsilon(1e-12));
    // The flat subdivision is unchanged (Method 1's published chords above).
    const Polyhedron flat = buildGeodesic(3, 0);
    CHECK(flat.method == Subdivision::Flat);
    CHECK(lengthClasses(edgeLengths(flat, computeAdjacency(flat)), 1e-9)[0].value ==
          doctest::Approx(0.34862).epsilon(2e-5));
}

TEST_CASE("both subdivisions on every base match Antiprism 0.32.99 for m + n <= 10 (issue 27)") {
    // tests/reference/antiprism-BASE.txt: counts and edge length classes made by Antiprism
    // itself (the commands are in each file's header).
    for (const Base base : {Base::Icosahedron, Base::Octahedron, Base::Tetrahedron}) {
        std::ifstream in(std::string(GEODOME_SOURCE_DIR) + "/tests/reference/antiprism-" +
                         baseName(base) + ".txt");
        REQUIRE(in.good());
        std::size_t rows = 0;
        for (std::string line; std::getline(in, line);) {
            if (line.empty() || line[0] == '#') {
                continue;
            }
            std::istringstream row(line);
            std::string method;
            int m = 0, n = 0;
            std::size_t vertices = 0, edges = 0;
            row >> method >> m >> n >> vertices >> edges;
            std::vector<LengthClass> want;
            for (std::string item; row >> item;) {
                const std::size_t colon = item.find(':');
                want.push_back({std::stod(item.substr(0, colon)),
                                static_cast<std::size_t>(std::stoul(item.substr(colon + 1)))});
            }
            const Subdivision how = method == "s" ? Subdivision::EqualArc : Subdivision::Flat;
            const Polyhedron gd = buildGeodesic(m, n, {1.0, how, base});
            const Adjacency adj = computeAdjacency(gd);
            INFO(baseName(base) << " -M " << method << " -c " << m << "," << n);
            CHECK(gd.vertexCount() == vertices);
            CHECK(adj.edgeVertices.size() == edges);
            const auto got = lengthClasses(edgeLengths(gd, adj), 1e-9);
            REQUIRE(got.size() == want.size());
            for (std::size_t i = 0; i < got.size(); ++i) {
                CHECK(std::abs(got[i].value - want[i].value) < 1e-7);
                CHECK(got[i].count == want[i].count);
            }
            checkInvariants(gd);
            checkInvariants(buildGoldberg(m, n, {1.0, DualMode::Planar, how, base}));
            ++rows;
        }
        CHECK(rows == 2 * 35); // m >= n >= 0, 1 <= m + n <= 10, both methods
    }
}

TEST_CASE("equal-arc keeps the longest/shortest strut near 1.16 where flat grows (issue 27)") {
    // Issue 27: Method 2 keeps the spread near 1.16-1.17 at every frequency, against 1.18
    // (3V) to 1.38 (8V) for Method 1.
    for (int f = 3; f <= 8; ++f) {
        auto spread = [f](Subdivision how) {
            const Polyhedron gd = buildGeodesic(f, 0, {1.0, how});
            const auto l = edgeLengths(gd, computeAdjacency(gd));
            return *std::max_element(l.begin(), l.end()) / *std::min_element(l.begin(), l.end());
        };
        INFO(f << "V");
        CHECK(spread(Subdivision::EqualArc) < 1.18);
        CHECK(spread(Subdivision::Flat) > 1.18 - 1e-3);
        CHECK(spread(Subdivision::EqualArc) < spread(Subdivision::Flat));
    }
    // GP follows its GD: the same method, and the dual of the equal-arc GD.
    const Polyhedron gp = buildGoldberg(3, 1, {1.0, DualMode::Planar, Subdivision::EqualArc});
    CHECK(gp.method == Subdivision::EqualArc);
    checkInvariants(gp);
}

TEST_CASE("GD(n,m) is the mirror image of GD(m,n), and Class III is chiral, on every base") {
    // (Not a structured binding: clang 14 cannot name one inside doctest's INFO lambda.)
    for (const auto& bm : {std::pair{Base::Icosahedron, 8}, std::pair{Base::Octahedron, 6},
                           std::pair{Base::Tetrahedron, 6}}) {
        const Base base = bm.first;
        for (const auto& mn : smallIndices(bm.second)) {
            const int m = mn.first, n = mn.second;
            const Polyhedron a = buildGeodesic(m, n, {1.0, Subdivision::Flat, base});
            const Polyhedron b = buildGeodesic(n, m, {1.0, Subdivision::Flat, base});
            INFO("GD(" << m << "," << n << ") on the " << baseName(base));
            const auto la = test::sortedEdgeLengths(a), lb = test::sortedEdgeLengths(b);
            REQUIRE(la.size() == lb.size());
            double worst = 0; // the same multiset of lengths...
            for (std::size_t i = 0; i < la.size(); ++i) {
                worst = std::max(worst, std::abs(la[i] - lb[i]));
            }
            CHECK(worst < 1e-13);
            // ...and, exactly, the reflection y -> -y (each base's mirror through its top vertex)
            // carries one onto the other, vertex for vertex and face for face.
            const Polyhedron ma = mirrored(a);
            const auto map = matchVertices(ma.positions, b.positions, 1e-12);
            REQUIRE(map.size() == a.vertexCount());
            CHECK(faceCycles(ma, map) == faceCycles(b, {}));
            // A copy would be the same set of points; a chiral one is not its own mirror.
            const bool chiral = m != n && m != 0 && n != 0;
            const auto self = matchVertices(ma.positions, a.positions, 1e-9);
            CHECK(self.empty() == chiral);
        }
    }
}

TEST_CASE("the radius scales every length and nothing else") {
    for (const auto& mn : std::vector<std::pair<int, int>>{{3, 0}, {2, 2}, {5, 2}, {1, 4}}) {
        const int m = mn.first, n = mn.second;
        const Polyhedron one = buildGeodesic(m, n, {1.0});
        const Polyhedron big = buildGeodesic(m, n, {2.5});
        CHECK(one.faceVertices == big.faceVertices);
        double worst = 0;
        for (std::size_t i = 0; i < one.vertexCount(); ++i) {
            worst = std::max(worst, norm(2.5 * one.positions[i] - big.positions[i]));
        }
        CHECK(worst < 1e-14 * 2.5);
        const Polyhedron gp1 = buildGoldberg(m, n, {1.0, DualMode::Planar});
        const Polyhedron gp2 = buildGoldberg(m, n, {2.5, DualMode::Planar});
        CHECK(gp1.faceVertices == gp2.faceVertices);
        worst = 0;
        for (std::size_t i = 0; i < gp1.vertexCount(); ++i) {
            worst = std::max(worst, norm(2.5 * gp1.positions[i] - gp2.positions[i]));
        }
        CHECK(worst < 1e-13 * 2.5);
    }
}

// The rotation group (order 60) moves an edge through 60 places, or 30 when a two-fold axis
// runs through the edge's midpoint. The mirrors of Class I and II make every orbit a
// multiple of 30. In chiral Class III, the only edges on a two-fold axis are those whose
// midpoint is an icosahedron edge's midpoint: there are 30 such when g = HCF(m,n) is odd
// (the midpoint (m/2, n/2) of OA is then the midpoint of a grid edge), none when g is even.
TEST_CASE("edge length classes have icosahedral symmetry") {
    for (const auto& mn : smallIndices(10)) {
        const int m = mn.first, n = mn.second;
        const Polyhedron gd = buildGeodesic(m, n);
        const bool chiral = m != n && m != 0 && n != 0;
        int halfOrbits = 0;
        for (const LengthClass& c : lengthClasses(edgeLengths(gd, computeAdjacency(gd)), 1e-9)) {
            INFO("GD(" << m << "," << n << ") length " << c.value);
            CHECK(c.count % 30 == 0);
            halfOrbits += c.count % 60 == 30;
        }
        if (chiral) {
            INFO("GD(" << m << "," << n << ")");
            CHECK(halfOrbits == (std::gcd(m, n) % 2 == 1 ? 1 : 0));
        }
    }
}

TEST_CASE("GP planar faces lie in the tangent planes at the GD vertices") {
    for (const auto& mn : std::vector<std::pair<int, int>>{{1, 0}, {2, 1}, {3, 3}, {5, 2}}) {
        const int m = mn.first, n = mn.second;
        const double r = 1.75;
        const Polyhedron gd = buildGeodesic(m, n, {r});
        const Polyhedron gp = buildGoldberg(m, n, {r, DualMode::Planar});
        REQUIRE(gp.faceCount() == gd.vertexCount());
        double worst = 0;
        bool outside = true;
        for (std::size_t v = 0; v < gp.faceCount(); ++v) {
            const Vec3 d = normalized(gd.positions[v]);
            for (std::uint32_t c : gp.face(v)) {
                worst = std::max(worst, std::abs(dot(gp.positions[c], d) - r));
                outside = outside && norm(gp.positions[c]) > r;
            }
        }
        CHECK(worst < 1e-12 * r);
        CHECK(outside);
        // The centroid variant is not planar once there are hexagons.
        if (m * m + m * n + n * n > 1) {
            CHECK(maxFaceDeviation(buildGoldberg(m, n, {r, DualMode::Centroid})) > 1e-6 * r);
        }
    }
}

// An independent construction of the vertices, sharing no code with the core: a textbook
// icosahedron (north pole, two rings of five, south pole), each face's lattice points found
// by brute force in floating point, every point of every face collected and merged.
TEST_CASE("vertices agree with a brute-force construction, every class") {
    const double h = 1 / std::sqrt(5.0), r = 2 / std::sqrt(5.0), pi = std::acos(-1.0);
    std::vector<Vec3> ico = {{0, 0, 1}};
    for (int k = 0; k < 5; ++k) {
        ico.push_back({r * std::cos(2 * pi * k / 5), r * std::sin(2 * pi * k / 5), h});
    }
    for (int k = 0; k < 5; ++k) {
        ico.push_back(
            {r * std::cos(2 * pi * (k + 0.5) / 5), r * std::sin(2 * pi * (k + 0.5) / 5), -h});
    }
    ico.push_back({0, 0, -1});
    // Faces: every triple at mutual distance of one edge, ordered counter-clockwise.
    std::vector<std::array<Vec3, 3>> faces;
    const double edge = norm(ico[1] - ico[2]);
    for (std::size_t a = 0; a < 12; ++a) {
        for (std::size_t b = a + 1; b < 12; ++b) {
            for (std::size_t c = b + 1; c < 12; ++c) {
                auto near = [&](std::size_t i, std::size_t j) {
                    return std::abs(norm(ico[i] - ico[j]) - edge) < 1e-9;
                };
                if (near(a, b) && near(b, c) && near(a, c)) {
                    std::array<Vec3, 3> f = {ico[a], ico[b], ico[c]};
                    if (dot(cross(f[1] - f[0], f[2] - f[0]), f[0]) < 0) {
                        std::swap(f[1], f[2]);
                    }
                    faces.push_back(f);
                }
            }
        }
    }
    REQUIRE(faces.size() == 20);
    for (const auto& mn : smallIndices(7)) {
        const int m = mn.first, n = mn.second;
        const double T = m * m + m * n + n * n;
        std::vector<Vec3> points;
        for (const auto& f : faces) {
            for (int y = -m - n; y <= m + n; ++y) {
                for (int x = -m - n; x <= m + n; ++x) {
                    // Solve x i + y j = a OA + b OB in the plane, then test the barycentrics.
                    const double a = ((m + n) * x + n * y) / T, b = (m * y - n * x) / T;
                    if (a < -1e-9 || b < -1e-9 || a + b > 1 + 1e-9) {
                        continue;
                    }
                    const Vec3 p = normalized(f[0] + a * (f[1] - f[0]) + b * (f[2] - f[0]));
                    if (points.empty() || nearest(points, p).second > 1e-9) {
                        points.push_back(p);
                    }
                }
            }
        }
        const Polyhedron gd = buildGeodesic(m, n);
        INFO("GD(" << m << "," << n << ")");
        CHECK(points.size() == gd.vertexCount());
        CHECK(matchVertices(gd.positions, points, 1e-12).size() == gd.vertexCount());
    }
}

TEST_CASE("bad indices and radii are rejected with a typed error") {
    CHECK_THROWS_AS(buildGeodesic(0, 0), Error);
    CHECK_THROWS_AS(buildGeodesic(-1, 2), Error);
    CHECK_THROWS_AS(buildGeodesic(2, 0, {0.0}), Error);
    CHECK_THROWS_AS(buildGeodesic(2, 0, {-1.0}), Error);
    CHECK_THROWS_AS(buildGeodesic(2, 0, {INFINITY}), Error);
    CHECK_THROWS_AS(buildGeodesic(2, 0, {NAN}), Error);
    CHECK_THROWS_AS(checkIndices(2001, 0), Error);
    CHECK_NOTHROW(checkIndices(2000, 0));
    try {
        checkIndices(0, 0);
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::InvalidInput);
        CHECK(std::string(e.what()) ==
              "m and n must be whole numbers >= 0, not both 0: got m=0 n=0");
    }
    try {
        checkIndices(3000, 0);
    } catch (const Error& e) {
        CHECK(e.code() == ErrorCode::TooLarge);
    }
}
