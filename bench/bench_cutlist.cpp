// Benchmark of the cut list: the dome (makeDome, with its cut) and the cut list
// (makeCutList) for growing T, the whole sphere beside a 5/8 dome, for GD(m,0) and GP(m,m).
// A program that prints figures, not a test. The cut must cost at most about what the whole
// sphere does, and both must grow linearly in T: the last column, microseconds per unit of
// T, should stay flat. Given the program, it also runs `geodome cutlist` end to end (building
// the polyhedron, the cut list and its JSON, written to /dev/null), five times each, and
// prints the fastest and the median time and the peak memory.
//
//   build/geodome_bench_cutlist                  # T from 100 to 40,000
//   build/geodome_bench_cutlist build/geodome    # and the program end to end
#include "core/core.hpp"
#include "fab/fab.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/core.h>
#include <optional>
#include <spawn.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;
#include <vector>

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

// Runs program with args, output to /dev/null: seconds and peak resident megabytes.
std::pair<double, double> runSeconds(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const std::string& a : args) {
        argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    const auto t0 = Clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
        fmt::print("cannot run {}\n", args[0]);
        return {0, 0};
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    const auto t1 = Clock::now();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fmt::print("{} failed\n", args[0]);
    }
    return {std::chrono::duration<double>(t1 - t0).count(),
            static_cast<double>(usage.ru_maxrss) / 1024.0};
}

void endToEnd(const std::string& program, const std::vector<std::string>& args) {
    std::vector<std::string> command{program, "cutlist"};
    command.insert(command.end(), args.begin(), args.end());
    command.insert(command.end(), {"-o", "/dev/null"});
    std::vector<double> seconds;
    double peak = 0;
    for (int run = 0; run < 5; ++run) {
        const auto [s, mb] = runSeconds(command);
        seconds.push_back(s);
        peak = std::max(peak, mb);
    }
    std::sort(seconds.begin(), seconds.end());
    std::string shown = "cutlist";
    for (const std::string& a : args) {
        shown += " " + a;
    }
    fmt::print("{:<28}  {:>8.2f}  {:>8.2f}  {:>6.0f}\n", shown, seconds[0], seconds[2], peak);
}

} // namespace

int main(int argc, char** argv) {
    // First, while this process is small: a child's peak memory counts its parent's at exec.
    if (argc > 1) {
        fmt::print("end to end                    fastest s  median s  peak MB\n");
        endToEnd(argv[1], {"gd", "50", "0"});
        endToEnd(argv[1], {"gd", "50", "0", "--cut", "5/8"});
        endToEnd(argv[1], {"gd", "200", "0", "--cut", "5/8"});
        endToEnd(argv[1], {"gp", "100", "100"});
        fmt::print("\n");
    }
    fmt::print("polyhedron       T      whole s     5/8 s   ratio  us/T whole  us/T 5/8\n");
    for (int m : {10, 20, 50, 100, 200}) {
        row("GD", m, 0);
    }
    for (int m : {6, 12, 29, 58, 100, 115}) {
        row("GP", m, m);
    }
}
