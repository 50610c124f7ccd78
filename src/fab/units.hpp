// Lengths as makers type them: "2.5m", "30mm", "96in", "8ft", or a bare number in the
// output units.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace geodome {

enum class Unit { Millimetre, Centimetre, Metre, Inch, Foot };

/// "mm", "cm", "m", "in", "ft" in any letter case, and "inch", "feet", ", ', the primes
/// and the spelled-out metric names; nullopt otherwise.
std::optional<Unit> parseUnit(std::string_view name);
std::string_view unitName(Unit u);
/// Millimetres in one u (exact: 1 in = 25.4 mm).
double millimetresPer(Unit u);

/// A length as typed: its number and the unit it was written in (none: bare). Feet and
/// inches (6'6") are `mixed`: the value in feet (6.5), and `inches` all of it in inches (78).
struct LengthReading {
    double value = 0;
    std::optional<Unit> unit;
    bool mixed = false;
    double inches = 0;
};

/// Reads a length as people write it: a number (2.5, 1e3, 3/4, 1 1/2), optionally a space,
/// and a unit (mm, cm, m, in, ft, ", ', any letter case), or feet then inches: 6'6", 6' 6",
/// 6ft6in, 7' 10 1/2" (what humanLength prints). Throws Error(InvalidInput) naming `what`.
LengthReading readLength(std::string_view text, std::string_view what);

/// The unit a length was typed in (feet for 6'6"), if it parses and has one.
std::optional<Unit> typedUnit(std::string_view text);

/// A length in `units`: a finite number, optionally followed by a unit suffix, which is
/// converted. Throws Error(InvalidInput) naming `what` for anything else.
double parseLength(std::string_view text, Unit units, std::string_view what);

/// The lengths an option may take, in millimetres: from least to most, or 0 where zero
/// means "none" (--bolt-hole 0). Every length option has one (issue 21: every number is
/// bounded, so no size can reach the geometry as an absurd one).
struct LengthRange {
    double least;
    double most;
    bool zero = false;
};

/// A reading in `units` (a bare one is taken as in them), as parseLength converts it;
/// Error(InvalidInput) naming `what` and the `text` typed if it overflows.
double lengthIn(const LengthReading& reading, Unit units, std::string_view what,
                std::string_view text);
/// Throws Error(InvalidInput) naming the limits if `value` (in `units`) is out of `range`.
void checkLengthRange(double value, Unit units, std::string_view what, LengthRange range,
                      std::string_view text);

/// parseLength, then the range: out of it throws Error(InvalidInput) naming the limits.
double parseLength(std::string_view text, Unit units, std::string_view what, LengthRange range);

/// A part's length (issue 22: one unit rule): a bare number is millimetres, whatever the
/// output units, as --sheet and --section read it; a unit suffix says otherwise. Converted
/// to `units` and checked against range. A bare number under 0.1 mm (not 0) is refused with
/// both readings, since it was written in another unit ("--kerf 0.003": 3 mm was meant).
double parsePartLength(std::string_view text, Unit units, std::string_view what, LengthRange range);

/// A length in `units` for a message, to 4 significant digits with its unit: "6.181 m",
/// "10 mm" (metric lengths under a metre in mm), "96 in".
std::string formatLength(double value, Unit units);

} // namespace geodome
