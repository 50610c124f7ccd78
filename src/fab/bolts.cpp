#include "bolts.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <iterator>

namespace geodome {
namespace {

constexpr Metric kMetric[] = {{3, 0.5, 2.4, 0.5, 5.03},    {4, 0.7, 3.2, 0.8, 8.78},
                              {5, 0.8, 4.7, 1.0, 14.2},    {6, 1.0, 5.2, 1.6, 20.1},
                              {8, 1.25, 6.8, 1.6, 36.6},   {10, 1.5, 8.4, 2.0, 58.0},
                              {12, 1.75, 10.8, 2.5, 84.3}, {16, 2.0, 14.8, 3.0, 157}};
// ISO 4017's preferred lengths, mm.
constexpr int kLengths[] = {6,  8,  10, 12, 16, 20,  25,  30,  35,  40,  45,  50,  55,  60,
                            65, 70, 75, 80, 90, 100, 110, 120, 130, 140, 150, 160, 180, 200};

// EMT by ANSI C80.3 (OD and wall in inches: 1/2 0.706 x 0.042, 3/4 0.922 x 0.049, 1 1.163
// x 0.057, 1 1/4 1.510 x 0.065), and EN 10255's medium series (ISO 65 M).
constexpr StockTube kTubes[] = {
    {0.706 * 25.4, 0.042 * 25.4, "EMT 1/2"}, {0.922 * 25.4, 0.049 * 25.4, "EMT 3/4"},
    {1.163 * 25.4, 0.057 * 25.4, "EMT 1"},   {1.510 * 25.4, 0.065 * 25.4, "EMT 1 1/4"},
    {21.3, 2.6, "EN 10255 medium 21.3"},     {26.9, 2.6, "EN 10255 medium 26.9"},
    {33.7, 3.2, "EN 10255 medium 33.7"},     {42.4, 3.2, "EN 10255 medium 42.4"}};

} // namespace

std::optional<Metric> boltFor(double holeMm) {
    std::optional<Metric> best;
    for (const Metric& m : kMetric) {
        if (m.size + 0.2 <= holeMm + 1e-9) {
            best = m;
        }
    }
    return best;
}

BoltLength boltLength(const Metric& bolt, double stackMm) {
    BoltLength b;
    b.need = stackMm + 2 * bolt.washer + bolt.nut + 2 * bolt.pitch;
    const int* len = std::find_if(std::begin(kLengths), std::end(kLengths),
                                  [&](int l) { return l >= b.need - 1e-9; });
    b.length = len == std::end(kLengths) ? 0 : *len;
    return b;
}

std::string boltLengthText(const BoltLength& b) {
    return b.length > 0 ? fmt::format("{}", b.length) : fmt::format("{:.0f}", std::ceil(b.need));
}

std::optional<StockTube> stockTube(double outerMm) {
    for (const StockTube& t : kTubes) {
        if (std::abs(t.outer - outerMm) <= 0.2) {
            return t;
        }
    }
    return std::nullopt;
}

} // namespace geodome
