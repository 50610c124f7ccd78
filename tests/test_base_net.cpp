// The nets the polyhedra are built on: the design's Table 1 for the icosahedron, and the
// octahedron's and tetrahedron's (issue 27), and the regular polyhedra they fold into.
#include "core/core.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <set>
#include <vector>

using namespace geodome;

namespace {

struct Solid {
    Base base;
    int faces, vertices, valence;
    double edge;  // for circumradius 1
    int topFaces; // faces 0 .. topFaces-1 have their B at the top vertex
};

// Edges for circumradius 1: icosahedron 1 / sin(2 pi / 5), octahedron sqrt(2),
// tetrahedron sqrt(8/3).
const Solid kSolids[] = {
    {Base::Icosahedron, 20, 12, 5, 1.0514622242382672, 5},
    {Base::Octahedron, 8, 6, 4, 1.4142135623730951, 4},
    {Base::Tetrahedron, 4, 4, 3, 1.6329931618554521, 3},
};

} // namespace

TEST_CASE("each net's joins cover each face edge exactly once") {
    for (const Solid& s : kSolids) {
        INFO(baseName(s.base));
        std::set<std::pair<int, int>> seen;
        for (const NetJoin& j : baseNet(s.base).joins()) {
            CHECK(seen.insert({j.from, static_cast<int>(fromEdge(j))}).second);
            CHECK(seen.insert({j.to, static_cast<int>(toEdge(j))}).second);
        }
        CHECK(seen.size() == static_cast<std::size_t>(3 * s.faces));
    }
    CHECK(baseNet(Base::Icosahedron).joins().size() == kTable1.size());
}

TEST_CASE("neighbours are symmetric and a point crossing an edge comes back") {
    const PrimaryTriangle t(5, 2);
    for (const Solid& s : kSolids) {
        INFO(baseName(s.base));
        const BaseNet& net = baseNet(s.base);
        for (int f = 0; f < net.faceCount(); ++f) {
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
}

TEST_CASE("turning a face as its join says lands on its neighbour") {
    // For every join, the "to" face's corners, taken into the "from" face's coordinates,
    // are two of the "from" face's corners with the same base vertex, and a point outside
    // the "from" face. Checked on a Class III triangle.
    const PrimaryTriangle t(5, 2);
    for (const Solid& s : kSolids) {
        INFO(baseName(s.base));
        const BaseNet& net = baseNet(s.base);
        for (const NetJoin& j : net.joins()) {
            const Neighbour& toFrom = net.neighbour(j.to, toEdge(j));
            REQUIRE(toFrom.face == j.from);
            int shared = 0;
            for (int c = 0; c < 3; ++c) {
                const IsoVec image = toFrom.toNeighbour(t.corner(static_cast<Corner>(c)), t);
                if (!j.halfTurn) {
                    CHECK(image ==
                          rotatePlusAbout(t.corner(static_cast<Corner>(c)), t.corner(j.about)));
                }
                const Site site = t.classify(image);
                if (site.kind == Site::Kind::Corner) {
                    ++shared;
                    CHECK(net.vertexAt(j.from, static_cast<Corner>(site.index)) ==
                          net.vertexAt(j.to, static_cast<Corner>(c)));
                } else {
                    CHECK(site.kind == Site::Kind::Outside);
                }
            }
            CHECK(shared == 2);
        }
    }
}

TEST_CASE("each net folds into its regular polyhedron, faces counter-clockwise from outside") {
    for (const Solid& s : kSolids) {
        INFO(baseName(s.base));
        const BaseNet& net = baseNet(s.base);
        CHECK(net.faceCount() == s.faces);
        CHECK(net.vertexCount() == s.vertices);
        CHECK(net.edgeCount() == 3 * s.faces / 2);
        CHECK(net.valence() == s.valence);
        CHECK(baseFaces(s.base) == s.faces);
        std::vector<int> facesAtVertex(static_cast<std::size_t>(s.vertices));
        for (int f = 0; f < s.faces; ++f) {
            const Vec3 o = net.position(net.vertexAt(f, Corner::O));
            const Vec3 a = net.position(net.vertexAt(f, Corner::A));
            const Vec3 b = net.position(net.vertexAt(f, Corner::B));
            CHECK(norm(a - o) == doctest::Approx(s.edge).epsilon(1e-14));
            CHECK(norm(b - a) == doctest::Approx(s.edge).epsilon(1e-14));
            CHECK(norm(o - b) == doctest::Approx(s.edge).epsilon(1e-14));
            CHECK(dot(cross(a - o, b - o), o + a + b) > 0);
            for (int c = 0; c < 3; ++c) {
                ++facesAtVertex[static_cast<std::size_t>(net.vertexAt(f, static_cast<Corner>(c)))];
            }
        }
        for (int v = 0; v < s.vertices; ++v) {
            CHECK(facesAtVertex[static_cast<std::size_t>(v)] == s.valence);
            CHECK(norm(net.position(v)) == doctest::Approx(1.0).epsilon(1e-15));
        }
        // B of the first faces is the top vertex: a hub of the base's valence on top.
        for (int f = 0; f < s.topFaces; ++f) {
            CHECK(net.vertexAt(f, Corner::B) == net.vertexAt(0, Corner::B));
        }
        CHECK(net.position(net.vertexAt(0, Corner::B)).z == 1.0);
    }
    // The octahedron's equator is level: its four vertices off the axis are at z = 0, so a
    // half dome is cut along base edges.
    const BaseNet& oct = baseNet(Base::Octahedron);
    int level = 0;
    for (int v = 0; v < 6; ++v) {
        level += std::abs(oct.position(v).z) < 1e-15 ? 1 : 0;
    }
    CHECK(level == 4);
}

TEST_CASE("the tetrahedron needs a half turn: no corner labels make every join a 60-degree turn") {
    // Across an edge, a 60-degree turn about a corner needs that corner to carry the same
    // label (O, A or B) in both faces. Try every labelling of the tetrahedron's faces
    // (each face's corners in counter-clockwise order, started at any of three): none has a
    // shared corner labelled alike on all six edges. The octahedron has such labellings.
    auto labellings = [](const std::vector<std::array<int, 3>>& faces) {
        int good = 0, total = 1;
        for (std::size_t i = 0; i < faces.size(); ++i) {
            total *= 3;
        }
        for (int code = 0; code < total; ++code) {
            std::vector<std::array<int, 3>> label(faces.size()); // label of vertex v in face f
            int c = code;
            for (std::size_t f = 0; f < faces.size(); ++f, c /= 3) {
                for (int k = 0; k < 3; ++k) {
                    label[f][static_cast<std::size_t>(k)] = (k + c % 3) % 3;
                }
            }
            bool ok = true;
            for (std::size_t f = 0; f < faces.size(); ++f) {
                for (std::size_t g = f + 1; g < faces.size(); ++g) {
                    int sharedCorners = 0;
                    bool alike = false;
                    for (int a = 0; a < 3; ++a) {
                        for (int b = 0; b < 3; ++b) {
                            if (faces[f][static_cast<std::size_t>(a)] ==
                                faces[g][static_cast<std::size_t>(b)]) {
                                ++sharedCorners;
                                alike = alike || label[f][static_cast<std::size_t>(a)] ==
                                                     label[g][static_cast<std::size_t>(b)];
                            }
                        }
                    }
                    ok = ok && (sharedCorners != 2 || alike);
                }
            }
            good += ok ? 1 : 0;
        }
        return good;
    };
    // Vertices: top 0 and ring 1, 2, 3 (tetrahedron); top 0, bottom 5, equator 1-4.
    CHECK(labellings({{1, 2, 0}, {2, 3, 0}, {3, 1, 0}, {1, 3, 2}}) == 0);
    CHECK(labellings({{1, 2, 0},
                      {2, 3, 0},
                      {3, 4, 0},
                      {4, 1, 0},
                      {2, 1, 5},
                      {3, 2, 5},
                      {4, 3, 5},
                      {1, 4, 5}}) == 18);
    int halfTurns = 0;
    for (const NetJoin& j : baseNet(Base::Tetrahedron).joins()) {
        halfTurns += j.halfTurn ? 1 : 0;
    }
    CHECK(halfTurns == 1);
}
