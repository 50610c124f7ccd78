// Benchmark of the cut list: the dome (makeDome, with its cut) and the cut list
// (makeCutList) for growing T, the whole sphere beside a 5/8 dome, for GD(m,0) and GP(m,m).
// A program that prints figures, not a test. The cut must cost at most about what the whole
// sphere does, and both must grow linearly in T: the last column, microseconds per unit of
// T, should stay flat.
//
//   build/geodome_bench_cutlist          # T from 100 to 40,000
#include "core/core.hpp"
#include "fab/fab.hpp"

#include <chrono>
#include <fmt/core.h>
#include <optional>

using namespace geodome;
using Clock = std::chrono::steady_clock;

namespace {

// Seconds to set p up as a dome (cut at fraction cut, if any) and make its cut list.
double cutListSeconds(const Polyhedron& p, std::optional<double> cut) {
    const auto t0 = Clock::now();
    DomeOptions o;
    o.cut = cut;
    const Dome d = makeDome(p, o);
    const CutList cl = makeCutList(d, {});
    const auto t1 = Clock::now();
    if (cl.struts.empty()) {
        fmt::print("no struts?\n");
    }
    return std::chrono::duration<double>(t1 - t0).count();
}

void row(const char* kind, int m, int n) {
    const Polyhedron p = kind[1] == 'D' ? buildGeodesic(m, n) : buildGoldberg(m, n);
    const double whole = cutListSeconds(p, std::nullopt);
    const double dome = cutListSeconds(p, 5.0 / 8);
    const auto t = static_cast<double>(p.triangulationNumber());
    fmt::print("{}({},{})  {:>8}  {:>9.3f}  {:>9.3f}  {:>6.2f}  {:>8.2f}  {:>8.2f}\n", kind, m, n,
               p.triangulationNumber(), whole, dome, dome / whole, 1e6 * whole / t, 1e6 * dome / t);
}

} // namespace

int main() {
    fmt::print("polyhedron       T      whole s     5/8 s   ratio  us/T whole  us/T 5/8\n");
    for (int m : {10, 20, 50, 100, 200}) {
        row("GD", m, 0);
    }
    for (int m : {6, 12, 29, 58, 100, 115}) {
        row("GP", m, m);
    }
}
