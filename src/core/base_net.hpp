// The nets the polyhedra are built on: the design's 20-face icosahedron net (section 4.2,
// Table 1), and an 8-face octahedron net and a 4-face tetrahedron net in the same form
// (issue 27). Each join says which face lies across which edge of which, and how the
// "from" face is turned in the plane to land on the "to" face: 60 degrees counter-clockwise
// about one of its corners (O, A or B), as in Table 1, or, where no such turn exists, half a
// turn about the midpoint of the shared edge.
//
// The tetrahedron needs the half turn: three faces meet at each of its vertices, and no
// choice of corner labels lets all six of its edges be 60-degree turns (a search over the
// 81 labellings finds none; the octahedron has 18). A half turn p -> c1 + c2 - p, with c1
// and c2 the edge's corners, is still exact on the grid, since c1 + c2 is a lattice vector.
//
// From its joins alone a net derives its vertices (which face corners coincide) and edges;
// it then places the vertices in 3D with vertex B of face 0 at the top (+z), O and A on a
// ring below it, and every other vertex by mirroring across shared edges.
#pragma once

#include "isometric.hpp"
#include "polyhedron.hpp"
#include "primary_triangle.hpp"
#include "vec3.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace geodome {

struct NetJoin {
    int from;
    int to;
    Corner about; // the corner of `from` that it is rotated about, 60 degrees ccw, onto `to`
    /// Instead of the rotation: half a turn about the midpoint of edge `edge`, which is the
    /// same edge (OA, AB or BO) of both faces.
    bool halfTurn = false;
    Edge edge = Edge::OA;
};

/// Table 1 of the design, row by row (left half, then right half).
inline constexpr std::array<NetJoin, 30> kTable1 = {{
    {0, 1, Corner::B},   {1, 2, Corner::B},  {2, 3, Corner::B},   {3, 4, Corner::B},
    {4, 0, Corner::B},   {5, 10, Corner::O}, {5, 14, Corner::A},  {6, 11, Corner::O},
    {6, 10, Corner::A},  {7, 12, Corner::O}, {7, 11, Corner::A},  {8, 13, Corner::O},
    {8, 12, Corner::A},  {9, 14, Corner::O}, {9, 13, Corner::A},  {10, 0, Corner::O},
    {11, 1, Corner::O},  {12, 2, Corner::O}, {13, 3, Corner::O},  {14, 4, Corner::O},
    {15, 19, Corner::B}, {15, 5, Corner::A}, {16, 15, Corner::B}, {16, 6, Corner::A},
    {17, 16, Corner::B}, {17, 7, Corner::A}, {18, 17, Corner::B}, {18, 8, Corner::A},
    {19, 18, Corner::B}, {19, 9, Corner::A},
}};

/// The octahedron: faces 0-3 around the top vertex (their B), 4-7 around the bottom one
/// (their A); O and A of faces 0-3 are on the equator.
inline constexpr std::array<NetJoin, 12> kOctahedronJoins = {{
    {0, 1, Corner::B},
    {1, 2, Corner::B},
    {2, 3, Corner::B},
    {3, 0, Corner::B},
    {4, 0, Corner::O},
    {5, 1, Corner::O},
    {6, 2, Corner::O},
    {7, 3, Corner::O},
    {4, 7, Corner::A},
    {5, 4, Corner::A},
    {6, 5, Corner::A},
    {7, 6, Corner::A},
}};

/// The tetrahedron: faces 0-2 around the top vertex (their B), face 3 underneath.
inline constexpr std::array<NetJoin, 6> kTetrahedronJoins = {{
    {0, 1, Corner::B},
    {1, 2, Corner::B},
    {2, 0, Corner::B},
    {3, 0, Corner::O},
    {1, 3, Corner::A},
    {2, 3, Corner::O, true, Edge::OA},
}};

/// The edge of the "from" face that a join crosses: rotating about B swings AB onto the
/// "to" face's OB, about O swings OB onto OA, about A swings OA onto BA (section 4.2).
constexpr Edge fromEdge(const NetJoin& j) {
    if (j.halfTurn) {
        return j.edge;
    }
    return j.about == Corner::B ? Edge::AB : j.about == Corner::O ? Edge::BO : Edge::OA;
}
constexpr Edge toEdge(const NetJoin& j) {
    if (j.halfTurn) {
        return j.edge;
    }
    return j.about == Corner::B ? Edge::BO : j.about == Corner::O ? Edge::OA : Edge::AB;
}

/// What lies across one edge of a face.
struct Neighbour {
    int face = -1;
    /// Maps a lattice point in this face's coordinates, lying across the edge, to the
    /// neighbour's own coordinates: S-(p, X) if this face is the join's "from" face, or
    /// S+(p, X) if it is the "to" face, with X the join's corner; or, for a half turn,
    /// c1 + c2 - p with c1, c2 the ends of the edge.
    Corner about = Corner::O;
    bool thisIsFrom = true;
    bool halfTurn = false;
    Edge edge = Edge::OA;

    IsoVec toNeighbour(IsoVec p, const PrimaryTriangle& t) const {
        if (halfTurn) {
            const int e = static_cast<int>(edge);
            const IsoVec c1 = t.corner(static_cast<Corner>(e));
            const IsoVec c2 = t.corner(static_cast<Corner>((e + 1) % 3));
            return {c1.x + c2.x - p.x, c1.y + c2.y - p.y};
        }
        const IsoVec c = t.corner(about);
        return thisIsFrom ? rotateMinusAbout(p, c) : rotatePlusAbout(p, c);
    }
};

class BaseNet {
  public:
    BaseNet(Base base, std::span<const NetJoin> joins);

    Base base() const { return base_; }
    std::span<const NetJoin> joins() const { return joins_; }
    int faceCount() const { return static_cast<int>(corners_.size()); }
    int vertexCount() const { return static_cast<int>(positions_.size()); }
    int edgeCount() const { return static_cast<int>(edgeEnds_.size()); }
    /// How many faces meet at each vertex: 5, 4 or 3.
    int valence() const { return 3 * faceCount() / vertexCount(); }

    /// The base vertex at corner c of face f.
    int vertexAt(int f, Corner c) const { return corners_[f][static_cast<int>(c)]; }
    /// What lies across edge e of face f.
    const Neighbour& neighbour(int f, Edge e) const { return neighbours_[f][static_cast<int>(e)]; }
    /// The base edge along edge e of face f, and whether it runs from the lower-numbered
    /// vertex to the higher one in f's counter-clockwise direction.
    int edgeAt(int f, Edge e) const { return edgeIds_[f][static_cast<int>(e)]; }
    bool edgeRunsUp(int f, Edge e) const;
    std::array<int, 2> edgeVertices(int edge) const { return edgeEnds_[edge]; }
    /// Unit-circumradius vertex position; faces are counter-clockwise seen from outside.
    Vec3 position(int vertex) const { return positions_[vertex]; }

  private:
    Base base_;
    std::span<const NetJoin> joins_;
    std::vector<std::array<int, 3>> corners_;
    std::vector<std::array<Neighbour, 3>> neighbours_;
    std::vector<std::array<int, 3>> edgeIds_;
    std::vector<std::array<int, 2>> edgeEnds_;
    std::vector<Vec3> positions_;
};

/// Each net is the same for every polyhedron; built once.
const BaseNet& baseNet(Base base);
inline const BaseNet& icosahedronNet() {
    return baseNet(Base::Icosahedron);
}

} // namespace geodome
