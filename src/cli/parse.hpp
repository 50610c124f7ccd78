// The small text formats makers type: lengths with their ranges, fractions and sizes. Each
// parser throws geodome::Error(InvalidInput) with one line naming the option and what was
// typed. Apart from options.hpp so that the fuzz targets need no CLI11.
#pragma once

#include "fab/units.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace geodome::cli {

/// The range of every length option, in millimetres (LengthRange), declared once.
namespace ranges {
inline constexpr LengthRange kRadius{1, 1e6};              // 1 mm to 1 km
inline constexpr LengthRange kWalkIn{1, 1e5};              // --riser, --door: to 100 m
inline constexpr LengthRange kStrutEnd{1e-3, 1e5, true};   // --hub-offset, --overlap
inline constexpr LengthRange kPanel{1e-3, 1e3, true};      // --panel-thickness
inline constexpr LengthRange kStock{1, 1e6};               // --stock
inline constexpr LengthRange kKerf{1e-3, 1e3, true};       // --kerf
inline constexpr LengthRange kStrut{0.1, 1e4};             // --strut-diameter, --socket-depth
inline constexpr LengthRange kFit{1e-3, 1e3, true};        // --clearance, --bolt-hole
inline constexpr LengthRange kWall{0.1, 1e3};              // --wall
inline constexpr LengthRange kSheetSide{1, 1e5};           // --sheet W and H
inline constexpr LengthRange kSheetSpace{1e-3, 1e4, true}; // --margin, --gap
inline constexpr LengthRange kTab{0.1, 1e3};               // --tab-height, --min-tab
inline constexpr LengthRange kStep{1e-3, 1e4};             // fit --step
} // namespace ranges

/// A length as typed, with the range its option declares. A part's length (a bare number is
/// millimetres, as parsePartLength reads it) is checked as it is read; a dome-scale length
/// (a bare number is in the output units, like the radius) is checked once the units are
/// known, by in().
class Length {
  public:
    Length() = default;
    /// `value` in `u`, exactly, for a command that sets a length itself (fit's probes).
    static Length of(double value, Unit u);
    /// A part's length: Error(InvalidInput) as parsePartLength says it.
    static Length part(const std::string& text, const std::string& what, LengthRange range);
    /// A dome-scale length: its form checked now, its range by in().
    static Length dome(const std::string& text, const std::string& what, LengthRange range);

    /// Given on the command line, or by a default.
    bool given() const { return set_; }
    /// In `u`, as parseLength converts it (a dome-scale length's range checked here).
    double in(Unit u) const;
    /// As typed, for messages.
    const std::string& text() const { return text_; }
    /// The unit it was typed in, if any (a part length's bare number: none).
    std::optional<Unit> typedUnit() const { return typed_; }

  private:
    LengthReading reading_;
    std::optional<Unit> typed_;
    std::string text_, what_;
    LengthRange range_{0, 0, true};
    bool checkRange_ = false, set_ = false;
};

/// Sizes as makers write them: WxH or WxDxH, each side a length (a bare side takes the last
/// side's unit, else mm), each side's range checked as it is read; or, for a sheet, a paper
/// size by name (A4, Letter, A3-landscape).
class Sizes {
  public:
    Sizes() = default;
    /// `shape` completes "OPTION must be ..." for a malformed one; `sides` name each side.
    static Sizes read(const std::string& text, const std::string& option, const std::string& shape,
                      const std::vector<std::string>& sides, bool paper = false);
    bool given() const { return !sides_.empty(); }
    std::vector<double> in(Unit u) const;
    const std::string& text() const { return text_; }

  private:
    std::vector<LengthReading> sides_; // each with its unit
    std::vector<std::string> names_;
    std::string text_;
};

/// A whole number >= 0 as the user typed it; the range check is checkIndices'.
std::int64_t parseIndex(const std::string& name, const std::string& text);

/// A fraction as makers write it: 5/8, 0.6, 1/2 (any finite number; the range is the
/// dome's to check). A malformed one is "OPTION must be SHAPE: got 'TEXT'".
double parseFraction(const std::string& text, const std::string& option = "--cut",
                     const std::string& shape = "a fraction of the height in (0, 1], like 5/8 "
                                                "or 0.6");

/// --sheet: "600x400", "24x12in" (in mm unless a unit follows) or a paper size by name.
Sizes readSheet(const std::string& text);
/// readSheet's sheet, converted to `units`.
std::pair<double, double> parseSheet(const std::string& text, Unit units);

} // namespace geodome::cli
