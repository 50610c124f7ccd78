// Test helpers for rendered STL: point-in-solid by ray parity.
#pragma once

#include "emit/stl.hpp"

namespace geodome::test {

/// Odd number of crossings of a ray from p in a fixed, generic direction: p is inside.
inline bool insideSolid(const TriangleSoup& soup, Vec3 p) {
    const Vec3 dir = normalized(Vec3{0.5377, 0.3138, 0.7826});
    int crossings = 0;
    for (const auto& t : soup) {
        // Moller-Trumbore.
        const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
        const Vec3 h = cross(dir, e2);
        const double a = dot(e1, h);
        if (std::abs(a) < 1e-15) {
            continue;
        }
        const Vec3 s = p - t[0];
        const double u = dot(s, h) / a;
        if (u < 0 || u > 1) {
            continue;
        }
        const Vec3 q = cross(s, e1);
        const double v = dot(dir, q) / a;
        if (v < 0 || u + v > 1) {
            continue;
        }
        crossings += dot(e2, q) / a > 0;
    }
    return crossings % 2 == 1;
}

} // namespace geodome::test
