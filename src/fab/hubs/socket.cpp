#include "socket.hpp"

#include "core/measure.hpp"
#include "fab/frame_mesh.hpp"

#include <algorithm>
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
    // A strut from a to b keeps length while
    // length - (d/2 + clearance + wall/2) (k_a + k_b) + 2 overlap > 0, with k_v its hub's
    // socketFactor; the offsets' rounding up to a step costs at most a step at each end.
    const double step = kHubOffsetStep / millimetresPer(units);
    double widest = INFINITY;
    for (std::uint32_t e : dome.struts) {
        const auto [a, b] = dome.adjacency.edgeVertices[e];
        const double length = norm(dome.sphere.positions[a] - dome.sphere.positions[b]);
        widest = std::min(widest, 2 * ((length + 2 * overlap - 2 * step) /
                                           (socketFactor(dome, a) + socketFactor(dome, b)) -
                                       o.clearance - o.wall / 2));
    }
    return widest;
}

} // namespace geodome
