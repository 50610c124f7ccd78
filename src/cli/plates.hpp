// Full beds: the hubs arranged on the printer's bed, as many as the slicer fits, of one type
// or mixed, and what printing them takes on one printer or several. The slicer is asked
// through PlateSlicer, so that the plan is the slicer's own arrangement and figures.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace geodome::cli {

/// Copies of one part on a plate.
struct PlateItem {
    std::size_t part = 0; // an index into the parts rendered
    int copies = 0;
};

/// One bed's worth, printed `times` times; the time and filament are one print's.
struct Plate {
    std::vector<PlateItem> items;
    int times = 1;
    double seconds = 0;  // the slicer's estimate
    double filament = 0; // mm^3
    std::string gcode;   // its G-code, in the render's temporary folder
};

/// What planPlates asks the slicer: whether the items can be arranged on one bed, and the
/// plates' sliced times (s) and filament (mm^3), all at once.
struct PlateSlicer {
    std::function<bool(const std::vector<PlateItem>&)> fits;
    std::function<std::vector<std::pair<double, double>>(
        const std::vector<std::vector<PlateItem>>&)>
        slice;
};

/// A part to print: its index, how many the dome needs, and its footprint on the bed (mm^2,
/// its bounding box; larger ones are placed first). Each must fit the bed alone.
struct PlatePart {
    std::size_t part = 0;
    int count = 0;
    double footprint = 0;
};

/// The plates: for each part as many full beds of it as its count fills (the most copies
/// the slicer arranges on one bed), then the rest mixed, the largest first, each bed filled
/// with as many of each next part as still fit. Each distinct plate is sliced once.
std::vector<Plate> planPlates(const std::vector<PlatePart>& parts, const PlateSlicer& slicer);

/// How long `printers` printers take for every plate, each print whole on one printer: the
/// longest prints first, each onto the printer that is free first (seconds).
double printersTime(const std::vector<Plate>& plates, int printers);

/// "4 x H5" or "2 x H1 + 1 x H4", with each part's name from `names`.
std::string plateName(const Plate& plate, const std::vector<std::string>& names);

} // namespace geodome::cli
