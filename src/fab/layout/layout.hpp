// Laying a dome's panels and hub plates out flat on sheets for a laser cutter (every one,
// nested); the foldable net is net/net.hpp. Lengths are in the dome's units; the plane's y
// axis points up, (0, 0) is a sheet's lower left corner.
#pragma once

#include "fab/cutlist.hpp"
#include "fab/units.hpp"
#include "polygon2d.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace geodome {

struct SheetOptions {
    double width = 600, height = 400; // the sheet
    double margin = 10;               // nothing cut closer to the sheet's edge than this
    double gap = 3;                   // at least this between two cut paths
    double kerf = 0;                  // cut paths are moved out by kerf / 2
    Unit units = Unit::Millimetre;    // the unit of these lengths, for messages
};

struct PlacedPanel {
    std::uint32_t face = 0; // the sphere's face id
    std::size_t type = 0;   // index into CutList::panels
    std::size_t serial = 0; // 1-based, in the order of Dome::panels
    std::size_t sheet = 0;  // 0-based
    Polygon2 outline;       // the panel's true outline on its sheet, edge i = type edge i
    Polygon2 cut;           // the cut path: outline moved out by kerf / 2
};

struct SheetLayout {
    std::vector<PlacedPanel> panels; // in serial order
    std::size_t sheetCount = 0;
    double usedFraction = 0; // panel area / sheet area
};

/// Throws Error(InvalidInput) for a sheet of no size, a negative margin, gap or kerf, or a
/// margin that leaves no room.
void checkSheetOptions(const SheetOptions& options);

/// Nests every panel (bottom-left fill, each tried at every edge-horizontal turn, both ways
/// up). Throws Error(InvalidInput) for a negative kerf or gap, or a sheet too small for a
/// panel.
SheetLayout layOutPanels(const Dome& dome, const CutList& cutList, const SheetOptions& options);

/// A flat hub plate on a sheet: its outline in the plate's own frame, mirrored first for the
/// inner plate (y to -y), then turned by `angle` and moved by `shift`.
struct PlacedPlate {
    std::size_t plate = 0;  // index into the outlines given
    std::size_t serial = 0; // 1-based among that plate's copies: outer ones first
    bool inner = false;
    std::size_t sheet = 0; // 0-based
    double angle = 0;
    Vec2 shift;
    Polygon2 outline, cut;    // placed; the cut path moved out by kerf / 2
    Vec2 place(Vec2 p) const; // a point of the plate's frame, placed
};

struct PlateLayout {
    std::vector<PlacedPlate> plates; // largest first, then by plate and serial
    std::size_t sheetCount = 0;
    double usedFraction = 0;
};

/// Nests counts[i] outer and counts[i] inner copies of each convex outline, as
/// layOutPanels does. Throws Error(InvalidInput) as it does, naming the plate.
PlateLayout layOutPlates(const std::vector<Polygon2>& outlines,
                         const std::vector<std::size_t>& counts,
                         const std::vector<std::string>& names, const SheetOptions& options);

/// Serial number of each kept face (1-based), 0 for the others.
std::vector<std::size_t> panelSerials(const Dome& dome);

} // namespace geodome
