#include "openscad_runner.hpp"

#include "child.hpp"
#include "core/error.hpp"
#include "emit/bom_writer.hpp"
#include "emit/stl.hpp"
#include "plates.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace geodome::cli {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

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
    std::string stl; // in the temporary folder
    int log;         // openscad's output and errors, a file in the temporary folder
    Clock::time_point start;
};

constexpr std::size_t kMaxStl = std::size_t{1} << 30; // bytes of an STL geodome reads back

// A new file in folder for a child's output and errors, open for reading it back after.
int openLog(const Folder& folder, const std::string& name) {
    const int fd = ::openat(folder.fd(), name.c_str(),
                            O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) {
        throw OutputError("cannot write " + folder.shown(name) + ": " + std::strerror(errno));
    }
    return fd;
}

// What a child wrote to its log (up to 1 MiB), and closes it.
std::string readLog(int fd) {
    std::string out;
    char buf[1 << 16];
    for (off_t at = 0; out.size() < (1u << 20);) {
        const ssize_t got = ::pread(fd, buf, sizeof buf, at);
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            break;
        }
        out.append(buf, static_cast<std::size_t>(got));
        at += got;
    }
    ::close(fd);
    return out;
}

// A text cell of a CSV that a spreadsheet opens: one that starts like a formula is prefixed
// with ' so that it stays text (the names come from parts.csv, which the folder supplies).
std::string csvText(const std::string& s) {
    return !s.empty() && std::string_view("=+-@\t\r").find(s.front()) != std::string_view::npos
               ? "'" + s
               : s;
}

// What print-list.csv says of a part.
struct PrintFacts {
    double volume = 0;    // mm^3, from the STL
    Vec3 size{};          // mm, the STL's bounding box as written (hubs: print orientation)
    std::string matrix;   // hubs: the print matrix, 16 numbers row by row
    double seconds = -1;  // sliced: the estimated print time
    double filament = -1; // sliced: mm^3 of filament
    double estimate = 0;  // mm^3 of filament as estimateFilament reckons it
};

// The hub's print matrix from openscad's log: "ECHO: print_matrix = [[1, 0, 0, 0], ...]",
// as 16 numbers row by row that geodome formats itself; "" if the log has none. The log is
// the child's, so it is parsed to that shape and nothing else is passed on (issue 35): any
// other text there throws std::invalid_argument saying what it is.
std::string printMatrix(const std::string& log) {
    constexpr std::string_view key = "ECHO: print_matrix = ";
    std::string line;
    bool found = false;
    std::istringstream in(log);
    for (std::string l; std::getline(in, l);) {
        if (!l.starts_with(key)) {
            continue; // another echo, even one whose text holds the key
        }
        if (found) {
            throw std::invalid_argument("it echoes print_matrix more than once");
        }
        found = true;
        line = l.substr(key.size());
    }
    if (!found) {
        return {};
    }
    std::vector<double> values;
    int nesting = 0;
    for (std::size_t i = 0; i < line.size();) {
        const char c = line[i];
        if (c == '[' || c == ']') {
            nesting += c == '[' ? 1 : -1;
            if (nesting < 0 || nesting > 2) {
                break;
            }
            ++i;
        } else if (c == ',' || c == ' ') {
            ++i;
        } else {
            double v = 0;
            const auto [end, ec] = std::from_chars(line.data() + i, line.data() + line.size(), v);
            if (ec != std::errc() || !std::isfinite(v) || values.size() == 16) {
                values.clear();
                break;
            }
            values.push_back(v);
            i = static_cast<std::size_t>(end - line.data());
        }
    }
    if (values.size() != 16 || nesting != 0) {
        throw std::invalid_argument("its print_matrix is not 4 rows of 4 finite numbers");
    }
    std::string out;
    for (const double v : values) {
        out += fmt::format("{}{}", out.empty() ? "" : " ", v);
    }
    return out;
}

// Why a finished render is not acceptable, or "" if it is; stl gets the STL's bytes.
std::string judge(int status, const Running& r, const Folder& temp, std::string& stl,
                  const PrintProfile& profile, PrintFacts& facts) {
    const std::string log = readLog(r.log);
    const std::string problem = firstProblem(log);
    try {
        facts.matrix = printMatrix(log);
    } catch (const std::invalid_argument& e) {
        return problem.empty() ? e.what() : problem;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        return problem.empty() ? fmt::format("openscad exited with status {}",
                                             WIFEXITED(status) ? WEXITSTATUS(status) : -1)
                               : problem;
    }
    if (!problem.empty()) {
        return problem;
    }
    stl = temp.read(r.stl, kMaxStl).value_or("");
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
    facts.volume = c.volume;
    facts.estimate = estimateFilament(*soup, profile);
    facts.size = c.max - c.min;
    if (auto canonical = canonicalBinaryStl(stl)) {
        stl = std::move(*canonical);
    }
    return {};
}

// A duration for people: 4h 50m 31s.
std::string clock(double seconds) {
    const long s = std::lround(seconds);
    return fmt::format("{}h {:02}m {:02}s", s / 3600, (s / 60) % 60, s % 60);
}

// "1d 2h 3m 4s" (prusa-slicer's estimate) in seconds; -1 if it does not read.
double slicerSeconds(const std::string& text) {
    double total = 0;
    bool any = false;
    std::istringstream in(text);
    std::string token;
    while (in >> token) {
        const char unit = token.back();
        const double mult = unit == 'd'   ? 86400
                            : unit == 'h' ? 3600
                            : unit == 'm' ? 60
                            : unit == 's' ? 1
                                          : 0;
        if (mult == 0) {
            return -1;
        }
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() + token.size() - 1) {
            return -1;
        }
        total += v * mult;
        any = true;
    }
    return any ? total : -1;
}

// The flattened --printer presets in the render's temp folder.
constexpr const char* kProfileFile = "slicer-profile.ini";

// The slicer's settings: --printer's presets flattened into one config (sliceHubs wrote it),
// or the profile stated in docs/reference.md on the --bed; supports off either way.
std::vector<std::string> slicerSettings(const Sandbox& sandbox, const RenderOptions& o) {
    if (o.profile) {
        return {"--load", childOutput(sandbox) + "/" + kProfileFile};
    }
    const PrintProfile pr = o.printProfile();
    const std::string layer = fmt::format("{}", pr.layerHeight);
    return {"--layer-height",
            layer,
            "--first-layer-height",
            layer,
            "--nozzle-diameter",
            fmt::format("{}", pr.nozzle),
            "--filament-diameter",
            fmt::format("{}", pr.filamentDiameter),
            "--perimeters",
            std::to_string(pr.perimeters),
            "--top-solid-layers",
            std::to_string(pr.topLayers),
            "--bottom-solid-layers",
            std::to_string(pr.bottomLayers),
            "--fill-density",
            fmt::format("{}%", 100 * pr.infill),
            "--skirts",
            "0",
            "--bed-shape",
            fmt::format("0x0,{0:g}x0,{0:g}x{1:g},0x{1:g}", o.bedWidth, o.bedDepth)};
}

// A prusa-slicer run: its arguments, and the stem of its log (`stem`.slice.log in temp).
struct SliceJob {
    std::vector<std::string> args;
    std::string stem;
};

// Runs the jobs, as many at once as this process has CPUs, each pinned to its own (one
// thread's G-code is the same every run), forwarding a signal to them; each job's exit status
// and what it said, in order.
std::vector<std::pair<int, std::string>> runSlicers(const Sandbox& sandbox,
                                                    const std::string& slicer, const Folder& dir,
                                                    const Folder& temp,
                                                    const std::vector<SliceJob>& jobs) {
    struct Run {
        std::size_t job;
        int log, cpu;
    };
    std::vector<std::pair<int, std::string>> out(jobs.size());
    std::map<pid_t, Run> running;
    std::vector<int> freeCpus;
    for (int c = std::min<int>(usableCpus(), kMaxChildren) - 1; c >= 0; --c) {
        freeCpus.push_back(c);
    }
    auto reap = [&](pid_t pid, int status) {
        const auto it = running.find(pid);
        if (it == running.end()) {
            return;
        }
        forgetChild(pid);
        out[it->second.job] = {status, readLog(it->second.log)};
        temp.remove(jobs[it->second.job].stem + ".slice.log");
        freeCpus.push_back(it->second.cpu);
        running.erase(it);
    };
    bool forwarded = false;
    for (std::size_t next = 0; (next < jobs.size() && !pendingSignal()) || !running.empty();) {
        if (const int sig = pendingSignal(); sig && !forwarded) {
            for (const auto& [p, r] : running) {
                ::kill(p, childSignal(sig));
            }
            forwarded = true;
        }
        while (next < jobs.size() && !freeCpus.empty() && !pendingSignal()) {
            const int log = openLog(temp, jobs[next].stem + ".slice.log");
            const int cpu = freeCpus.back();
            const pid_t pid =
                spawnChild(sandbox, slicer, jobs[next].args, dir.fd(), temp.fd(), log, cpu);
            if (pid < 0) {
                ::close(log);
                for (const auto& [p, r] : running) {
                    ::kill(p, SIGTERM);
                }
                throw ToolError(std::string("cannot start prusa-slicer: ") + std::strerror(errno));
            }
            watchChild(pid);
            freeCpus.pop_back();
            running[pid] = {next++, log, cpu};
        }
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        if (pid > 0) {
            reap(pid, status);
        } else if (errno != EINTR) {
            break; // no child left to wait for
        }
    }
    if (const int sig = pendingSignal()) {
        throw Interrupted(sig);
    }
    return out;
}

// One prusa-slicer run; its exit status and what it said.
std::pair<int, std::string> runSlicer(const Sandbox& sandbox, const std::string& slicer,
                                      const Folder& dir, const Folder& temp,
                                      const std::vector<std::string>& args,
                                      const std::string& stem) {
    return runSlicers(sandbox, slicer, dir, temp, {{args, stem}}).front();
}

bool exitedWell(int status) {
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string slicerFailure(int status, const std::string& said) {
    const std::string problem = firstProblem(said);
    if (!problem.empty()) {
        return problem;
    }
    return WIFEXITED(status)
               ? "prusa-slicer exited with status " + std::to_string(WEXITSTATUS(status))
               : "prusa-slicer was killed by signal " +
                     std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : -1);
}

// The print time (s) and filament (mm^3) in a G-code's closing comments; the G-code is
// removed unless kept (a plate's, to be written into the folder).
std::pair<double, double> gcodeFigures(const Folder& temp, const std::string& gcode,
                                       const std::string& what, bool keep = false) {
    double seconds = -1, filament = -1;
    std::istringstream g(temp.read(gcode, kMaxStl).value_or(""));
    if (!keep) {
        temp.remove(gcode);
    }
    std::string line;
    while (std::getline(g, line)) {
        if (line.starts_with("; estimated printing time (normal mode) = ")) {
            seconds = slicerSeconds(line.substr(42));
        } else if (line.starts_with("; filament used [cm3] = ")) {
            filament = 1000 * std::strtod(line.c_str() + 24, nullptr);
        }
    }
    if (seconds < 0 || filament < 0) {
        throw ToolError("slicing " + what +
                        ": prusa-slicer's G-code gave no print time or filament");
    }
    return {seconds, filament};
}

// The run that slices one STL alone, centred on the bed, into `stem`.gcode.
SliceJob hubJob(const Sandbox& sandbox, const std::string& stl, const RenderOptions& o) {
    const std::string stem = fs::path(stl).stem().string();
    SliceJob job{{"--export-gcode"}, stem};
    for (std::string& a : slicerSettings(sandbox, o)) {
        job.args.push_back(std::move(a));
    }
    for (const std::string& a :
         {std::string("--center"), fmt::format("{:g},{:g}", o.bedWidth / 2, o.bedDepth / 2),
          std::string("--output"), childOutput(sandbox) + "/" + stem + ".gcode",
          childInput(sandbox) + "/" + stl}) {
        job.args.push_back(a);
    }
    return job;
}

// What prusa-slicer is given for a plate: copies of one hub, or a mixed bed.
std::vector<std::string> plateInputs(const Sandbox& sandbox, const std::vector<ProjectPart>& parts,
                                     const std::vector<PlateItem>& items) {
    std::vector<std::string> args;
    if (items.size() == 1) {
        args = {"--duplicate", std::to_string(items[0].copies),
                childInput(sandbox) + "/" + parts[items[0].part].stl};
        return args;
    }
    args.push_back("--merge");
    for (const PlateItem& i : items) {
        args.insert(args.end(), static_cast<std::size_t>(i.copies),
                    childInput(sandbox) + "/" + parts[i.part].stl);
    }
    return args;
}

// Each plate sliced so far, by what prusa-slicer was given: its time (s), filament (mm^3)
// and its G-code, kept in the render's temporary folder until the plates are chosen.
struct SlicedPlate {
    double seconds = 0, filament = 0;
    std::string gcode;
};
using SlicedPlates = std::map<std::vector<std::string>, SlicedPlate>;

// The plates, asked of prusa-slicer and arranged by its own arrange. Copies of one hub
// (--duplicate) are checked cheaply, by a 3MF export, which refuses what does not fit; a
// mixed bed (--merge) only by slicing it, which the 3MF export does not check, so those
// slices are kept for the plate's. Every slice is kept in sliced.
PlateSlicer plateSlicer(const Sandbox& sandbox, const std::string& slicer, const Folder& dir,
                        const Folder& temp, const RenderOptions& o,
                        const std::vector<ProjectPart>& parts,
                        const std::shared_ptr<SlicedPlates>& sliced) {
    auto inputs = [&sandbox, &parts](const std::vector<PlateItem>& items) {
        return plateInputs(sandbox, parts, items);
    };
    // prusa-slicer's arguments for action (--export-gcode, --export-3mf) into output in temp
    auto plateArgs = [&sandbox, settings = slicerSettings(sandbox, o)](
                         const std::string& action, const std::string& output,
                         const std::vector<std::string>& files) {
        std::vector<std::string> args = {action};
        args.insert(args.end(), settings.begin(), settings.end());
        args.push_back("--output");
        args.push_back(childOutput(sandbox) + "/" + output);
        args.insert(args.end(), files.begin(), files.end());
        return args;
    };
    auto run = [&sandbox, &slicer, &dir, &temp, plateArgs](const std::string& action,
                                                           const std::string& output,
                                                           const std::vector<std::string>& files) {
        auto [status, said] =
            runSlicer(sandbox, slicer, dir, temp, plateArgs(action, output, files), "plate");
        if (exitedWell(status)) {
            return std::optional<std::string>();
        }
        if (said.find("could not fit on the bed") != std::string::npos) {
            return std::optional<std::string>(""); // refused: too many
        }
        return std::optional<std::string>(slicerFailure(status, said));
    };
    auto slice = [run, &temp, sliced](const std::vector<std::string>& in) {
        if (const auto it = sliced->find(in); it != sliced->end()) {
            return std::optional<std::pair<double, double>>(
                std::pair(it->second.seconds, it->second.filament));
        }
        const std::string gcode = fmt::format("slice-{}.gcode", sliced->size() + 1);
        if (const std::optional<std::string> failed = run("--export-gcode", gcode, in)) {
            if (failed->empty()) {
                return std::optional<std::pair<double, double>>();
            }
            throw ToolError("slicing a plate of hubs failed: " + *failed);
        }
        const auto figures = gcodeFigures(temp, gcode, "a plate of hubs", true);
        (*sliced)[in] = {figures.first, figures.second, gcode};
        return std::optional<std::pair<double, double>>(figures);
    };
    PlateSlicer s;
    s.fits = [inputs, run, slice, &temp](const std::vector<PlateItem>& items) {
        if (items.size() > 1) {
            return slice(inputs(items)).has_value();
        }
        const std::optional<std::string> failed = run("--export-3mf", "plate.3mf", inputs(items));
        temp.remove("plate.3mf");
        if (failed && !failed->empty()) {
            throw ToolError("arranging the hubs on the bed failed: " + *failed);
        }
        return !failed.has_value();
    };
    // The plates not sliced yet, all at once, one a CPU.
    s.slice = [=, &sandbox, &slicer, &dir,
               &temp](const std::vector<std::vector<PlateItem>>& plates) {
        std::vector<SliceJob> jobs;
        std::vector<std::size_t> which;
        for (std::size_t k = 0; k < plates.size(); ++k) {
            const std::vector<std::string> in = inputs(plates[k]);
            if (sliced->count(in) > 0) {
                continue;
            }
            const std::string stem = fmt::format("slice-{}", sliced->size() + jobs.size() + 1);
            jobs.push_back({plateArgs("--export-gcode", stem + ".gcode", in), stem});
            which.push_back(k);
        }
        const auto ran = runSlicers(sandbox, slicer, dir, temp, jobs);
        for (std::size_t j = 0; j < jobs.size(); ++j) {
            if (!exitedWell(ran[j].first)) {
                throw ToolError("slicing a plate of hubs failed: " +
                                slicerFailure(ran[j].first, ran[j].second));
            }
            const std::string gcode = jobs[j].stem + ".gcode";
            const auto figures = gcodeFigures(temp, gcode, "a plate of hubs", true);
            (*sliced)[inputs(plates[which[j]])] = {figures.first, figures.second, gcode};
        }
        std::vector<std::pair<double, double>> figures;
        for (const std::vector<PlateItem>& items : plates) {
            const SlicedPlate& done = sliced->at(inputs(items));
            figures.emplace_back(done.seconds, done.filament);
        }
        return figures;
    };
    return s;
}

} // namespace

std::vector<ProjectPart> selectParts(const std::vector<ProjectPart>& parts,
                                     const std::string& only) {
    if (only.empty()) {
        return parts;
    }
    std::vector<ProjectPart> out;
    for (const ProjectPart& p : parts) {
        if ((only == "hubs" && p.kind == "hub") || (only == "panels" && p.kind == "panel") ||
            (only == "frame" && p.kind == "frame") || only == p.name || only == p.stl) {
            out.push_back(p);
        }
    }
    if (out.empty()) {
        std::string names;
        for (const ProjectPart& p : parts) {
            names += (names.empty() ? "" : ", ") + p.name;
        }
        throw Error(ErrorCode::InvalidInput,
                    "--only must be hubs, panels, frame or a part's name (" + names + "): got '" +
                        only + "'");
    }
    return out;
}

PrintProfile RenderOptions::printProfile() const {
    if (profile) {
        return profile->estimate;
    }
    PrintProfile p;
    p.layerHeight = layerHeight;
    return p;
}

std::string RenderOptions::profileName() const {
    if (profile) {
        return profile->name();
    }
    const PrintProfile p = printProfile();
    return fmt::format("generic (no --printer): {:g} mm layers; {} perimeters; {:g}% infill; "
                       "{:g} mm nozzle; {:g} x {:g} x {:g} mm bed",
                       p.layerHeight, p.perimeters, 100 * p.infill, p.nozzle, bedWidth, bedDepth,
                       bedHeight);
}

double filamentDensity(const std::string& f) {
    return f == "pla" ? 1.24 : f == "petg" ? 1.27 : f == "abs" ? 1.04 : f == "asa" ? 1.07 : 0;
}

std::string findSlicer() {
    if (auto found = onPath("prusa-slicer")) {
        return *found;
    }
    throw ToolError("--slice needs prusa-slicer, which was not found on PATH: install it "
                    "(apt-get install prusa-slicer, or tools/setup)");
}

std::string findOpenscad(const std::string& given) {
    if (!given.empty()) {
        std::error_code ec;
        const fs::path p = fs::absolute(given, ec);
        if (ec || !fs::is_regular_file(p, ec) || ::access(p.c_str(), X_OK) != 0) {
            throw ToolError("--openscad " + given + " is not an executable file");
        }
        return p.string();
    }
    if (auto found = onPath("openscad")) {
        return *found;
    }
    throw ToolError(
        "openscad was not found on PATH: install it (apt-get install openscad, or tools/setup) or "
        "pass --openscad PATH");
}

std::string plateFile(std::size_t k) {
    return fmt::format("plate-{}.gcode", k + 1);
}

std::vector<std::string> plateFilesIn(const Folder& dir) {
    constexpr std::string_view head = "plate-", tail = ".gcode";
    auto isPlate = [&](std::string_view n) {
        if (n.size() <= head.size() + tail.size() || !n.starts_with(head) || !n.ends_with(tail)) {
            return false;
        }
        const std::string_view k = n.substr(head.size(), n.size() - head.size() - tail.size());
        return k.front() != '0' &&
               std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    std::vector<std::string> names;
    for (const std::string& n : entryNames(dir.fd()).value_or(std::vector<std::string>())) {
        if (isPlate(n)) {
            names.push_back(n);
        }
    }
    return names;
}

std::vector<std::string> renderedFiles(const Folder& dir, const std::vector<ProjectPart>& parts) {
    std::vector<std::string> names{"print-list.csv", "print-list.js"};
    for (const ProjectPart& p : parts) {
        names.push_back(p.stl);
    }
    for (const std::string& plate : plateFilesIn(dir)) {
        names.push_back(plate);
    }
    return names;
}

void checkPartFiles(const Folder& dir, const std::vector<ProjectPart>& parts) {
    auto refuse = [&](std::size_t i, const std::string& name, const std::string& why) {
        throw Error(ErrorCode::InvalidInput,
                    fmt::format("parts.csv row {}: {} in {} {}", i + 2, name, dir.path(), why));
    };
    for (std::size_t i = 0; i < parts.size(); ++i) {
        switch (dir.entry(parts[i].scad)) {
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
        switch (dir.entry(parts[i].stl)) {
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
    for (const char* name : {"print-list.csv", "print-list.js"}) {
        if (const Entry e = dir.entry(name); e != Entry::None && e != Entry::File) {
            throw Error(ErrorCode::InvalidInput, std::string(name) + " in " + dir.path() +
                                                     " is not a plain file; geodome will not "
                                                     "write through it");
        }
    }
}

namespace {

// Stops every render: sig to each, SIGKILL to any still there after five seconds; their
// logs closed, running emptied.
void stopRenders(std::map<pid_t, Running>& running, int sig) {
    for (auto& [pid, r] : running) {
        ::kill(pid, sig);
    }
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    while (!running.empty()) {
        int st = 0;
        const pid_t pid = ::waitpid(-1, &st, Clock::now() < deadline ? WNOHANG : 0);
        if (pid > 0) {
            forgetChild(pid);
            if (const auto it = running.find(pid); it != running.end()) {
                ::close(it->second.log);
                running.erase(it);
            }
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
    for (auto& [pid, r] : running) {
        ::close(r.log);
    }
    running.clear();
}

// The parts' names, by index, for plateName.
std::vector<std::string> partNames(const std::vector<ProjectPart>& parts) {
    std::vector<std::string> names;
    for (const ProjectPart& p : parts) {
        names.push_back(p.name);
    }
    return names;
}

// Whether a part fits the bed in its print orientation, turned about z if need be.
bool fitsBed(const PrintFacts& f, const RenderOptions& o) {
    return f.size.z <= o.bedHeight && ((f.size.x <= o.bedWidth && f.size.y <= o.bedDepth) ||
                                       (f.size.y <= o.bedWidth && f.size.x <= o.bedDepth));
}

// Each hub sliced alone, one a CPU (runSlicers); then the full beds, each plate's G-code
// kept in temp for placePlates.
std::vector<Plate> sliceHubs(const Sandbox& sandbox, const std::string& slicer, const Folder& dir,
                             const std::vector<ProjectPart>& parts, const Folder& temp,
                             const RenderOptions& options, std::vector<PrintFacts>& facts,
                             std::ostream& progress) {
    if (options.profile) {
        temp.write(kProfileFile, options.profile->ini());
    }
    std::vector<std::size_t> hubParts;
    std::vector<SliceJob> jobs;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].kind == "hub") {
            hubParts.push_back(i);
            jobs.push_back(hubJob(sandbox, parts[i].stl, options));
        }
    }
    const auto ran = runSlicers(sandbox, slicer, dir, temp, jobs);
    std::vector<PlatePart> hubs;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const std::size_t i = hubParts[j];
        if (!exitedWell(ran[j].first)) {
            throw ToolError("slicing " + parts[i].stl +
                            " failed: " + slicerFailure(ran[j].first, ran[j].second));
        }
        std::tie(facts[i].seconds, facts[i].filament) =
            gcodeFigures(temp, jobs[j].stem + ".gcode", parts[i].stl);
        progress << fmt::format("{} sliced: {} and {:.1f} cm3 of filament\n", parts[i].stl,
                                clock(facts[i].seconds), facts[i].filament / 1000)
                 << std::flush;
        if (fitsBed(facts[i], options)) {
            hubs.push_back(
                {i, static_cast<int>(parts[i].count), facts[i].size.x * facts[i].size.y});
        }
    }
    const auto sliced = std::make_shared<SlicedPlates>();
    std::vector<Plate> plates =
        planPlates(hubs, plateSlicer(sandbox, slicer, dir, temp, options, parts, sliced));
    const std::vector<std::string> names = partNames(parts);
    for (std::size_t k = 0; k < plates.size(); ++k) {
        plates[k].gcode = sliced->at(plateInputs(sandbox, parts, plates[k].items)).gcode;
        progress << fmt::format("plate {} ({}) sliced: {} and {:.1f} cm3, printed {} time(s)\n",
                                k + 1, plateName(plates[k], names), clock(plates[k].seconds),
                                plates[k].filament / 1000, plates[k].times)
                 << std::flush;
    }
    return plates;
}

// The plates' G-code into the folder, plate-1.gcode and on, as prusa-slicer wrote it but for
// the date in its first line, so that the same folder gives the same bytes; their names.
std::vector<std::string> placePlates(const Folder& temp, const std::vector<Plate>& plates,
                                     const PlaceFile& place) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < plates.size(); ++k) {
        std::string g = temp.read(plates[k].gcode, kMaxStl).value_or("");
        // "; generated by PrusaSlicer 2.5.0 on 2026-12-22 at 05:02:44 UTC"
        const std::size_t eol = g.find('\n');
        const std::size_t on = g.rfind(" on ", eol);
        if (eol == std::string::npos || !g.starts_with("; generated by ") ||
            on == std::string::npos) {
            throw ToolError("slicing a plate of hubs: prusa-slicer's G-code is not one");
        }
        g.erase(on, eol - on);
        names.push_back(plateFile(k));
        place(names.back(), g);
    }
    return names;
}

// Days, for a long print.
std::string days(double seconds) {
    return fmt::format("{:.2f}", seconds / 86400);
}

// What every print of the plates takes: s, cm^3 and g.
struct PlateSums {
    double seconds = 0, filament = 0, mass = 0;
};

// The plates' rows of print-list.csv and print-list.js: each distinct plate, what is on it,
// how often to print it, and one print's figures; returns their sum.
PlateSums listPlates(const std::vector<ProjectPart>& parts, const std::vector<PrintFacts>& facts,
                     const std::vector<Plate>& plates, const RenderOptions& options,
                     const std::string& profile, std::string& list, nlohmann::json& js) {
    const double density = filamentDensity(options.filament);
    const std::vector<std::string> names = partNames(parts);
    PlateSums sum;
    const std::string bed = fmt::format("{:g} x {:g}", options.bedWidth, options.bedDepth);
    for (std::size_t k = 0; k < plates.size(); ++k) {
        const Plate& pl = plates[k];
        double solid = 0;
        int hubs = 0;
        for (const PlateItem& i : pl.items) {
            solid += i.copies * facts[i.part].volume / 1000;
            hubs += i.copies;
        }
        const double grams = density * pl.filament / 1000;
        const std::string name = plateName(pl, names);
        list += fmt::format("{},plate,{},{},{:.2f},{:.1f},{},{:.0f},{:.2f},,sliced,{},{},{}\n",
                            plateFile(k), name, pl.times, solid, grams, clock(pl.seconds),
                            pl.seconds, pl.filament / 1000, bed, days(pl.seconds), profile);
        js["plates"].push_back({{"plate", k + 1},
                                {"gcode", plateFile(k)},
                                {"hubs", name},
                                {"count", hubs},
                                {"times", pl.times},
                                {"volume_cm3", solid},
                                {"mass_g", grams},
                                {"filament_cm3", pl.filament / 1000},
                                {"print_time", clock(pl.seconds)},
                                {"print_s", std::round(pl.seconds)}});
        sum.seconds += pl.times * pl.seconds;
        sum.filament += pl.times * pl.filament / 1000;
        sum.mass += pl.times * grams;
    }
    return sum;
}

// print-list.csv, and the same for the report page, print-list.js, which it reads as a script
// beside it (file:// pages cannot read a CSV): what each part takes to print, the plates
// (sliced: the hubs arranged on full beds), and the hubs' total, on one printer and on
// --printers. Only what fits the bed; the rest named once.
PrintTotals writePrintList(const std::vector<ProjectPart>& parts,
                           const std::vector<PrintFacts>& facts, const std::vector<Plate>& plates,
                           const RenderOptions& options, const PlaceFile& place,
                           std::ostream& progress) {
    const double density = filamentDensity(options.filament);
    std::string list = fmt::format("stl,kind,name,count,volume_cm3,{}_g,print_time,print_s,"
                                   "filament_cm3,print_matrix,mass_from,size_mm,days,profile\n",
                                   options.filament);
    // A preset's name may hold a comma or a quote: the cell quoted then.
    const std::string profile = csvField(csvText(options.profileName()));
    nlohmann::json js{{"filament", options.filament},
                      {"profile", options.profileName()},
                      {"parts", nlohmann::json::object()},
                      {"bed", {options.bedWidth, options.bedDepth, options.bedHeight}},
                      {"tooBig", nlohmann::json::array()}};
    double count = 0, volume = 0, mass = 0, seconds = 0, filament = 0;
    std::string tooBig;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const ProjectPart& p = parts[i];
        const PrintFacts& f = facts[i];
        const std::string size =
            fmt::format("{:.0f} x {:.0f} x {:.0f}", f.size.x, f.size.y, f.size.z);
        if (!fitsBed(f, options)) {
            js["tooBig"].push_back({{"stl", p.stl}, {"kind", p.kind}, {"size_mm", size}});
            tooBig += (tooBig.empty() ? "" : ", ") + p.stl + " (" + size + " mm)";
            continue;
        }
        const double n = static_cast<double>(p.count);
        // The filament the slicer lays down when sliced, else as estimateFilament reckons
        // it for the same profile (issue 22: the column says which).
        const double used = f.filament >= 0 ? f.filament : f.estimate;
        const double grams = density * used / 1000;
        const char* from = f.filament >= 0 ? "sliced" : "estimate";
        list += fmt::format("{},{},{},{},{:.2f},{:.1f},{},{},{},{},{},{},,{}\n", csvText(p.stl),
                            csvText(p.kind), csvText(p.name), p.count, f.volume / 1000, grams,
                            f.seconds >= 0 ? clock(f.seconds) : "",
                            f.seconds >= 0 ? fmt::format("{:.0f}", f.seconds) : "",
                            fmt::format("{:.2f}", used / 1000), f.matrix, from, size, profile);
        nlohmann::json row{{"volume_cm3", f.volume / 1000},
                           {"mass_g", grams},
                           {"mass_from", from},
                           {"size_mm", size},
                           {"filament_cm3", used / 1000}};
        if (f.seconds >= 0) {
            row["print_time"] = clock(f.seconds);
            row["print_s"] = std::round(f.seconds);
        }
        js["parts"][p.stl] = row;
        if (p.kind != "hub") {
            continue; // the total is what the printer does: the hubs
        }
        count += n;
        volume += n * f.volume / 1000;
        mass += n * grams;
        filament += n * used / 1000;
        if (f.seconds >= 0) {
            seconds += n * f.seconds;
        }
    }
    // The plates, when sliced: what the printer does, so the total is theirs.
    js["plates"] = nlohmann::json::array();
    if (!plates.empty()) {
        const PlateSums onPlates = listPlates(parts, facts, plates, options, profile, list, js);
        seconds = onPlates.seconds;
        filament = onPlates.filament;
        mass = onPlates.mass;
    }
    list += fmt::format("total,,,{:.0f},{:.2f},{:.1f},{},{},{:.2f},,{},,{},{}\n", count, volume,
                        mass, options.slice ? clock(seconds) : "",
                        options.slice ? fmt::format("{:.0f}", seconds) : "", filament,
                        options.slice ? "sliced" : "estimate", options.slice ? days(seconds) : "",
                        profile);
    const double onPrinters = printersTime(plates, options.printers);
    if (!plates.empty()) {
        list += fmt::format("printers,,on {} printer(s),{},,,{},{:.0f},,,sliced,,{},{}\n",
                            options.printers, options.printers, clock(onPrinters), onPrinters,
                            days(onPrinters), profile);
    }
    if (!tooBig.empty()) {
        progress << fmt::format("too big for the {:.0f} x {:.0f} x {:.0f} mm bed (--bed), so not "
                                "in print-list.csv; models to look at: {}\n",
                                options.bedWidth, options.bedDepth, options.bedHeight, tooBig)
                 << std::flush;
    }
    place("print-list.csv", list);
    js["total"] = {{"count", count},
                   {"volume_cm3", volume},
                   {"mass_g", mass},
                   {"filament_cm3", filament},
                   {"mass_from", options.slice ? "sliced" : "estimate"}};
    if (options.slice) {
        js["total"]["print_time"] = clock(seconds);
        js["total"]["print_s"] = std::round(seconds);
        js["total"]["days"] = seconds / 86400;
    }
    if (!plates.empty()) {
        js["printers"] = {{"printers", options.printers},
                          {"print_time", clock(onPrinters)},
                          {"print_s", std::round(onPrinters)},
                          {"days", onPrinters / 86400}};
    }
    const std::string script = "window.geodomePrintList = " + js.dump() + ";\n";
    place("print-list.js", script);
    return {filament, mass, options.slice, options.filament, js["tooBig"].size(), {}};
}

constexpr std::size_t kMostEntries = 100000; // in a folder openscad reads from, all told
constexpr int kDeepest = 32;

// Walks the folder open as fd (shown as `shown`), refusing the first entry a render could
// hang on or read without end; counts entries into `seen`.
void walkForHangs(int fd, const std::string& shown, int level, std::size_t& seen) {
    const std::optional<std::vector<std::string>> names = entryNames(fd);
    if (!names) {
        throw Error(ErrorCode::InvalidInput, shown + " cannot be read: " + std::strerror(errno));
    }
    auto refuse = [&](const std::string& n, const std::string& why) {
        throw Error(ErrorCode::InvalidInput,
                    shown + "/" + n + " " + why +
                        "; openscad reads the whole folder, and would wait on it or read it "
                        "without end: remove it, or render a copy of the folder");
    };
    for (const std::string& n : *names) {
        if (++seen > kMostEntries) {
            throw Error(ErrorCode::InvalidInput,
                        shown + " holds more than 100000 files and folders, which is no build "
                                "folder: render a folder that holds the build alone");
        }
        struct stat st;
        if (::fstatat(fd, n.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
            continue; // gone meanwhile
        }
        if (S_ISLNK(st.st_mode)) {
            char target[4096];
            const ssize_t len = ::readlinkat(fd, n.c_str(), target, sizeof target - 1);
            const std::string to(target, len > 0 ? static_cast<std::size_t>(len) : 0);
            struct stat at;
            const bool followed = ::fstatat(fd, n.c_str(), &at, 0) == 0;
            if (to.starts_with("/dev") || to.starts_with("/proc") || to.starts_with("/sys") ||
                (followed && !S_ISREG(at.st_mode) && !S_ISDIR(at.st_mode))) {
                refuse(n, "is a link to " + to + ", which is not a plain file");
            }
        } else if (S_ISDIR(st.st_mode)) {
            if (level >= kDeepest) {
                refuse(n, "is a folder 32 deep");
            }
            const int sub =
                ::openat(fd, n.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            if (sub >= 0) {
                try {
                    walkForHangs(sub, shown + "/" + n, level + 1, seen);
                } catch (...) {
                    ::close(sub);
                    throw;
                }
                ::close(sub);
            }
        } else if (!S_ISREG(st.st_mode)) {
            refuse(n, S_ISFIFO(st.st_mode)   ? "is a FIFO"
                      : S_ISSOCK(st.st_mode) ? "is a socket"
                                             : "is a device");
        }
    }
}

} // namespace

void checkNothingToHang(const Folder& dir) {
    std::size_t seen = 0;
    walkForHangs(dir.fd(), dir.path(), 0, seen);
}

PrintTotals renderParts(const Folder& dir, const std::vector<ProjectPart>& parts,
                        const RenderOptions& options, std::ostream& progress,
                        const PlaceFile& placeFile) {
    const std::string openscad = findOpenscad(options.openscad);
    const std::string slicer = options.slice ? findSlicer() : std::string();
    const Sandbox sandbox = findSandbox(options.sandbox);
    checkPartFiles(dir, parts);
    checkNothingToHang(dir);
    const PlaceFile place =
        placeFile ? placeFile : [&](const std::string& name, const std::string& bytes) {
            dir.write(name, bytes);
        };
    const int jobs = std::min(
        kMaxChildren, options.jobs > 0
                          ? options.jobs
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
    const InterruptGuard guard;
    const Folder::TempFolder temp = dir.makeTemp(".geodome-render-");
    checkSandbox(sandbox, dir.fd(), temp.fd());
    const auto begin = Clock::now();
    std::map<pid_t, Running> running;
    std::vector<PrintFacts> facts(parts.size());
    std::size_t next = 0, done = 0;
    auto stopAll = [&](int sig) { stopRenders(running, sig); };
    // A render that failed on a full disk is the disk's fault, not the part's.
    auto failed = [&](const std::string& what) {
        if (temp.freeBytes() < (std::size_t{1} << 20)) {
            throw OutputError("cannot write the STLs into " + dir.path() + ": the disk is full");
        }
        throw ToolError(what);
    };
    while (done < parts.size()) {
        if (const int sig = pendingSignal()) {
            stopAll(childSignal(sig));
            throw Interrupted(sig);
        }
        while (next < parts.size() && static_cast<int>(running.size()) < jobs) {
            const ProjectPart& part = parts[next];
            const std::string stem = fs::path(part.stl).stem().string();
            Running r{next, 0, stem + ".stl", openLog(temp.folder(), stem + ".log"), Clock::now()};
            r.pid =
                spawnChild(sandbox, openscad,
                           {"--export-format", "binstl", "-o", childOutput(sandbox) + "/" + r.stl,
                            childInput(sandbox) + "/" + part.scad},
                           dir.fd(), temp.fd(), r.log);
            if (r.pid < 0) {
                ::close(r.log);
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
        const std::string why =
            judge(status, r, temp.folder(), stl, options.printProfile(), facts[r.part]);
        if (!why.empty()) {
            stopAll(SIGTERM);
            if (const int sig = pendingSignal()) {
                throw Interrupted(sig); // openscad died of the signal we forwarded
            }
            failed("rendering " + part.scad + " failed: " + why);
        }
        temp.folder().remove(r.stl);
        try {
            place(part.stl, stl);
        } catch (const OutputError&) {
            stopAll(SIGTERM);
            throw;
        }
        ++done;
        const double took = std::chrono::duration<double>(Clock::now() - r.start).count();
        progress << fmt::format("[{}/{}] {} rendered in {:.1f} s ({:.1f} s elapsed)\n", done,
                                parts.size(), part.stl, took,
                                std::chrono::duration<double>(Clock::now() - begin).count())
                 << std::flush;
    }
    std::vector<Plate> plates;
    std::vector<std::string> plateFiles;
    if (options.slice) {
        plates = sliceHubs(sandbox, slicer, dir, parts, temp.folder(), options, facts, progress);
        plateFiles = placePlates(temp.folder(), plates, place);
    }
    PrintTotals totals = writePrintList(parts, facts, plates, options, place, progress);
    totals.plateFiles = std::move(plateFiles);
    return totals;
}

} // namespace geodome::cli
