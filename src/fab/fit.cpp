#include "fit.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace geodome {

std::vector<RadiusFit> fitRadius(const std::vector<AffineStrut>& struts, double stock, double kerf,
                                 double lo, double hi, double step, std::size_t best) {
    if (!(lo > 0 && hi >= lo && step > 0) || struts.empty()) {
        throw Error(ErrorCode::InvalidInput, "the radius range must run from a smaller radius "
                                             "to a larger one, both > 0");
    }
    auto cut = [&](std::size_t t, double r) { return struts[t].slope * r + struts[t].intercept; };
    // The longest strut must fit somewhere in the range: up to where it fills the stock.
    double top = hi;
    for (std::size_t t = 0; t < struts.size(); ++t) {
        if (struts[t].slope > 0) {
            top = std::min(top, (stock - kerf - struts[t].intercept) / struts[t].slope);
        }
    }
    if (top < lo) {
        throw Error(ErrorCode::InvalidInput,
                    "no radius in the range lets the longest strut fit the stock");
    }
    hi = top;
    // Every set of struts that fits one stock piece at the smallest radius (the most that
    // can ever share one), as counts per type: the radius at which it fills the stock.
    std::vector<double> candidates{lo, hi};
    double shortest = INFINITY;
    for (std::size_t t = 0; t < struts.size(); ++t) {
        shortest = std::min(shortest, cut(t, lo) + kerf);
    }
    const std::size_t most = shortest > 0 ? static_cast<std::size_t>(stock / shortest) : 0;
    std::size_t sets = 0;
    std::vector<std::size_t> used(struts.size(), 0);
    // Sets grown in type order (t >= from), so each is met once; slope and intercept are the
    // set's, kerfs included.
    std::function<void(std::size_t, std::size_t, double, double)> grow =
        [&](std::size_t from, std::size_t pieces, double slope, double intercept) {
            if (pieces > 0 && slope > 0) {
                const double r = (stock - intercept) / slope;
                if (r >= lo && r <= hi) {
                    candidates.push_back(r);
                }
            }
            if (pieces == most) {
                return;
            }
            if (++sets > kMostStrutSets) {
                // Past this the search would not finish in seconds: refused, never cut short
                // (a best radius from a partial search would look right and not be).
                throw Error(ErrorCode::TooLarge,
                            "more than 200000 sets of struts fit one stock piece in the range, "
                            "too many to search: give a shorter --stock or a narrower "
                            "--radius range");
            }
            for (std::size_t t = from; t < struts.size(); ++t) {
                if (used[t] == struts[t].count ||
                    slope * lo + intercept + cut(t, lo) + kerf > stock * (1 + 1e-12)) {
                    continue; // none left, or no room beside the rest even at the smallest
                }
                ++used[t];
                grow(t, pieces + 1, slope + struts[t].slope,
                     intercept + struts[t].intercept + kerf);
                --used[t];
            }
        };
    grow(0, 0, 0, 0);
    // Rounded down to the step: a radius shown and built is never above the one that fits.
    for (double& r : candidates) {
        r = std::max(lo, std::floor(r / step + 1e-9) * step);
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::size_t total = 0;
    for (const AffineStrut& t : struts) {
        total += t.count;
    }
    if (candidates.size() * total > kMostPackingWork) {
        throw Error(ErrorCode::TooLarge,
                    "the range holds too many candidate radii to pack each (" +
                        std::to_string(candidates.size()) + " radii, " + std::to_string(total) +
                        " struts): give a shorter --stock or a narrower --radius range");
    }
    // Only the best are kept, as they come: the list never grows past what is printed.
    std::vector<RadiusFit> fits;
    std::vector<double> lengths(struts.size());
    std::vector<std::size_t> counts(struts.size());
    for (std::size_t t = 0; t < struts.size(); ++t) {
        counts[t] = struts[t].count;
    }
    for (double r : candidates) {
        for (std::size_t t = 0; t < struts.size(); ++t) {
            lengths[t] = cut(t, r);
        }
        CuttingPlan plan = packStock(lengths, counts, stock, kerf);
        // The fewest sticks bought first, then the least waste; after every kept one that is
        // no worse: the smaller radius first among equals.
        const auto at =
            std::upper_bound(fits.begin(), fits.end(), std::pair{plan.pieces.size(), plan.waste},
                             [](const std::pair<std::size_t, double>& key, const RadiusFit& f) {
                                 return key < std::pair{f.plan.pieces.size(), f.plan.waste};
                             });
        if (static_cast<std::size_t>(at - fits.begin()) < best) {
            fits.insert(at, {r, std::move(plan)});
            if (fits.size() > best) {
                fits.pop_back();
            }
        }
    }
    return fits;
}

} // namespace geodome
