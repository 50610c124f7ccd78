// A build folder is shared: a maker downloads someone's dome and renders it. Whatever the
// folder holds, geodome reads and writes only plain files inside it (issue 15).
#include "cli_harness.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace geodome::test;

namespace {

// coreutils' SHA-256 of a file: a second opinion on the manifest's hashes.
std::string sha256sumOf(const fs::path& file) {
    const fs::path out = scratch() / "sha256sum.out";
    const std::string cmd = "sha256sum '" + file.string() + "' > " + out.string();
    REQUIRE(std::system(cmd.c_str()) == 0);
    return slurp(out).substr(0, 64);
}

// A small real build folder, made once; each case copies it.
fs::path builtFolder() {
    static const fs::path dir = [] {
        const fs::path d = scratch() / "gd20";
        const Run r = runGeodome("build gd 2 0 --cut 1/2 --radius 1m -o " + d.string());
        REQUIRE(r.code == 0);
        return d;
    }();
    return dir;
}

// Inside a fresh sandbox: a copy of the build folder as "dome", a victim file and a victim
// .scad beside it. Renders the folder with this parts.csv (after setUp), and checks that it
// is refused with exit 2 and one line naming the row, before any render, and that nothing
// in the sandbox changed but what setUp made.
void checkRefused(const std::string& label, const std::string& partsCsv,
                  const std::string& mentions,
                  const std::function<void(const fs::path&)>& setUp = {}) {
    const fs::path box = scratch() / ("box-" + label);
    fs::remove_all(box);
    fs::create_directories(box);
    fs::copy(builtFolder(), box / "dome", fs::copy_options::recursive);
    writeFile(box / "victim.txt", "keep me\n");
    writeFile(box / "outside.scad", "cube(1);\n");
    writeFile(box / "dome" / "parts.csv", partsCsv);
    if (setUp) {
        setUp(box);
    }
    const auto before = snapshot(box);
    const Run r = runGeodome("render " + (box / "dome").string());
    INFO(label << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(mentions) != std::string::npos);
    CHECK(r.out.empty()); // no render started
    CHECK(snapshot(box) == before);
}

const std::string kHeader = "scad,stl,kind,name,count\n";

} // namespace

TEST_CASE("render refuses every name that is not a plain file in the folder") {
    // The crafted folder: a path through a subfolder up and out.
    checkRefused("crafted", kHeader + "x/../../outside.scad,x/../../victim.txt,hub,H1,5\n",
                 "row 2: 'x/../../outside.scad' is a path", [](const fs::path& box) {
                     fs::create_directories(box / "dome" / "x");
                     fs::create_directories(box / "dome" / ".x");
                 });
    checkRefused("dotdot", kHeader + "hub_H1.scad,../x.stl,hub,H1,5\n", "row 2: '../x.stl'");
    checkRefused("absolute",
                 kHeader + "hub_H1.scad," + (scratch() / "abs.stl").string() + ",hub,H1,5\n",
                 "is a path");
    checkRefused("absolute-scad", kHeader + "/etc/hostname.scad,hub_H1.stl,hub,H1,5\n",
                 "is a path");
    checkRefused("backslash", kHeader + "hub_H1.scad,..\\x.stl,hub,H1,5\n", "is a path");
    // A newline in a name splits the row: the first half has too few fields.
    checkRefused("newline", kHeader + "hub_H1.scad,hub\nH1.stl,hub,H1,5\n", "row 2: has 2 fields");
    checkRefused("control", kHeader + "hub_H1.scad,hub\tH1.stl,hub,H1,5\n", "control character");
    checkRefused("wrong-extension", kHeader + "hub_H1.scad,hub_H1.txt,hub,H1,5\n",
                 "does not end in .stl");
    checkRefused("hidden", kHeader + "hub_H1.scad,.hub_H1.stl,hub,H1,5\n", "starts with '.'");
    checkRefused("twice",
                 kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,5\nhub_H2.scad,hub_H1.stl,hub,H2,5\n",
                 "row 3: 'hub_H1.stl' is named twice");
    checkRefused("count", kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,many\n", "count must be");
    checkRefused("header", "stl,scad\nhub_H1.stl,hub_H1.scad\n", "row 1: the header");
    // A later bad row stops the render before the good first row starts.
    checkRefused("later",
                 kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,5\nhub_H2.scad,../y.stl,hub,H2,5\n",
                 "row 3: '../y.stl'");
}

TEST_CASE("render never follows a symbolic link out of the folder") {
    const std::string row = kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,5\n";
    checkRefused("stl-link", row, "row 2: hub_H1.stl in", [](const fs::path& box) {
        fs::create_symlink(box / "victim.txt", box / "dome" / "hub_H1.stl");
    });
    checkRefused("scad-link", row, "hub_H1.scad in", [](const fs::path& box) {
        fs::remove(box / "dome" / "hub_H1.scad");
        fs::create_symlink(box / "outside.scad", box / "dome" / "hub_H1.scad");
    });
    checkRefused("print-list-link", row, "print-list.csv", [](const fs::path& box) {
        fs::create_symlink(box / "victim.txt", box / "dome" / "print-list.csv");
    });
    checkRefused("parts-link", row, "parts.csv", [](const fs::path& box) {
        writeFile(box / "parts-real.csv", kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,5\n");
        fs::remove(box / "dome" / "parts.csv");
        fs::create_symlink(box / "parts-real.csv", box / "dome" / "parts.csv");
    });
}

TEST_CASE("a plain parts.csv still renders, and leaves no temporary behind") {
    const fs::path box = scratch() / "box-good";
    fs::remove_all(box);
    fs::create_directories(box);
    fs::copy(builtFolder(), box / "dome", fs::copy_options::recursive);
    writeFile(box / "dome" / "parts.csv", kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,5\r\n");
    const Run r = runGeodome("render " + (box / "dome").string());
    CHECK(r.code == 0);
    CHECK(fs::file_size(box / "dome" / "hub_H1.stl") > 84);
    // One row for the part (its volume from the STL, its PLA mass, its print matrix from
    // openscad's echo) and the hubs' total.
    const std::string list = slurp(box / "dome" / "print-list.csv");
    CHECK(list.starts_with("stl,kind,name,count,volume_cm3,pla_g,print_time,print_s,filament_cm3,"
                           "print_matrix,mass_from,size_mm,days,profile\nhub_H1.stl,hub,H1,5,"));
    CHECK(std::count(list.begin(), list.end(), '\n') == 3);
    CHECK(list.find("\ntotal,,,5,") != std::string::npos);
    for (const auto& e : fs::directory_iterator(box / "dome")) {
        CHECK(e.path().filename().string().front() != '.');
    }
    // The folder's manifest now knows the STL and the print list.
    const auto m = nlohmann::json::parse(slurp(box / "dome" / "geodome.json"));
    std::map<std::string, std::string> hashes;
    for (const auto& f : m["files"]) {
        hashes[f["name"]] = f["sha256"];
    }
    CHECK(hashes["hub_H1.stl"] == sha256sumOf(box / "dome" / "hub_H1.stl"));
    CHECK(hashes["print-list.csv"] == sha256sumOf(box / "dome" / "print-list.csv"));
}

// ---- Rebuilds (issue 10): a manifest, no lost edits, no stale parts ----

namespace {

// The manifest's files against the folder: every file listed is there with that SHA-256,
// as coreutils' sha256sum computes it, and every file in the folder but the manifest is
// listed.
void checkManifestTrue(const fs::path& dir) {
    const auto m = nlohmann::json::parse(slurp(dir / "geodome.json"));
    CHECK(m["schema"] == "geodome.build/1");
    std::set<std::string> listed;
    for (const auto& f : m["files"]) {
        const std::string name = f["name"];
        listed.insert(name);
        CHECK_MESSAGE(sha256sumOf(dir / name) == f["sha256"].get<std::string>(), name);
    }
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name != "geodome.json" && name != ".geodome-replaced") {
            CHECK_MESSAGE(listed.count(name) == 1, name << " is not in the manifest");
        }
    }
}

// The files moved into dir/.geodome-replaced/<stamp>/ by every --force so far, by name.
std::multimap<std::string, std::string> replacedFiles(const fs::path& dir) {
    std::multimap<std::string, std::string> out;
    if (!fs::exists(dir / ".geodome-replaced")) {
        return out;
    }
    for (const auto& stamp : fs::directory_iterator(dir / ".geodome-replaced")) {
        for (const auto& e : fs::directory_iterator(stamp.path())) {
            out.emplace(e.path().filename().string(), slurp(e.path()));
        }
    }
    return out;
}

std::set<std::string> namesIn(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        out.insert(e.path().filename().string());
    }
    return out;
}

const std::string kSmall = "build gd 2 0 --cut 1/2 --radius 250mm --strut-diameter 4mm -o ";
const std::string kLarge = "build gd 3 0 --cut 5/8 --radius 250mm --strut-diameter 4mm -o ";

} // namespace

TEST_CASE("a build writes a manifest of every file with its SHA-256") {
    const fs::path d = scratch() / "manifest";
    fs::remove_all(d);
    REQUIRE(runGeodome(kLarge + d.string()).code == 0);
    checkManifestTrue(d);
    const auto m = nlohmann::json::parse(slurp(d / "geodome.json"));
    CHECK(m["command"] ==
          "geodome build gd 3 0 --radius 250mm --cut 5/8 --strut-diameter 4mm -o " + d.string());
    CHECK(m["options"]["cut"] == "5/8");
    CHECK(m["options"]["clearance"] == "0.3mm"); // a default, recorded too
    CHECK(m["options"]["tabs"] == false);
    // It follows its published schema (python3-jsonschema reads it).
    const fs::path log = scratch() / "build-schema.log";
    const std::string cmd = std::string("/usr/bin/python3 ") + GEODOME_SOURCE_DIR +
                            "/tests/validate_schema.py " + GEODOME_SOURCE_DIR +
                            "/schema/build.schema.json " + (d / "geodome.json").string() + " > " +
                            log.string() + " 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
    CHECK(slurp(log) == "1 valid\n");
    // The same input, the same bytes.
    const fs::path again = scratch() / "manifest-again";
    fs::remove_all(again);
    REQUIRE(runGeodome(kLarge + again.string()).code == 0);
    CHECK(nlohmann::json::parse(slurp(again / "geodome.json"))["files"] == m["files"]);
}

TEST_CASE("a rebuild removes the previous build's files and leaves the maker's alone") {
    const fs::path d = scratch() / "rebuild";
    fs::remove_all(d);
    REQUIRE(runGeodome(kLarge + d.string()).code == 0);
    const auto large = namesIn(d);
    writeFile(d / "notes.txt", "my notes\n");
    const Run r = runGeodome(kSmall + d.string());
    CHECK(r.code == 0);
    CHECK(r.out.find("removed") != std::string::npos);
    CHECK(slurp(d / "notes.txt") == "my notes\n");
    // Exactly what a fresh build of the small dome writes, and the notes.
    const fs::path fresh = scratch() / "rebuild-fresh";
    fs::remove_all(fresh);
    REQUIRE(runGeodome(kSmall + fresh.string()).code == 0);
    auto expected = namesIn(fresh);
    expected.insert("notes.txt");
    CHECK(namesIn(d) == expected);
    CHECK(large.count("hub_H6.scad") == 1); // the large dome had parts the small one has not
    CHECK(namesIn(d).count("hub_H6.scad") == 0);
    fs::remove(d / "notes.txt");
    checkManifestTrue(d);
}

TEST_CASE("a rebuild over an edited file stops before writing anything, unless --force") {
    const fs::path d = scratch() / "edited";
    fs::remove_all(d);
    REQUIRE(runGeodome(kLarge + d.string()).code == 0);
    std::ofstream(d / "hub_H1.scad", std::ios::app) << "// my change\n";
    const auto before = snapshot(d);
    const Run r = runGeodome(kSmall + d.string());
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("hub_H1.scad was changed since geodome wrote it") != std::string::npos);
    CHECK(r.err.find("--force") != std::string::npos);
    CHECK(snapshot(d) == before);
    // Editing a file the rebuild would only remove stops it too.
    const Run forced = runGeodome(kSmall + d.string() + " --force");
    CHECK(forced.code == 0);
    CHECK(slurp(d / "hub_H1.scad").find("my change") == std::string::npos);
    checkManifestTrue(d);
    // The edit is not lost: it was moved aside, and the build said where.
    const auto moved = replacedFiles(d);
    REQUIRE(moved.size() == 1);
    CHECK(moved.begin()->first == "hub_H1.scad");
    CHECK(moved.begin()->second.find("// my change") != std::string::npos);
    CHECK(forced.out.find("moved 1 file(s)") != std::string::npos);
    CHECK(forced.out.find("hub_H1.scad") != std::string::npos);
}

TEST_CASE("into a folder without a manifest, a build overwrites nothing unless --force") {
    const fs::path d = scratch() / "foreign";
    fs::remove_all(d);
    fs::create_directories(d);
    writeFile(d / "cutlist.json", "{\"mine\": true}\n");
    const auto before = snapshot(d);
    const Run r = runGeodome(kSmall + d.string());
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("cutlist.json is not from an earlier geodome build") != std::string::npos);
    CHECK(snapshot(d) == before);
    // Unrelated files: the build goes ahead beside them.
    fs::remove(d / "cutlist.json");
    writeFile(d / "photo.jpg", "jpeg");
    CHECK(runGeodome(kSmall + d.string()).code == 0);
    CHECK(slurp(d / "photo.jpg") == "jpeg");
    // A broken manifest is not trusted.
    writeFile(d / "geodome.json", "{\"schema\": \"something else\"}");
    const Run broken = runGeodome(kSmall + d.string());
    CHECK(broken.code == 2);
    CHECK(broken.err.find("geodome.json is not a geodome build manifest") != std::string::npos);
    // Nor one that lists a path out of the folder.
    writeFile(d / "geodome.json",
              "{\"schema\": \"geodome.build/1\", \"geodome\": \"0\", \"command\": "
              "\"\", \"arguments\": [], \"files\": [{\"name\": \"../photo.jpg\", "
              "\"sha256\": \"" +
                  std::string(64, '0') + "\"}]}");
    const Run escape = runGeodome(kSmall + d.string());
    CHECK(escape.code == 2);
    CHECK(escape.err.find("is a path") != std::string::npos);
}

TEST_CASE("build --from rebuilds a folder from its manifest alone") {
    const fs::path d = scratch() / "from", copy = scratch() / "from-copy";
    fs::remove_all(d);
    fs::remove_all(copy);
    REQUIRE(runGeodome(kLarge + d.string() + " --tabs --sheet 297x210").code == 0);
    const Run r =
        runGeodome("build --from " + (d / "geodome.json").string() + " -o " + copy.string());
    CHECK(r.code == 0);
    auto a = snapshot(d), b = snapshot(copy);
    CHECK(a.size() == b.size());
    a.erase("geodome.json");
    b.erase("geodome.json");
    CHECK(a == b);
    // In place, it is a no-op rebuild.
    CHECK(runGeodome("build --from " + (d / "geodome.json").string()).code == 0);
    checkManifestTrue(d);
    const Run extra = runGeodome("build --from " + (d / "geodome.json").string() + " --radius 3");
    CHECK(extra.code == 2);
    CHECK(extra.err.find("--radius") != std::string::npos);
    const Run none =
        runGeodome("build --from " + (scratch() / "nowhere" / "geodome.json").string());
    CHECK(none.code == 2);
    CHECK(lines(none.err) == 1);
}

// ---- Interrupts (issue 10): no orphaned openscad, no temporaries ----

namespace {

// The processes (not zombies) descended from pid: geodome's sandboxes and their openscad.
std::set<int> descendantsOf(int root) {
    std::map<int, int> parent;
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string pid = e.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) {
            continue;
        }
        const std::string stat = slurp(e.path() / "stat");
        const auto close = stat.rfind(')');
        if (close == std::string::npos || stat.compare(close, 3, ") Z") == 0) {
            continue;
        }
        std::istringstream rest(stat.substr(close + 2));
        std::string state;
        int ppid = 0;
        rest >> state >> ppid;
        parent[std::stoi(pid)] = ppid;
    }
    std::set<int> out;
    for (const auto& [pid, pp] : parent) {
        for (int up = pp; up > 1 && parent.count(up); up = parent[up]) {
            if (up == root) {
                out.insert(pid);
                break;
            }
        }
        if (pp == root) {
            out.insert(pid);
        }
    }
    return out;
}

bool alive(int pid) {
    const std::string stat = slurp(fs::path("/proc") / std::to_string(pid) / "stat");
    return !stat.empty() && stat.find(") Z") == std::string::npos;
}

// Starts `geodome render dir -j 2`, waits until openscad is at work, sends sig, and returns
// geodome's exit code and its stderr; after, no process it started is left.
std::pair<int, std::string> interruptRender(const fs::path& dir, int sig) {
    const fs::path err = scratch() / "interrupt.err";
    std::fflush(nullptr); // or the child flushes our buffered output again
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::freopen("/dev/null", "w", stdout);
        ::freopen(err.c_str(), "w", stderr);
        ::execl(GEODOME_CLI, GEODOME_CLI, "render", dir.c_str(), "-j", "2",
                static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // openscad has started when its log appears in geodome's temporary folder.
    bool started = false;
    for (int i = 0; i < 400 && !started; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
        for (const auto& e : fs::directory_iterator(dir)) {
            if (e.path().filename().string().rfind(".geodome-render-", 0) == 0 &&
                !fs::is_empty(e.path())) {
                started = true;
            }
        }
    }
    CHECK(started);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const std::set<int> children = descendantsOf(pid);
    CHECK(children.size() >= 2); // a sandbox and its openscad, at least
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    // The sandboxes' inner processes die with them (a kill from the kernel, so allow it a
    // moment); none may go on rendering.
    for (int child : children) {
        for (int i = 0; i < 100 && alive(child); ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        CHECK_MESSAGE(!alive(child), "process " << child << " outlived geodome");
    }
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

} // namespace

TEST_CASE("an interrupted render stops its openscad children and removes their temporaries") {
    const fs::path d = scratch() / "interrupt";
    fs::remove_all(d);
    // Engraved labels make each hub take seconds to render.
    REQUIRE(runGeodome("build gd 3 0 --cut 5/8 --radius 2m --labels -o " + d.string()).code == 0);
    const auto before = snapshot(d);
    for (const auto& [which, code] :
         {std::pair{SIGTERM, 143}, {SIGINT, 130}, {SIGHUP, 129}, {SIGQUIT, 131}}) {
        const int sig = which;
        const auto [exit, message] = interruptRender(d, sig);
        const std::string err = message;
        INFO("signal " << sig << ": " << err);
        CHECK(exit == code);
        CHECK(lines(err) == 1);
        CHECK(err.find("interrupted by") != std::string::npos);
        for (const auto& e : fs::directory_iterator(d)) {
            const std::string name = e.path().filename().string();
            CHECK_MESSAGE(name.front() != '.', name);
            CHECK_MESSAGE(name.find("partial") == std::string::npos, name);
        }
        // Whatever finished is in place and in the manifest; nothing else changed.
        auto now = snapshot(d);
        for (const auto& [file, bytes] : before) {
            const std::string& name = file;
            if (name != "geodome.json") {
                CHECK_MESSAGE(now[name] == bytes, name);
            }
        }
        checkManifestTrue(d);
    }
}
