// Flat hub plates (issue 25): each hub is two plates cut from sheet (plywood, aluminium or
// steel), an outer and an inner, with the struts' ends held between them. In the plates'
// plane (square to the hub's axis, seen from outside) every strut end is a straight arm of
// its width along the strut's azimuth, from where the strut ends to where it leaves the
// plates; the plate is the convex hull of its arms. Lengths are in the dome's units.
//
// Two kinds of strut:
// - a tube flattened and bent (--strut-diameter): its flat end, pi d / 2 wide, lies in the
//   plates' plane and is bent by the strut's bend where it leaves them; one bolt through
//   plate, flat and plate, 1.5 hole widths from the end and from the plate's edge;
// - a rectangular timber strut (rect:WxH, W across the plates, H between them): its end is
//   cut parallel to the hub's axis, and over the plates its two faces are cut parallel to
//   them (the seat), so that it lies flat between them. Fixings follow EN 1995-1-1 along
//   the grain: two screws a plate (8.7.1: screws up to 6 mm as nails, predrilled, Table
//   8.2: 12 d from the end, 5 d apart), then the bolt (Table 8.4: max(7 d, 80 mm) from the
//   end and 5 d past the screws).
#pragma once

#include "fab/cutlist.hpp"
#include "fab/layout/layout.hpp"
#include "fab/layout/polygon2d.hpp"

#include <cstddef>
#include <vector>

namespace geodome {

/// The fixings' distances from a strut's end, along it in the plates' plane (the same at
/// every hub): the bolt, the screws (timber), and where the strut leaves the plates.
struct PlateFixings {
    double bolt = 0;
    std::vector<double> screws;
    double reach = 0;     // the plate's edge: past the last fixing by its edge distance
    double halfWidth = 0; // each arm's: the strut's half width, or the bolt's edge distance
};
PlateFixings plateFixings(const FlatPlateOptions& options);

/// Per sphere vertex (0 off the dome): how far from the hub centre, in the plates' plane,
/// its struts end, so that neighbouring ends keep `gap` apart at their corners:
/// (w / 2) / tan(t / 2) + gap / (2 sin(t / 2)) over the smallest azimuth step t between
/// them, rounded up to kHubOffsetStep mm (hubs as small as their own angles allow). Throws
/// Error(InvalidInput) where two struts leave a hub at the same azimuth.
std::vector<double> flatPlateEndRadii(const Dome& dome, const FlatPlateOptions& options);

/// The cut list's options for flat plates: o with its hub offsets where the struts end,
/// where they leave the plates, and where each end is drilled (FabricationOptions).
FabricationOptions withFlatPlates(FabricationOptions o, const Dome& dome,
                                  const FlatPlateOptions& plates);

/// A strut end's seat, timber only, measured parallel to the hub's axis: how much comes off
/// its outer face at its end, and off its inner face where it leaves the plates.
struct PlateSeat {
    double outerAtEnd = 0;
    double innerAtReach = 0;
};

struct PlateHole {
    Vec2 at;
    double diameter = 0;
    bool bolt = false; // else a screw
};

/// Both plates of a hub type, drawn as the outer one seen from outside (the inner one is its
/// mirror image seen from inside, so that its engraved face shows inside the dome).
struct FlatPlate {
    std::size_t hub = 0;      // index into CutList::hubs
    std::vector<double> ends; // per hub strut: where it ends (HubStrut::end)
    double endRadius = 0;     // where its nearest struts end
    double boltRadius = 0;    // its furthest bolt hole's centre
    double reachRadius = 0;   // where its furthest struts leave the plates
    double seatThickness = 0; // timber: between the plates; 0 for flattened tubes
    Polygon2 outline;         // counter-clockwise, hub centre at the origin, strut 0 along +x
    std::vector<PlateHole> holes;
    std::vector<Vec2> armEnds;    // per hub strut: its arm's end, for a label
    std::vector<PlateSeat> seats; // per hub strut (timber)
};

/// The plates of every hub type, in cut-list order, for a cut list made with flat plates
/// (FabricationOptions::flatPlates; none otherwise). Throws Error(InvalidInput) when a
/// timber seat would keep less than a third of the strut's depth.
std::vector<FlatPlate> flatPlates(const CutList& cutList);

/// Both plates of every hub, each hub type's count of each, laid out on `sheet`.
PlateLayout layOutFlatPlates(const CutList& cutList, const std::vector<FlatPlate>& plates,
                             const SheetOptions& sheet);

} // namespace geodome
