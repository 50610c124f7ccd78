// A build folder is shared: a maker downloads someone's dome and renders it. Whatever the
// folder holds, geodome reads and writes only plain files inside it (issue 15).
#include "cli_harness.hpp"

#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

namespace fs = std::filesystem;
using namespace geodome::test;

namespace {

// Every file below root (links as links), with its bytes: a snapshot to compare.
std::map<std::string, std::string> snapshot(const fs::path& root) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        const std::string rel = fs::relative(e.path(), root).string();
        if (e.is_symlink()) {
            out[rel] = "-> " + fs::read_symlink(e.path()).string();
        } else if (e.is_regular_file()) {
            out[rel] = slurp(e.path());
        } else {
            out[rel] = "<folder>";
        }
    }
    return out;
}

void write(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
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
    write(box / "victim.txt", "keep me\n");
    write(box / "outside.scad", "cube(1);\n");
    write(box / "dome" / "parts.csv", partsCsv);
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
        write(box / "parts-real.csv", kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,5\n");
        fs::remove(box / "dome" / "parts.csv");
        fs::create_symlink(box / "parts-real.csv", box / "dome" / "parts.csv");
    });
}

TEST_CASE("a plain parts.csv still renders, and leaves no temporary behind") {
    const fs::path box = scratch() / "box-good";
    fs::remove_all(box);
    fs::create_directories(box);
    fs::copy(builtFolder(), box / "dome", fs::copy_options::recursive);
    write(box / "dome" / "parts.csv", kHeader + "hub_H1.scad,hub_H1.stl,hub,H1,5\r\n");
    const Run r = runGeodome("render " + (box / "dome").string());
    CHECK(r.code == 0);
    CHECK(fs::file_size(box / "dome" / "hub_H1.stl") > 84);
    CHECK(slurp(box / "dome" / "print-list.csv") == "stl,kind,name,count\nhub_H1.stl,hub,H1,5\n");
    for (const auto& e : fs::directory_iterator(box / "dome")) {
        CHECK(e.path().filename().string().front() != '.');
    }
}
