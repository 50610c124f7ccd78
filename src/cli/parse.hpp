// The small text formats makers type: fractions and sheet sizes. Each parser throws
// geodome::Error(InvalidInput) with one line naming the option and what was typed. Apart
// from args.hpp so that the fuzz targets need no CLI11.
#pragma once

#include "fab/units.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace geodome::cli {

/// A whole number >= 0 as the user typed it; the range check is checkIndices'.
std::int64_t parseIndex(const std::string& name, const std::string& text);

/// A fraction as makers write it: 5/8, 0.6, 1/2 (any finite number; the range is the
/// dome's to check). A malformed one is "OPTION must be SHAPE: got 'TEXT'".
double parseFraction(const std::string& text, const std::string& option = "--cut",
                     const std::string& shape = "a fraction of the height in (0, 1], like 5/8 "
                                                "or 0.6");

/// "600x400", "24x12in": a sheet in mm unless a unit follows, converted to `units`.
std::pair<double, double> parseSheet(const std::string& text, Unit units);

} // namespace geodome::cli
