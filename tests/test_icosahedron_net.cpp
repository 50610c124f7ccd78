// The net of the design's Table 1, and the icosahedron it folds into.
#include "core/core.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <set>

using namespace geodome;

TEST_CASE("Table 1 covers each of the 60 face edges exactly once") {
    std::set<std::pair<int, int>> seen;
    for (const NetJoin& j : kTable1) {
        CHECK(seen.insert({j.from, static_cast<int>(fromEdge(j.about))}).second);
        CHECK(seen.insert({j.to, static_cast<int>(toEdge(j.about))}).second);
    }
    CHECK(seen.size() == 60);
}

TEST_CASE("neighbours are symmetric and a point crossing an edge comes back") {
    const IcosahedronNet& net = icosahedronNet();
    const PrimaryTriangle t(5, 2);
    for (int f = 0; f < 20; ++f) {
        for (int e = 0; e < 3; ++e) {
            const Neighbour& nb = net.neighbour(f, static_cast<Edge>(e));
            REQUIRE(nb.face >= 0);
            int back = 0;
            for (int e2 = 0; e2 < 3; ++e2) {
                const Neighbour& nb2 = net.neighbour(nb.face, static_cast<Edge>(e2));
                if (nb2.face == f) {
                    ++back;
                    const IsoVec p{7, -1};
                    CHECK(nb2.toNeighbour(nb.toNeighbour(p, t), t) == p);
                }
            }
            CHECK(back == 1);
        }
    }
}

TEST_CASE("rotating a face 60 degrees about Table 1's corner lands on its neighbour") {
    // For every join, S+(c, X) of each corner c of the "to" face is a corner of the "from"
    // face for the two shared corners, with the same icosahedron vertex, and lies outside
    // the "from" face for the third. Checked on a Class III triangle.
    const IcosahedronNet& net = icosahedronNet();
    const PrimaryTriangle t(5, 2);
    for (const NetJoin& j : kTable1) {
        int shared = 0;
        for (int c = 0; c < 3; ++c) {
            const IsoVec image =
                rotatePlusAbout(t.corner(static_cast<Corner>(c)), t.corner(j.about));
            const Site s = t.classify(image);
            if (s.kind == Site::Kind::Corner) {
                ++shared;
                CHECK(net.vertexAt(j.from, static_cast<Corner>(s.index)) ==
                      net.vertexAt(j.to, static_cast<Corner>(c)));
            } else {
                CHECK(s.kind == Site::Kind::Outside);
            }
        }
        CHECK(shared == 2);
    }
}

TEST_CASE("the net folds into a regular icosahedron, faces counter-clockwise from outside") {
    const IcosahedronNet& net = icosahedronNet();
    std::array<int, 12> facesAtVertex{};
    // Icosahedron edge for circumradius 1: 1 / sin(2 pi / 5) = 1.0514622242382672.
    const double edge = 1.0514622242382672;
    for (int f = 0; f < 20; ++f) {
        const Vec3 o = net.position(net.vertexAt(f, Corner::O));
        const Vec3 a = net.position(net.vertexAt(f, Corner::A));
        const Vec3 b = net.position(net.vertexAt(f, Corner::B));
        CHECK(norm(a - o) == doctest::Approx(edge).epsilon(1e-14));
        CHECK(norm(b - a) == doctest::Approx(edge).epsilon(1e-14));
        CHECK(norm(o - b) == doctest::Approx(edge).epsilon(1e-14));
        CHECK(dot(cross(a - o, b - o), o + a + b) > 0);
        for (int c = 0; c < 3; ++c) {
            ++facesAtVertex[net.vertexAt(f, static_cast<Corner>(c))];
        }
    }
    for (int v = 0; v < 12; ++v) {
        CHECK(facesAtVertex[v] == 5);
        CHECK(norm(net.position(v)) == doctest::Approx(1.0).epsilon(1e-15));
    }
    // B of faces 0-4 is the top vertex: a 5-valent hub on top.
    for (int f = 0; f < 5; ++f) {
        CHECK(net.vertexAt(f, Corner::B) == net.vertexAt(0, Corner::B));
    }
    CHECK(net.position(net.vertexAt(0, Corner::B)).z == 1.0);
}
