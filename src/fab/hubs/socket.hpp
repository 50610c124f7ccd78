// Socket hubs (the default): a printed hub with a socket for each strut end. Each hub's own
// offset is as far out as keeps its neighbouring sockets half a wall apart; a strut type's
// one cut length then ends it where the furthest-out hub of its type needs, and the other
// hubs' sockets start that much further out (CutList, HubStrut::end). The SCAD of the hubs
// is src/emit's.
#pragma once

#include "fab/dome.hpp"
#include "fab/units.hpp"

#include <vector>

namespace geodome {

/// What sets a socket's size, in the dome's units.
struct SocketSizes {
    double strutDiameter = 0;
    double clearance = 0; // added to the socket's radius
    double wall = 0;
};

/// Socket hub offsets are rounded up to this many mm, so that cut lengths are round numbers.
inline constexpr double kHubOffsetStep = 0.5;

/// Where the struts end in each socket hub (per sphere vertex, 0 off the dome), in the
/// dome's units: far enough out that its neighbouring sockets keep half a wall apart,
/// (d/2 + clearance + wall/2) / sin(its smallest strut angle / 2), rounded up to
/// kHubOffsetStep mm. Each hub its own, so a riser's tight corner does not grow the others.
std::vector<double> socketHubOffsets(const Dome& dome, const SocketSizes& sizes, Unit units);

/// The largest strut diameter whose socket hubs (socketHubOffsets) leave every strut some
/// length, given the overlap added at each end; <= 0 when even the thinnest does not.
double largestSocketStrutDiameter(const Dome& dome, const SocketSizes& sizes, double overlap,
                                  Unit units);

} // namespace geodome
