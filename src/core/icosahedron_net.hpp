// The 20-face icosahedron net of the design in ../shared/design/, section 4.2, Table 1:
// which face lies across which edge of which, and which corner (O, A or B) the "from" face
// is rotated 60 degrees counter-clockwise about to land on the "to" face in the plane.
//
// From Table 1 alone this file derives the 12 icosahedron vertices (which face corners
// coincide) and the 30 edges; it then places the vertices in 3D with vertex B of faces 0-4
// at the top (+z), so the default orientation has a 5-valent hub on top.
#pragma once

#include "isometric.hpp"
#include "primary_triangle.hpp"
#include "vec3.hpp"

#include <array>
#include <cstdint>

namespace geodome {

struct NetJoin {
    int from;     // face 0..19
    int to;       // face 0..19
    Corner about; // the corner of `from` that it is rotated about, 60 degrees ccw, onto `to`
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

/// The edge of the "from" face that a join crosses: rotating about B swings AB onto the
/// "to" face's OB, about O swings OB onto OA, about A swings OA onto BA (section 4.2).
constexpr Edge fromEdge(Corner about) {
    return about == Corner::B ? Edge::AB : about == Corner::O ? Edge::BO : Edge::OA;
}
constexpr Edge toEdge(Corner about) {
    return about == Corner::B ? Edge::BO : about == Corner::O ? Edge::OA : Edge::AB;
}

/// What lies across one edge of a face.
struct Neighbour {
    int face = -1;
    /// Maps a lattice point in this face's coordinates, lying across the edge, to the
    /// neighbour's own coordinates: S-(p, X) if this face is the join's "from" face, or
    /// S+(p, X) if it is the "to" face, with X the join's corner.
    Corner about = Corner::O;
    bool thisIsFrom = true;

    IsoVec toNeighbour(IsoVec p, const PrimaryTriangle& t) const {
        const IsoVec c = t.corner(about);
        return thisIsFrom ? rotateMinusAbout(p, c) : rotatePlusAbout(p, c);
    }
};

class IcosahedronNet {
  public:
    static constexpr int kFaces = 20;
    static constexpr int kVertices = 12;
    static constexpr int kEdges = 30;

    IcosahedronNet();

    /// The icosahedron vertex (0..11) at corner c of face f.
    int vertexAt(int f, Corner c) const { return corners_[f][static_cast<int>(c)]; }
    /// What lies across edge e of face f.
    const Neighbour& neighbour(int f, Edge e) const { return neighbours_[f][static_cast<int>(e)]; }
    /// The icosahedron edge (0..29) along edge e of face f, and whether it runs from the
    /// lower-numbered vertex to the higher one in f's counter-clockwise direction.
    int edgeAt(int f, Edge e) const { return edgeIds_[f][static_cast<int>(e)]; }
    bool edgeRunsUp(int f, Edge e) const;
    std::array<int, 2> edgeVertices(int edge) const { return edgeEnds_[edge]; }
    /// Unit-circumradius vertex position; faces are counter-clockwise seen from outside.
    Vec3 position(int vertex) const { return positions_[vertex]; }

  private:
    std::array<std::array<int, 3>, kFaces> corners_{};
    std::array<std::array<Neighbour, 3>, kFaces> neighbours_{};
    std::array<std::array<int, 3>, kFaces> edgeIds_{};
    std::array<std::array<int, 2>, kEdges> edgeEnds_{};
    std::array<Vec3, kVertices> positions_{};
};

/// The net is the same for every polyhedron; built once.
const IcosahedronNet& icosahedronNet();

} // namespace geodome
