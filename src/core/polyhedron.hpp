// The one polyhedron type of the project, with topology apart from positions: faces as
// index lists in one place, positions in another (geometry-central's SurfaceMesh vs
// VertexPositionGeometry), and adjacency computed on demand.
#pragma once

#include "vec3.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace geodome {

enum class PolyhedronKind : std::uint8_t {
    Geodesic, // GD(m,n): triangles, vertices on the sphere
    Goldberg, // GP(m,n): the dual of GD(m,n); on the icosahedron 12 pentagons, 10(T-1) hexagons
};

/// The regular polyhedron whose faces are divided (issue 27): 20, 8 or 4 triangles.
enum class Base : std::uint8_t { Icosahedron, Octahedron, Tetrahedron };

/// "icosahedron", "octahedron" or "tetrahedron", as --base takes it.
inline const char* baseName(Base b) {
    return b == Base::Octahedron    ? "octahedron"
           : b == Base::Tetrahedron ? "tetrahedron"
                                    : "icosahedron";
}

/// How many faces the base has: 20, 8 or 4. GD(m,n) has that many times T triangles.
inline int baseFaces(Base b) {
    return b == Base::Octahedron ? 8 : b == Base::Tetrahedron ? 4 : 20;
}

/// How each base face is divided (issue 27).
enum class Subdivision : std::uint8_t {
    /// Method 1: the lattice laid flat on the face, then projected radially (Antiprism
    /// `geodesic -M p` then `off_util -S`).
    Flat,
    /// Method 2: each face edge in equal angles at the centre, each point inside the
    /// normalised sum of the three pairwise crossings of the great circles through its
    /// matching edge points (Antiprism `geodesic -M s`).
    EqualArc,
};

/// How GP(m,n) is made from GD(m,n).
enum class DualMode : std::uint8_t {
    Planar,   // polar reciprocation: face v lies in the sphere's tangent plane at GD vertex v
    Centroid, // vertex f is GD face f's centroid pushed out to the sphere; faces not planar
};

struct Polyhedron {
    PolyhedronKind kind = PolyhedronKind::Geodesic;
    int m = 0;
    int n = 0;
    /// GD and centroid GP: every vertex is at this distance from the centre. Planar GP:
    /// every face touches the sphere of this radius, so its corners stand outside it.
    double radius = 1.0;
    DualMode dual = DualMode::Planar; // GP only
    Subdivision method = Subdivision::Flat;
    Base base = Base::Icosahedron;
    /// c/a of the spheroid a dome was moved onto (--stretch; issue 27): 1 for a sphere. Set by
    /// makeDome, which moves every vertex along its ray from the centre by the factor that
    /// takes the sphere of `radius` onto x^2/a^2 + y^2/a^2 + z^2/c^2 = 1, a = radius.
    double stretch = 1.0;

    std::vector<Vec3> positions; // length vertexCount()
    /// Face f's corners are faceVertices[faceStart[f] .. faceStart[f + 1]), 0-based vertex
    /// indices, counter-clockwise seen from outside. Length faceCount() + 1; starts at 0.
    std::vector<std::uint32_t> faceStart{0};
    std::vector<std::uint32_t> faceVertices; // length faceStart.back()

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t faceCount() const { return faceStart.size() - 1; }
    std::size_t cornerCount() const { return faceVertices.size(); }
    /// Every closed polyhedron here is a sphere: E = V + F - 2.
    std::size_t edgeCount() const { return vertexCount() + faceCount() - 2; }
    std::span<const std::uint32_t> face(std::size_t f) const {
        return {faceVertices.data() + faceStart[f], faceStart[f + 1] - faceStart[f]};
    }
    /// T = m^2 + m n + n^2.
    std::int64_t triangulationNumber() const {
        return std::int64_t{m} * m + std::int64_t{m} * n + std::int64_t{n} * n;
    }
};

/// "GD(3,0)", "GD(3,0) equal-arc", "GD(3,0) octahedral equal-arc" or "GD(3,0) stretched
/// 1.25": what every output calls the polyhedron. The icosahedron, flat and a sphere, the
/// defaults, are not named.
inline std::string polyhedronName(const Polyhedron& p) {
    std::string stretch;
    if (p.stretch != 1.0) {
        char buf[32];
        stretch =
            " stretched " + std::string(buf, std::to_chars(buf, buf + sizeof buf, p.stretch).ptr);
    }
    return std::string(p.kind == PolyhedronKind::Geodesic ? "GD(" : "GP(") + std::to_string(p.m) +
           "," + std::to_string(p.n) + ")" +
           (p.base == Base::Octahedron    ? " octahedral"
            : p.base == Base::Tetrahedron ? " tetrahedral"
                                          : "") +
           (p.method == Subdivision::EqualArc ? " equal-arc" : "") + stretch;
}

/// "I" (m or n is 0), "II" (m = n) or "III".
inline const char* polyhedronClass(int m, int n) {
    return (m == 0 || n == 0) ? "I" : m == n ? "II" : "III";
}

/// Neighbourhoods for the fabrication layer and the dual. Vertex v's ring is the range
/// ringStart[v] .. ringStart[v + 1] of both ringVertices and ringFaces.
struct Adjacency {
    std::vector<std::uint32_t> ringStart;    // length vertexCount() + 1
    std::vector<std::uint32_t> ringVertices; // v's neighbours, counter-clockwise from outside
    /// ringFaces[i] is the face between ringVertices[i] and the ring's next vertex.
    std::vector<std::uint32_t> ringFaces; // length cornerCount()
    /// ringEdges[i] is the edge from the ring's vertex to ringVertices[i].
    std::vector<std::uint32_t> ringEdges; // length cornerCount()
    /// Edge e joins edgeVertices[e][0] < edgeVertices[e][1]; edgeFaces[e][0] holds the
    /// directed edge 0 -> 1 and edgeFaces[e][1] holds 1 -> 0. Both of length edgeCount().
    std::vector<std::array<std::uint32_t, 2>> edgeVertices;
    std::vector<std::array<std::uint32_t, 2>> edgeFaces;

    std::size_t valence(std::uint32_t v) const { return ringStart[v + 1] - ringStart[v]; }
    std::span<const std::uint32_t> ring(std::uint32_t v) const {
        return {ringVertices.data() + ringStart[v], valence(v)};
    }
    std::span<const std::uint32_t> ringOfFaces(std::uint32_t v) const {
        return {ringFaces.data() + ringStart[v], valence(v)};
    }
    /// The edge joining a and b, which must be neighbours.
    std::uint32_t edgeBetween(std::uint32_t a, std::uint32_t b) const {
        for (std::uint32_t i = ringStart[a]; i < ringStart[a + 1]; ++i) {
            if (ringVertices[i] == b) {
                return ringEdges[i];
            }
        }
        throw std::logic_error("edgeBetween: not neighbours");
    }
    /// The edge from v to its i-th ring neighbour.
    std::uint32_t ringEdge(std::uint32_t v, std::uint32_t i) const {
        return ringEdges[ringStart[v] + i];
    }
};

/// Rings and edges of a closed, consistently oriented 2-manifold; O(corners).
/// Throws std::logic_error if the mesh is not one (an internal invariant for our meshes).
Adjacency computeAdjacency(const Polyhedron& p);

/// Adds edges that cross a face from corner to corner (a braced panel's diagonal), each
/// given as {face, a, b}. Each goes into a's and b's rings inside the face, so the rings
/// stay counter-clockwise; its edgeFaces are {face, face}. Ids follow the existing edges in
/// the order given. Throws std::logic_error if a or b is not a corner of the face.
void addDiagonals(Adjacency& adj, const Polyhedron& p,
                  const std::vector<std::array<std::uint32_t, 3>>& diagonals);

} // namespace geodome
