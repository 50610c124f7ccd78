#include "socket.hpp"

#include "core/measure.hpp"
#include "fab/cutlist.hpp"
#include "fab/frame_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace geodome {
namespace {

// 1 / sin(half the smallest angle between v's struts): a socket's offset per unit of
// (d/2 + clearance + wall/2).
double socketFactor(const Dome& dome, std::uint32_t v) {
    return 1 / std::sin(smallestStrutAngle(dome, v) / 2);
}

} // namespace

std::vector<double> socketHubOffsets(const Dome& dome, const SocketSizes& o, Unit units) {
    const double mm = millimetresPer(units);
    const double needed = (o.strutDiameter / 2 + o.clearance + o.wall / 2) * mm;
    std::vector<double> out(dome.sphere.vertexCount(), 0.0);
    for (std::uint32_t v : dome.hubs) {
        // A hair under a step's multiple stays there, so that rounding error cannot add one;
        // rounded in mm, so that 25.5 mm is 0.0255 m and not 0.025500000000000002.
        out[v] =
            kHubOffsetStep * std::ceil(needed * socketFactor(dome, v) / kHubOffsetStep - 1e-9) / mm;
    }
    return out;
}

double largestSocketStrutDiameter(const Dome& dome, const SocketSizes& o, double overlap,
                                  Unit units) {
    // A strut type (a chord class) ends its struts where the furthest-out of its hubs need:
    // at its nearer ends by the largest nearer socketFactor k1 of its struts' two hubs, at
    // its further ends by the largest further k2. It keeps length while
    // length - (d/2 + clearance + wall/2) (k1 + k2) + 2 overlap > 0; the offsets' rounding
    // up to a step costs at most a step at each end.
    const double step = kHubOffsetStep / millimetresPer(units);
    const std::vector<std::uint32_t> group = strutClasses(dome);
    std::vector<std::array<double, 2>> factor;
    std::vector<double> length;
    for (std::size_t i = 0; i < dome.struts.size(); ++i) {
        const auto [a, b] = dome.adjacency.edgeVertices[dome.struts[i]];
        const std::size_t c = group[i];
        if (c >= factor.size()) {
            factor.resize(c + 1, {0.0, 0.0});
            length.resize(c + 1, 0.0);
        }
        const double ka = socketFactor(dome, a), kb = socketFactor(dome, b);
        factor[c] = {std::max(factor[c][0], std::min(ka, kb)),
                     std::max(factor[c][1], std::max(ka, kb))};
        length[c] = norm(dome.sphere.positions[a] - dome.sphere.positions[b]);
    }
    double widest = INFINITY;
    for (std::size_t c = 0; c < factor.size(); ++c) {
        widest = std::min(
            widest, 2 * ((length[c] + 2 * overlap - 2 * step) / (factor[c][0] + factor[c][1]) -
                         o.clearance - o.wall / 2));
    }
    return widest;
}

} // namespace geodome
