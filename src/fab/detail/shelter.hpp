// The walk-in parts of a dome: the ground ring, a riser wall and a raised-hub door.
#pragma once

#include "../dome.hpp"

namespace geodome::detail {

/// Throws Error(InvalidInput) for a riser or door the options cannot have (no cut, a height
/// that is not a length > 0, a door on a GP dome), before any work is done.
void checkShelterOptions(const Polyhedron& p, const DomeOptions& o);

/// After the cut: orders the ground hubs and, if asked, raises the door hub, opens the
/// entrance and adds the riser wall, rebuilding the dome's mesh and kept parts.
void finishShelter(Dome& d, const DomeOptions& o);

} // namespace geodome::detail
