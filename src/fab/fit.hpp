// The radius that wastes least stock: makers pick a "sweet spot" radius at which the struts
// come out of their sticks with almost nothing left over (two to a 10 ft stick, three to a
// 20 ft pipe). Each strut's cut length is affine in the radius (its chord grows with it; the
// hub offsets, set by the hubs' angles, do not), so the waste of a packing falls as the
// radius grows until some stick no longer holds what it held: the best radii are where a
// set of struts fills a stick exactly, less the kerf. fitRadius finds every such radius.
#pragma once

#include "cutlist.hpp"

#include <cstddef>
#include <vector>

namespace geodome {

/// One strut type: cut = slope x radius + intercept, count of them.
struct AffineStrut {
    double slope = 0, intercept = 0;
    std::size_t count = 0;
};

struct RadiusFit {
    double radius = 0;
    CuttingPlan plan; // first fit decreasing at that radius
};

/// The most sets of struts fitRadius enumerates, and the most radii x struts it packs:
/// beyond either it refuses (Error(TooLarge)), in about a second, rather than search for
/// minutes or answer from part of the search.
inline constexpr std::size_t kMostStrutSets = 200'000;
inline constexpr std::size_t kMostPackingWork = 20'000'000;

/// Every radius in [lo, hi] at which some set of struts (any types, each no more often than
/// it occurs) fills a stock piece exactly with a kerf per cut, rounded down to a multiple
/// of `step`, and the two ends; each packed by first fit decreasing (packStock), the least
/// sticks first, then the least waste (then the smaller radius), at most `best` of them (only those
/// are kept). A set is taken only when it fits a stock piece at all in the range. Throws
/// Error(InvalidInput) for an empty or reversed range, or a strut that no radius in it lets fit the
/// stock.
std::vector<RadiusFit> fitRadius(const std::vector<AffineStrut>& struts, double stock, double kerf,
                                 double lo, double hi, double step, std::size_t best);

} // namespace geodome
