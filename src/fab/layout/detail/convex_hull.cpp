#include "convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace geodome::detail {
namespace {

struct Face {
    std::array<std::uint32_t, 3> v;
    Vec3 normal; // unit, outward
    double offset;
    bool alive = true;
};

Face makeFace(const std::vector<Vec3>& p, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const Vec3 n = normalized(cross(p[b] - p[a], p[c] - p[a]));
    return {{a, b, c}, n, dot(n, p[a])};
}

} // namespace

std::vector<std::array<std::uint32_t, 3>> convexHull(const std::vector<Vec3>& p, double eps) {
    const auto n = static_cast<std::uint32_t>(p.size());
    if (n < 4) {
        throw std::logic_error("convexHull: fewer than 4 points");
    }
    // A first tetrahedron from well-spread points: extreme in x, farthest from it, farthest
    // from that line, farthest from that plane.
    std::uint32_t i0 = 0;
    for (std::uint32_t i = 1; i < n; ++i) {
        if (p[i].x < p[i0].x) {
            i0 = i;
        }
    }
    auto farthest = [&](auto dist) {
        std::uint32_t best = 0;
        double d = -1;
        for (std::uint32_t i = 0; i < n; ++i) {
            if (dist(i) > d) {
                d = dist(i);
                best = i;
            }
        }
        return std::pair{best, d};
    };
    const auto [i1, d1] = farthest([&](std::uint32_t i) { return norm(p[i] - p[i0]); });
    const Vec3 axis = normalized(p[i1] - p[i0]);
    const auto [i2, d2] = farthest([&](std::uint32_t i) {
        const Vec3 q = p[i] - p[i0];
        return norm(q - dot(q, axis) * axis);
    });
    const Vec3 pn = normalized(cross(p[i1] - p[i0], p[i2] - p[i0]));
    const auto [i3, d3] =
        farthest([&](std::uint32_t i) { return std::abs(dot(p[i] - p[i0], pn)); });
    if (d1 <= eps || d2 <= eps || d3 <= eps) {
        throw std::logic_error("convexHull: points are (nearly) coplanar");
    }

    std::vector<Face> faces;
    // Orient the four faces so the fourth point is behind each.
    auto addOriented = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c,
                           std::uint32_t inside) {
        Face f = makeFace(p, a, b, c);
        if (dot(f.normal, p[inside]) - f.offset > 0) {
            f = makeFace(p, a, c, b);
        }
        faces.push_back(f);
    };
    addOriented(i0, i1, i2, i3);
    addOriented(i0, i1, i3, i2);
    addOriented(i0, i2, i3, i1);
    addOriented(i1, i2, i3, i0);

    for (std::uint32_t q = 0; q < n; ++q) {
        if (q == i0 || q == i1 || q == i2 || q == i3) {
            continue;
        }
        std::vector<std::size_t> visible;
        for (std::size_t f = 0; f < faces.size(); ++f) {
            if (faces[f].alive && dot(faces[f].normal, p[q]) - faces[f].offset > eps) {
                visible.push_back(f);
            }
        }
        if (visible.empty()) {
            continue; // inside or on the hull
        }
        // Horizon: directed edges of visible faces whose twin is not visible.
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
        for (std::size_t f : visible) {
            faces[f].alive = false;
            for (int k = 0; k < 3; ++k) {
                edges[{faces[f].v[k], faces[f].v[(k + 1) % 3]}] += 1;
            }
        }
        for (const auto& [e, count] : edges) {
            if (edges.count({e.second, e.first}) == 0) {
                faces.push_back(makeFace(p, e.first, e.second, q));
            }
        }
    }
    std::vector<std::array<std::uint32_t, 3>> out;
    for (const Face& f : faces) {
        if (f.alive) {
            out.push_back(f.v);
        }
    }
    return out;
}

} // namespace geodome::detail
