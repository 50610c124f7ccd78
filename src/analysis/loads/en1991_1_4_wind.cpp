// EN 1991-1-4, wind actions: terrain categories (Table 4.1), the peak velocity pressure
// (4.8), and the external pressure along a dome (Figure 7.12), with the coefficients the
// user reads from it.
#include "analysis/analysis.hpp"
#include "analysis/detail/quantity.hpp"

#include <algorithm>
#include <cmath>

namespace geodome {
using namespace detail;

Terrain terrainCategory(int category) {
    // EN 1991-1-4 Table 4.1: z0 and zmin of terrain categories 0 (sea), I, II, III and IV.
    constexpr Terrain kTerrains[] = {{0.003, 1}, {0.01, 1}, {0.05, 2}, {0.3, 5}, {1.0, 10}};
    if (category < 0 || category > 4) {
        throw bad("--terrain must be 0, I, II, III or IV (EN 1991-1-4 Table 4.1)");
    }
    return kTerrains[category];
}

double peakVelocityPressure(double vb, double z, const Terrain& t) {
    const double lnz = std::log(std::max(z, t.zmin) / t.z0);
    const double kr = 0.19 * std::pow(t.z0 / 0.05, 0.07);
    const double vm = kr * lnz * vb;
    const double iv = 1 / lnz;
    return (1 + 7 * iv) * 0.5 * 1.25 * vm * vm;
}

DomeShape domeShape(const StructuralModel& m) {
    double top = -INFINITY;
    for (const Vec3& q : m.nodes) {
        top = std::max(top, q.z);
    }
    return {top - m.springline, m.springline - m.ground, m.baseDiameter};
}

double domeWindCoefficient(const StructuralModel& m, const std::array<double, 3>& abc, double u,
                           bool caseB) {
    // The meridian in the wind's plane, from the windward springline (theta 0) over the
    // crown (90) to the leeward springline: a point takes the theta of the meridian's point
    // as far downwind, so cpe is constant along every arc across the wind (both codes'
    // note). The cap's half-angle psi0 from the crown: sin psi0 = (d/2) / R.
    const double r = m.sphereRadius;
    const double psi0 = std::asin(std::min(1.0, m.baseDiameter / 2 / r));
    const double psi = std::asin(std::clamp(u / r, -1.0, 1.0));
    const double t = std::clamp(psi / psi0, -1.0, 1.0); // -1 windward, 0 crown, 1 leeward
    const auto [a, b, c] = abc;
    if (t > 0) {
        return b + (c - b) * t;
    }
    const double theta = 90 * (1 + t);
    if (caseB) {
        return theta <= 25 ? a : a + (b - a) * (theta - 25) / 65;
    }
    return a + (b - a) * theta / 90;
}
} // namespace geodome
