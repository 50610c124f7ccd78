#include "polygon2d.hpp"

#include <algorithm>

namespace geodome {

double area(const Polygon2& p) {
    double a2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        a2 += cross(p[i], p[(i + 1) % p.size()]);
    }
    return a2 / 2;
}

Box2 bounds(const Polygon2& p) {
    Box2 b;
    for (const Vec2& v : p) {
        b.min = {std::min(b.min.x, v.x), std::min(b.min.y, v.y)};
        b.max = {std::max(b.max.x, v.x), std::max(b.max.y, v.y)};
    }
    return b;
}

Polygon2 offsetConvex(const Polygon2& p, double d) {
    const std::size_t n = p.size();
    Polygon2 out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = p[(i + n - 1) % n], b = p[i], c = p[(i + 1) % n];
        const Vec2 t1 = (1 / norm(b - a)) * (b - a), t2 = (1 / norm(c - b)) * (c - b);
        // Outward normals of a counter-clockwise polygon point to the right of each edge.
        const Vec2 n1{t1.y, -t1.x}, n2{t2.y, -t2.x};
        const Vec2 p1 = a + d * n1, p2 = b + d * n2;
        const double s = cross(p2 - p1, t2) / cross(t1, t2);
        out[i] = p1 + s * t1;
    }
    return out;
}

Polygon2 transformed(const Polygon2& p, double angle, Vec2 by) {
    const double c = std::cos(angle), s = std::sin(angle);
    Polygon2 out;
    out.reserve(p.size());
    for (const Vec2& v : p) {
        out.push_back({c * v.x - s * v.y + by.x, s * v.x + c * v.y + by.y});
    }
    return out;
}

bool convexOverlap(const Polygon2& a, const Polygon2& b, double tol) {
    for (const Polygon2* poly : {&a, &b}) {
        const Polygon2& p = *poly;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec2 e = p[(i + 1) % p.size()] - p[i];
            const Vec2 axis = (1 / norm(e)) * Vec2{e.y, -e.x};
            double aMin = INFINITY, aMax = -INFINITY, bMin = INFINITY, bMax = -INFINITY;
            for (const Vec2& v : a) {
                aMin = std::min(aMin, dot(v, axis));
                aMax = std::max(aMax, dot(v, axis));
            }
            for (const Vec2& v : b) {
                bMin = std::min(bMin, dot(v, axis));
                bMax = std::max(bMax, dot(v, axis));
            }
            if (aMax <= bMin + tol || bMax <= aMin + tol) {
                return false; // a separating axis
            }
        }
    }
    return true;
}

namespace {
// Distance along ray o + s d (s >= 0) to segment p q, for a ray that enters through it.
double rayHit(Vec2 o, Vec2 d, Vec2 p, Vec2 q) {
    const Vec2 e = q - p;
    const double den = cross(d, e);
    if (std::abs(den) < 1e-15) {
        return INFINITY;
    }
    const double s = cross(p - o, e) / den, u = cross(p - o, d) / den;
    if (u < -1e-12 || u > 1 + 1e-12 || s < -1e-9) {
        return INFINITY;
    }
    return std::max(0.0, s);
}
} // namespace

double travelUntilContact(const Polygon2& a, const Polygon2& b, Vec2 d) {
    double best = INFINITY;
    auto sweep = [&](const Polygon2& moving, const Polygon2& fixed, Vec2 dir) {
        for (std::size_t i = 0; i < fixed.size(); ++i) {
            const Vec2 p = fixed[i], q = fixed[(i + 1) % fixed.size()];
            const Vec2 outward{(q - p).y, -(q - p).x};
            if (dot(dir, outward) >= 0) {
                continue; // moving along or away from this edge: a graze, not a contact
            }
            for (const Vec2& v : moving) {
                best = std::min(best, rayHit(v, dir, p, q));
            }
        }
    };
    sweep(a, b, d);                // a's corners run into b's edges
    sweep(b, a, Vec2{-d.x, -d.y}); // b's corners run into a's edges, seen from a
    return best;
}

// Andrew's monotone chain.
Polygon2 convexHull(std::vector<Vec2> pts, double tol) {
    std::sort(pts.begin(), pts.end(),
              [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    Polygon2 hull(2 * pts.size());
    std::size_t k = 0;
    auto turn = [](Vec2 o, Vec2 a, Vec2 b) { return cross(a - o, b - o); };
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], pts[i]) <= tol) {
            --k;
        }
        hull[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && turn(hull[k - 2], hull[k - 1], pts[i]) <= tol) {
            --k;
        }
        hull[k++] = pts[i];
    }
    hull.resize(k - 1);
    return hull;
}

} // namespace geodome
