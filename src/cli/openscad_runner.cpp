#include "openscad_runner.hpp"

#include "emit/stl.hpp"
#include "output_file.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace geodome::cli {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

bool isExecutable(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The first line of openscad's output that reports a problem.
std::string firstProblem(const std::string& log) {
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.find("WARNING:") != std::string::npos ||
            line.find("ERROR:") != std::string::npos) {
            return line;
        }
    }
    return {};
}

struct Running {
    std::size_t part;
    pid_t pid;
    fs::path tmp, log;
    Clock::time_point start;
};

pid_t spawn(const std::string& openscad, const fs::path& scad, const fs::path& tmp,
            const fs::path& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            ::close(fd);
        }
        const std::string out = tmp.string(), in = scad.string();
        const char* argv[] = {openscad.c_str(), "--export-format", "binstl", "-o",
                              out.c_str(),      in.c_str(),        nullptr};
        ::execv(openscad.c_str(), const_cast<char* const*>(argv));
        std::fprintf(stderr, "ERROR: cannot run %s: %s\n", openscad.c_str(), std::strerror(errno));
        ::_exit(127);
    }
    return pid;
}

void cleanUp(const Running& r) {
    std::error_code ec;
    fs::remove(r.tmp, ec);
    fs::remove(r.log, ec);
}

// Why a finished render is not acceptable, or "" if it is.
std::string judge(int status, const Running& r) {
    const std::string log = slurp(r.log);
    const std::string problem = firstProblem(log);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        return problem.empty() ? fmt::format("openscad exited with status {}",
                                             WIFEXITED(status) ? WEXITSTATUS(status) : -1)
                               : problem;
    }
    if (!problem.empty()) {
        return problem;
    }
    const auto soup = parseStl(slurp(r.tmp));
    if (!soup) {
        return "openscad wrote no readable STL";
    }
    const MeshCheck c = checkMesh(*soup);
    if (!c.closed()) {
        return fmt::format("the STL is not a closed 2-manifold ({} open edges)", c.openEdges);
    }
    if (c.shells != 1) {
        return fmt::format("the STL is {} separate shells, not one part", c.shells);
    }
    if (!(c.volume > 0)) {
        return "the STL has its faces turned inside out";
    }
    return {};
}

} // namespace

std::string findOpenscad(const std::string& given) {
    if (!given.empty()) {
        if (!isExecutable(given)) {
            throw ToolError("--openscad " + given + " is not an executable file");
        }
        return given;
    }
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "openscad";
        if (isExecutable(candidate)) {
            return candidate.string();
        }
    }
    throw ToolError(
        "openscad was not found on PATH: install it (apt-get install openscad, or tools/setup) or "
        "pass --openscad PATH");
}

void renderParts(const fs::path& dir, const std::vector<ProjectPart>& parts,
                 const RenderOptions& options, std::ostream& progress) {
    const std::string openscad = findOpenscad(options.openscad);
    const int jobs = options.jobs > 0
                         ? options.jobs
                         : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const auto begin = Clock::now();
    std::map<pid_t, Running> running;
    std::size_t next = 0, done = 0;
    auto stopAll = [&] {
        for (auto& [pid, r] : running) {
            ::kill(pid, SIGTERM);
        }
        for (auto& [pid, r] : running) {
            int st = 0;
            ::waitpid(pid, &st, 0);
            cleanUp(r);
        }
        running.clear();
    };
    while (done < parts.size()) {
        while (next < parts.size() && static_cast<int>(running.size()) < jobs) {
            const ProjectPart& part = parts[next];
            const std::string tag = fmt::format(".{}.partial-{}", part.stl, ::getpid());
            Running r{next, 0, dir / (tag + ".stl"), dir / (tag + ".log"), Clock::now()};
            if (!fs::exists(dir / part.scad)) {
                stopAll();
                throw ToolError("the project has no " + part.scad + " (is " + dir.string() +
                                " a geodome build folder?)");
            }
            r.pid = spawn(openscad, dir / part.scad, r.tmp, r.log);
            if (r.pid < 0) {
                stopAll();
                throw ToolError(std::string("cannot start openscad: ") + std::strerror(errno));
            }
            running[r.pid] = r;
            ++next;
        }
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        const auto it = running.find(pid);
        if (it == running.end()) {
            continue;
        }
        const Running r = it->second;
        running.erase(it);
        const ProjectPart& part = parts[r.part];
        const std::string why = judge(status, r);
        if (!why.empty()) {
            cleanUp(r);
            stopAll();
            throw ToolError("rendering " + part.scad + " failed: " + why);
        }
        std::error_code ec;
        fs::rename(r.tmp, dir / part.stl, ec);
        if (ec) {
            cleanUp(r);
            stopAll();
            throw OutputError("cannot write " + (dir / part.stl).string() + ": " + ec.message());
        }
        cleanUp(r);
        ++done;
        const double took = std::chrono::duration<double>(Clock::now() - r.start).count();
        progress << fmt::format("[{}/{}] {} rendered in {:.1f} s ({:.1f} s elapsed)\n", done,
                                parts.size(), part.stl, took,
                                std::chrono::duration<double>(Clock::now() - begin).count())
                 << std::flush;
    }
    std::string list = "stl,kind,name,count\n";
    for (const ProjectPart& p : parts) {
        list += fmt::format("{},{},{},{}\n", p.stl, p.kind, p.name, p.count);
    }
    writeFileAtomically(dir / "print-list.csv", [&](std::ostream& out) { out << list; });
}

} // namespace geodome::cli
