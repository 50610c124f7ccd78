// PrusaSlicer's own printer, print and filament presets, from the vendor bundles the Debian
// package ships (/usr/share/PrusaSlicer/profiles/*.ini): --printer NAME slices with the
// printer's preset, the print preset of its layer height that PrusaSlicer would offer for it
// and the filament preset of --filament's type, each resolved through its `inherits` chain as
// PrusaSlicer resolves them, and flattened into the one config file `prusa-slicer --load`
// reads.
#pragma once

#include "emit/stl.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace geodome::cli {

/// Where the vendor bundles are: the Debian package's folder.
inline constexpr const char* kSlicerProfiles = "/usr/share/PrusaSlicer/profiles";

struct SlicerProfile {
    std::string vendor;                        // the bundle's [vendor] name: "Prusa Research"
    std::string printer, print, filament;      // the three presets' names
    std::map<std::string, std::string> config; // flattened: what prusa-slicer --load reads
    double bedWidth = 0, bedDepth = 0, bedHeight = 0; // mm, from bed_shape, max_print_height
    PrintProfile estimate; // the same presets' layers, walls and infill, for the estimate
    /// "Original Prusa i3 MK3S & MK3S+ / 0.30mm DRAFT @MK3 / Prusament PLA (Prusa Research)".
    std::string name() const;
    /// The config as an .ini file.
    std::string ini() const;
};

/// Every printer preset of the bundles in dir that a maker can pick (no abstract "*...*"
/// ones), as (vendor, printer), in the bundles' order. Throws ToolError, saying how to get
/// them, when dir holds no bundle (as slicerProfile does).
std::vector<std::pair<std::string, std::string>> slicerPrinters(const std::string& dir);

/// The presets for --printer NAME at the layer height (mm) and filament (pla, petg, abs,
/// asa). Throws Error(InvalidInput) naming what there is when the printer is unknown, or it
/// has no print preset of that layer height or no filament preset of that type.
SlicerProfile slicerProfile(const std::string& dir, const std::string& printer, double layerHeight,
                            const std::string& filament);

/// Whether a compatible_printers_condition (PrusaSlicer's expression language: == != < >
/// <= >= on numbers and "strings", =~ and !~ on /regular expressions/, ! and not, and, or,
/// brackets, key[i] for a vector's i-th value, a bare key for a boolean) holds for the
/// config. An expression it cannot read holds for nothing.
bool conditionHolds(const std::string& condition, const std::map<std::string, std::string>& config);

} // namespace geodome::cli
