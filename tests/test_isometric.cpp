// The design's section 4.1 and 4.3 formulas as written, on small cases worked by hand.
#include "core/core.hpp"

#include <doctest/doctest.h>

using namespace geodome;

// The unit vectors (section 4.1, Fig 9), 60 degrees apart, and k = -i + j:
//
//        k (-1,1)   j (0,1)
//             \   /
//              \ /   .
//   -i (-1,0) --O-- i (1,0)
//              / \   .
//             /   \  .
//     -j (0,-1)   i-j (1,-1)
//
// Going counter-clockwise, each is R+ of the one before: i -> j -> k -> -i -> -j -> i-j -> i.
TEST_CASE("R+ and R- turn the six unit vectors 60 degrees") {
    const IsoVec ring[6] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};
    for (int i = 0; i < 6; ++i) {
        CHECK(rotatePlus(ring[i]) == ring[(i + 1) % 6]);
        CHECK(rotateMinus(ring[(i + 1) % 6]) == ring[i]);
    }
    // R+(x i + y j) = -y i + (x + y) j; R-(x i + y j) = (x + y) i - x j.
    CHECK(rotatePlus({5, 2}) == IsoVec{-2, 7});
    CHECK(rotateMinus({5, 2}) == IsoVec{7, -5});
    // Lengths are kept: |x i + y j|^2 = x^2 + x y + y^2.
    CHECK(normSquared({5, 2}) == 39);
    CHECK(normSquared(rotatePlus({5, 2})) == 39);
}

// S+ and S- turn about a point c. About c = (1,0), p = (2,0) is c + i, so S+ gives c + j:
//
//      (1,1)
//       *
//      /
//   c *---* p (2,0)        S+(p, c) = (1,1),  S-(p, c) = c + (i - j) = (2,-1)
TEST_CASE("S+ and S- turn 60 degrees about a point") {
    CHECK(rotatePlusAbout({2, 0}, {1, 0}) == IsoVec{1, 1});
    CHECK(rotateMinusAbout({2, 0}, {1, 0}) == IsoVec{2, -1});
    // The design's closed forms: S+ = (a + b - y, x + y - a); S- = (x + y - b, a + b - x).
    const IsoVec p{3, -4}, c{-2, 5};
    CHECK(rotatePlusAbout(p, c) == IsoVec{-2 + 5 + 4, 3 - 4 + 2});
    CHECK(rotateMinusAbout(p, c) == IsoVec{3 - 4 - 5, -2 + 5 - 3});
    // S- undoes S+, and six turns are the identity.
    CHECK(rotateMinusAbout(rotatePlusAbout(p, c), c) == p);
    IsoVec q = p;
    for (int i = 0; i < 6; ++i) {
        q = rotatePlusAbout(q, c);
    }
    CHECK(q == p);
    // Turning B of GD(5,2) about itself fixes it; the design's P = S+(x i + y j, B)
    // = (m - y) i + (x + y + n) j for B = (-n, m + n).
    CHECK(rotatePlusAbout({-2, 7}, {-2, 7}) == IsoVec{-2, 7});
    CHECK(rotatePlusAbout({1, 3}, {-2, 7}) == IsoVec{5 - 3, 1 + 3 + 2});
}

// GD(2,1): O(0,0), A(2,1), B(-1,3), T = 7, g = 1. RC+ takes O -> A -> B -> O:
//
//   row 3   B(-1,3)
//   row 2        (0,2)
//   row 1        (0,1) (1,1) A(2,1)
//   row 0   O(0,0)
//
// The three points in between are the interior, (7 - 3 + 2) / 2 = 3 of them.
TEST_CASE("RC+ and RC- turn the primary triangle about its centre") {
    const PrimaryTriangle t(2, 1);
    CHECK(t.a() == IsoVec{2, 1});
    CHECK(t.b() == IsoVec{-1, 3});
    CHECK(t.rotateCentrePlus(t.o()) == t.a());
    CHECK(t.rotateCentrePlus(t.a()) == t.b());
    CHECK(t.rotateCentrePlus(t.b()) == t.o());
    CHECK(t.rotateCentreMinus(t.a()) == t.o());
    CHECK(t.rotateCentreMinus(t.o()) == t.b());
    // RC+(x i + y j) = (m - x - y) i + (n + x) j; RC-(x i + y j) = (y - n) i + (m + n - x - y) j.
    CHECK(t.rotateCentrePlus({0, 1}) == IsoVec{1, 1});
    CHECK(t.rotateCentrePlus({1, 1}) == IsoVec{0, 2});
    CHECK(t.rotateCentreMinus({0, 2}) == IsoVec{1, 1});

    CHECK(t.interiorCount() == 3);
    CHECK(t.classify({0, 1}).kind == Site::Kind::Interior);
    CHECK(t.classify({1, 1}).kind == Site::Kind::Interior);
    CHECK(t.classify({0, 2}).kind == Site::Kind::Interior);
    CHECK(t.classify({0, 1}).index == 0);
    CHECK(t.classify({1, 1}).index == 1);
    CHECK(t.classify({0, 2}).index == 2);
    CHECK(t.classify({2, 1}).kind == Site::Kind::Corner);
    CHECK(t.classify({2, 1}).index == 1);
    CHECK(t.classify({-1, 3}).index == 2);
    CHECK(t.classify({1, 0}).kind == Site::Kind::Outside);
    CHECK(t.classify({-1, 2}).kind == Site::Kind::Outside);
}

// GD(5,2) (the design's Fig 21): C = (0, n) = (0,2), D = RC+(C) = (m - n, n) = (3,2),
// E = RC-(C) = (0, m) = (0,5).
TEST_CASE("the inner triangle CDE of section 4.3") {
    const PrimaryTriangle t(5, 2);
    CHECK(t.innerC() == IsoVec{0, 2});
    CHECK(t.innerD() == IsoVec{3, 2});
    CHECK(t.innerE() == IsoVec{0, 5});
    CHECK(t.classify(t.innerD()).kind == Site::Kind::Interior);
    CHECK(t.classify(t.innerE()).kind == Site::Kind::Interior);
}

// GD(6,3): g = 3, (m1, n1) = (2,1). Along OA: (2,1), (4,2). Along AB, from A(6,3) to
// B(-3,9) in thirds: (3,5), (0,7). Along BO, from B to O: (-2,6), (-1,3).
TEST_CASE("the g - 1 shared positions along each edge") {
    const PrimaryTriangle t(6, 3);
    CHECK(t.hcf() == 3);
    using V = std::vector<IsoVec>;
    CHECK(t.sharedEdgePositions(Edge::OA) == V{{2, 1}, {4, 2}});
    CHECK(t.sharedEdgePositions(Edge::AB) == V{{3, 5}, {0, 7}});
    CHECK(t.sharedEdgePositions(Edge::BO) == V{{-2, 6}, {-1, 3}});
    for (int e = 0; e < 3; ++e) {
        const auto positions = t.sharedEdgePositions(static_cast<Edge>(e));
        for (std::size_t k = 0; k < positions.size(); ++k) {
            const Site s = t.classify(positions[k]);
            CHECK(s.kind == Site::Kind::Edge);
            CHECK(s.index == e);
            CHECK(s.step == static_cast<std::int64_t>(k + 1));
        }
    }
    // n = 0: m - 1 positions, one per grid step. g = 1 (GD(5,2)): none.
    CHECK(PrimaryTriangle(4, 0).sharedEdgePositions(Edge::OA) == V{{1, 0}, {2, 0}, {3, 0}});
    CHECK(PrimaryTriangle(5, 2).sharedEdgePositions(Edge::AB).empty());
    CHECK(PrimaryTriangle(2, 2).sharedEdgePositions(Edge::OA) == V{{1, 1}});
}

TEST_CASE("lattice point counts follow Pick's theorem for every small triangle") {
    for (int m = 0; m <= 9; ++m) {
        for (int n = 0; n <= 9; ++n) {
            if (m + n == 0) {
                continue;
            }
            const PrimaryTriangle t(m, n);
            std::int64_t interior = 0, boundary = 0;
            for (std::int64_t y = 0; y <= m + n; ++y) {
                for (std::int64_t x = -n; x <= m; ++x) {
                    const Site s = t.classify({x, y});
                    interior += s.kind == Site::Kind::Interior;
                    boundary += s.kind == Site::Kind::Corner || s.kind == Site::Kind::Edge;
                }
            }
            INFO("GD(" << m << "," << n << ")");
            // Area in unit triangles is T; Pick on the triangular lattice: T = 2I + B - 2.
            CHECK(2 * interior + boundary - 2 == t.triangulationNumber());
            CHECK(boundary == 3 * t.hcf());
            CHECK(interior == t.interiorCount());
        }
    }
}
