// Benchmark of the structural check beside CalculiX: the hemisphere of GD(M,0) at radius 3 m
// as a pinned truss, 100 N down at every hub, solved by geodome (CHOLMOD's supernodal Cholesky) and
// by ccx 2.20 (SPOOLES) on the same deck. Each runs in a child process, so that its peak memory
// (max RSS, from wait4) is its own. A program that prints figures, not a test.
//
//   build/geodome_bench_analysis              # M = 16 and 50
//   build/geodome_bench_analysis 16 50 100    # M = 100: ccx needs about 135 s and 10 GiB
//   build/geodome_bench_analysis --no-ccx 100 # geodome alone
// Then global buckling alone, and the whole verdict (static, buckling, hubs, joints) of the
// same hemispheres in 3/4" EMT under self weight.
#include "analysis/analysis.hpp"
#include "core/core.hpp"
#include "fab/fab.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace geodome;
namespace fs = std::filesystem;

namespace {

struct Measure {
    double seconds = 0;
    double mib = 0;
    bool ok = false;
};

// Runs f in a child; its wall time and peak resident memory.
template <class F> Measure inChild(F f) {
    std::fflush(stdout); // or the child prints the parent's buffer again
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::_exit(f() ? 0 : 1);
    }
    int status = 0;
    rusage use{};
    ::wait4(pid, &status, 0, &use);
    Measure m;
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m.mib = static_cast<double>(use.ru_maxrss) / 1024.0;
    m.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    return m;
}

StructuralModel hemisphere(int m) {
    DomeOptions o;
    o.cut = 0.5;
    const Dome d = makeDome(buildGeodesic(m, 0, {3.0}), o);
    FabricationOptions fo;
    fo.units = Unit::Metre;
    return structuralModel(d, makeCutList(d, fo));
}

AnalysisOptions steelTube() {
    AnalysisOptions o;
    o.section = parseSection("tube:25mm,2mm");
    o.material = parseMaterial("steel");
    o.buckling = false; // the static solve alone; buckling is measured on its own below
    return o;
}

void writeDeck(const StructuralModel& m, const AnalysisOptions& o, const fs::path& inp) {
    std::ofstream out(inp);
    out.precision(12);
    out << "*NODE\n";
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const Vec3 q = m.nodes[i];
        out << i + 1 << ", " << std::round(q.x * 1e9) / 1e9 << ", " << std::round(q.y * 1e9) / 1e9
            << ", " << std::round(q.z * 1e9) / 1e9 << "\n";
    }
    out << "*ELEMENT, TYPE=T3D2, ELSET=EALL\n";
    for (std::size_t e = 0; e < m.members.size(); ++e) {
        out << e + 1 << ", " << m.members[e][0] + 1 << ", " << m.members[e][1] + 1 << "\n";
    }
    out << "*MATERIAL, NAME=M\n*ELASTIC\n" << o.material.E << ", 0\n";
    out << "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n" << o.section.area << "\n*BOUNDARY\n";
    std::vector<bool> held(m.nodes.size(), false);
    for (std::uint32_t s : m.supports) {
        held[s] = true;
        out << s + 1 << ", 1, 3\n";
    }
    out << "*STEP\n*STATIC\n*CLOAD\n";
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        if (!held[i]) {
            out << i + 1 << ", 3, -100\n";
        }
    }
    out << "*EL PRINT, ELSET=EALL\nS\n*END STEP\n";
}

} // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes;
    bool ccx = true;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--no-ccx") {
            ccx = false;
        } else {
            sizes.push_back(std::atoi(argv[i]));
        }
    }
    if (sizes.empty()) {
        sizes = {16, 50};
    }
    const bool haveCcx = ccx && std::system("command -v ccx > /dev/null 2>&1") == 0;
    const fs::path dir =
        fs::temp_directory_path() / ("geodome-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fmt::print("hemisphere of GD(M,0), radius 3 m, pinned truss, 100 N per hub\n");
    fmt::print("{:>5} {:>8} {:>8}  {:>10} {:>10}  {:>10} {:>10}  {:>7}\n", "M", "hubs", "struts",
               "geodome s", "MiB", "ccx s", "MiB", "speedup");
    const AnalysisOptions o = steelTube();
    for (int m : sizes) {
        const StructuralModel model = hemisphere(m);
        const Measure ours = inChild([&] {
            std::vector<Vec3> loads(model.nodes.size(), Vec3{0, 0, -100});
            const CaseResult r = solveLoads(model, o, "100N", loads);
            return r.equilibrium < 1e-9;
        });
        Measure theirs;
        if (haveCcx) {
            writeDeck(model, o, dir / "dome.inp");
            const std::string cmd = "cd " + dir.string() + " && ccx dome > ccx.log 2>&1";
            theirs = inChild([&] { return std::system(cmd.c_str()) == 0; });
        }
        fmt::print("{:>5} {:>8} {:>8}  {:>10.3f} {:>10.1f}  {:>10} {:>10}  {:>7}\n", m,
                   model.nodes.size(), model.members.size(), ours.seconds, ours.mib,
                   theirs.ok ? fmt::format("{:.2f}", theirs.seconds) : "-",
                   theirs.ok ? fmt::format("{:.0f}", theirs.mib) : "-",
                   theirs.ok ? fmt::format("{:.0f}x", theirs.seconds / ours.seconds) : "-");
    }
    // Global buckling of the same hemispheres under the same loads: the static solve, then
    // Lanczos on L^-1 P (-K_G) P^T L^-T, the factor's halves solved on both cores.
    fmt::print(
        "\nglobal (linear) buckling, the same domes and loads\n{:>5} {:>10} {:>10}  {:>10}\n", "M",
        "geodome s", "MiB", "factor");
    for (int m : sizes) {
        const StructuralModel model = hemisphere(m);
        // The child writes the factor to a file: the parent's copy of it is not written.
        const fs::path out = dir / "factor.txt";
        const Measure ours = inChild([&] {
            AnalysisOptions b = o;
            b.buckling = true;
            std::vector<Vec3> loads(model.nodes.size(), Vec3{0, 0, -100});
            const CaseResult r = solveLoads(model, b, "100N", loads);
            std::ofstream(out) << r.buckling;
            return r.buckling > 0;
        });
        double factor = 0;
        std::ifstream(out) >> factor;
        fmt::print("{:>5} {:>10.3f} {:>10.1f}  {:>10.5g}\n", m, ours.seconds, ours.mib, factor);
    }
    // The whole verdict as a user runs it: `geodome analyze gd M 0 --cut 1/2 --radius 3m
    // --section emt-3/4 --material steel --load self`, the program beside this one, from
    // its start to its exit (the dome, its cut list, EN 1990's cases: 1.35 self for strength
    // and buckling, self for deflection; the hubs' stiffness, the joints, the summary).
    const fs::path program = fs::absolute(fs::path(argv[0])).parent_path() / "geodome";
    fmt::print("\nthe whole verdict, {} analyze gd M 0 --cut 1/2 --radius 3m --section emt-3/4 "
               "--material steel --load self\n{:>5} {:>10} {:>10}  {:>10}\n",
               program.filename().string(), "M", "geodome s", "MiB", "factor");
    for (int m : sizes) {
        const fs::path out = dir / "verdict.txt";
        const std::string size = std::to_string(m);
        const Measure ours = inChild([&] {
            if (!std::freopen(out.c_str(), "w", stdout)) {
                return false;
            }
            ::execl(program.c_str(), "geodome", "analyze", "gd", size.c_str(), "0", "--cut", "1/2",
                    "--radius", "3m", "--section", "emt-3/4", "--material", "steel", "--load",
                    "self", static_cast<char*>(nullptr));
            return false; // not run
        });
        std::ifstream in(out);
        std::string text, line;
        while (std::getline(in, line)) {
            text += line + "\n";
        }
        const std::size_t at = text.find("buckles at ");
        const std::string factor =
            at == std::string::npos ? "-" : text.substr(at + 11, text.find(' ', at + 11) - at - 11);
        fmt::print("{:>5} {:>10.3f} {:>10.1f}  {:>10}\n", m, ours.seconds, ours.mib,
                   ours.ok || at != std::string::npos ? factor : "failed");
    }
    fs::remove_all(dir);
    return 0;
}
