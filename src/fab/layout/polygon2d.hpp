// Convex polygons in a plane: what panel sheets and nets are made of.
#pragma once

#include <cmath>
#include <vector>

namespace geodome {

struct Vec2 {
    double x = 0, y = 0;
    friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
};
constexpr double dot(Vec2 a, Vec2 b) {
    return a.x * b.x + a.y * b.y;
}
constexpr double cross(Vec2 a, Vec2 b) {
    return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a) {
    return std::hypot(a.x, a.y);
}

/// Corners counter-clockwise.
using Polygon2 = std::vector<Vec2>;

struct Box2 {
    Vec2 min{INFINITY, INFINITY}, max{-INFINITY, -INFINITY};
    bool overlaps(const Box2& o, double tol = 0) const {
        return min.x < o.max.x - tol && o.min.x < max.x - tol && min.y < o.max.y - tol &&
               o.min.y < max.y - tol;
    }
};

double area(const Polygon2& p);
Box2 bounds(const Polygon2& p);
/// Each edge moved outward by d (inward for d < 0), corners mitred: a convex polygon only.
Polygon2 offsetConvex(const Polygon2& p, double d);
/// Rotated by `angle` radians about the origin, then moved by `by`.
Polygon2 transformed(const Polygon2& p, double angle, Vec2 by);
/// Do the interiors of two convex polygons overlap by more than tol (separating axes)?
/// Touching along an edge or at a corner is not overlapping.
bool convexOverlap(const Polygon2& a, const Polygon2& b, double tol);
/// How far a may move along unit direction d before it touches b (convex both, apart now);
/// INFINITY if never.
double travelUntilContact(const Polygon2& a, const Polygon2& b, Vec2 d);

/// The convex hull of pts, counter-clockwise, without corners that turn by tol or less.
Polygon2 convexHull(std::vector<Vec2> pts, double tol);

} // namespace geodome
