// A shared build folder is data (issue 21): it never runs a program, never loses an edit,
// and never makes geodome write outside it, whoever wrote it and whoever writes to it while
// geodome runs. Each case is one of the findings, tried against the real program.
#include "cli_harness.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <doctest/doctest.h>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <tuple>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace geodome::test;

namespace {

const std::string kSmall = "build gd 2 0 --cut 1/2 --radius 250mm --strut-diameter 4mm -o ";
const std::string kLarge = "build gd 3 0 --cut 5/8 --radius 250mm --strut-diameter 4mm -o ";
// The smallest folder that renders: a 1V icosahedron, one hub, one panel, the frame.
const std::string kTiny = "build gd 1 0 --radius 100mm --strut-diameter 2mm -o ";

fs::path fresh(const std::string& name) {
    const fs::path d = scratch() / name;
    fs::remove_all(d);
    return d;
}

// The manifest's files against the folder: each there as a plain file with its hash.
void checkManifestTrue(const fs::path& dir) {
    const auto m = nlohmann::json::parse(slurp(dir / "geodome.json"));
    for (const auto& f : m["files"]) {
        const fs::path p = dir / f["name"].get<std::string>();
        INFO(p);
        CHECK(fs::is_regular_file(fs::symlink_status(p)));
    }
    for (const auto& e : fs::directory_iterator(dir)) {
        CHECK_MESSAGE(!e.is_symlink(), e.path() << " is a link");
    }
}

// The manifest's arguments replaced by args.
void setArguments(const fs::path& dir, const std::vector<std::string>& args) {
    auto m = nlohmann::json::parse(slurp(dir / "geodome.json"));
    m["arguments"] = args;
    writeFile(dir / "geodome.json", m.dump(2) + "\n");
}

// A program started in the background with its output in files; stop() signals it and
// returns its exit code.
struct Background {
    pid_t pid = -1;
    int wait() {
        int status = 0;
        ::waitpid(pid, &status, 0);
        return WIFEXITED(status)     ? WEXITSTATUS(status)
               : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                     : -1;
    }
};

Background start(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err) {
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::freopen(out.c_str(), "w", stdout);
        ::freopen(err.c_str(), "w", stderr);
        std::vector<char*> a;
        for (const std::string& s : argv) {
            a.push_back(const_cast<char*>(s.c_str()));
        }
        a.push_back(nullptr);
        ::execv(a[0], a.data());
        ::_exit(127);
    }
    return {pid};
}

// The swapper (tests/swapper.cpp) on dir, until it is stopped; returns once it watches.
struct Swapper {
    Background process;
    fs::path out;
    long stop() {
        ::kill(process.pid, SIGTERM);
        process.wait();
        return 0;
    }
};

Swapper startSwapper(const fs::path& dir, const std::string& prefix, const fs::path& target) {
    const fs::path out = scratch() / "swapper.out";
    fs::remove(out);
    Swapper s{start({GEODOME_SWAPPER, dir.string(), prefix, target.string(), "600"}, out,
                    scratch() / "swapper.err"),
              out};
    for (int i = 0; i < 400 && slurp(out).find("ready") == std::string::npos; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    REQUIRE(slurp(out).find("ready") != std::string::npos);
    return s;
}

bool anyTemporaryIn(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.starts_with(".geodome-render-") || n.find(".tmp-") != std::string::npos) {
            return true;
        }
    }
    return false;
}

} // namespace

TEST_CASE("build --from takes only the dome's and the parts' options from a manifest") {
    const fs::path d = fresh("from-data"), out = fresh("from-data-out");
    REQUIRE(runGeodome(kSmall + d.string()).code == 0);
    const auto base = nlohmann::json::parse(slurp(d / "geodome.json"))["arguments"]
                          .get<std::vector<std::string>>();
    // A program the manifest names, which would leave a mark if it ran.
    const fs::path evil = scratch() / "evil.sh", mark = scratch() / "evil-ran";
    writeFile(evil, "#!/bin/sh\ntouch " + mark.string() + "\n");
    fs::permissions(evil, fs::perms::owner_all);
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--stl", "--openscad", evil.string()}, "--stl"},
        {{"--openscad", evil.string()}, "--openscad"},
        {{"--force"}, "--force"},
        {{"--from", (d / "geodome.json").string()}, "--from"},
        {{"-o", out.string()}, "-o"},
        {{"--output", out.string()}, "--output"},
        {{"-j", "64"}, "-j"},
        {{"--slice"}, "--slice"},
        {{"--no-sandbox"}, "--no-sandbox"},
        {{"--wait"}, "--wait"},
        {{"--radius", "--stl"}, "--radius"},
        {{"--radius", "2m;touch"}, "--radius"},
        {{"--section", "-o"}, "--section"},
        {{"extra"}, "extra"},
    };
    for (const auto& item : cases) {
        const std::vector<std::string>& extra = item.first;
        const std::string& names = item.second;
        std::vector<std::string> args = base;
        args.insert(args.end(), extra.begin(), extra.end());
        setArguments(d, args);
        const auto before = snapshot(d);
        const Run r = runGeodome("build --from " + (d / "geodome.json").string() + " -o " +
                                 (out / "x").string());
        INFO(extra.front() << ": " << r.err);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find(names) != std::string::npos);
        CHECK(!fs::exists(mark));
        CHECK(!fs::exists(out));
        CHECK(snapshot(d) == before);
    }
    // The attack: --stl and a program path from the manifest, rebuilt in place.
    std::vector<std::string> args = base;
    args.insert(args.end(), {"--stl", "--openscad", evil.string()});
    setArguments(d, args);
    CHECK(runGeodome("build --from " + (d / "geodome.json").string()).code == 2);
    CHECK(!fs::exists(mark));
    // The manifest as geodome wrote it rebuilds, and the user's own where and how join it.
    setArguments(d, base);
    const Run ok = runGeodome("build --from " + (d / "geodome.json").string() + " -o " +
                              out.string() + " --force -j 1");
    CHECK(ok.code == 0);
    CHECK(fs::exists(out / "cutlist.json"));
}

TEST_CASE("a shared manifest cannot carry --force into the maker's folder") {
    // The finding 2: shared/geodome.json says --force; mine/ has an edit.
    const fs::path shared = fresh("shared"), mine = fresh("mine");
    REQUIRE(
        runGeodome("build gd 1 0 --radius 100mm --strut-diameter 2mm -o " + shared.string()).code ==
        0);
    REQUIRE(
        runGeodome("build gd 1 0 --radius 100mm --strut-diameter 2mm -o " + mine.string()).code ==
        0);
    std::ofstream(mine / "hub_H1.scad", std::ios::app) << "// mine\n";
    auto m = nlohmann::json::parse(slurp(shared / "geodome.json"));
    m["arguments"] = {"gd", "1", "0", "--force"};
    writeFile(shared / "geodome.json", m.dump(2));
    const auto before = snapshot(mine);
    const Run r =
        runGeodome("build --from " + (shared / "geodome.json").string() + " -o " + mine.string());
    CHECK(r.code == 2);
    CHECK(r.err.find("--force") != std::string::npos);
    CHECK(snapshot(mine) == before);
}

TEST_CASE("no edit is lost: the refusal names every changed file, --force moves them aside") {
    const fs::path d = fresh("edits");
    REQUIRE(runGeodome(kLarge + d.string()).code == 0);
    std::ofstream(d / "hub_H1.scad", std::ios::app) << "// edit one\n";
    std::ofstream(d / "hub_H6.scad", std::ios::app) << "// edit six\n"; // the small dome has no H6
    writeFile(d / "notes.txt", "mine\n");
    const auto before = snapshot(d);
    const Run refused = runGeodome(kSmall + d.string());
    CHECK(refused.code == 2);
    CHECK(lines(refused.err) == 1);
    CHECK(refused.err.find("hub_H1.scad was changed") != std::string::npos);
    CHECK(refused.err.find("hub_H6.scad was changed") != std::string::npos);
    CHECK(refused.err.find(".geodome-replaced") != std::string::npos);
    CHECK(snapshot(d) == before);
    const Run forced = runGeodome(kSmall + d.string() + " --force");
    CHECK(forced.code == 0);
    CHECK(forced.out.find("moved 2 file(s)") != std::string::npos);
    CHECK(forced.out.find("hub_H1.scad, hub_H6.scad") != std::string::npos);
    std::map<std::string, std::string> moved;
    for (const auto& stamp : fs::directory_iterator(d / ".geodome-replaced")) {
        // Named by the UTC time: 20261216T023154Z.
        const std::string n = stamp.path().filename().string();
        CHECK(n.size() >= 16);
        CHECK(n[8] == 'T');
        CHECK(n[15] == 'Z');
        for (const auto& e : fs::directory_iterator(stamp.path())) {
            moved[e.path().filename().string()] = slurp(e.path());
        }
    }
    CHECK(moved.size() == 2);
    CHECK(moved["hub_H1.scad"].find("// edit one") != std::string::npos);
    CHECK(moved["hub_H6.scad"].find("// edit six") != std::string::npos);
    CHECK(!fs::exists(d / "hub_H6.scad"));
    CHECK(slurp(d / "notes.txt") == "mine\n");
    // A file of the maker's where the build writes goes aside too, with --force.
    writeFile(d / "frame.scad", "// my frame\n");
    fs::remove(d / "geodome.json");
    CHECK(runGeodome(kSmall + d.string()).code == 2);
    const Run again = runGeodome(kSmall + d.string() + " --force");
    CHECK(again.code == 0);
    bool kept = false;
    for (const auto& e : fs::recursive_directory_iterator(d / ".geodome-replaced")) {
        kept = kept || (e.path().filename() == "frame.scad" && slurp(e.path()) == "// my frame\n");
    }
    CHECK(kept);
}

TEST_CASE("a folder swapped under geodome is never written outside (inotify race)") {
    const fs::path victim = scratch() / "race-victim.txt";
    writeFile(victim, "keep me\n");
    long refusedRounds = 0, cleanRounds = 0;
    for (int round = 0; round < 12; ++round) {
        const fs::path d = fresh("race");
        fs::create_directories(d);
        Swapper s = startSwapper(d, ".", victim);
        const Run r = runGeodome(kSmall + d.string());
        s.stop();
        INFO("round " << round << ": " << r.err);
        CHECK(slurp(victim) == "keep me\n");
        CHECK((r.code == 0 || r.code == 4));
        for (const auto& e : fs::directory_iterator(d)) {
            // Nothing the build put there is a link out (the swapper's own, left after the
            // build, start with '.': those are its, not the build's).
            if (e.path().filename().string().front() != '.') {
                CHECK_MESSAGE(!e.is_symlink(), e.path() << " is a link");
            }
        }
        if (r.code == 4) {
            CHECK(lines(r.err) == 1);
            CHECK(r.err.find("while geodome wrote it") != std::string::npos);
            ++refusedRounds;
        } else {
            checkManifestTrue(d);
            ++cleanRounds;
        }
    }
    MESSAGE("race: " << refusedRounds << " builds caught the swap, " << cleanRounds
                     << " finished first");
    CHECK(refusedRounds > 0); // the race was really run
}

TEST_CASE("render's temporary folder swapped for a link: nothing is written outside") {
    const fs::path d = fresh("race-render"), away = fresh("race-away");
    fs::create_directories(away);
    REQUIRE(runGeodome(kTiny + d.string()).code == 0);
    for (int round = 0; round < 3; ++round) {
        Swapper s = startSwapper(d, ".geodome-render-", away);
        const Run r = runGeodome("render " + d.string() + " -j 2");
        s.stop();
        INFO("round " << round << ": " << r.err);
        // The swap usually comes after geodome holds the folder, and the render goes on
        // through its handle; one that comes between making it and opening it is refused.
        CHECK((r.code == 0 || (r.code == 4 && r.err.find("replaced") != std::string::npos)));
        CHECK(fs::is_empty(away));
        if (r.code == 0) {
            CHECK(fs::file_size(d / "hub_H1.stl") > 84);
        }
        CHECK(!fs::is_symlink(d / "hub_H1.stl"));
        // The folder it moved aside was emptied through its handle; the link is the swapper's.
        for (const auto& e : fs::directory_iterator(d)) {
            if (e.is_directory() && !e.is_symlink()) {
                CHECK_MESSAGE(fs::is_empty(e.path()), e.path());
            }
        }
        for (const auto& e : fs::directory_iterator(d)) {
            if (e.path().filename().string().starts_with(".geodome-render-")) {
                fs::remove_all(e.path());
            }
        }
    }
}

TEST_CASE("-o writes a FIFO, a device and a link to standard output in place") {
    const fs::path fifo = scratch() / "out.fifo";
    fs::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    std::string got;
    std::thread reader([&] { got = slurp(fifo); });
    const Run r = runGeodome("export gd 2 0 -f off -o " + fifo.string());
    reader.join();
    CHECK(r.code == 0);
    CHECK(got == runGeodome("export gd 2 0 -f off").out);
    CHECK(got.starts_with("OFF"));
    CHECK(fs::is_fifo(fs::symlink_status(fifo)));
    // A device stays a device.
    CHECK(runGeodome("cutlist gd 2 0 -o /dev/null").code == 0);
    CHECK(fs::is_character_file(fs::symlink_status("/dev/null")));
    // A link to standard output (what /dev/stdout is): the text goes there, the link stays.
    const fs::path link = scratch() / "stdout-link";
    fs::remove(link);
    fs::create_symlink("/proc/self/fd/1", link);
    const Run through = runGeodome("cutlist gd 2 0 -o " + link.string());
    CHECK(through.code == 0);
    CHECK(through.out == runGeodome("cutlist gd 2 0").out);
    CHECK(fs::is_symlink(link));
    // A link to a folder that is not there: said so, in one line.
    const fs::path dangling = scratch() / "dangling";
    fs::remove(dangling);
    fs::create_symlink(scratch() / "not-there", dangling);
    const Run gone = runGeodome(kSmall + dangling.string());
    CHECK(gone.code == 4);
    CHECK(lines(gone.err) == 1);
    CHECK(gone.err.find("is a symbolic link to") != std::string::npos);
    CHECK(gone.err.find("which does not exist") != std::string::npos);
    CHECK(!fs::exists(scratch() / "not-there"));
}

TEST_CASE("one writer at a time: a second one is told who has the folder, or waits") {
    const fs::path d = fresh("locked");
    // Engraved labels make each hub take seconds to render.
    REQUIRE(runGeodome("build gd 3 0 --cut 5/8 --radius 2m --labels -o " + d.string()).code == 0);
    const fs::path out = scratch() / "locked.out", err = scratch() / "locked.err";
    Background first = start({GEODOME_CLI, "render", d.string(), "-j", "1"}, out, err);
    bool busy = false;
    for (int i = 0; i < 400 && !busy; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
        busy = anyTemporaryIn(d);
    }
    REQUIRE(busy);
    const auto before = snapshot(d);
    const Run second = runGeodome(kSmall + d.string());
    CHECK(second.code == 7);
    CHECK(lines(second.err) == 1);
    CHECK(second.err.find("is in use by another geodome (process " + std::to_string(first.pid) +
                          ")") != std::string::npos);
    CHECK(second.err.find("--wait") != std::string::npos);
    const Run third = runGeodome("render " + d.string());
    CHECK(third.code == 7);
    // --wait: the build goes ahead once the render is stopped.
    Background waiting =
        start({GEODOME_CLI, "build", "gd", "2", "0", "--cut", "1/2", "--radius", "250mm",
               "--strut-diameter", "4mm", "-o", d.string(), "--force", "--wait"},
              scratch() / "waiting.out", scratch() / "waiting.err");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    int status = 0;
    CHECK(::waitpid(waiting.pid, &status, WNOHANG) == 0); // still waiting
    ::kill(first.pid, SIGTERM);
    CHECK(first.wait() == 143);
    CHECK(waiting.wait() == 0);
    CHECK(slurp(scratch() / "waiting.out").find("wrote") != std::string::npos);
    (void)before;
}

TEST_CASE("numbers out of range, and the issue's crashes, are one line and exit 2") {
    const fs::path d = fresh("bounds");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"analyze gd 3 0 --cut 5/8 --radius 1e200m --section emt-1 --material steel --load self",
         "--radius must be from 1 mm to 1000 m"},
        {"build gd 3 0 --cut 5/8 --radius 1e6m -o " + d.string(), "--radius must be from"},
        {"build gd 3 0 --cut 5/8 --radius 1e15m -o " + d.string(), "--radius must be from"},
        {"build gd 3 0 --radius 1e-320 -o " + d.string(), "--radius must be from"},
        {"build gd 3 0 --cut 5/8 --radius 3m --riser 1e9m -o " + d.string(),
         "--riser must be from 1 mm to 100 m"},
        {"build gd 3 0 --cut 5/8 --radius 3m --door 1e9m -o " + d.string(), "--door must be from"},
        {"build gd 3 0 --radius 2m --strut-diameter 1e300mm -o " + d.string(),
         "--strut-diameter must be from"},
        {"build gd 3 0 --radius 2m --sheet 100000000x5 -o " + d.string(), "--sheet width must be"},
        {"cutlist gd 3 0 --radius 2m --stock 1e300m", "--stock must be from"},
        {"build gd 3 0 --radius 2m --frame-sides 100000 -o " + d.string(), "--frame-sides"},
    };
    for (const auto& item : cases) {
        const std::string& args = item.first;
        const std::string& says = item.second;
        const Run r = runGeodome(args);
        INFO(args << ": " << r.err);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find(says) != std::string::npos);
        CHECK(!fs::exists(d));
    }
    // A manifest that rebuilds itself is refused, not recursed into.
    const fs::path self = fresh("self");
    REQUIRE(runGeodome(kSmall + self.string()).code == 0);
    setArguments(self, {"--from", (self / "geodome.json").string()});
    const Run loop = runGeodome("build --from " + (self / "geodome.json").string());
    CHECK(loop.code == 2);
    CHECK(lines(loop.err) == 1);
    // A FIFO named parts.csv is refused at once, not read for ever.
    fs::remove(self / "parts.csv");
    REQUIRE(::mkfifo((self / "parts.csv").c_str(), 0600) == 0);
    const auto t0 = std::chrono::steady_clock::now();
    const Run fifo = runGeodome("render " + self.string(), "timeout 60");
    CHECK(fifo.code == 2);
    CHECK(fifo.err.find("parts.csv is not a plain file") != std::string::npos);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20));
}

TEST_CASE("SIGPIPE stops a render like SIGTERM: children stopped, temporaries removed") {
    const fs::path d = fresh("pipe");
    REQUIRE(runGeodome(kSmall + d.string()).code == 0);
    const fs::path code = scratch() / "pipe.code", err = scratch() / "pipe.err";
    // head takes the first progress line and goes; the next line meets a closed pipe.
    const std::string cmd = "bash -c '" + std::string(GEODOME_CLI) + " render " + d.string() +
                            " -j 2 2>" + err.string() +
                            " | head -1 >/dev/null; echo ${PIPESTATUS[0]} >" + code.string() + "'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    CHECK(slurp(code) == "141\n");
    CHECK(lines(slurp(err)) == 1);
    CHECK(slurp(err).find("interrupted by SIGPIPE") != std::string::npos);
    CHECK(slurp(err).find("stopped the renders") != std::string::npos);
    // No openscad goes on to drop an STL into a temporary folder later.
    std::this_thread::sleep_for(std::chrono::seconds(3));
    CHECK(!anyTemporaryIn(d));
}

TEST_CASE("any bytes in a path: a folder whose name is not UTF-8 builds, its manifest stays JSON") {
    const fs::path d = fresh("lat\xe9");
    const Run r = runGeodome(kSmall + "'" + d.string() + "'");
    CHECK(r.code == 0);
    const std::string text = slurp(d / "geodome.json");
    const auto m = nlohmann::json::parse(text, nullptr, false);
    REQUIRE(!m.is_discarded()); // nlohmann refuses JSON that is not UTF-8
    CHECK(m["command"].get<std::string>().find("$'" + scratch().string() + "/lat\\xe9'") !=
          std::string::npos);
    CHECK(runGeodome("build --from '" + (d / "geodome.json").string() + "'").code == 0);
    // A parts.csv name that is not UTF-8 is refused before any render.
    writeFile(d / "parts.csv", "scad,stl,kind,name,count\nhub_H1.scad,hub_\xff\xfe.stl,hub,H1,5\n");
    const Run bad = runGeodome("render '" + d.string() + "'");
    CHECK(bad.code == 2);
    CHECK(bad.err.find("not UTF-8") != std::string::npos);
    CHECK(bad.out.empty());
}

TEST_CASE("a full disk is exit 4 on every command, standard output included") {
    for (const std::string& args :
         {std::string("cutlist gd 3 0 --cut 5/8"), std::string("info gd 3 0 --cut 5/8"),
          std::string("export gd 3 0 -f off"),
          std::string("analyze gd 3 0 --cut 5/8 --section emt-1 --material steel --load self")}) {
        const fs::path err = scratch() / "full.err", code = scratch() / "full.code";
        const std::string cmd = std::string(GEODOME_CLI) + " " + args + " >/dev/full 2>" +
                                err.string() + "; echo $? >" + code.string();
        REQUIRE(std::system(cmd.c_str()) == 0);
        INFO(args << ": " << slurp(err));
        CHECK(slurp(code) == "4\n");
        CHECK(lines(slurp(err)) == 1);
        CHECK(slurp(err).find("cannot write to standard output: the disk is full") !=
              std::string::npos);
    }
    if (::geteuid() != 0) {
        MESSAGE("not root: the full file system cases need a tmpfs of their own, skipped");
        return;
    }
    // A small file system of its own (a mount namespace, gone with the shell): a build that
    // does not fit, then a render into a full one.
    const fs::path log = scratch() / "full.log";
    const std::string script = "set -u; m=$(mktemp -d); mount -t tmpfs -o size=256k tmpfs $m; "
                               "G=" +
                               std::string(GEODOME_CLI) + "; " + "$G " + kLarge +
                               "$m/big 2>/dev/null; echo build=$?; "
                               "umount $m; mount -t tmpfs -o size=4m tmpfs $m; "
                               "$G " +
                               kTiny +
                               "$m/d >/dev/null; "
                               "dd if=/dev/zero of=$m/fill bs=64k 2>/dev/null; "
                               "$G render $m/d -j 1 >/dev/null; echo render=$?; "
                               "ls -a $m/d | grep -c geodome-render; umount $m";
    const std::string cmd = "unshare -m sh -c '" + script + "' > " + log.string() + " 2>&1";
    std::system(cmd.c_str());
    const std::string said = slurp(log);
    INFO(said);
    CHECK(said.find("build=4") != std::string::npos);
    CHECK(said.find("render=4") != std::string::npos);
    CHECK(said.find("\n0\n") != std::string::npos); // no temporary folder left
}

TEST_CASE("openscad runs confined: a .scad cannot read a file outside the folder") {
    const fs::path d = fresh("import"), secret = scratch() / "private.stl";
    REQUIRE(runGeodome(kTiny + d.string()).code == 0);
    // A real solid, so that an unconfined openscad would render it into the folder.
    writeFile(secret, "solid s\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\n"
                      "vertex 1 0 0\nendloop\nendfacet\nendsolid s\n");
    std::ofstream(d / "hub_H1.scad", std::ios::app) << "import(\"" << secret.string() << "\");\n";
    const Run r = runGeodome("render " + d.string());
    CHECK(r.code == 5);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("hub_H1.scad") != std::string::npos);
    CHECK(r.err.find(secret.string()) != std::string::npos);
    CHECK(!anyTemporaryIn(d));
    // --no-sandbox is the maker's own choice for a folder they trust: the import is read.
    const Run open = runGeodome("render " + d.string() + " --no-sandbox");
    CHECK(open.err.find("Can't open import file") == std::string::npos);
    // Without bwrap, rendering refuses in one line that names the way out.
    const fs::path bin = fresh("bin-no-bwrap");
    fs::create_directories(bin);
    fs::create_symlink("/usr/bin/openscad", bin / "openscad");
    const Run none = runGeodome("render " + d.string(), "PATH=" + bin.string());
    CHECK(none.code == 5);
    CHECK(lines(none.err) == 1);
    CHECK(none.err.find("--no-sandbox") != std::string::npos);
}

TEST_CASE("smaller ones: formulas in print-list.csv, a folder named '-', the interrupt line") {
    // A part name that a spreadsheet would run as a formula is written as text.
    const fs::path d = fresh("formula");
    REQUIRE(runGeodome(kTiny + d.string()).code == 0);
    std::string parts = slurp(d / "parts.csv");
    const auto at = parts.find(",hub,H1,");
    REQUIRE(at != std::string::npos);
    parts.replace(at, 8, ",hub,=HYPERLINK(1),");
    writeFile(d / "parts.csv", parts);
    REQUIRE(runGeodome("render " + d.string()).code == 0);
    const std::string list = slurp(d / "print-list.csv");
    CHECK(list.find(",'=HYPERLINK(1),") != std::string::npos);
    CHECK(list.find(",=HYPERLINK") == std::string::npos);
    // A folder called '-' is a folder, not an option to openscad.
    const fs::path box = fresh("dash-box");
    fs::create_directories(box);
    const std::string inBox = "cd " + box.string() + " && ";
    CHECK(runGeodome(kTiny + "-", inBox).code == 0);
    const Run rendered = runGeodome("render -", inBox);
    INFO(rendered.err);
    CHECK(rendered.code == 0);
    CHECK(fs::file_size(box / "-" / "hub_H1.stl") > 84);
}

TEST_CASE("a print bed: the print list holds what fits, and names the rest once with its size") {
    // Issue 22. By hand: the 1V icosahedron of radius 100 mm has edges of 1.05146 x 100 =
    // 105.1 mm, so its panel is a triangle 105 mm wide and 105.1 x sqrt(3)/2 = 91 mm deep.
    const fs::path d = fresh("bed");
    const Run small = runGeodome(kTiny + d.string() + " --stl --bed 60x60x60");
    INFO(small.err);
    REQUIRE(small.code == 0);
    CHECK(small.out.find("too big for the 60 x 60 x 60 mm bed") != std::string::npos);
    CHECK(small.out.find("panel_P1.stl (105 x 91 x 3 mm)") != std::string::npos);
    const std::string list = slurp(d / "print-list.csv");
    CHECK(list.find("panel_P1.stl,") == std::string::npos);
    CHECK(list.find("frame.stl,") == std::string::npos);
    CHECK(list.find("\ntotal,") != std::string::npos);
    // On a bed that holds them all, every part is listed, its filament an estimate.
    const Run big = runGeodome("render " + d.string() + " --bed 300x300x300");
    REQUIRE(big.code == 0);
    CHECK(big.out.find("too big") == std::string::npos);
    const std::string all = slurp(d / "print-list.csv");
    const auto row = all.find("\npanel_P1.stl,panel,P1,20,");
    REQUIRE(row != std::string::npos);
    CHECK(all.find(",estimate,105 x 91 x 3,,generic (no --printer): 0.2 mm layers; 2 "
                   "perimeters; 15% infill; 0.4 mm nozzle; 300 x 300 x 300 mm bed\n") !=
          std::string::npos);
    // By hand: the 3 mm panel's edges are bevelled by half the icosahedron's outside angle,
    // (180 - acos(-sqrt 5 / 3)) / 2 = 20.905 degrees, so its inside face is a triangle
    // 2 sqrt 3 x 3 tan 20.905 = 3.964 mm smaller. It prints outside face up, so its sides
    // face down. Skin: 5 top layers of 0.2 mm over the outside face, 4 under the inside face
    // and the sides' shadow (together the outside face's area); walls: two perimeters of
    // 0.45 - 0.2 (1 - pi/4) = 0.4071 mm round the 3 mm high sides (their mean length); 15%
    // of the rest.
    std::vector<std::string> cells;
    std::stringstream line(all.substr(row + 1, all.find('\n', row + 1) - row - 1));
    for (std::string c; std::getline(line, c, ',');) {
        cells.push_back(c);
    }
    REQUIRE(cells.size() >= 11);
    const double filament = std::stod(cells[8]) * 1000;
    const double outer = 4 / std::sqrt(10 + 2 * std::sqrt(5.0)) * 100, inner = outer - 3.964;
    const double areaOut = std::sqrt(3.0) / 4 * outer * outer,
                 areaIn = std::sqrt(3.0) / 4 * inner * inner;
    const double v = 3 * (areaOut + areaIn + std::sqrt(areaOut * areaIn)) / 3; // a frustum
    const double shell = 1.0 * areaOut + 0.8 * areaOut + 2 * 0.4071 * 3 * 1.5 * (outer + inner);
    CHECK(std::stod(cells[4]) * 1000 == doctest::Approx(v).epsilon(0.002));
    CHECK(filament == doctest::Approx(shell + 0.15 * (v - shell)).epsilon(0.01));
    // --only renders a subset; a name that is no part is refused, naming the parts.
    const Run only = runGeodome("render " + d.string() + " --only panels");
    CHECK(only.code == 0);
    CHECK(only.out.find("[1/1] panel_P1.stl") != std::string::npos);
    const Run none = runGeodome("render " + d.string() + " --only H9");
    CHECK(none.code == 2);
    CHECK(none.err.find("(H1, P1, frame)") != std::string::npos);
    CHECK(runGeodome("render " + d.string() + " --bed 250x210").code == 2);
}

// Issue 35: what an attacker's probe of the landed program still got through, each as it
// was reproduced, and what a user now gets instead.

TEST_CASE("issue 35.1: openscad's log is parsed to the print matrix's shape, never passed on") {
    const fs::path d = fresh("matrix");
    REQUIRE(runGeodome(kTiny + d.string()).code == 0);
    const std::string scad = slurp(d / "hub_H1.scad");
    const auto at = scad.find("hub(\"H1\");");
    REQUIRE(at != std::string::npos);
    // The line: an echo whose text holds the key and a formula. openscad writes it
    // as ECHO: "ECHO: print_matrix = =2+3&\"", which is no print matrix.
    std::string quoted = scad;
    quoted.insert(at, "echo(\"ECHO: print_matrix = =2+3&\\\"\");\n");
    writeFile(d / "hub_H1.scad", quoted);
    const Run r = runGeodome("render " + d.string() + " --only H1 --force");
    INFO(r.err);
    REQUIRE(r.code == 0);
    const std::string list = slurp(d / "print-list.csv");
    CHECK(list.find("=2+3") == std::string::npos);
    // Column 10 of the hub's row: 16 numbers, a rotation's last row 0 0 0 1.
    const auto row = list.find("\nhub_H1.stl,");
    REQUIRE(row != std::string::npos);
    std::vector<std::string> cells;
    std::stringstream line(list.substr(row + 1, list.find('\n', row + 1) - row - 1));
    for (std::string c; std::getline(line, c, ',');) {
        cells.push_back(c);
    }
    REQUIRE(cells.size() >= 10);
    std::stringstream numbers(cells[9]);
    std::vector<double> m;
    for (double v = 0; numbers >> v;) {
        m.push_back(v);
    }
    CHECK(numbers.eof());
    REQUIRE(m.size() == 16);
    CHECK(m[12] == 0);
    CHECK(m[15] == 1);
    // A second print_matrix of its own, or one that is not 16 numbers: the part is refused.
    for (const std::string& echo : {std::string("echo(print_matrix = \"=2+3\");\n"),
                                    std::string("echo(print_matrix = [[1, 2], [3, 4]]);\n")}) {
        std::string edited = scad;
        edited.insert(at, echo);
        // The hub's own echo comes too: a matrix of the wrong shape stands alone without it.
        if (echo.find("[[1, 2]") != std::string::npos) {
            edited.replace(edited.find("hub(\"H1\");"), 10, "cube(1);");
        }
        writeFile(d / "hub_H1.scad", edited);
        const Run bad = runGeodome("render " + d.string() + " --only H1");
        INFO(echo << bad.err);
        CHECK(bad.code == 5);
        CHECK(lines(bad.err) == 1);
        CHECK(bad.err.find("print_matrix") != std::string::npos);
    }
}

TEST_CASE("issue 35.2: render replaces only the files the manifest owns unchanged") {
    const fs::path d = fresh("render-owns");
    REQUIRE(runGeodome(kTiny + d.string() + " --stl").code == 0);
    // parts.csv pointed at the maker's own mine.stl, which the manifest does not list.
    writeFile(d / "mine.stl", "my own model\n");
    std::string parts = slurp(d / "parts.csv");
    parts.replace(parts.find(",hub_H1.stl,"), 12, ",mine.stl,");
    writeFile(d / "parts.csv", parts);
    auto before = snapshot(d);
    Run r = runGeodome("render " + d.string() + " --only H1");
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("mine.stl is not geodome's") != std::string::npos);
    CHECK(r.err.find("--force") != std::string::npos);
    CHECK(snapshot(d) == before);
    // An edited STL and an edited print list: refused, naming both, the folder as it was.
    REQUIRE(runGeodome("build --from " + (d / "geodome.json").string() + " --stl --force").code ==
            0);
    writeFile(d / "panel_P1.stl", "edited\n");
    writeFile(d / "print-list.csv", "my notes\n");
    before = snapshot(d);
    r = runGeodome("render " + d.string());
    CHECK(r.code == 2);
    CHECK(r.err.find("panel_P1.stl was changed since geodome wrote it") != std::string::npos);
    CHECK(r.err.find("print-list.csv was changed") != std::string::npos);
    CHECK(snapshot(d) == before);
    // --force moves them aside, never deletes; the manifest then owns the new files.
    r = runGeodome("render " + d.string() + " --force");
    INFO(r.err);
    REQUIRE(r.code == 0);
    bool kept = false;
    for (const auto& e : fs::recursive_directory_iterator(d / ".geodome-replaced")) {
        kept = kept || (e.path().filename() == "panel_P1.stl" && slurp(e.path()) == "edited\n");
    }
    CHECK(kept);
    checkManifestTrue(d);
    CHECK(runGeodome("render " + d.string()).code == 0); // its own files: replaced freely
    // build --stl over a maker's STL of a part's name is refused before it writes anything.
    const fs::path e = fresh("build-owns");
    fs::create_directories(e);
    writeFile(e / "hub_H1.stl", "mine\n");
    before = snapshot(e);
    r = runGeodome(kTiny + e.string() + " --stl");
    CHECK(r.code == 2);
    CHECK(r.err.find("hub_H1.stl is not geodome's") != std::string::npos);
    CHECK(snapshot(e) == before);
}

TEST_CASE("issue 35.3: a trailing slash or /. does not take a symbolic link to a folder") {
    const fs::path real = fresh("slash-real"), link = fresh("slash-link");
    REQUIRE(runGeodome(kTiny + real.string()).code == 0);
    fs::create_directory_symlink(real, link);
    const auto before = snapshot(real);
    for (const std::string& args :
         {kTiny + link.string() + "/", kTiny + link.string() + "/./", kTiny + link.string() + "/.",
          "render " + link.string() + "/", "build --from " + link.string() + "/./geodome.json",
          "info gd 1 0 --csv " + link.string() + "/"}) {
        const Run r = runGeodome(args);
        INFO(args << ": " << r.err);
        CHECK(r.code != 0);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("symbolic link") != std::string::npos);
        CHECK(snapshot(real) == before);
    }
    // A folder of its own, with the slash a shell adds: as before.
    const fs::path plain = fresh("slash-plain");
    CHECK(runGeodome(kTiny + plain.string() + "/").code == 0);
    CHECK(runGeodome("render " + plain.string() + "/").code == 0);
}

TEST_CASE("issue 35.4: info --csv writes through the folder's owner: lock, edits kept, manifest") {
    const fs::path d = fresh("info-csv");
    REQUIRE(runGeodome(kLarge + d.string()).code == 0);
    const std::string info = "info gd 3 0 --cut 5/8 --radius 250mm --strut-diameter 4mm --csv ";
    // The build's own CSVs are replaced freely, and the manifest stays true.
    REQUIRE(runGeodome(info + d.string()).code == 0);
    checkManifestTrue(d);
    CHECK(runGeodome(kLarge + d.string()).code == 0); // none of them "changed"
    // An edited footing.csv and the maker's own struts.csv are refused, named, kept.
    writeFile(d / "footing.csv", slurp(d / "footing.csv") + "my note\n");
    auto before = snapshot(d);
    Run r = runGeodome(info + d.string());
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("footing.csv was changed since geodome wrote it") != std::string::npos);
    CHECK(snapshot(d) == before);
    r = runGeodome(info + d.string() + " --force");
    CHECK(r.code == 0);
    CHECK(r.out.find("moved the files in the way into") != std::string::npos);
    checkManifestTrue(d);
    const fs::path own = fresh("info-own");
    fs::create_directories(own);
    writeFile(own / "struts.csv", "mine\n");
    before = snapshot(own);
    r = runGeodome(info + own.string());
    CHECK(r.code == 2);
    CHECK(r.err.find("struts.csv is not geodome's") != std::string::npos);
    CHECK(snapshot(own) == before);
    // A folder of its own: a manifest of its own, so a second run knows its files; build
    // --from refuses that manifest (it holds no build).
    const fs::path fresh1 = fresh("info-fresh");
    REQUIRE(runGeodome(info + fresh1.string()).code == 0);
    CHECK(runGeodome("info gd 2 0 --csv " + fresh1.string()).code == 0);
    const Run from = runGeodome("build --from " + (fresh1 / "geodome.json").string());
    CHECK(from.code == 2);
    // While a build holds the folder, info --csv is told so (exit 7), and waits with --wait.
    const fs::path busy = fresh("info-busy");
    REQUIRE(runGeodome("build gd 3 0 --cut 5/8 --radius 2m --labels -o " + busy.string()).code ==
            0);
    Background render = start({GEODOME_CLI, "render", busy.string(), "-j", "1"},
                              scratch() / "info-busy.out", scratch() / "info-busy.err");
    bool started = false;
    for (int i = 0; i < 400 && !started; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
        started = anyTemporaryIn(busy);
    }
    REQUIRE(started);
    r = runGeodome("info gd 3 0 --cut 5/8 --radius 2m --csv " + busy.string());
    CHECK(r.code == 7);
    CHECK(r.err.find("is in use by another geodome") != std::string::npos);
    ::kill(render.pid, SIGTERM);
    render.wait();
}

TEST_CASE("issue 35.5: --prices is read bounded, plain files only, prices in a stated range") {
    const fs::path p = scratch() / "prices-sparse.csv";
    { std::ofstream out(p); }
    fs::resize_file(p, std::uintmax_t{3} << 30); // 3 GB, sparse: no disk is used
    const fs::path fifo = scratch() / "prices.fifo";
    fs::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const fs::path huge = scratch() / "prices-huge.csv";
    writeFile(huge, "strut,1e308\n");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {p.string(), "over the 1 MiB geodome reads"},
        {"/dev/zero", "is not a plain file"},
        {fifo.string(), "is not a plain file"},
        {scratch().string(), "is a folder"},
        {huge.string(), "a price from 0 to 1000000"},
        {(scratch() / "no-such.csv").string(), "cannot be opened"},
    };
    for (const auto& item : cases) {
        const std::string file = item.first, says = item.second; // clang 14: INFO takes no binding
        for (const std::string& command :
             {std::string("info gd 2 0 --prices "),
              "build gd 2 0 -o " + (scratch() / "prices-out").string() + " --prices "}) {
            const auto t0 = std::chrono::steady_clock::now();
            const Run r = runGeodome(command + file, "timeout 60");
            INFO(command << file << ": " << r.err);
            CHECK(r.code == 2);
            CHECK(lines(r.err) == 1);
            CHECK(r.err.find(says) != std::string::npos);
            CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
            CHECK(!fs::exists(scratch() / "prices-out"));
        }
    }
    fs::remove(p);
}

TEST_CASE("issue 35.6: work has bounds: refused up front, naming the limit") {
    const std::vector<std::tuple<std::string, int, std::string>> cases = {
        {"fit gd 20 0 --cut 1/2 --hub-style plate --stock 1000m --radius 1mm..1000m", 3,
         "too many to search"},
        {"cutlist gd 2000 0", 3, "limit of T = 250000"},
        {"info gd 600 0", 3, "limit of T = 250000"},
        {"build gd 101 0 -o " + (scratch() / "bounds-out").string(), 3, "limit of T = 10000"},
        {"analyze gd 201 0 --section emt-1 --material steel --load self", 3, "limit of T = 40000"},
        {"info gd 201 0 --section emt-1 --material steel --load self", 3, "limit of T = 40000"},
    };
    for (const auto& item : cases) {
        const std::string args = std::get<0>(item), says = std::get<2>(item);
        const int code = std::get<1>(item);
        const auto t0 = std::chrono::steady_clock::now();
        const Run r = runGeodome(args, "timeout 120");
        INFO(args << ": " << r.err);
        CHECK(r.code == code);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find(says) != std::string::npos);
        CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
    }
    CHECK(!fs::exists(scratch() / "bounds-out"));
    // The mesh alone is not held to a build's limit (export goes to the core's).
    CHECK(runGeodome("export gd 101 0 -f off -o " + (scratch() / "big.off").string()).code == 0);
    fs::remove(scratch() / "big.off");
    // fit's usual work is untouched: the 3V 5/8 dome's radius for 10 ft sticks.
    const Run fit = runGeodome("fit gd 3 0 --cut 5/8 --stock 10ft --radius 7ft..9ft");
    INFO(fit.err);
    CHECK(fit.code == 0);
}

TEST_CASE("issue 35.7: control characters from a file or a child reach the terminal escaped") {
    const fs::path d = fresh("escapes");
    REQUIRE(runGeodome(kTiny + d.string()).code == 0);
    std::string scad = slurp(d / "hub_H1.scad");
    scad.insert(scad.find("hub(\"H1\");"),
                "echo(\"ERROR: \\x1b[2J\\x1b]0;title\\x07 \\u202e\");\n");
    writeFile(d / "hub_H1.scad", scad);
    const Run r = runGeodome("render " + d.string() + " --only H1");
    INFO(r.err);
    CHECK(r.code == 5);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find('\x1b') == std::string::npos);
    CHECK(r.err.find('\x07') == std::string::npos);
    CHECK(r.err.find("\xe2\x80\xae") == std::string::npos); // U+202E
    CHECK(r.err.find("\\x1b[2J\\x1b]0;title\\x07") != std::string::npos);
    CHECK(r.err.find("\\u{202e}") != std::string::npos);
    const fs::path prices = scratch() / "escape-prices.csv";
    writeFile(prices, "strut\x1b[31m,x\n");
    const Run p = runGeodome("info gd 2 0 --prices " + prices.string());
    CHECK(p.code == 2);
    CHECK(p.err.find('\x1b') == std::string::npos);
    CHECK(p.err.find("strut\\x1b[31m") != std::string::npos);
}

TEST_CASE("issue 35.8: every hub style's folder rebuilds from its own manifest, byte for byte") {
    const std::vector<std::string> styles = {
        "build gd 2 0 --cut 1/2 --radius 1m --strut-diameter 10mm",
        "build gd 2 0 --cut 1/2 --radius 1m --hub-style plate --hub-offset 35mm --bolt-hole 6mm",
        "build gd 2 0 --cut 1/2 --radius 1.5m --hub-style flat-plate --strut-section rect:38x64 "
        "--plate-thickness 10mm --screw 4mm --sheet 1200x1200",
        "build gd 2 0 --cut 1/2 --radius 1.5m --hub-style flat-plate --strut-diameter 21.3mm "
        "--plate-thickness 8mm --sheet 1200x1200",
    };
    for (std::size_t i = 0; i < styles.size(); ++i) {
        const fs::path d = fresh("style-" + std::to_string(i)),
                       again = fresh("style-again-" + std::to_string(i));
        const Run first = runGeodome(styles[i] + " -o " + d.string());
        INFO(styles[i] << ": " << first.err);
        REQUIRE(first.code == 0);
        const Run rebuilt =
            runGeodome("build --from " + (d / "geodome.json").string() + " -o " + again.string());
        INFO(rebuilt.err);
        REQUIRE(rebuilt.code == 0);
        auto a = snapshot(d), b = snapshot(again);
        CHECK(a.size() == b.size());
        for (const auto& entry : a) {
            const std::string name = entry.first;
            if (name.find("geodome.json") == std::string::npos) { // it names its -o folder
                INFO(name);
                CHECK(b[name] == entry.second);
            }
        }
        const auto ma = nlohmann::json::parse(slurp(d / "geodome.json")),
                   mb = nlohmann::json::parse(slurp(again / "geodome.json"));
        CHECK(ma["arguments"] == mb["arguments"]);
        CHECK(ma["files"] == mb["files"]);
    }
}

TEST_CASE("issue 35.9: leftovers of a killed geodome are swept; hidden names refused; FIFOs") {
    const fs::path d = fresh("leftovers");
    REQUIRE(runGeodome(kSmall + d.string()).code == 0);
    // What kill -9 leaves: a temporary of a process that is gone (no pid is that large), in
    // today's names and the older ones, and a render folder with an STL half written.
    writeFile(d / ".hub_H1.scad.tmp-4194399-0123456789ab", "half");
    writeFile(d / ".panel_P1.scad.tmp-0123456789ab", "half");
    fs::create_directories(d / ".geodome-render-4194399-0123456789ab");
    writeFile(d / ".geodome-render-4194399-0123456789ab" / "hub_H1.stl", "half");
    fs::create_directories(d / ".geodome-render-ba9876543210");
    // A live process's temporary (this test's own pid) is another writer's: left alone.
    const std::string live = ".x.stl.tmp-" + std::to_string(::getpid()) + "-0123456789ab";
    writeFile(d / live, "busy");
    REQUIRE(runGeodome(kSmall + d.string()).code == 0);
    std::set<std::string> hidden;
    for (const auto& e : fs::directory_iterator(d)) {
        if (e.path().filename().string().front() == '.') {
            hidden.insert(e.path().filename().string());
        }
    }
    CHECK(hidden == std::set<std::string>{live});
    fs::remove(d / live);
    // kill -9 at any moment of a build: the next build of another dome finds only geodome's
    // own files (none "changed"), and no temporary stays.
    const fs::path k = fresh("killed");
    REQUIRE(runGeodome(kSmall + k.string()).code == 0);
    for (int delay : {20, 60, 120, 200, 300, 450}) {
        Background b = start({GEODOME_CLI, "build", "gd", "3", "0", "--cut", "5/8", "--radius",
                              "250mm", "--strut-diameter", "4mm", "-o", k.string()},
                             scratch() / "killed.out", scratch() / "killed.err");
        std::this_thread::sleep_for(std::chrono::milliseconds(delay));
        ::kill(b.pid, SIGKILL);
        b.wait();
        const Run next =
            runGeodome("build gd 2 1 --radius 300mm --strut-diameter 4mm -o " + k.string());
        INFO("killed after " << delay << " ms: " << next.err);
        CHECK(next.code == 0);
        CHECK(!anyTemporaryIn(k));
        checkManifestTrue(k);
        const auto m = nlohmann::json::parse(slurp(k / "geodome.json"));
        CHECK(!m.contains("pending"));
    }
    // A right-to-left override in a manifest's file name is refused.
    auto m = nlohmann::json::parse(slurp(d / "geodome.json"));
    m["files"].push_back(
        {{"name", "hub_H1\xe2\x80\xaelts.scad"}, {"sha256", std::string(64, 'a')}});
    writeFile(d / "geodome.json", m.dump(2) + "\n");
    const Run rtl = runGeodome(kSmall + d.string());
    CHECK(rtl.code == 2);
    CHECK(rtl.err.find("U+202E") != std::string::npos);
    // A FIFO the render could include: refused at once, before openscad starts.
    const fs::path f = fresh("fifo-include");
    REQUIRE(runGeodome(kTiny + f.string()).code == 0);
    REQUIRE(::mkfifo((f / "extra.scad").c_str(), 0600) == 0);
    std::string scad = slurp(f / "hub_H1.scad");
    scad.insert(scad.find("hub(\"H1\");"), "include <extra.scad>\n");
    writeFile(f / "hub_H1.scad", scad);
    const auto t0 = std::chrono::steady_clock::now();
    const Run fifo = runGeodome("render " + f.string() + " --only H1", "timeout 60");
    INFO(fifo.err);
    CHECK(fifo.code == 2);
    CHECK(fifo.err.find("extra.scad is a FIFO") != std::string::npos);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
    fs::remove(f / "extra.scad");
    fs::create_symlink("/dev/zero", f / "extra.scad");
    const Run zero = runGeodome("render " + f.string() + " --only H1", "timeout 60");
    CHECK(zero.code == 2);
    CHECK(zero.err.find("is a link to /dev/zero") != std::string::npos);
}
