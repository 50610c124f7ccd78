// The fused frame of a dome as one closed triangle mesh: each strut an n-sided prism, each
// hub a convex node (the hull of its struts' end rings), every seam explicit, one shell.
// OpenSCAD takes it as a single polyhedron(), with no boolean to run.
#pragma once

#include "dome.hpp"
#include "units.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace geodome {

struct TriangleMesh {
    std::vector<Vec3> points;
    /// Counter-clockwise seen from outside.
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct FrameMeshOptions {
    double strutDiameter = 0; // > 0, in the dome's units
    int sides = 16;           // prism sides, >= 3
    /// A strut's prism starts nodeFactor * r * cot(theta / 2) from its hub centre, theta
    /// being the smallest angle between two struts at that hub; > 1 keeps the struts' end
    /// rings apart, so each is a face of the node's hull.
    double nodeFactor = 1.25;
    Unit units = Unit::Metre; // the dome's unit, for messages
};

/// Throws Error(InvalidInput) when the struts are too thick for the dome (two nodes would
/// meet along a strut) or the options are out of range.
TriangleMesh fuseFrame(const Dome& dome, const FrameMeshOptions& options);

/// The smallest angle (radians) between two kept struts at hub v; pi with one strut.
double smallestStrutAngle(const Dome& dome, std::uint32_t v);

/// Distance from hub v's centre to where its struts' prisms start.
double nodeDistance(const Dome& dome, std::uint32_t v, const FrameMeshOptions& options);

} // namespace geodome
