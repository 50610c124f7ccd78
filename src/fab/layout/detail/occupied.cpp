#include "occupied.hpp"

#include <boost/geometry/algorithms/equals.hpp>
#include <boost/geometry/algorithms/intersects.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <utility>

namespace geodome::detail {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using Point = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<Point>;
using Entry = std::pair<Box, std::size_t>;

struct Occupied::Index {
    bgi::rtree<Entry, bgi::quadratic<16>> tree;
};

namespace {

Box toBox(const Box2& b) {
    return {Point(b.min.x, b.min.y), Point(b.max.x, b.max.y)};
}
Box2 fromBox(const Box& b) {
    return {{b.min_corner().get<0>(), b.min_corner().get<1>()},
            {b.max_corner().get<0>(), b.max_corner().get<1>()}};
}

} // namespace

Occupied::Occupied() : index_(std::make_unique<Index>()) {}
Occupied::~Occupied() = default;
Occupied::Occupied(Occupied&&) noexcept = default;
Occupied& Occupied::operator=(Occupied&&) noexcept = default;

std::size_t Occupied::add(const Polygon2& shape) {
    index_->tree.insert({toBox(bounds(shape)), shapes_.size()});
    shapes_.push_back(shape);
    return shapes_.size() - 1;
}

void Occupied::remove(std::size_t id) {
    index_->tree.remove(Entry{toBox(bounds(shapes_[id])), id});
}

bool Occupied::hits(const Polygon2& p, double tol, std::size_t skip) const {
    const Box2 b = bounds(p);
    for (auto it = index_->tree.qbegin(bgi::intersects(toBox(b))); it != index_->tree.qend();
         ++it) {
        if (it->second != skip && b.overlaps(fromBox(it->first), tol) &&
            convexOverlap(p, shapes_[it->second], tol)) {
            return true;
        }
    }
    return false;
}

double Occupied::travel(const Polygon2& p, Vec2 d) const {
    if (index_->tree.empty()) {
        return INFINITY;
    }
    const Box2 b = bounds(p);
    // The strip p sweeps along d, out to the index's own bounds.
    const Box2 all = fromBox(index_->tree.bounds());
    Box2 swept = b;
    if (d.x < 0) {
        swept.min.x = std::min(b.min.x, all.min.x);
    } else if (d.x > 0) {
        swept.max.x = std::max(b.max.x, all.max.x);
    }
    if (d.y < 0) {
        swept.min.y = std::min(b.min.y, all.min.y);
    } else if (d.y > 0) {
        swept.max.y = std::max(b.max.y, all.max.y);
    }
    double best = INFINITY;
    for (auto it = index_->tree.qbegin(bgi::intersects(toBox(swept))); it != index_->tree.qend();
         ++it) {
        const Box2 o = fromBox(it->first);
        const bool inPath = d.y != 0 ? (o.min.x < b.max.x && b.min.x < o.max.x &&
                                        (d.y < 0 ? o.min.y < b.max.y : o.max.y > b.min.y))
                                     : (o.min.y < b.max.y && b.min.y < o.max.y &&
                                        (d.x < 0 ? o.min.x < b.max.x : o.max.x > b.min.x));
        if (inPath) {
            best = std::min(best, travelUntilContact(p, shapes_[it->second], d));
        }
    }
    return best;
}

} // namespace geodome::detail
