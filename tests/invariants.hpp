// The one invariant checker every polyhedron the tests make goes through (after Manifold's
// CheckGL): counts, Euler, a closed oriented 2-manifold, outward faces, convexity,
// valences, vertices on the sphere (GD, centroid GP) or faces planar and tangent (GP).
#pragma once

#include "core/core.hpp"

#include <string>
#include <vector>

namespace geodome::test {

/// Runs every check as doctest CHECKs, labelled with the polyhedron's name.
void checkInvariants(const Polyhedron& p);

/// "GD(3,0)" and the like, for messages.
std::string name(const Polyhedron& p);

/// Sorted edge lengths, found from the faces alone (not from computeAdjacency).
std::vector<double> sortedEdgeLengths(const Polyhedron& p);

} // namespace geodome::test
