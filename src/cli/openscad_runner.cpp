#include "openscad_runner.hpp"

#include "core/error.hpp"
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

// A folder of geodome's own inside the build folder, made fresh (mkdtemp: mode 0700, a
// name no one could have prepared), removed with everything in it when done.
class TempFolder {
  public:
    explicit TempFolder(const fs::path& dir) {
        std::string name = (dir / ".geodome-render-XXXXXX").string();
        if (!::mkdtemp(name.data())) {
            throw OutputError("cannot write to folder " + dir.string() + ": " +
                              std::strerror(errno));
        }
        path_ = name;
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

pid_t spawn(const std::string& openscad, const fs::path& scad, const fs::path& tmp,
            const fs::path& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0644);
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

// Why a finished render is not acceptable, or "" if it is; stl gets the STL's bytes.
std::string judge(int status, const Running& r, std::string& stl) {
    const std::string log = readFile(r.log);
    const std::string problem = firstProblem(log);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        return problem.empty() ? fmt::format("openscad exited with status {}",
                                             WIFEXITED(status) ? WEXITSTATUS(status) : -1)
                               : problem;
    }
    if (!problem.empty()) {
        return problem;
    }
    stl = readFile(r.tmp);
    const auto soup = parseStl(stl);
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
    if (auto canonical = canonicalBinaryStl(stl)) {
        stl = std::move(*canonical);
        std::ofstream f(r.tmp, std::ios::binary | std::ios::trunc);
        if (!(f << stl) || !f.flush()) {
            return "cannot rewrite the STL in order";
        }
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

void checkPartFiles(const fs::path& dir, const std::vector<ProjectPart>& parts) {
    auto refuse = [&](std::size_t i, const std::string& name, const std::string& why) {
        throw Error(ErrorCode::InvalidInput,
                    fmt::format("parts.csv row {}: {} in {} {}", i + 2, name, dir.string(), why));
    };
    for (std::size_t i = 0; i < parts.size(); ++i) {
        switch (entryAt(dir / parts[i].scad)) {
        case Entry::None:
            refuse(i, parts[i].scad, "is missing (is it a geodome build folder?)");
            break;
        case Entry::File:
            break;
        case Entry::Link:
            refuse(i, parts[i].scad, "is a symbolic link; geodome reads only plain files there");
            break;
        default:
            refuse(i, parts[i].scad, "is not a plain file");
        }
        switch (entryAt(dir / parts[i].stl)) {
        case Entry::None:
        case Entry::File:
            break;
        case Entry::Link:
            refuse(i, parts[i].stl, "is a symbolic link; geodome writes only plain files there");
            break;
        default:
            refuse(i, parts[i].stl, "is not a plain file");
        }
    }
    if (const Entry e = entryAt(dir / "print-list.csv"); e != Entry::None && e != Entry::File) {
        throw Error(ErrorCode::InvalidInput, "print-list.csv in " + dir.string() +
                                                 " is not a plain file; geodome will not "
                                                 "write through it");
    }
}

void renderParts(const fs::path& dir, const std::vector<ProjectPart>& parts,
                 const RenderOptions& options, std::ostream& progress, const PlacedFile& placed) {
    const std::string openscad = findOpenscad(options.openscad);
    checkPartFiles(dir, parts);
    const int jobs = std::min(
        kMaxChildren, options.jobs > 0
                          ? options.jobs
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
    const InterruptGuard guard;
    const TempFolder temp(dir);
    const auto begin = Clock::now();
    std::map<pid_t, Running> running;
    std::size_t next = 0, done = 0;
    // Stops every render: sig to each, SIGKILL to any still there after five seconds.
    auto stopAll = [&](int sig) {
        for (auto& [pid, r] : running) {
            ::kill(pid, sig);
        }
        const auto deadline = Clock::now() + std::chrono::seconds(5);
        while (!running.empty()) {
            int st = 0;
            const pid_t pid = ::waitpid(-1, &st, Clock::now() < deadline ? WNOHANG : 0);
            if (pid > 0) {
                forgetChild(pid);
                running.erase(pid);
            } else if (pid == 0) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                if (Clock::now() >= deadline) {
                    for (auto& [p, r] : running) {
                        ::kill(p, SIGKILL);
                    }
                }
            } else if (errno == ECHILD) {
                break;
            }
        }
        running.clear();
    };
    while (done < parts.size()) {
        if (const int sig = pendingSignal()) {
            stopAll(sig);
            throw Interrupted(sig);
        }
        while (next < parts.size() && static_cast<int>(running.size()) < jobs) {
            const ProjectPart& part = parts[next];
            const fs::path stem = temp.path() / fs::path(part.stl).stem();
            Running r{next, 0, stem.string() + ".stl", stem.string() + ".log", Clock::now()};
            r.pid = spawn(openscad, dir / part.scad, r.tmp, r.log);
            if (r.pid < 0) {
                stopAll(SIGTERM);
                throw ToolError(std::string("cannot start openscad: ") + std::strerror(errno));
            }
            watchChild(r.pid);
            running[r.pid] = r;
            ++next;
        }
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        if (pid < 0) {
            if (errno == EINTR) {
                continue; // a signal: the loop's head sees it
            }
            stopAll(SIGTERM);
            throw ToolError(std::string("waiting for openscad failed: ") + std::strerror(errno));
        }
        forgetChild(pid);
        const auto it = running.find(pid);
        if (it == running.end()) {
            continue;
        }
        const Running r = it->second;
        running.erase(it);
        const ProjectPart& part = parts[r.part];
        std::string stl;
        const std::string why = judge(status, r, stl);
        if (!why.empty()) {
            stopAll(SIGTERM);
            if (const int sig = pendingSignal()) {
                throw Interrupted(sig); // openscad died of the signal we forwarded
            }
            throw ToolError("rendering " + part.scad + " failed: " + why);
        }
        std::error_code ec;
        fs::rename(r.tmp, dir / part.stl, ec); // replaces a name, never writes through a link
        if (ec) {
            stopAll(SIGTERM);
            throw OutputError("cannot write " + (dir / part.stl).string() + ": " + ec.message());
        }
        if (placed) {
            placed(part.stl, stl);
        }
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
    if (placed) {
        placed("print-list.csv", list);
    }
}

} // namespace geodome::cli
