// The convex shapes already placed on one sheet (or one piece of a net), in a spatial index
// (Boost.Geometry's rtree over their bounding boxes), so that a collision query costs about
// log n plus the shapes near it, not every shape placed.
#pragma once

#include "fab/layout/polygon2d.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace geodome::detail {

class Occupied {
  public:
    Occupied();
    ~Occupied();
    Occupied(Occupied&&) noexcept;
    Occupied& operator=(Occupied&&) noexcept;

    /// Returns the shape's id, for remove.
    std::size_t add(const Polygon2& shape);
    /// Takes a shape out of every later query.
    void remove(std::size_t id);
    /// Does p's interior overlap a placed shape's (but shape `skip`'s) by more than tol
    /// (convexOverlap)?
    bool hits(const Polygon2& p, double tol, std::size_t skip = SIZE_MAX) const;
    /// How far p may travel along d (a unit axis direction) before it touches a placed
    /// shape; INFINITY if it never does.
    double travel(const Polygon2& p, Vec2 d) const;

  private:
    struct Index;
    std::vector<Polygon2> shapes_;
    std::unique_ptr<Index> index_;
};

} // namespace geodome::detail
