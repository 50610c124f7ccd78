// The OpenSCAD project, rendered by the real openscad binary; every STL read back.
#include "cli/slicer_profiles.hpp"
#include "cli_harness.hpp"
#include "core/core.hpp"
#include "emit/scad_project.hpp"
#include "emit/stl.hpp"
#include "emit/templates.hpp"
#include "fab/fab.hpp"
#include "stl_probe.hpp"

#include <cmath>
#include <cstdlib>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace geodome;
using namespace geodome::test;
using geodome::test::insideSolid;

namespace {

constexpr double kPi = 3.14159265358979323846;

TriangleSoup readStl(const fs::path& p) {
    auto soup = parseStl(slurp(p));
    REQUIRE(soup.has_value());
    return *soup;
}

// A built and rendered project, once per test run.
struct Project {
    fs::path dir;
    nlohmann::json cut;
};

const Project& project(const std::string& name, const std::string& args) {
    static std::map<std::string, Project> built;
    auto it = built.find(name);
    if (it == built.end()) {
        const fs::path dir = scratch() / name;
        const Run r = runGeodome("build " + args + " -o " + dir.string() + " --stl");
        INFO(r.err);
        REQUIRE(r.code == 0);
        it = built.emplace(name, Project{dir, nlohmann::json::parse(slurp(dir / "cutlist.json"))})
                 .first;
    }
    return it->second;
}

// The build options every project here uses, in mm.
// The default socket for the default 21.3 mm strut, by the stated rule: as deep as the
// strut's diameter rounded up to half a millimetre, and a wall of 2 perimeters from each
// face of the generic profile's 0.45 mm lines (2 x 2 x 0.45 = 1.8 mm, over a twelfth of 21.3).
constexpr double kStrut = 21.3, kClearance = 0.3, kDepth = 21.5, kWall = 1.8;

Vec3 socketDir(const nlohmann::json& s) {
    const double az = s["azimuth"].get<double>() * kPi / 180,
                 el = s["elevation"].get<double>() * kPi / 180;
    return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el)};
}

// The spec's hub offset, each hub its own: (d/2 + clearance + wall/2) / sin(theta/2), theta
// the smallest angle between its sockets, rounded up to half a millimetre (insert hubs: no
// wall round the strut, wall 0).
double expectedHubOffset(const nlohmann::json& hub, double strut, double wall = kWall) {
    double smallest = kPi;
    for (std::size_t i = 0; i < hub["struts"].size(); ++i) {
        for (std::size_t j = i + 1; j < hub["struts"].size(); ++j) {
            smallest = std::min(smallest, std::acos(std::clamp(dot(socketDir(hub["struts"][i]),
                                                                   socketDir(hub["struts"][j])),
                                                               -1.0, 1.0)));
        }
    }
    const double exact = (strut / 2 + kClearance + wall / 2) / std::sin(smallest / 2);
    return 0.5 * std::ceil(exact / 0.5 - 1e-9);
}

double mmPerUnit(const nlohmann::json& cut) {
    const std::string u = cut["units"];
    return u == "mm" ? 1 : u == "cm" ? 10 : u == "m" ? 1000 : u == "in" ? 25.4 : 304.8;
}

void checkPrintable(const TriangleSoup& soup, const std::string& what) {
    INFO(what);
    const MeshCheck c = checkMesh(soup);
    CHECK(c.closed());
    CHECK(c.shells == 1);
    CHECK(c.volume > 0);
}

// print-list.csv's print matrix of a hub (16 numbers, row by row): turn() carries a direction
// of the hub frame into the print frame, place() a point.
struct PrintFrame {
    std::vector<double> m;
    Vec3 turn(Vec3 v) const {
        return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[4] * v.x + m[5] * v.y + m[6] * v.z,
                m[8] * v.x + m[9] * v.y + m[10] * v.z};
    }
    Vec3 place(Vec3 v) const { return turn(v) + Vec3{m[3], m[7], m[11]}; }
};

// Every hub of a project: printable, the size the geometry says, sockets where struts go.
// Each strut type has one cut length, its chord less its two ends' offsets: every socket
// that holds it starts at one of the two (or, between hubs that need alike, their mean),
// never nearer than its hub's own offset, and some hub needs the further one.
void checkStrutEnds(const Project& p) {
    CHECK(p.cut["options"]["hubOffset"].is_null());
    for (const auto& strut : p.cut["struts"]) {
        const std::string name = strut["type"];
        INFO(p.dir.filename().string() << " strut " << name);
        const double a = strut["hubOffsets"][0], b = strut["hubOffsets"][1];
        CHECK(strut["cutLength"].get<double>() ==
              doctest::Approx(strut["length"].get<double>() - a - b).epsilon(1e-12));
        bool needsFurther = false;
        for (const auto& hub : p.cut["hubs"]) {
            for (const auto& s : hub["struts"]) {
                if (s["strut"] == name) {
                    const double h = hub["hubOffset"], end = s["end"];
                    CHECK((std::abs(end - a) < 1e-12 || std::abs(end - b) < 1e-12 ||
                           std::abs(end - (a + b) / 2) < 1e-12));
                    CHECK(end >= h - 1e-12);
                    needsFurther = needsFurther || std::abs(h - b) < 1e-12;
                }
            }
        }
        CHECK(needsFurther);
    }
}

void checkHubs(const Project& p) {
    checkStrutEnds(p);
    const double rb = kStrut / 2 + kClearance, ro = rb + kWall;
    for (const auto& hub : p.cut["hubs"]) {
        const std::string name = hub["type"];
        INFO(p.dir.filename().string() << " hub " << name);
        const double h = expectedHubOffset(hub, kStrut);
        CHECK(hub["hubOffset"].get<double>() * mmPerUnit(p.cut) ==
              doctest::Approx(h).epsilon(1e-9));
        const TriangleSoup soup = readStl(p.dir / ("hub_" + name + ".stl"));
        checkPrintable(soup, name);
        // Bounding box: the core sphere (radius h) and each socket tube, a cylinder of radius
        // ro from the core out to where its strut ends, plus the depth, along its direction.
        Vec3 lo{-h, -h, -h}, hi{h, h, h};
        for (const auto& s : hub["struts"]) {
            const double at = s["end"].get<double>() * mmPerUnit(p.cut);
            const Vec3 d = socketDir(s), end = (at + kDepth) * d;
            const Vec3 spread{ro * std::sqrt(1 - d.x * d.x), ro * std::sqrt(1 - d.y * d.y),
                              ro * std::sqrt(1 - d.z * d.z)};
            lo = {std::min(lo.x, end.x - spread.x), std::min(lo.y, end.y - spread.y),
                  std::min(lo.z, end.z - spread.z)};
            hi = {std::max(hi.x, end.x + spread.x), std::max(hi.y, end.y + spread.y),
                  std::max(hi.z, end.z + spread.z)};
        }
        const MeshCheck c = checkMesh(soup);
        CHECK(std::abs(c.min.x - lo.x) < 0.5);
        CHECK(std::abs(c.min.y - lo.y) < 0.5);
        CHECK(std::abs(c.min.z - lo.z) < 0.5);
        CHECK(std::abs(c.max.x - hi.x) < 0.5);
        CHECK(std::abs(c.max.y - hi.y) < 0.5);
        CHECK(std::abs(c.max.z - hi.z) < 0.5);
        // Each socket: its axis at mid-depth is open (the strut's place), its wall is solid.
        for (const auto& s : hub["struts"]) {
            const Vec3 d = socketDir(s);
            const Vec3 side = normalized(cross(d, Vec3{0.3, -0.7, 0.64}));
            const Vec3 mid = (s["end"].get<double>() * mmPerUnit(p.cut) + kDepth / 2) * d;
            CHECK_FALSE(insideSolid(soup, mid));
            CHECK(insideSolid(soup, mid + (rb + kWall / 2) * side));
            CHECK_FALSE(insideSolid(soup, mid + (ro + 1) * side));
        }
    }
}

struct PrintRow {
    std::string kind;
    double volume = 0, grams = 0, seconds = -1, filament = -1; // cm^3, g, s, cm^3
    std::vector<double> matrix;                                // 16, row by row
    std::string massFrom;                                      // sliced or estimate
};

// print-list.csv, by STL name.
std::map<std::string, PrintRow> printList(const fs::path& dir) {
    std::istringstream in(slurp(dir / "print-list.csv"));
    std::string line;
    std::getline(in, line); // header
    std::map<std::string, PrintRow> out;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::string cell;
        std::istringstream cells(line);
        while (std::getline(cells, cell, ',')) {
            f.push_back(cell);
        }
        f.resize(11);
        PrintRow r;
        r.kind = f[1];
        r.massFrom = f[10];
        r.volume = f[4].empty() ? 0 : std::stod(f[4]);
        r.grams = f[5].empty() ? 0 : std::stod(f[5]);
        r.seconds = f[7].empty() ? -1 : std::stod(f[7]);
        r.filament = f[8].empty() ? -1 : std::stod(f[8]);
        std::istringstream m(f[9]);
        double x = 0;
        while (m >> x) {
            r.matrix.push_back(x);
        }
        out[f[0]] = r;
    }
    return out;
}

// The share of a part's surface that a printer cannot lay down without support: faces whose
// outward normal points more than 45 degrees below horizontal, but those on the bed (z = 0).
double overhangShare(const TriangleSoup& soup) {
    double total = 0, over = 0;
    for (const auto& t : soup) {
        const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
        const double a = norm(n) / 2;
        if (a == 0) {
            continue;
        }
        total += a;
        const bool onBed = std::max({t[0].z, t[1].z, t[2].z}) < 1e-3;
        if (!onBed && n.z / norm(n) < -std::sin(kPi / 4)) {
            over += a;
        }
    }
    return over / total;
}

// Support-free hubs: standing on z = 0 in the print frame print-list.csv records, under 1%
// overhang, and each socket, carried into the print frame by that matrix, open along its
// axis and 0.5 mm inside its radius all the way down, and solid 0.5 mm outside its radius
// except under its teardrop roof (within 60 degrees of up).
void checkSupportFreeHubs(const Project& p, double strut, double mostOverhang = 0.01,
                          double depth = kDepth) {
    checkStrutEnds(p);
    const double rb = strut / 2 + kClearance;
    const auto rows = printList(p.dir);
    for (const auto& hub : p.cut["hubs"]) {
        const std::string name = hub["type"], stl = "hub_" + name + ".stl";
        INFO(p.dir.filename().string() << " hub " << name);
        const double h = expectedHubOffset(hub, strut);
        CHECK(hub["hubOffset"].get<double>() * mmPerUnit(p.cut) ==
              doctest::Approx(h).epsilon(1e-9));
        const TriangleSoup soup = readStl(p.dir / stl);
        checkPrintable(soup, name);
        const MeshCheck c = checkMesh(soup);
        CHECK(std::abs(c.min.z) < 1e-6);
        const double share = overhangShare(soup);
        MESSAGE(p.dir.filename().string() << " " << name << ": overhang " << 100 * share
                                          << "% of the surface, " << c.volume / 1000 << " cm3");
        CHECK(share < mostOverhang);
        REQUIRE(rows.count(stl) == 1);
        const PrintFrame frame{rows.at(stl).matrix};
        REQUIRE(frame.m.size() == 16);
        auto turn = [&](Vec3 v) { return frame.turn(v); };
        auto place = [&](Vec3 v) { return frame.place(v); };
        // A rotation: its columns orthonormal, right-handed.
        const Vec3 X = turn({1, 0, 0}), Y = turn({0, 1, 0}), Z = turn({0, 0, 1});
        CHECK(std::abs(norm(X) - 1) < 1e-9);
        CHECK(std::abs(dot(X, Y)) < 1e-9);
        CHECK(norm(cross(X, Y) - Z) < 1e-9);
        for (const auto& s : hub["struts"]) {
            const Vec3 d = turn(socketDir(s)); // in the print frame
            const Vec3 up0 = Vec3{0, 0, 1} - d.z * d;
            const Vec3 up = norm(up0) > 1e-6 ? normalized(up0) : normalized(cross(d, {1, 0, 0}));
            const Vec3 across = cross(d, up);
            const double at = s["end"].get<double>() * mmPerUnit(p.cut);
            for (const double t : {at + 1, at + depth / 2, at + depth - 1}) {
                const Vec3 axis = place(t * socketDir(s));
                CHECK_FALSE(insideSolid(soup, axis));
                for (int k = 0; k < 12; ++k) {
                    const double psi = k * kPi / 6;
                    const Vec3 ring = std::cos(psi) * up + std::sin(psi) * across;
                    CHECK_FALSE(insideSolid(soup, axis + (rb - 0.5) * ring));
                    if (std::abs(std::remainder(psi, 2 * kPi)) >= kPi / 3 - 1e-9) {
                        CHECK(insideSolid(soup, axis + (rb + 0.5) * ring));
                    }
                }
            }
        }
    }
}

// A G-code's print time (s) and filament (cm3), as prusa-slicer states them in it.
std::pair<double, double> gcodeFigures(const std::string& text) {
    double seconds = -1, cm3 = -1;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("; estimated printing time (normal mode) = ")) {
            seconds = 0;
            std::istringstream t(line.substr(42));
            for (std::string tok; t >> tok;) {
                const double v = std::stod(tok);
                seconds += v * (tok.back() == 'd'   ? 86400
                                : tok.back() == 'h' ? 3600
                                : tok.back() == 'm' ? 60
                                                    : 1);
            }
        } else if (line.starts_with("; filament used [cm3] = ")) {
            cm3 = std::stod(line.substr(24));
        }
    }
    return std::pair(seconds, cm3);
}

// prusa-slicer run by the test itself on the folder's STLs with the generic profile
// docs/reference.md states: the G-code's print time (s) and filament (cm3), or none when
// it cannot arrange them on the 250 x 210 bed.
std::optional<std::pair<double, double>> slicePlate(const fs::path& dir, const std::string& hub,
                                                    int copies) {
    const fs::path gcode = scratch() / "plate-check.gcode";
    fs::remove(gcode);
    const std::string cmd =
        "cd " + dir.string() +
        " && prusa-slicer --export-gcode --layer-height 0.2 --first-layer-height 0.2 "
        "--nozzle-diameter 0.4 --filament-diameter 1.75 --perimeters 2 --top-solid-layers 5 "
        "--bottom-solid-layers 4 --fill-density 15% --skirts 0 --bed-shape "
        "0x0,250x0,250x210,0x210 --output " +
        gcode.string() + " --duplicate " + std::to_string(copies) + " hub_" + hub +
        ".stl > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) {
        return std::nullopt;
    }
    return gcodeFigures(slurp(gcode));
}
// The plates print-list.csv gives after render --slice --printers N: every hub the dome
// needs on them, as often as it needs it; a bed of one hub type holds as many as
// prusa-slicer (run here) arranges, one more it refuses, and its time and filament are
// that slice's; the total is the plates' sum, and N printers take between the even share
// and it plus the longest plate.
void checkPlates(const fs::path& dir, int printers) {
    std::istringstream in(slurp(dir / "print-list.csv"));
    std::string line;
    std::map<std::string, int> onPlates;
    double total = 0, longest = 0, listedTotal = -1, onPrinters = -1;
    int checkedFull = 0, plates = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::istringstream cells(line);
        for (std::string c; std::getline(cells, c, ',');) {
            f.push_back(c);
        }
        if (f.size() < 9) {
            continue;
        }
        if (f[0] == "total") {
            listedTotal = std::stod(f[7]);
        } else if (f[0] == "printers") {
            CHECK(f[3] == std::to_string(printers));
            onPrinters = std::stod(f[7]);
        }
        if (f[1] != "plate") {
            continue;
        }
        INFO(line);
        ++plates;
        const int times = std::stoi(f[3]);
        const double seconds = std::stod(f[7]), cm3 = std::stod(f[8]);
        // The plate's G-code, beside the list: the figures are its own, and its first line
        // has no date, so the same folder gives the same bytes.
        CHECK(f[0] == "plate-" + std::to_string(plates) + ".gcode");
        const std::string gcode = slurp(dir / f[0]);
        CHECK(gcode.substr(0, gcode.find('\n')) == "; generated by PrusaSlicer 2.5.0");
        const auto [gs, gcm3] = gcodeFigures(gcode);
        CHECK(std::abs(gs - seconds) <= 0.5);
        CHECK(gcm3 == doctest::Approx(cm3).epsilon(1e-3));
        total += times * seconds;
        longest = std::max(longest, seconds);
        std::istringstream items(f[2]);
        std::vector<std::pair<int, std::string>> parts;
        for (std::string item; std::getline(items, item, '+');) {
            std::istringstream words(item);
            int n = 0;
            std::string x, name;
            words >> n >> x >> name;
            onPlates[name] += n * times;
            parts.emplace_back(n, name);
        }
        if (parts.size() == 1 && checkedFull < 2) { // two beds of one type, checked by hand
            ++checkedFull;
            const auto same = slicePlate(dir, parts[0].second, parts[0].first);
            REQUIRE(same.has_value());
            // to seconds in a day: prusa-slicer here runs on every core, whose threads vary
            // the G-code by that much from run to run (geodome runs it on one)
            CHECK(same->first == doctest::Approx(seconds).epsilon(1e-4));
            CHECK(same->second == doctest::Approx(cm3).epsilon(1e-3));
            if (times > 1) { // a full bed, with more of the type left for the next
                CHECK_FALSE(slicePlate(dir, parts[0].second, parts[0].first + 1).has_value());
            }
        }
    }
    for (const auto& hub : nlohmann::json::parse(slurp(dir / "cutlist.json"))["hubs"]) {
        CHECK(onPlates[hub["type"].get<std::string>()] == hub["count"].get<int>());
    }
    CHECK(checkedFull > 0);
    CHECK(std::abs(listedTotal - total) <= plates); // each plate's seconds rounded
    CHECK(onPrinters >= total / printers - 1);
    CHECK(onPrinters >= longest - 1);
    CHECK(onPrinters <= total / printers + longest + 1);
    // and no plate's G-code but these
    CHECK_FALSE(fs::exists(dir / ("plate-" + std::to_string(plates + 1) + ".gcode")));
}

} // namespace

TEST_CASE("round hubs (--support-free off) of a 2V dome render printable, sockets in place") {
    checkHubs(project("gd20", "gd 2 0 --cut 1/2 --radius 1.5m --support-free off"));
}

TEST_CASE("support-free hubs of a 3V 5/8 dome and a GP(2,1) lamp: under 1% overhang, sockets "
          "open along their exact axes in the print frame") {
    checkSupportFreeHubs(project("gd30", "gd 3 0 --cut 5/8 --radius 2m"), kStrut);
    const Project& gp = project("lamp", "gp 2 1 --radius 150mm --strut-diameter 4mm");
    checkSupportFreeHubs(gp, 4, 0.01, 10); // a 4 mm strut's socket: the least, 10 mm deep
    for (const auto& hub : gp.cut["hubs"]) {
        CHECK(hub["valence"] == 3);
    }
}

TEST_CASE("insert hubs: a prong inside each tube along its exact axis, a stop collar, no "
          "support; sliced under the lean socket's plastic (issue 39)") {
    // The README dome on 1/2 inch EN 10255 medium tube, 21.3 x 2.6 mm: a 16.1 mm bore. The
    // struts' ends keep a clearance apart: (10.65 + 0.3) / sin(theta / 2), rounded up to
    // half a millimetre; each prong a diamond whose corners touch the bore less the 0.3 mm
    // clearance (7.75 mm from the axis), 21.5 mm in (the strut's diameter rounded up), hollow
    // inside a wall 1.8 mm across (its hollow's corners 5.95 mm out); the collar, a wall thick,
    // reaches the tube's outer radius (10.65 mm) at its corners and above the axis all round,
    // and nowhere further.
    const Project& p = project("insert", "gd 3 0 --cut 5/8 --radius 2m --hub-style insert");
    CHECK(p.cut["options"]["insertBore"].get<double>() == doctest::Approx(0.0161));
    CHECK(p.cut["options"]["insertDepth"].get<double>() == doctest::Approx(0.0215));
    CHECK(p.cut["struts"][0]["insertionMark"].is_null());
    checkStrutEnds(p);
    const auto rows = printList(p.dir);
    const double prong = 16.1 / 2 - kClearance, hollow = prong - kWall, depth = 21.5;
    for (const auto& hub : p.cut["hubs"]) {
        const std::string name = hub["type"], stl = "hub_" + name + ".stl";
        INFO("insert hub " << name);
        CHECK(hub["hubOffset"].get<double>() * mmPerUnit(p.cut) ==
              doctest::Approx(expectedHubOffset(hub, kStrut, 0)).epsilon(1e-9));
        const TriangleSoup soup = readStl(p.dir / stl);
        checkPrintable(soup, name);
        CHECK(std::abs(checkMesh(soup).min.z) < 1e-6);
        CHECK(overhangShare(soup) < 0.01);
        const PrintFrame frame{rows.at(stl).matrix};
        REQUIRE(frame.m.size() == 16);
        auto turn = [&](Vec3 v) { return frame.turn(v); };
        auto place = [&](Vec3 v) { return frame.place(v); };
        for (const auto& s : hub["struts"]) {
            const Vec3 d = turn(socketDir(s));
            const Vec3 up0 = Vec3{0, 0, 1} - d.z * d;
            const Vec3 up = normalized(up0), across = cross(d, up);
            auto ring = [&](int k) { // 12 directions round the axis, k = 0 straight up
                const double psi = k * kPi / 6;
                return std::cos(psi) * up + std::sin(psi) * across;
            };
            const double at = s["end"].get<double>() * mmPerUnit(p.cut);
            for (const double t : {at + 1, at + depth / 2, at + depth - 1}) {
                const Vec3 axis = place(t * socketDir(s));
                CHECK_FALSE(insideSolid(soup, axis)); // the prong is hollow round its axis
                for (int k = 0; k < 12; ++k) {
                    // nothing where the tube's wall goes
                    CHECK_FALSE(insideSolid(soup, axis + (16.1 / 2 + 0.3) * ring(k)));
                    if (k % 3 == 0) { // its corners reach the bore, up, down and to the sides
                        CHECK(insideSolid(soup, axis + (prong - 0.3) * ring(k)));
                        CHECK(insideSolid(soup, axis + (hollow + 0.3) * ring(k)));
                        CHECK_FALSE(insideSolid(soup, axis + (hollow - 0.3) * ring(k)));
                    }
                }
            }
            // The collar: solid across the tube's end at its four corners and all round its
            // upper half, and no wider than the tube anywhere, where the next struts are.
            const Vec3 c = place((at - kWall / 2) * socketDir(s));
            for (int k = 0; k < 12; ++k) {
                if (k % 3 == 0 || k <= 3 || k >= 9) {
                    CHECK(insideSolid(soup, c + 9.3 * ring(k)));
                }
                CHECK_FALSE(insideSolid(soup, c + (kStrut / 2 + 0.3) * ring(k)));
            }
        }
    }
    // The 6-strut hub sliced on the MK3S at 0.30 mm, its walls fitted to it: far less than
    // the lean socket hub's plastic (57 cm3 sliced, docs/reference.md). Sliced twice, the
    // same print list byte for byte: the slicer's G-code, and so its time, once differed by
    // seconds from run to run.
    const std::string mk3s = "--printer 'Original Prusa i3 MK3S & MK3S+' --layer-height 0.3";
    auto sliceH5 = [&mk3s](const std::string& name) {
        const fs::path dir = scratch() / name;
        fs::remove_all(dir);
        const Run r = runGeodome("build gd 3 0 --cut 5/8 --radius 2m --hub-style insert --stl "
                                 "--only H5 --slice -o " +
                                 dir.string() + " " + mk3s);
        INFO(r.err);
        REQUIRE(r.code == 0);
        return dir;
    };
    const fs::path dir = sliceH5("insert-mk3s"), again = sliceH5("insert-mk3s-again");
    const PrintRow h5 = printList(dir).at("hub_H5.stl");
    MESSAGE("insert H5 on the MK3S: " << h5.filament << " cm3 in " << h5.seconds << " s");
    CHECK(h5.massFrom == "sliced");
    CHECK(h5.filament < 0.5 * 57);
    CHECK(slurp(dir / "print-list.csv") == slurp(again / "print-list.csv"));
    // geodome's estimate, where the hollow prongs' thin walls carry no more shell than they
    // are thick, within 15% of prusa-slicer's own slice of the same hub.
    for (const char* name : {"H1", "H5"}) {
        const auto sliced = slicePlate(p.dir, name, 1);
        REQUIRE(sliced.has_value());
        const double guess = rows.at(std::string("hub_") + name + ".stl").filament;
        MESSAGE("insert " << std::string(name) << ": estimated " << guess << " cm3, sliced "
                          << sliced->second << " cm3 (" << 100 * (guess / sliced->second - 1)
                          << "%)");
        CHECK(std::abs(guess / sliced->second - 1) < 0.15);
    }
    // A tube --section's wall gives the bore when no stock tube does: 25 - 2 x 2 mm.
    {
        const fs::path sec = scratch() / "insert-section";
        fs::remove_all(sec);
        const Run r = runGeodome("build gd 2 0 --cut 1/2 --radius 1m --strut-diameter 25mm "
                                 "--section tube:25mm,2mm --material steel --load self "
                                 "--hub-style insert -o " +
                                 sec.string());
        INFO(r.err);
        REQUIRE(r.code == 0);
        const auto cut = nlohmann::json::parse(slurp(sec / "cutlist.json"));
        CHECK(cut["options"]["insertBore"].get<double>() == doctest::Approx(0.021));
    }
    // Refused: a strut of no known bore, a bore wider than the strut, a bolt across.
    for (const char* bad :
         {"--strut-diameter 25mm", "--strut-bore 22mm", "--bolt-hole 6mm", "--labels"}) {
        const Run no = runGeodome(std::string("build gd 2 0 --cut 1/2 --radius 1m --hub-style "
                                              "insert -o ") +
                                  (scratch() / "no-insert").string() + " " + bad);
        INFO(bad << ": " << no.err);
        CHECK(no.code != 0);
        CHECK(std::count(no.err.begin(), no.err.end(), '\n') == 1);
        CHECK_FALSE(fs::exists(scratch() / "no-insert"));
    }
}

TEST_CASE("support-free hubs on the octahedron and the tetrahedron: 4- and 3-strut hubs, "
          "sockets along their exact axes (issue 27)") {
    // The octahedral 2V half dome: the top hub has 4 struts, the four on the equator 3.
    const Project& oct = project("oct20", "gd 2 0 --base octahedron --cut 1/2 --radius 1.5m");
    // Its hubs' sockets point 22.5 to 30 degrees below their tangent planes, twice an
    // icosahedral dome's: the unsupported strip under each mouth (test tet30 below) is
    // 1.1% of the lean socket's smaller surface.
    checkSupportFreeHubs(oct, kStrut, 0.015);
    std::map<int, int> valences;
    for (const auto& hub : oct.cut["hubs"]) {
        valences[hub["valence"].get<int>()] += hub["count"].get<int>();
    }
    // 13 hubs: the top (4), 4 upper edge midpoints (6), and on the equator 4 octahedron
    // vertices (3 struts kept) and 4 edge midpoints (4 kept).
    CHECK(valences == std::map<int, int>{{3, 4}, {4, 5}, {6, 4}});
    // The tetrahedral 3V half dome: a 3-strut hub on top. Its base hubs' sockets point 29
    // degrees below their tangent plane, twice an icosahedral dome's, and the unsupported
    // underside near each mouth grows with that angle's tangent: 1.2% of the surface, just
    // over 45 degrees and near the bed, against under 1% on the icosahedron.
    const Project& tet = project("tet30", "gd 3 0 --base tetrahedron --cut 1/2 --radius 2m");
    checkSupportFreeHubs(tet, kStrut, 0.015);
    CHECK(tet.cut["polyhedron"]["base"] == "tetrahedron");
}

TEST_CASE("support-free hubs of a stretched dome: the new hub types, sockets along their exact "
          "axes (issue 27)") {
    // The 2V half dome's 4 hub types (gd20 above) become 6 at 1.25.
    const Project& tall = project("tall20", "gd 2 0 --cut 1/2 --radius 1.5m --stretch 1.25");
    CHECK(tall.cut["hubs"].size() == 6);
    checkSupportFreeHubs(tall, kStrut, 0.015); // its base hubs' sockets point further down
}

TEST_CASE("render --slice: prusa-slicer's print time and filament per hub in print-list.csv, "
          "and geodome's estimate without it within 15%") {
    // The README dome's hubs, rendered without --slice (their filament an estimate), then
    // a copy of the folder sliced.
    const Project& readme = project("gd30", "gd 3 0 --cut 5/8 --radius 2m");
    const auto estimated = printList(readme.dir);
    // build --stl rendered every part: the bill of materials carries the print list's total.
    {
        REQUIRE(estimated.count("total") == 1);
        const std::string bom = slurp(readme.dir / "bom.csv");
        const std::size_t at = bom.find("\nfilament,filament,");
        REQUIRE(at != std::string::npos);
        const std::string line = bom.substr(at + 1, bom.find('\n', at + 1) - at - 1);
        INFO(line);
        const std::size_t q = std::string("filament,filament,").size();
        const double cm3 = std::stod(line.substr(q, line.find(',', q) - q));
        CHECK(cm3 == doctest::Approx(estimated.at("total").filament).epsilon(1e-3));
        CHECK(line.find(",cm3,") != std::string::npos);
        CHECK(line.find(" g of pla, estimated") != std::string::npos);
        // And the manifest knows it: the folder is geodome's as it stands.
        const fs::path sum = scratch() / "bom.sha256";
        const std::string cmd =
            "sha256sum " + (readme.dir / "bom.csv").string() + " > " + sum.string();
        REQUIRE(std::system(cmd.c_str()) == 0);
        const std::string hash = slurp(sum).substr(0, 64);
        CHECK(slurp(readme.dir / "geodome.json").find(hash) != std::string::npos);
    }
    const fs::path dir = scratch() / "slice";
    fs::remove_all(dir);
    fs::copy(readme.dir, dir, fs::copy_options::recursive);
    Run r =
        runGeodome("render " + dir.string() + " --slice --filament petg --only hubs --printers 3");
    INFO(r.err);
    REQUIRE(r.code == 0);
    checkPlates(dir, 3);
    CHECK(slurp(dir / "geodome.json").find("\"plate-1.gcode\"") != std::string::npos);
    {
        // --printers shares sliced plates: without --slice it is refused, not ignored.
        const Run no = runGeodome("render " + dir.string() + " --only hubs --printers 2");
        CHECK(no.code == 2);
        CHECK(no.err.find("--printers") != std::string::npos);
        CHECK(std::count(no.err.begin(), no.err.end(), '\n') == 1);
    }
    const auto rows = printList(dir);
    std::size_t sliced = 0;
    for (const auto& [file, row] : rows) {
        const std::string& stl = file;
        if (row.kind != "hub") {
            continue;
        }
        ++sliced;
        INFO(stl);
        CHECK(row.massFrom == "sliced");
        REQUIRE(estimated.count(stl) == 1);
        const PrintRow& guess = estimated.at(stl);
        CHECK(guess.massFrom == "estimate");
        MESSAGE(stl << ": estimated " << guess.filament << " cm3, sliced " << row.filament
                    << " cm3 (" << 100 * (guess.filament / row.filament - 1) << "%)");
        CHECK(std::abs(guess.filament / row.filament - 1) < 0.15);
        CHECK(guess.grams == doctest::Approx(1.24 * guess.filament).epsilon(0.01)); // PLA
        // A real slice with sparse infill lays down less plastic than the solid part but
        // more than its walls alone, and takes minutes, not seconds.
        CHECK(row.filament > 0.2 * row.volume);
        CHECK(row.filament < row.volume);
        CHECK(row.seconds > 600);
        CHECK(row.grams == doctest::Approx(1.27 * row.filament).epsilon(0.01));
    }
    CHECK(sliced == nlohmann::json::parse(slurp(dir / "cutlist.json"))["hubs"].size());
    // Without prusa-slicer on PATH, --slice says so before rendering anything.
    const fs::path empty = scratch() / "empty-path";
    fs::create_directories(empty);
    r = runGeodome("render " + dir.string() + " --slice --openscad /usr/bin/openscad",
                   "PATH=" + empty.string());
    CHECK(r.code != 0);
    CHECK(r.err.find("prusa-slicer") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(fs::exists(dir / "plate-1.gcode")); // that refusal changed nothing
    // A render that slices nothing leaves no plate's G-code behind, in the folder or its
    // manifest: the folder's plates are always print-list.csv's.
    r = runGeodome("render " + dir.string() + " --only H1");
    INFO(r.err);
    REQUIRE(r.code == 0);
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        CHECK_FALSE((n.starts_with("plate-") && n.ends_with(".gcode")));
    }
    CHECK(slurp(dir / "geodome.json").find(".gcode\"") == std::string::npos);
}

TEST_CASE("PrusaSlicer's compatibility conditions, read as PrusaSlicer reads them") {
    using cli::conditionHolds;
    const std::map<std::string, std::string> mk3 = {
        {"printer_notes", "Don't remove\\nPRINTER_VENDOR_PRUSA3D\\nPRINTER_MODEL_MK3\\n"},
        {"nozzle_diameter", "0.4"},
        {"printer_model", "MK3S"},
        {"single_extruder_multi_material", "0"},
        {"num_extruders", "1"}};
    CHECK(conditionHolds("printer_notes=~/.*PRINTER_VENDOR_PRUSA3D.*/ and "
                         "printer_notes=~/.*PRINTER_MODEL_MK3.*/ and nozzle_diameter[0]==0.4",
                         mk3));
    CHECK_FALSE(
        conditionHolds("printer_notes=~/.*PRINTER_MODEL_MK3.*/ and nozzle_diameter[0]==0.6", mk3));
    CHECK(
        conditionHolds("nozzle_diameter[0]!=0.8 and ! (printer_notes=~/.*PRINTER_VENDOR_PRUSA3D.*/ "
                       "and printer_notes=~/.*PRINTER_MODEL_MK(2.5|3).*/ and "
                       "single_extruder_multi_material)",
                       mk3)); // Generic PLA: every MK3 but the MMU's
    CHECK(conditionHolds("printer_model!=\"MINI\" and num_extruders==1", mk3));
    CHECK_FALSE(conditionHolds("printer_model==\"MINI\" or num_extruders>1", mk3));
    CHECK(conditionHolds("printer_notes!~/.*PRINTER_MODEL_MK(2|2.5).*/ and nozzle_diameter[0]>=0.4",
                         mk3));
    // What it cannot read holds for nothing: an unknown key, an unclosed bracket, a stray sign.
    CHECK_FALSE(conditionHolds("no_such_key==1", mk3));
    CHECK_FALSE(conditionHolds("(nozzle_diameter[0]==0.4", mk3));
    CHECK_FALSE(conditionHolds("nozzle_diameter[0]==0.4 $", mk3));
}

TEST_CASE("--printer: the bundle's presets, as PrusaResearch.ini gives them by hand") {
    // [printer:Original Prusa i3 MK3S & MK3S+] inherits MK3's bed_shape 0x0,250x0,250x210,0x210,
    // max_print_height 210, default_filament_profile Prusament PLA; [print:0.30mm DRAFT @MK3]
    // (*0.30mm*; *MK3*) is 0.3 mm layers, 2 perimeters, 20% infill, top 4, bottom 3.
    const cli::SlicerProfile mk3s =
        cli::slicerProfile(cli::kSlicerProfiles, "Original Prusa i3 MK3S & MK3S+", 0.3, "pla");
    CHECK(mk3s.vendor == "Prusa Research");
    CHECK(mk3s.print == "0.30mm DRAFT @MK3");
    CHECK(mk3s.filament == "Prusament PLA");
    CHECK(mk3s.bedWidth == 250);
    CHECK(mk3s.bedDepth == 210);
    CHECK(mk3s.bedHeight == 210);
    CHECK(mk3s.estimate.perimeters == 2);
    CHECK(mk3s.estimate.infill == doctest::Approx(0.2));
    CHECK(mk3s.estimate.topLayers == 4);
    CHECK(mk3s.estimate.bottomLayers == 3);
    // Its perimeters are 0.5 mm lines (perimeter_extrusion_width = 0.5 in *0.30mm*).
    CHECK(mk3s.estimate.perimeterLine() == doctest::Approx(0.5));
    CHECK(mk3s.config.at("print_settings_id") == "0.30mm DRAFT @MK3");
    CHECK(mk3s.config.at("support_material") == "0");
    CHECK(mk3s.config.count("inherits") == 0);
    // The MINI's bed is 180 x 180 x 180.
    const cli::SlicerProfile mini =
        cli::slicerProfile(cli::kSlicerProfiles, "Original Prusa MINI & MINI+", 0.2, "petg");
    CHECK(mini.bedWidth == 180);
    CHECK(mini.bedHeight == 180);
    CHECK(mini.config.at("filament_type") == "PETG");
    // Refusals say what there is.
    try {
        cli::slicerProfile(cli::kSlicerProfiles, "Original Prusa i3 MK3S & MK3S+", 0.33, "pla");
        FAIL("0.33 mm layers were accepted");
    } catch (const Error& e) {
        CHECK(std::string(e.what()).find("0.05; 0.07; 0.1; 0.15; 0.2; 0.3 mm") !=
              std::string::npos);
    }
    CHECK_THROWS_AS(cli::slicerProfile(cli::kSlicerProfiles, "No Such Printer", 0.2, "pla"), Error);
    const Run list = runGeodome("build --printer list");
    CHECK(list.code == 0);
    CHECK(list.out.find("Prusa Research: Original Prusa i3 MK3S & MK3S+\n") != std::string::npos);
    CHECK(list.out.find("Creality: Creality Ender-3 (0.4 mm nozzle)\n") != std::string::npos);
}

// An axis-aligned box's 12 triangles, wound outward.
TriangleSoup boxSoup(Vec3 lo, Vec3 hi) {
    auto at = [&](int i) {
        return Vec3{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    };
    TriangleSoup soup;
    for (const auto& q : std::vector<std::array<int, 4>>{
             {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
        soup.push_back({at(q[0]), at(q[1]), at(q[2])});
        soup.push_back({at(q[0]), at(q[2]), at(q[3])});
    }
    return soup;
}

TEST_CASE("the filament estimate, by hand: a wall thinner than both faces' shells carries "
          "only itself") {
    // The generic profile: walls 2 x (0.45 - 0.2 (1 - pi/4)) = 0.81416 mm, skin 5 top and 4
    // bottom layers of 0.2 mm, 15% infill. A 20 mm cube: sides 1600 mm2 x 0.81416 + top
    // 400 x 1.0 + bottom 400 x 0.8 = 2022.65 mm3 of shell. Beside it a plate 20 wide, 1 thick
    // and 20 tall: its two big faces carry half its 1 mm each (400 mm3, not 800 x 0.81416),
    // its edges 2 x 20 x 0.81416, its top 20 x 1.0 and bottom 20 x 0.8: 468.57. Together
    // 2491.22 of the 8400 mm3, and 15% of the rest: 3377.54 mm3.
    const PrintProfile generic;
    TriangleSoup soup = boxSoup({0, 0, 0}, {20, 20, 20});
    const TriangleSoup plate = boxSoup({40, 0, 0}, {60, 1, 20});
    soup.insert(soup.end(), plate.begin(), plate.end());
    CHECK(estimateFilament(soup, generic) == doctest::Approx(3377.54).epsilon(1e-5));
    // The cube alone: nothing thin, 2022.65 + 0.15 x (8000 - 2022.65).
    CHECK(estimateFilament(boxSoup({0, 0, 0}, {20, 20, 20}), generic) ==
          doctest::Approx(2919.26).epsilon(1e-5));
}

TEST_CASE("lean sockets: as deep as the strut, walls of whole perimeters, by hand (issue 39)") {
    // The generic profile: 2 perimeters of 1.125 x 0.4 = 0.45 mm lines from each face.
    const PrintProfile generic;
    CHECK(socketWallFor(21.3, generic) == doctest::Approx(1.8));
    CHECK(socketDepthFor(21.3) == doctest::Approx(21.5));
    CHECK(socketDepthFor(29.5402) == doctest::Approx(30)); // EMT 1 inch
    // A 4 mm strut's socket is 10 mm deep, the least; a 48.3 mm one's wall is at least
    // 48.3 / 12 = 4.03 mm: 5 loops a face, 4.5 mm.
    CHECK(socketDepthFor(4) == doctest::Approx(10));
    CHECK(socketWallFor(48.3, generic) == doctest::Approx(4.5));
    // The MK3S's 0.30 mm DRAFT: 2 perimeters of 0.5 mm lines a face, 2 mm; built for it,
    // the project's sockets are, and --wall and --socket-depth still win.
    const fs::path dir = scratch() / "lean";
    const std::string mk3s = "--printer 'Original Prusa i3 MK3S & MK3S+' --layer-height 0.3";
    fs::remove_all(dir);
    Run r = runGeodome("build gd 3 0 --cut 5/8 --radius 2m -o " + dir.string() + " " + mk3s);
    INFO(r.err);
    REQUIRE(r.code == 0);
    std::string data = slurp(dir / "dome_data.scad");
    CHECK(data.find("\nwall = 2.0;\n") != std::string::npos);
    CHECK(data.find("\nsocket_depth = 21.5;\n") != std::string::npos);
    fs::remove_all(dir);
    r = runGeodome("build gd 3 0 --cut 5/8 --radius 2m --wall 3mm --socket-depth 30mm -o " +
                   dir.string() + " " + mk3s);
    REQUIRE(r.code == 0);
    data = slurp(dir / "dome_data.scad");
    CHECK(data.find("\nwall = 3.0;\n") != std::string::npos);
    CHECK(data.find("\nsocket_depth = 30.0;\n") != std::string::npos);
}

TEST_CASE("render --slice --printer: the MK3S's own presets slice the hub, and print-list.csv "
          "and print-list.js name them") {
    const Project& readme = project("gd30", "gd 3 0 --cut 5/8 --radius 2m");
    const fs::path dir = scratch() / "printer";
    fs::remove_all(dir);
    fs::copy(readme.dir, dir, fs::copy_options::recursive);
    const std::string mk3s = "--printer 'Original Prusa i3 MK3S & MK3S+' --layer-height 0.3";
    Run r = runGeodome("render " + dir.string() + " --only H1 " + mk3s);
    INFO(r.err);
    REQUIRE(r.code == 0);
    const PrintRow estimated = printList(dir).at("hub_H1.stl");
    r = runGeodome("render " + dir.string() + " --only H1 --slice " + mk3s);
    REQUIRE(r.code == 0);
    const PrintRow sliced = printList(dir).at("hub_H1.stl");
    CHECK(sliced.massFrom == "sliced");
    CHECK(sliced.seconds > 600);
    MESSAGE("H1 on the MK3S at 0.30 mm: estimated " << estimated.filament << " cm3, sliced "
                                                    << sliced.filament << " cm3 in "
                                                    << sliced.seconds << " s");
    CHECK(std::abs(estimated.filament / sliced.filament - 1) < 0.15);
    const std::string csv = slurp(dir / "print-list.csv");
    CHECK(csv.find(",profile\n") != std::string::npos);
    CHECK(csv.find(",Original Prusa i3 MK3S & MK3S+ / 0.30mm DRAFT @MK3 / Prusament PLA (Prusa "
                   "Research)\n") != std::string::npos);
    CHECK(slurp(dir / "print-list.js")
              .find("\"profile\":\"Original Prusa i3 MK3S & MK3S+ / 0.30mm "
                    "DRAFT @MK3") != std::string::npos);
    // Without --printer, the list says its profile is the generic one.
    r = runGeodome("render " + dir.string() + " --only H1");
    REQUIRE(r.code == 0);
    CHECK(slurp(dir / "print-list.csv").find(",generic (no --printer): 0.2 mm layers") !=
          std::string::npos);
    // Its bed is the printer's: --bed beside it is refused, in one line, and nothing written.
    r = runGeodome("render " + dir.string() + " --only H1 --bed 200x200x200 " + mk3s);
    CHECK(r.code == 2);
    CHECK(r.err.find("--bed and --printer both give the bed") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

// The hubs' sockets, turned into the dome's frame at each hub, point along the dome's
// struts: the cut list's directions are the dome's.
TEST_CASE("socket directions are the dome's strut directions at every hub") {
    for (const auto& [m, n, cut] :
         std::vector<std::tuple<int, int, double>>{{3, 0, 5.0 / 8}, {2, 1, 0.5}}) {
        DomeOptions o;
        o.cut = cut;
        const Dome d = makeDome(buildGeodesic(m, n, {2000}), o);
        const CutList cl = makeCutList(d, {});
        double worst = 0;
        for (std::uint32_t v : d.hubs) {
            const HubType& t = cl.hubs[static_cast<std::size_t>(cl.hubTypeOfVertex[v])];
            const Vec3 hub = d.sphere.positions[v], z = normalized(hub);
            const auto ring = d.adjacency.ring(v);
            std::vector<Vec3> actual;
            for (std::uint32_t i = 0; i < ring.size(); ++i) {
                if (d.strutKept[d.adjacency.ringEdge(v, i)]) {
                    actual.push_back(normalized(d.sphere.positions[ring[i]] - hub));
                }
            }
            const Vec3 first = normalized(d.sphere.positions[ring[cl.hubFirstStrut[v]]] - hub);
            const Vec3 x = normalized(first - dot(first, z) * z), y = cross(z, x);
            REQUIRE(actual.size() == t.struts.size());
            for (const HubStrut& s : t.struts) {
                const double az = s.azimuth * kPi / 180, el = s.elevation * kPi / 180;
                const Vec3 dir = (std::cos(el) * std::cos(az)) * x +
                                 (std::cos(el) * std::sin(az)) * y + (-std::sin(el)) * z;
                double best = INFINITY;
                for (const Vec3& a : actual) {
                    best = std::min(best, norm(a - dir));
                }
                worst = std::max(worst, best);
            }
        }
        CHECK(worst < 1e-9);
    }
}

TEST_CASE(
    "the fused frame of a 2V dome and of GP(2,1) is one closed shell with E - V + 1 handles") {
    for (const char* name : {"gd20", "gp21"}) {
        const Project& p = project(name, std::string(name) == "gd20"
                                             ? "gd 2 0 --cut 1/2 --radius 1.5m --support-free off"
                                             : "gp 2 1 --radius 1m");
        INFO(name);
        const TriangleSoup soup = readStl(p.dir / "frame.stl");
        checkPrintable(soup, "frame");
        const MeshCheck c = checkMesh(soup);
        const long long V = p.cut["counts"]["hubs"], E = p.cut["counts"]["struts"];
        CHECK(c.euler() == 2 - 2 * (E - V + 1));
        // Its size: the dome's hubs plus at most a node's reach. The top node is the hull of
        // its struts' end rings, which slope down from the hub, so it rises a little above
        // the top hub's centre but less than a strut radius.
        const double mm = mmPerUnit(p.cut), r = p.cut["radius"].get<double>() * mm;
        CHECK(c.max.z <= r + kStrut / 2);
        CHECK(c.max.z > r);
        CHECK(c.max.x <= r + 60);
        CHECK(c.max.x >= 0.9 * r);
    }
}

TEST_CASE("a panel renders as a closed solid of the panel's outline and thickness") {
    const Project& p = project("gd30", "gd 3 0 --cut 5/8 --radius 2m");
    const auto& panel = p.cut["panels"][0];
    const TriangleSoup soup =
        readStl(p.dir / ("panel_" + panel["type"].get<std::string>() + ".stl"));
    checkPrintable(soup, "panel");
    const MeshCheck c = checkMesh(soup);
    const double mm = mmPerUnit(p.cut);
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (const auto& q : panel["outline"]) {
        xmin = std::min(xmin, q[0].get<double>() * mm);
        xmax = std::max(xmax, q[0].get<double>() * mm);
        ymin = std::min(ymin, q[1].get<double>() * mm);
        ymax = std::max(ymax, q[1].get<double>() * mm);
    }
    CHECK(std::abs(c.min.x - xmin) < 0.5);
    CHECK(std::abs(c.max.x - xmax) < 0.5);
    CHECK(std::abs(c.min.y - ymin) < 0.5);
    CHECK(std::abs(c.max.y - ymax) < 0.5);
    CHECK(c.min.z == doctest::Approx(-3.0).epsilon(1e-6)); // the default 3 mm panel
    CHECK(c.max.z == doctest::Approx(0.0));
    // The volume lies between the inner and outer outline's prisms.
    CHECK(c.volume < panel["area"].get<double>() * mm * mm * 3);
    CHECK(c.volume > 0.9 * panel["area"].get<double>() * mm * mm * 3);
}

// openscad 2021.01 writes a mesh's facets in an order that changes from run to run; the
// renderer puts them in one order, so that the same input gives the same bytes.
TEST_CASE("rendering the same folder again gives byte-identical STLs") {
    const Project& p = project("gd20", "gd 2 0 --cut 1/2 --radius 1.5m --support-free off");
    std::map<std::string, std::string> before;
    for (const auto& f : fs::directory_iterator(p.dir)) {
        if (f.path().extension() == ".stl") {
            before[f.path().filename().string()] = slurp(f.path());
        }
    }
    REQUIRE(before.size() > 3);
    const Run r = runGeodome("render " + p.dir.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    for (const auto& [file, bytes] : before) {
        const auto& name = file;
        INFO(name);
        CHECK(slurp(p.dir / name) == bytes);
    }
}

TEST_CASE("-D overrides reach the render: a thinner strut makes thinner sockets, a thicker "
          "one than the struts are cut for stops") {
    const Project& p = project("gd20", "gd 2 0 --cut 1/2 --radius 1.5m --support-free off");
    const auto& hubJson = p.cut["hubs"][0];
    const std::string hub = hubJson["type"];
    const fs::path scad = p.dir / ("hub_" + hub + ".scad");
    auto renderWith = [&](const std::string& define, const fs::path& stl) {
        const std::string cmd = "openscad " + define + " --export-format binstl -o " +
                                stl.string() + " " + scad.string() + " > " +
                                (scratch() / "define.log").string() + " 2>&1";
        return std::system(cmd.c_str());
    };
    const fs::path thin = scratch() / "thin.stl";
    REQUIRE(renderWith("-D strut_diameter=15", thin) == 0);
    const TriangleSoup normal = readStl(p.dir / ("hub_" + hub + ".stl")), small = readStl(thin);
    // In the 15 mm socket's wall, inside the 21.3 mm socket's bore; both at the written offset.
    const Vec3 d = socketDir(hubJson["struts"][0]);
    const Vec3 side = normalized(cross(d, Vec3{0.3, -0.7, 0.64}));
    const double h = hubJson["struts"][0]["end"].get<double>() * mmPerUnit(p.cut);
    const double probe = 15.0 / 2 + kClearance + kWall / 2;
    CHECK_FALSE(insideSolid(normal, (h + kDepth / 2) * d + probe * side));
    CHECK(insideSolid(small, (h + kDepth / 2) * d + probe * side));
    // A 30 mm strut's sockets would need a larger offset than the struts were cut for.
    CHECK(renderWith("-D strut_diameter=30", scratch() / "wide.stl") != 0);
    CHECK(slurp(scratch() / "define.log").find("more than the") != std::string::npos);
}

TEST_CASE("the library's hub offsets are the cut list's, and what each hub's sockets need") {
    const Project& p = project("gd30", "gd 3 0 --cut 5/8 --radius 2m");
    const fs::path probe = p.dir / "echo_offset.scad", out = scratch() / "offset.echo";
    std::ofstream(probe) << "include <geodome.scad>\ninclude <dome_data.scad>\n"
                            "for (h = hub_types) echo(h[0], hub_offset_of(h), "
                            "socket_offset_needed(h));\n";
    const std::string cmd =
        "openscad -o " + out.string() + " " + probe.string() + " > /dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::istringstream echo(slurp(out));
    std::map<std::string, std::pair<double, double>> scad;
    for (std::string line; std::getline(echo, line);) {
        const auto q1 = line.find('"'), q2 = line.find('"', q1 + 1);
        if (line.rfind("ECHO: ", 0) != 0 || q2 == std::string::npos) {
            continue;
        }
        const auto c2 = line.find(',', q2 + 2);
        scad[line.substr(q1 + 1, q2 - q1 - 1)] = {std::stod(line.substr(q2 + 2)),
                                                  std::stod(line.substr(c2 + 1))};
    }
    REQUIRE(scad.size() == p.cut["hubs"].size());
    for (const auto& hub : p.cut["hubs"]) {
        const std::string name = hub["type"];
        INFO(name);
        REQUIRE(scad.count(name) == 1);
        const double offset = scad[name].first, needed = scad[name].second;
        CHECK(offset == doctest::Approx(hub["hubOffset"].get<double>() * mmPerUnit(p.cut)));
        CHECK(offset == doctest::Approx(expectedHubOffset(hub, kStrut)));
        CHECK(needed <= offset + 1e-6);
        CHECK(needed > offset - 0.5);
    }
    fs::remove(probe);
}

TEST_CASE("rendering fails cleanly: no openscad, a broken template, an unwritable folder") {
    const Project& p = project("gd20", "gd 2 0 --cut 1/2 --radius 1.5m --support-free off");
    auto stls = [](const fs::path& dir) {
        std::size_t n = 0;
        for (const auto& e : fs::directory_iterator(dir)) {
            const std::string f = e.path().filename().string();
            n += f.size() > 4 && f.substr(f.size() - 4) == ".stl";
            CHECK(f.find(".partial-") == std::string::npos);
        }
        return n;
    };
    // A copy without its STLs.
    const fs::path copy = scratch() / "copy";
    fs::remove_all(copy);
    fs::create_directories(copy);
    for (const auto& e : fs::directory_iterator(p.dir)) {
        if (e.path().extension() != ".stl") {
            fs::copy_file(e.path(), copy / e.path().filename());
        }
    }
    Run r = runGeodome("render " + copy.string(), "PATH=/nonexistent");
    CHECK(r.code == 5);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("openscad was not found") != std::string::npos);
    CHECK(stls(copy) == 0);
    r = runGeodome("build gd 2 0 -o " + (scratch() / "never").string() +
                   " --stl --openscad /nonexistent/openscad");
    CHECK(r.code == 5);
    CHECK(!fs::exists(scratch() / "never"));

    std::ofstream(copy / "geodome.scad", std::ios::app) << "\nthis is not openscad (\n";
    r = runGeodome("render " + copy.string() + " -j 2");
    CHECK(r.code == 5);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("rendering") != std::string::npos);
    CHECK(r.err.find("ERROR") != std::string::npos); // openscad's own message
    CHECK(stls(copy) == 0);

    std::ofstream(scratch() / "plain") << "x";
    r = runGeodome("build gd 2 0 -o " + (scratch() / "plain" / "dome").string());
    CHECK(r.code == 4);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("cannot write") != std::string::npos);
}

TEST_CASE("templates: every placeholder filled, nothing left over") {
    CHECK(fillTemplate("a @X@ b @Y@", {{"X", "1"}, {"Y", "2"}}) == "a 1 b 2");
    CHECK(fillTemplate("mail@example, @X@", {{"X", "1"}}) == "mail@example, 1");
    CHECK_THROWS_AS(fillTemplate("@X@ @Z@", {{"X", "1"}}), std::logic_error);
    CHECK_THROWS_AS(fillTemplate("@X@", {{"X", "1"}, {"W", "2"}}), std::logic_error);
    CHECK(templateText("geodome.scad").find("module hub(name)") != std::string_view::npos);
}

TEST_CASE("the fused frame mesh is closed for every class and for GP") {
    std::vector<Dome> domes;
    for (const auto& [m, n] : std::vector<std::pair<int, int>>{{1, 0}, {3, 0}, {2, 2}, {4, 1}}) {
        DomeOptions o;
        o.cut = 0.6;
        domes.push_back(makeDome(buildGeodesic(m, n, {1500}), o));
        domes.push_back(makeDome(buildGeodesic(m, n, {1500}), {}));
    }
    domes.push_back(makeDome(buildGoldberg(2, 1, {1000}), {}));
    for (const Dome& d : domes) {
        FrameMeshOptions o;
        o.strutDiameter = 21.3;
        o.sides = 12;
        const TriangleMesh mesh = fuseFrame(d, o);
        TriangleSoup soup;
        for (const auto& t : mesh.triangles) {
            soup.push_back({mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]});
        }
        const MeshCheck c = checkMesh(soup);
        CHECK(c.closed());
        CHECK(c.shells == 1);
        CHECK(c.volume > 0);
        const auto V = static_cast<long long>(d.hubs.size()),
                   E = static_cast<long long>(d.struts.size());
        CHECK(c.euler() == 2 - 2 * (E - V + 1));
    }
    // Struts too thick to fit.
    FrameMeshOptions fat;
    fat.strutDiameter = 900;
    CHECK_THROWS_AS(fuseFrame(domes[0], fat), Error);
}

TEST_CASE("plate hubs and struts render: bolt holes at the hub angles, struts at cut length") {
    const Project& p = project("plates", "gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate");
    for (const auto& hub : p.cut["hubs"]) {
        const std::string name = hub["type"];
        INFO("plate " << name);
        const TriangleSoup soup = readStl(p.dir / ("hub_" + name + ".stl"));
        checkPrintable(soup, name);
        CHECK(overhangShare(soup) < 0.01); // a flat plate, its holes straight through
        // Library defaults: 5 mm thick, 6.5 mm bolts on a 45 mm circle, lugs 1.5 bolts wide.
        for (const auto& s : hub["struts"]) {
            const double az = s["azimuth"].get<double>() * kPi / 180;
            const Vec3 bolt{45 * std::cos(az), 45 * std::sin(az), 2.5};
            CHECK_FALSE(insideSolid(soup, bolt)); // the hole
            CHECK(insideSolid(
                soup, bolt + Vec3{6 * std::cos(az), 6 * std::sin(az), 0})); // the lug around it
        }
    }
    // A strut: the chord less a socket hub's offset at each end, along z.
    const Project& s = project("gd20", "gd 2 0 --cut 1/2 --radius 1.5m --support-free off");
    const auto& strut = s.cut["struts"][0];
    const fs::path stl = scratch() / "strut.stl";
    const std::string cmd =
        "openscad --export-format binstl -o " + stl.string() + " " +
        (s.dir / ("strut_" + strut["type"].get<std::string>() + ".scad")).string() + " > " +
        (scratch() / "strut.log").string() + " 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const TriangleSoup soup = readStl(stl);
    checkPrintable(soup, "strut");
    const MeshCheck c = checkMesh(soup);
    const double mm = mmPerUnit(s.cut);
    CHECK(c.max.z - c.min.z ==
          doctest::Approx(strut["cutLength"].get<double>() * mm).epsilon(1e-6));
    CHECK(c.max.x - c.min.x == doctest::Approx(kStrut).epsilon(1e-3));
}

TEST_CASE("flat hub plates render in openscad to the plate the cut list and the sheets cut") {
    const fs::path dir = scratch() / "flat_plates";
    const Run r = runGeodome("build gd 2 0 --cut 1/2 --radius 1m --units mm --hub-style "
                             "flat-plate --strut-section rect:38x89 --plate-thickness 18mm -o " +
                             dir.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    const nlohmann::json cut = nlohmann::json::parse(slurp(dir / "cutlist.json"));
    REQUIRE(cut["plates"]["hubs"].size() == cut["hubs"].size());
    for (const auto& plate : cut["plates"]["hubs"]) {
        const std::string name = plate["hub"];
        INFO(name);
        const fs::path stl = scratch() / ("plate_" + name + ".stl");
        const std::string cmd = "openscad -o " + stl.string() + " " +
                                (dir / ("plate_" + name + ".scad")).string() + " > /dev/null 2>&1";
        REQUIRE(std::system(cmd.c_str()) == 0);
        const MeshCheck c = checkMesh(readStl(stl));
        CHECK(c.closed());
        CHECK(c.shells == 1);
        // A plate with a hole for each fixing: genus = holes, so V - E + F = 2 - 2 holes.
        const auto holes = static_cast<long long>(plate["holes"].size());
        CHECK(c.euler() == 2 - 2 * holes);
        // Its volume: the outline's area less the holes' (32-gons), times 18 mm.
        double area = 0;
        const auto& o = plate["outline"];
        for (std::size_t i = 0; i < o.size(); ++i) {
            const auto& a = o[i];
            const auto& b = o[(i + 1) % o.size()];
            area += (a[0].get<double>() * b[1].get<double>() -
                     b[0].get<double>() * a[1].get<double>()) /
                    2;
        }
        for (const auto& h : plate["holes"]) {
            const double d = h["diameter"];
            area -= 32 * d * d / 8 * std::sin(2 * kPi / 32);
        }
        CHECK(c.volume == doctest::Approx(18 * area).epsilon(1e-4));
        CHECK(c.max.z - c.min.z == doctest::Approx(18));
    }
}
