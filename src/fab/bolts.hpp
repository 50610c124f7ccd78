// The bolts through strut ends: ISO metric sizes and lengths, and the walls of the tubes
// builders flatten, so that a bolt's length follows from its stack without an analysis.
#pragma once

#include <optional>
#include <string>

namespace geodome {

/// An ISO metric coarse bolt: size, pitch, ISO 4032 nut height, ISO 7089 washer thickness
/// (mm).
struct Metric {
    int size = 0;
    double pitch = 0, nut = 0, washer = 0;
    double stressArea = 0; // ISO 898-1's tensile stress area As, mm^2
};

/// The largest bolt that passes a hole of this many mm with 0.2 mm to spare, if any.
std::optional<Metric> boltFor(double holeMm);

/// What a bolt through `stack` mm needs: the stack, two washers, a nut and two threads past
/// it; and the ISO 4017 preferred length that covers it (0 when it is longer than any).
struct BoltLength {
    double need = 0;
    int length = 0;
};
BoltLength boltLength(const Metric& bolt, double stackMm);

/// "25", or the need rounded up when no preferred length covers it.
std::string boltLengthText(const BoltLength& b);

/// A tube a builder buys by its outer diameter: its wall and what it is called.
struct StockTube {
    double outer = 0, wall = 0; // mm
    const char* name = "";
};

/// The EMT (ANSI C80.3) or EN 10255 medium tube of this outer diameter, to 0.2 mm; none
/// when no stocked tube has it.
std::optional<StockTube> stockTube(double outerMm);

} // namespace geodome
