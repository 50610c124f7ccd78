// Building GD(m,n) and its dual GP(m,n) on the icosahedron (or the octahedron or
// tetrahedron, issue 27): the design in
// ../shared/design/, as implemented in geodesic.cpp and goldberg.cpp.
#pragma once

#include "polyhedron.hpp"

#include <cstdint>

namespace geodome {

/// The largest triangulation number T = m^2 + m n + n^2 built: GD(2000,0), 80 million
/// faces; a GD takes about 0.6 kB of memory per unit of T, its adjacency as much again.
inline constexpr std::int64_t kMaxTriangulationNumber = 4'000'000;

/// Throws Error unless m, n >= 0, not both 0, and T <= kMaxTriangulationNumber.
void checkIndices(std::int64_t m, std::int64_t n);

struct GeodesicOptions {
    double radius = 1.0; // every vertex lies on the sphere of this radius; finite, > 0
    Subdivision method = Subdivision::Flat;
    Base base = Base::Icosahedron;
};

/// GD(m,n) for any m, n >= 0 not both 0. GD(n,m) is the mirror image of GD(m,n). Vertex B
/// of base face 0 is the top (+z): on the icosahedron a 5-valent vertex. Vertices are
/// numbered: the base's vertices (12 for the icosahedron), then the g - 1 points along each
/// of its edges (30), then each face's interior points.
Polyhedron buildGeodesic(int m, int n, const GeodesicOptions& options = {});

struct GoldbergOptions {
    /// Planar: every face touches the sphere of this radius. Centroid: every vertex lies
    /// on it. Finite, > 0.
    double radius = 1.0;
    DualMode dual = DualMode::Planar;
    Subdivision method = Subdivision::Flat; // of the GD it is the dual of
    Base base = Base::Icosahedron;
};

/// GP(m,n), the dual of GD(m,n): face v is GD vertex v, vertex f is GD face f.
Polyhedron buildGoldberg(int m, int n, const GoldbergOptions& options = {});

/// The dual of a GD built by buildGeodesic, from its adjacency (GP faces are GD rings).
Polyhedron goldbergFromGeodesic(const Polyhedron& gd, const Adjacency& gdAdjacency, DualMode dual);

} // namespace geodome
