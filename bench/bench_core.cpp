// Benchmark of the geometry core: time and peak memory to build GD(m,0) for growing T, and
// to write it as OFF. A program that prints figures, not a test. Each size runs in a child
// process of its own, so its peak memory (ru_maxrss) is its own.
//
//   build/geodome_bench_core            # sizes up to GD(1000,0), 20 million faces
//   build/geodome_bench_core 200        # one size
#include "core/core.hpp"
#include "emit/mesh_writer.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fmt/core.h>
#include <ostream>
#include <streambuf>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace geodome;
using Clock = std::chrono::steady_clock;

namespace {

// Counts what is written and keeps none of it: the OFF text of GD(1000,0) is 1.5 GB.
struct CountingBuffer : std::streambuf {
    std::size_t bytes = 0;
    std::streamsize xsputn(const char*, std::streamsize n) override {
        bytes += static_cast<std::size_t>(n);
        return n;
    }
    int_type overflow(int_type c) override {
        ++bytes;
        return c;
    }
};

double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

void measure(int m) {
    const auto t0 = Clock::now();
    const Polyhedron gd = buildGeodesic(m, 0);
    const auto t1 = Clock::now();
    CountingBuffer counter;
    {
        std::ostream out(&counter);
        writeMesh(out, gd, MeshFormat::Off);
    }
    const std::size_t bytes = counter.bytes;
    const auto t2 = Clock::now();
    const Adjacency adj = computeAdjacency(gd);
    const auto t3 = Clock::now();
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double T = static_cast<double>(gd.triangulationNumber());
    // The adjacency is built only to be timed.
    fmt::print("{:>6} {:>9.0f} {:>10} {:>9.3f} {:>10.1f} {:>9.3f} {:>8.0f} {:>10.3f} {:>9.0f}\n", m,
               T, gd.faceCount(), seconds(t0, t1), 1e9 * seconds(t0, t1) / T, seconds(t1, t2),
               static_cast<double>(bytes) / 1e6, seconds(t2, t3),
               static_cast<double>(ru.ru_maxrss) / 1024.0);
    (void)adj;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes = {10, 20, 50, 100, 200, 500, 1000};
    if (argc > 1) {
        sizes = {std::atoi(argv[1])};
    }
    fmt::print(
        "GD(m,0): build = buildGeodesic, OFF = writeMesh, counted and discarded, adjacency = "
        "computeAdjacency\n");
    fmt::print("{:>6} {:>9} {:>10} {:>9} {:>10} {:>9} {:>8} {:>10} {:>9}\n", "m", "T", "faces",
               "build s", "ns per T", "OFF s", "OFF MB", "adjac. s", "peak MB");
    std::fflush(stdout);
    for (int m : sizes) {
        const pid_t pid = fork();
        if (pid == 0) {
            measure(m);
            std::fflush(stdout);
            _exit(0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
    }
}
