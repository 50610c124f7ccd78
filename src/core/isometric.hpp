// Exact arithmetic on the isometric grid: the design in ../shared/design/, section 4.1
// (vectors x i + y j with i and j 60 degrees apart, the rotations R+, R-, S+, S-) and
// section 4.1's rotations RC+ and RC- about the centre of the primary triangle OAB.
//
// Every operation here is on integers and cannot drift; floating point starts only at
// the Cartesian mapping in geodesic.cpp.
#pragma once

#include <cstdint>

namespace geodome {

/// A point or vector x i + y j of the isometric grid ("isometric coordinate").
struct IsoVec {
    std::int64_t x = 0;
    std::int64_t y = 0;

    friend constexpr bool operator==(IsoVec, IsoVec) = default;
    friend constexpr IsoVec operator+(IsoVec a, IsoVec b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr IsoVec operator-(IsoVec a, IsoVec b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr IsoVec operator*(std::int64_t k, IsoVec a) { return {k * a.x, k * a.y}; }
};

/// Twice the signed area of the triangle (0, a, b), in units of the grid's unit rhombus:
/// positive when b lies counter-clockwise of a. The Cartesian cross product is this value
/// times sqrt(3)/2, so the sign is exact.
constexpr std::int64_t cross(IsoVec a, IsoVec b) {
    return a.x * b.y - a.y * b.x;
}

/// |x i + y j|^2 = x^2 + x y + y^2 (section 4.1, cosine rule).
constexpr std::int64_t normSquared(IsoVec a) {
    return a.x * a.x + a.x * a.y + a.y * a.y;
}

/// R+: 60 degrees counter-clockwise about the origin. R+(x i + y j) = -y i + (x + y) j.
constexpr IsoVec rotatePlus(IsoVec p) {
    return {-p.y, p.x + p.y};
}

/// R-: 60 degrees clockwise about the origin. R-(x i + y j) = (x + y) i - x j.
constexpr IsoVec rotateMinus(IsoVec p) {
    return {p.x + p.y, -p.x};
}

/// S+(p, c): 60 degrees counter-clockwise about c. = (a + b - y) i + (x + y - a) j.
constexpr IsoVec rotatePlusAbout(IsoVec p, IsoVec c) {
    return {c.x + c.y - p.y, p.x + p.y - c.x};
}

/// S-(p, c): 60 degrees clockwise about c. = (x + y - b) i + (a + b - x) j.
constexpr IsoVec rotateMinusAbout(IsoVec p, IsoVec c) {
    return {p.x + p.y - c.y, c.x + c.y - p.x};
}

} // namespace geodome
