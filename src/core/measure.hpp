// Measurements on a polyhedron: edge lengths, length classes, planarity.
#pragma once

#include "polyhedron.hpp"

#include <cstddef>
#include <cstdint>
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

/// Where a surface is not a convex dome: edges whose two faces fold inward (the neighbour's
/// centroid above a face's plane, by more than 1e-9 of the radius), and edges of no length.
/// Tetrahedral geodesics from 4V on have such dimples (issue 27); every icosahedral and
/// octahedral one is convex. With `faceKept` (1 per face), only edges between two kept faces
/// are checked for folds, and edges of a kept face for length.
struct Dimples {
    std::size_t inward = 0; // edges that fold inward
    std::size_t empty = 0;  // edges shorter than 1e-9 of the radius
    double deepest = 0;     // the largest rise, as a fraction of the radius
    bool any() const { return inward + empty > 0; }
};
Dimples findDimples(const Polyhedron& p, const Adjacency& adj,
                    const std::vector<std::uint8_t>* faceKept = nullptr);

} // namespace geodome
