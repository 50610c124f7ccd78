#include "plates.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>

namespace geodome::cli {
namespace {

// The most of `copies` (at least `least`) that fit beside `plate`; the slicer's arrangement
// fits n whenever it fits more, so a bisection finds it.
int mostThatFit(const PlateSlicer& slicer, const std::vector<PlateItem>& plate, std::size_t part,
                int least, int copies) {
    int lo = least, hi = copies;
    while (lo < hi) {
        const int mid = lo + (hi - lo + 1) / 2;
        std::vector<PlateItem> trial = plate;
        trial.push_back({part, mid});
        if (slicer.fits(trial)) {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    return lo;
}

} // namespace

std::vector<Plate> planPlates(const std::vector<PlatePart>& parts, const PlateSlicer& slicer) {
    std::vector<PlatePart> order = parts;
    std::stable_sort(order.begin(), order.end(), [](const PlatePart& a, const PlatePart& b) {
        return a.footprint > b.footprint;
    });
    std::vector<Plate> plates;
    std::vector<PlatePart> rest;
    for (const PlatePart& p : order) {
        if (p.count <= 0) {
            continue;
        }
        const int full = mostThatFit(slicer, {}, p.part, 1, p.count);
        if (p.count / full > 0) {
            plates.push_back({{{p.part, full}}, p.count / full, 0, 0, {}});
        }
        if (p.count % full > 0) {
            rest.push_back({p.part, p.count % full, p.footprint});
        }
    }
    // The rest, fewer of each than fill a bed: mixed beds, each opened with the largest left.
    for (std::size_t first = 0; first < rest.size();) {
        Plate plate;
        plate.items.push_back({rest[first].part, rest[first].count});
        rest[first].count = 0;
        for (std::size_t j = first + 1; j < rest.size(); ++j) {
            if (rest[j].count == 0) {
                continue;
            }
            const int n = mostThatFit(slicer, plate.items, rest[j].part, 0, rest[j].count);
            if (n > 0) {
                plate.items.push_back({rest[j].part, n});
                rest[j].count -= n;
            }
        }
        plates.push_back(plate);
        while (first < rest.size() && rest[first].count == 0) {
            ++first;
        }
    }
    std::vector<std::vector<PlateItem>> beds;
    for (const Plate& p : plates) {
        beds.push_back(p.items);
    }
    const std::vector<std::pair<double, double>> figures = slicer.slice(beds);
    for (std::size_t k = 0; k < plates.size(); ++k) {
        std::tie(plates[k].seconds, plates[k].filament) = figures.at(k);
    }
    return plates;
}

double printersTime(const std::vector<Plate>& plates, int printers) {
    std::vector<double> prints;
    for (const Plate& p : plates) {
        prints.insert(prints.end(), static_cast<std::size_t>(p.times), p.seconds);
    }
    std::sort(prints.begin(), prints.end(), std::greater<>());
    std::priority_queue<double, std::vector<double>, std::greater<>> free;
    for (int i = 0; i < std::max(1, printers); ++i) {
        free.push(0);
    }
    double done = 0;
    for (const double s : prints) {
        const double at = free.top() + s;
        free.pop();
        free.push(at);
        done = std::max(done, at);
    }
    return done;
}

std::string plateName(const Plate& plate, const std::vector<std::string>& names) {
    std::string out;
    for (const PlateItem& i : plate.items) {
        out += (out.empty() ? "" : " + ") + std::to_string(i.copies) + " x " + names.at(i.part);
    }
    return out;
}

} // namespace geodome::cli
