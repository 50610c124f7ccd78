// Plate hubs: a printed plate with a bolt for each strut end, the ends flattened (flattened
// conduit). Every hub takes the same --hub-offset off each strut, so both ends of a strut
// are drilled and flattened alike. The SCAD of the plates is src/emit's.
#pragma once

#include "fab/cutlist.hpp"

namespace geodome {

/// The least --hub-offset for plate hubs: where every strut end, flattened to half its
/// tube's girth (pi d / 2 wide) and lying on the plate, keeps `clearance` from its
/// neighbours' at every hub (flatPlateEndRadii's rule, the tightest hub's), in the dome's
/// units, rounded up to 0.5 mm. It depends on the hubs' angles, not the radius.
double leastPlateHubOffset(const Dome& dome, double strutDiameter, double clearance, Unit units);

/// Where strut type `t` is drilled and flattened for plate hubs whose bolt holes lie on
/// o.boltCircle: Error(InvalidInput) naming the options to change when the hole would
/// leave less than a hole's width of strut beyond it, or would not lie on the strut.
PlateEnd plateEnd(const StrutType& t, const FabricationOptions& o);

} // namespace geodome
