// What the analysis parsers share (sections, materials, load cases): a number with its
// unit, the unit tables, and one way to word a refusal. Private to src/analysis/.
#pragma once

#include "core/error.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace geodome::detail {

inline constexpr double kPi = 3.14159265358979323846;

using UnitTable = std::vector<std::pair<std::string_view, double>>;
extern const UnitTable kPressures; // Pa, kPa, MPa, GPa, psf
extern const UnitTable kSpeeds;    // m/s, km/h, mph
extern const UnitTable kForces;    // N, kN, lbf

/// Error(InvalidInput) with what.
Error bad(const std::string& what);

/// A number, optionally a space, and one of the suffixes, in any letter case that cannot
/// mislead (kpa, KPA; not mpa for MPa), or none (`bare`); SI value, or nullopt.
std::optional<double> quantity(std::string_view text, const UnitTable& units, double bare);

/// s cut at each `by`, empty pieces kept.
std::vector<std::string_view> split(std::string_view s, char by);

} // namespace geodome::detail
