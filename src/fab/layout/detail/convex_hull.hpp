// Incremental 3D convex hull for the small point sets of a frame node (tens to a few
// hundred points). O(n^2); faces come out counter-clockwise seen from outside.
#pragma once

#include "core/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace geodome::detail {

/// Triangles over indices into points. Points within `eps` of a face's plane count as on
/// it, so points coplanar with a face (a strut's port ring) stay hull vertices as long as
/// they lie outside the polygon already built. Throws std::logic_error when the points are
/// (nearly) coplanar.
std::vector<std::array<std::uint32_t, 3>> convexHull(const std::vector<Vec3>& points, double eps);

} // namespace geodome::detail
