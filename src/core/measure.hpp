// Measurements on a polyhedron: edge lengths, length classes, planarity.
#pragma once

#include "polyhedron.hpp"

#include <cstddef>
#include <vector>

namespace geodome {

/// Length of each edge of adj, in adj's edge order.
std::vector<double> edgeLengths(const Polyhedron& p, const Adjacency& adj);

/// A group of values that agree to a tolerance.
struct LengthClass {
    double value = 0;      // the smallest member
    std::size_t count = 0; // members
};

/// Sorts values and starts a new class wherever the gap to the previous value exceeds
/// tolerance. Classes come out in ascending order.
std::vector<LengthClass> lengthClasses(std::vector<double> values, double tolerance);

/// A face's outward unit normal (Newell's, so a non-planar face gets its best fit): for a
/// planar GP face it points at the tangent point, for a GD face at its middle.
Vec3 faceNormal(const Polyhedron& p, std::size_t f);

/// Largest distance of a face's corners from the plane through its centroid with its
/// Newell normal; 0 for every triangle.
double faceDeviation(const Polyhedron& p, std::size_t f);
double maxFaceDeviation(const Polyhedron& p);

} // namespace geodome
