// The geodome program as a user runs it: real process, real files.
#include "cli_harness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <doctest/doctest.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <tuple>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace geodome::test;

namespace {

// One line on stderr, a non-zero exit, nothing on stdout and no output file.
void checkRejected(const std::string& args, int code, const std::string& mentions) {
    const fs::path target = scratch() / "rejected.off";
    fs::remove(target);
    const Run r = runGeodome(args + " -o " + target.string());
    INFO(args << " -> " << r.err);
    CHECK(r.code == code);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(mentions) != std::string::npos);
    CHECK(r.out.empty());
    CHECK(!fs::exists(target));
}

} // namespace

TEST_CASE("export writes OFF, OBJ and JSON to stdout or a file") {
    const Run off = runGeodome("export gd 3 0 --format off");
    CHECK(off.code == 0);
    CHECK(off.err.empty());
    CHECK(off.out.rfind("OFF\n92 180 270\n", 0) == 0);

    const fs::path file = scratch() / "gd52.json";
    const Run json = runGeodome("export gd 5 2 --format json -o " + file.string());
    CHECK(json.code == 0);
    const auto j = nlohmann::json::parse(slurp(file));
    CHECK(j["kind"] == "GD");
    CHECK(j["m"] == 5);
    CHECK(j["n"] == 2);
    CHECK(j["vertices"].size() == 392); // 10 T + 2, T = 39
    CHECK(j["faces"].size() == 780);
    for (const auto& e : fs::directory_iterator(scratch())) {
        CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
    }

    const Run gp = runGeodome("export gp 2 1 --radius 2 --dual centroid --format obj");
    CHECK(gp.code == 0);
    CHECK(gp.out.find("\nf ") != std::string::npos);
}

TEST_CASE("the same input gives byte-identical output") {
    const Run a = runGeodome("export gp 4 3 --radius 1.5 --format json");
    const Run b = runGeodome("export gp 4 3 --radius 1.5 --format json");
    CHECK(a.code == 0);
    CHECK(a.out == b.out);
    CHECK(a.out.size() > 1000);
    // A decimal-comma locale in the environment changes nothing.
    const Run c = runGeodome("export gp 4 3 --radius 1.5 --format json",
                             "LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8");
    CHECK(c.out == a.out);
}

TEST_CASE("info summarises the polyhedron") {
    const Run r = runGeodome("info gd 3 0");
    CHECK(r.code == 0);
    CHECK(r.out.find("GD(3,0)  class I  T = 9") != std::string::npos);
    CHECK(r.out.find("92 (12 of valence 5, 80 of valence 6)") != std::string::npos);
    CHECK(r.out.find("3 distinct, shortest 0.348615") != std::string::npos);
    const Run g = runGeodome("info gp 2 2");
    CHECK(g.out.find("12 pentagons, 110 hexagons") != std::string::npos);
    CHECK(g.out.find("faces planar") != std::string::npos);
    CHECK(runGeodome("info gp 5 2").out.find("class III") != std::string::npos);
    CHECK(runGeodome("info gd 4 4").out.find("class II") != std::string::npos);
}

TEST_CASE("bad input: one clear line, a non-zero exit, no output file") {
    checkRejected("export gd 0 0 --format off", 2, "not both 0: got m=0 n=0");
    checkRejected("export gd -1 2 --format off", 2, "whole numbers >= 0");
    checkRejected("export gd 2 -3 --format off", 2, "whole numbers >= 0");
    checkRejected("export gd x 2 --format off", 2, "got m=x");
    checkRejected("export gd 2.5 2 --format off", 2, "got m=2.5");
    checkRejected("export gd 3 0 --radius 0 --format off", 2,
                  "--radius must be from 1 mm to 1000 m");
    checkRejected("export gd 3 0 --radius -2 --format off", 2, "radius");
    checkRejected("export gd 3 0 --radius inf --format off", 2, "radius");
    checkRejected("export gd 3 0 --radius nan --format off", 2, "radius");
    checkRejected("export gd 3 0 --radius abc --format off", 2, "radius");
    checkRejected("export gd 3 0 --format stl", 2, "--format must be off, obj or json");
    checkRejected("export gx 3 0 --format off", 2, "kind must be gd");
    checkRejected("export gp 3 0 --dual round --format off", 2,
                  "--dual must be planar or centroid");
    checkRejected("export gd 3 0 --format off --bogus", 2, "bogus");
    checkRejected("export gd 3000 0 --format off", 3, "at most 4000000");
    checkRejected("export gd 99999999999999999999 0 --format off", 3, "too large");
    const Run none = runGeodome("");
    CHECK(none.code == 2);
    CHECK(lines(none.err) == 1);
}

TEST_CASE("an unwritable output path fails cleanly") {
    Run r = runGeodome("export gd 2 0 --format off -o /nonexistent-folder/x.off");
    CHECK(r.code == 4);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("cannot write /nonexistent-folder/x.off") != std::string::npos);

    // Under a plain file: fails for root too.
    const fs::path file = scratch() / "plain-file";
    std::ofstream(file) << "x";
    r = runGeodome("export gd 2 0 --format off -o " + (file / "x.off").string());
    CHECK(r.code == 4);
    CHECK(lines(r.err) == 1);
    CHECK(slurp(file) == "x");

    r = runGeodome("export gd 2 0 --format off -o " + scratch().string());
    CHECK(r.code == 4);
    CHECK(r.err.find("it is a folder") != std::string::npos);
}

TEST_CASE("cutlist: the 3V 5/8 dome of the issue, in metres from the radius's unit") {
    const Run r = runGeodome(
        "cutlist gd 3 0 --radius 2.5m --cut 5/8 --hub-offset 30mm --strut-diameter 16mm --stock 6m "
        "--kerf 3mm"); // a 16 mm tube: flattened, its ends clear each other from 24.5 mm out
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["schema"] == "geodome.cutlist/1");
    CHECK(j["units"] == "m");
    CHECK(j["polyhedron"]["T"] == 9);
    CHECK(j["polyhedron"]["class"] == "I");
    CHECK(j["counts"]["struts"] == 165);
    CHECK(j["counts"]["hubs"] == 61);
    const double factors[] = {0.34862, 0.40355, 0.41241};
    const int counts[] = {30, 55, 80};
    REQUIRE(j["struts"].size() == 3);
    for (int i = 0; i < 3; ++i) {
        const auto& s = j["struts"][static_cast<std::size_t>(i)];
        CHECK(s["count"] == counts[i]);
        CHECK(std::abs(s["length"].get<double>() - 2.5 * factors[i]) < 2.5 * 5e-6);
        CHECK(s["cutLength"].get<double>() ==
              doctest::Approx(s["length"].get<double>() - 0.06).epsilon(1e-12));
    }
    CHECK(j["cut"]["kept"].get<double>() == doctest::Approx(0.594).epsilon(1e-3));
    CHECK(j["plan"]["pieces"].get<int>() >= 1);
    // --units in is millimetres / 25.4.
    const auto mm =
        nlohmann::json::parse(runGeodome("cutlist gd 3 0 --radius 2500 --units mm").out);
    const auto in =
        nlohmann::json::parse(runGeodome("cutlist gd 3 0 --radius 2500mm --units in").out);
    CHECK(in["struts"][0]["length"].get<double>() ==
          doctest::Approx(mm["struts"][0]["length"].get<double>() / 25.4).epsilon(1e-12));
}

TEST_CASE("cutlist JSON validates against schema/cutlist.schema.json") {
    const std::string cases[] = {
        "gd 3 0 --cut 5/8 --stock 6 --kerf 3mm --panel-thickness 12mm",
        "gd 2 0",
        "gp 2 1 --cut 1/2 --radius 1200mm",
        "gp 3 0 --dual centroid",
        "gd 5 2 --cut 0.5 --up face --flat-base --radius 8ft --units ft",
        "gd 2 2 --cut 3/8 --up edge --hub-offset 10mm --overlap 20mm --strut-diameter 6mm",
        "gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m",
        "gp 2 1 --cut 1/2 --riser 0.2 --riser-bracing none --strut-diameter 10mm",
        "gd 3 0 --cut 5/8 --radius 3m --hub-style flat-plate --strut-section rect:38x89",
        "gd 2 0 --cut 1/2 --radius 2m --hub-style flat-plate --plate-thickness 3mm",
        "gp 2 1 --radius 150mm --hub-style none",
        "gd 5 2 --radius 200mm", // the default strut cannot reach: panels alone
        "gd 5 0 --cut 5/8 --radius 3m --merge-within 5mm",
    };
    std::string files;
    int i = 0;
    for (const std::string& c : cases) {
        const fs::path f = scratch() / ("cut" + std::to_string(i++) + ".json");
        const Run r = runGeodome("cutlist " + c + " -o " + f.string());
        INFO(c << ": " << r.err);
        REQUIRE(r.code == 0);
        files += " " + f.string();
    }
    const std::string cmd = std::string("/usr/bin/python3 ") + GEODOME_SOURCE_DIR +
                            "/tests/validate_schema.py " + GEODOME_SOURCE_DIR +
                            "/schema/cutlist.schema.json" + files + " > " +
                            (scratch() / "schema.log").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    INFO(slurp(scratch() / "schema.log"));
    CHECK(status == 0);
    CHECK(slurp(scratch() / "schema.log") == "13 valid\n");
}

TEST_CASE("info prints the cut list as tables, inches to 1/16, and writes CSV") {
    const fs::path dir = scratch() / "csv";
    const Run r = runGeodome("info gd 3 0 --radius 8ft --units in --cut 5/8 --csv " + dir.string());
    REQUIRE(r.code == 0);
    CHECK(r.out.find("STRUTS (in;") != std::string::npos);
    // 0.34862 x 96 in = 33.468 in: 33 7/16" to the nearest sixteenth.
    CHECK(r.out.find("33 7/16\"") != std::string::npos);
    CHECK(r.out.find("HUBS") != std::string::npos);
    CHECK(r.out.find("PANELS") != std::string::npos);
    const std::string struts = slurp(dir / "struts.csv");
    CHECK(struts.rfind("type,count,length,", 0) == 0);
    // One row per type: the three chords of 3V, each split by the socket offsets at its
    // two ends, 165 struts in all (as cutlist counts them).
    std::size_t total = 0, rows = 0;
    for (std::size_t at = struts.find('\n') + 1; at < struts.size();
         at = struts.find('\n', at) + 1) {
        const std::string row = struts.substr(at, struts.find('\n', at) - at);
        const auto c1 = row.find(','), c2 = row.find(',', c1 + 1), c3 = row.find(',', c2 + 1);
        total += std::stoul(row.substr(c1 + 1, c2 - c1 - 1));
        const double factor = std::stod(row.substr(c3 + 1));
        INFO(row);
        CHECK((std::abs(factor - 0.34862) < 1e-5 || std::abs(factor - 0.40355) < 1e-5 ||
               std::abs(factor - 0.41241) < 1e-5));
        ++rows;
    }
    CHECK(total == 165);
    CHECK(lines(struts) == rows + 1);
    CHECK(slurp(dir / "hubs.csv").find("H1,") != std::string::npos);
    CHECK(slurp(dir / "panels.csv").find("P1,3,") != std::string::npos);
}

TEST_CASE("bad cut-list input: one clear line and a non-zero exit") {
    auto rejected = [](const std::string& args, const std::string& mentions) {
        const fs::path target = scratch() / "bad-cut.json";
        fs::remove(target);
        const Run r = runGeodome("cutlist " + args + " -o " + target.string());
        INFO(args << " -> " << r.err);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find(mentions) != std::string::npos);
        CHECK(!fs::exists(target));
    };
    rejected("gd 3 0 --cut 0", "--cut must be a fraction");
    rejected("gd 3 0 --cut 1.5", "--cut must be a fraction");
    rejected("gd 3 0 --cut -1/2", "--cut must be a fraction");
    rejected("gd 3 0 --cut 5/0", "zero denominator");
    rejected("gd 3 0 --cut half", "--cut must be a fraction");
    rejected("gd 3 0 --radius 2.5m --stock 0.5m", "shorter than the longest strut");
    rejected("gd 3 0 --radius 2.5m --stock 6m --kerf -3mm",
             "--kerf must be 0 or from 0.001 mm to 1 m");
    rejected("gd 3 0 --radius 2.5m --hub-offset 600mm", "with no length");
    rejected("gd 3 0 --radius 2.5m --units furlong", "--units must be mm, cm, m, in or ft");
    rejected("gd 3 0 --radius 2.5furlong", "unknown unit 'furlong'");
    rejected("gd 3 0 --up sideways", "--up must be vertex, face or edge");
    rejected("gp 2 1 --cut 1/2 --flat-base", "GD domes");
    const Run csv = runGeodome("info gd 2 0 --csv /proc/no-such/dir");
    CHECK(csv.code == 4);
    CHECK(lines(csv.err) == 1);
}

TEST_CASE("messages a maker can act on") {
    // An unknown command is named, with the commands there are.
    const Run unknown = runGeodome("frobnicate");
    CHECK(unknown.code == 2);
    CHECK(lines(unknown.err) == 1);
    CHECK(unknown.err.find("unknown command 'frobnicate'") != std::string::npos);
    CHECK(unknown.err.find("export, info, cutlist, build, render") != std::string::npos);

    // Lengths carry units and four digits. The longest strut of a 3V 5/8 dome of radius 2 m
    // is C, chord factor 0.41241 (the published table): 824.8 mm, cut 2 x 40 mm shorter by
    // plate hubs with a 40 mm hub offset: 744.8 mm, and 3 mm for the saw (--saw-kerf's
    // default): 747.8 mm.
    const Run stock = runGeodome("info gd 3 0 --cut 5/8 --radius 2m --units m --stock 10mm "
                                 "--hub-style plate --hub-offset 40 --bolt-circle 60");
    CHECK(stock.code == 2);
    CHECK(stock.err.find("--stock 10 mm is shorter than the longest strut plus kerf (747.8 mm)") !=
          std::string::npos);
    const Run cut = runGeodome("info gd 3 0 --cut 1.5");
    CHECK(cut.err.find("got 1.5\n") != std::string::npos);

    // Struts too thick for a small dome: name the option the maker gave, and the largest
    // diameter that fits, which does fit. (The default strut makes a panel job instead.)
    const fs::path out = scratch() / "too-thick";
    fs::remove_all(out);
    const Run thick =
        runGeodome("build gd 5 2 --radius 200mm --strut-diameter 21.3mm -o " + out.string());
    CHECK(thick.code == 2);
    CHECK(lines(thick.err) == 1);
    CHECK(thick.err.find("--strut-diameter 21.3 mm is too thick") != std::string::npos);
    CHECK(thick.err.find("--hub-offset") == std::string::npos);
    CHECK(!fs::exists(out));
    const auto at = thick.err.find("at most ");
    REQUIRE(at != std::string::npos);
    const std::string widest = thick.err.substr(at + 8, thick.err.find(" mm fits") - at - 8);
    CHECK(std::stod(widest) > 5);
    CHECK(runGeodome("build gd 5 2 --radius 200mm --strut-diameter " + widest + "mm -o " +
                     out.string())
              .code == 0);

    // -j 0 is refused, not taken silently.
    const Run jobs = runGeodome("render " + out.string() + " -j 0");
    CHECK(jobs.code == 2);
    CHECK(jobs.err.find("-j must be a whole number from 1 to 64") != std::string::npos);
}

TEST_CASE("export with dome options writes the dome as built, its parts named by type") {
    // The published 3V 5/8 dome (../shared/reference/class-I-published.md): 165 struts,
    // 0.34862 x 30, 0.40355 x 55, 0.41241 x 80; 15 4-way, 6 5-way and 40 6-way hubs.
    const Run r = runGeodome("export gd 3 0 --cut 5/8 --radius 2 --format json");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    const auto& vertices = j["vertices"];
    REQUIRE(vertices.size() == 61);
    CHECK(j["faces"].size() == 105);
    REQUIRE(j["edges"].size() == 165);
    REQUIRE(j["strutTypes"].size() == 165);
    REQUIRE(j["hubTypes"].size() == 61);
    REQUIRE(j["panelTypes"].size() == 105);
    std::map<std::string, std::vector<double>> factors;
    std::vector<int> valence(61, 0);
    for (std::size_t e = 0; e < 165; ++e) {
        const std::size_t a = j["edges"][e][0], b = j["edges"][e][1];
        REQUIRE(a < b);
        REQUIRE(b < 61);
        ++valence[a];
        ++valence[b];
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
            const double d = vertices[a][k].get<double>() - vertices[b][k].get<double>();
            d2 += d * d;
        }
        factors[j["strutTypes"][e]].push_back(std::sqrt(d2) / 2);
    }
    const std::map<std::string, std::pair<double, std::size_t>> published = {
        {"A", {0.34862, 30}}, {"B", {0.40355, 55}}, {"C", {0.41241, 80}}};
    REQUIRE(factors.size() == 3);
    for (const auto& [name, fs] : factors) {
        const std::string& type = name;
        INFO("strut " << type);
        CHECK(fs.size() == published.at(type).second);
        for (double f : fs) {
            CHECK(f == doctest::Approx(published.at(type).first).epsilon(2e-5));
        }
    }
    std::map<int, int> byValence;
    for (int v : valence) {
        ++byValence[v];
    }
    CHECK(byValence == std::map<int, int>{{4, 15}, {5, 6}, {6, 40}});
    // A hub type is one valence; a panel's corners are the dome's hubs.
    std::map<std::string, std::set<int>> hubValences;
    for (std::size_t v = 0; v < 61; ++v) {
        hubValences[j["hubTypes"][v]].insert(valence[v]);
    }
    for (const auto& [name, vs] : hubValences) {
        const std::string& type = name;
        CHECK_MESSAGE(vs.size() == 1, type);
    }
    for (const auto& f : j["faces"]) {
        CHECK(f.size() == 3);
        for (const auto& v : f) {
            CHECK(v.get<std::size_t>() < 61);
        }
    }
    // OFF counts the struts as its edges; OBJ has the same hubs.
    CHECK(runGeodome("export gd 3 0 --cut 5/8 --format off").out.rfind("OFF\n61 105 165\n", 0) ==
          0);
    const std::string obj = runGeodome("export gd 3 0 --cut 5/8 --format obj").out;
    std::size_t objVertices = 0;
    for (auto at = obj.find("\nv "); at != std::string::npos; at = obj.find("\nv ", at + 1)) {
        ++objVertices;
    }
    CHECK(objVertices == 61);
    // Without a dome option it is the sphere, as before: no parts, no types.
    const auto sphere = nlohmann::json::parse(runGeodome("export gd 3 0 --format json").out);
    CHECK(sphere["vertices"].size() == 92);
    CHECK(!sphere.contains("edges"));
    // A bad dome option is refused like any other.
    checkRejected("export gd 3 0 --cut 2 --format off", 2, "--cut must be a fraction");
}

TEST_CASE("one unit rule: a bare part length is millimetres, whatever the radius's unit") {
    // Issue 22: --socket-depth 30 on a 2 m dome was 30 m. Read by hand: 30 mm, 0.3 mm, 3 mm.
    const fs::path dir = scratch() / "units";
    fs::remove_all(dir);
    const Run r = runGeodome("build gd 3 0 --cut 5/8 --radius 2m --socket-depth 30 --clearance "
                             "0.3 --wall 3 --strut-diameter 21.3 -o " +
                             dir.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    const std::string data = slurp(dir / "dome_data.scad");
    CHECK(data.find("socket_depth = 30.0;") != std::string::npos);
    CHECK(data.find("clearance = 0.3;") != std::string::npos);
    CHECK(data.find("wall = 3.0;") != std::string::npos);
    CHECK(data.find("strut_diameter = 21.3;") != std::string::npos);
    // The radius, --riser and --door stay in the output units (metres here), and a unit
    // always says what it says: 1.2in is 30.48 mm.
    const fs::path inches = scratch() / "units-in";
    fs::remove_all(inches);
    REQUIRE(
        runGeodome("build gd 3 0 --cut 5/8 --radius 2 --socket-depth 1.2in -o " + inches.string())
            .code == 0);
    const std::string inData = slurp(inches / "dome_data.scad");
    const auto depth = inData.find("socket_depth = ");
    REQUIRE(depth != std::string::npos);
    CHECK(std::stod(inData.substr(depth + 15)) == doctest::Approx(30.48).epsilon(1e-12));
    // Off by a factor of 1000: refused, with both readings. 30 m is past every socket; 3 m
    // is a possible socket, but not on a dome of radius 2 m.
    const Run huge = runGeodome("build gd 3 0 --cut 5/8 --radius 2m --socket-depth 30m -o " +
                                (scratch() / "units-big").string());
    CHECK(huge.code == 2);
    CHECK(lines(huge.err) == 1);
    CHECK(huge.err.find("--socket-depth must be from 0.1 mm to 10 m: got '30m'") !=
          std::string::npos);
    CHECK(huge.err.find("--socket-depth 30 (30 mm") != std::string::npos);
    const Run big = runGeodome("build gd 3 0 --cut 5/8 --radius 2m --socket-depth 3m -o " +
                               (scratch() / "units-big").string());
    CHECK(big.code == 2);
    CHECK(lines(big.err) == 1);
    CHECK(big.err.find("--socket-depth 3 m is larger than the dome's radius (2 m)") !=
          std::string::npos);
    CHECK(big.err.find("3 mm") != std::string::npos);
    const Run small = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 2m --kerf 0.003");
    CHECK(small.code == 2);
    CHECK(lines(small.err) == 1);
    CHECK(small.err.find("--kerf 0.003 is read as 0.003 mm") != std::string::npos);
    CHECK(small.err.find("3 mm") != std::string::npos);
    CHECK(!fs::exists(scratch() / "units-big"));
    // --clearance and --wall blame themselves, not --strut-diameter.
    const Run wall = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 2m --wall 5m");
    CHECK(wall.err.find("--wall") == wall.err.find("geodome: error: ") + 16);
}

TEST_CASE("plate hubs: --bolt-hole and --bolt-circle, and where to drill and flatten each end") {
    // By hand: the strut ends at hub offset - overlap = 10 - 20 = -10 mm from the hub centre
    // (past it), so the hole on the 40 mm circle is 40 + 10 = 50 mm from the strut's end; the
    // end is flattened one and a half holes past it, 50 + 1.5 x 6 = 59 mm.
    // (A 6 mm tube, whose flattened ends clear each other from 9 mm out.)
    const std::string dome = "gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate --hub-offset 10 "
                             "--overlap 20 --bolt-hole 6 --bolt-circle 40 --strut-diameter 6";
    const Run r = runGeodome("cutlist " + dome);
    INFO(r.err);
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["options"]["boltCircle"].get<double>() == doctest::Approx(0.040));
    for (const auto& s : j["struts"]) {
        CHECK(s["plateEnd"]["holeFromEnd"].get<double>() == doctest::Approx(0.050));
        CHECK(s["plateEnd"]["flatLength"].get<double>() == doctest::Approx(0.059));
        CHECK(s["plateEnd"]["boltHole"].get<double>() == doctest::Approx(0.006));
        // The cut length is the chord less the offsets plus the overlaps: + 20 mm.
        CHECK(s["cutLength"].get<double>() ==
              doctest::Approx(s["length"].get<double>() + 0.020).epsilon(1e-12));
        // The drilling jig's setting: the holes sit on the bolt circle round each hub
        // centre, so they are the chord less two bolt circles apart, whatever the offset.
        CHECK(s["plateEnd"]["holeToHole"].get<double>() ==
              doctest::Approx(s["length"].get<double>() - 2 * 0.040).epsilon(1e-12));
    }
    // The plates get the same holes on the same circle.
    const fs::path dir = scratch() / "plates";
    fs::remove_all(dir);
    REQUIRE(runGeodome("build " + dome + " -o " + dir.string()).code == 0);
    const std::string data = slurp(dir / "dome_data.scad");
    CHECK(data.find("plate_bolt = 6.0;") != std::string::npos);
    CHECK(data.find("plate_bolt_circle = 40.0;") != std::string::npos);
    // And the same in info's table and struts.csv.
    const fs::path csv = scratch() / "plates-csv";
    fs::remove_all(csv);
    const Run info = runGeodome("info " + dome + " --units mm --csv " + csv.string());
    CHECK(info.out.find("STRUT ENDS on plate hubs: at each end, drill a 6.0 mm hole") !=
          std::string::npos);
    // In mm to a tenth, as a rule reads, in metric; to 1/32 in in imperial, never in feet:
    // 50 mm is 1 31/32" (1.9685 in, 62.99 / 32), 59 mm 2 5/16" (2.3228 in, 74.33 / 32).
    CHECK(info.out.find("     50.0 mm") != std::string::npos);
    const Run inches = runGeodome("info " + dome + " --units ft");
    CHECK(inches.out.find("1 31/32\"") != std::string::npos);
    CHECK(inches.out.find("2 5/16\"") != std::string::npos);
    CHECK(slurp(csv / "struts.csv").find(",50.000000,59.000000,") != std::string::npos);
    // A hole with less than its own width of strut before the end is refused, saying how.
    const Run tight = runGeodome(
        "cutlist gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate --bolt-hole 6 --bolt-circle 5");
    CHECK(tight.code == 2);
    CHECK(lines(tight.err) == 1);
    CHECK(tight.err.find("change --bolt-circle, --hub-offset or --overlap") != std::string::npos);
    // Socket hubs have nothing to drill.
    const auto sockets =
        nlohmann::json::parse(runGeodome("cutlist gd 2 0 --cut 1/2 --radius 1.5m").out);
    CHECK(sockets["struts"][0]["plateEnd"].is_null());
}

TEST_CASE("socket hubs: each hub its own offset, each strut its own two hubs' (by hand)") {
    // The icosahedron: five struts 60 degrees apart at every hub, so a 21.3 mm strut with
    // 0.3 mm clearance and the default wall, 2 perimeters of 0.45 mm lines from each face
    // (1.8 mm), ends (10.65 + 0.3 + 0.9) / sin 30 = 23.7 mm out, 24 mm rounded up to half a
    // millimetre; the 1 m sphere's edge is 4 / sqrt(10 + 2 sqrt 5) = 1.0514622 m, so every
    // strut is cut to 1.0034622 m.
    const auto ico = nlohmann::json::parse(runGeodome("cutlist gd 1 0 --radius 1m").out);
    REQUIRE(ico["struts"].size() == 1);
    CHECK(ico["options"]["hubOffset"].is_null());
    CHECK(ico["hubs"][0]["hubOffset"].get<double>() == doctest::Approx(0.024).epsilon(1e-12));
    CHECK(ico["struts"][0]["cutLength"].get<double>() ==
          doctest::Approx(4 / std::sqrt(10 + 2 * std::sqrt(5.0)) - 0.048).epsilon(1e-12));
    // A riser's tight brace corners make the base hubs' offsets larger, and no other hub's:
    // the dome's own hubs, and the struts between two of them, are as without the riser.
    const std::string dome = "cutlist gd 3 0 --cut 5/8 --radius 3m --strut-diameter 29.5mm";
    const auto plain = nlohmann::json::parse(runGeodome(dome).out);
    const auto raised = nlohmann::json::parse(runGeodome(dome + " --riser 0.6m").out);
    std::map<std::string, double> offsets; // non-base hubs by their sockets' strut lengths
    auto key = [](const nlohmann::json& cut, const nlohmann::json& hub) {
        std::string k;
        for (const auto& s : hub["struts"]) {
            for (const auto& t : cut["struts"]) {
                if (t["type"] == s["strut"]) {
                    k += fmt::format("{:.6f} ", t["length"].get<double>());
                }
            }
        }
        return k;
    };
    double largestPlain = 0, largestRaisedBase = 0;
    for (const auto& hub : plain["hubs"]) {
        largestPlain = std::max(largestPlain, hub["hubOffset"].get<double>());
        if (!hub["base"].get<bool>()) {
            offsets[key(plain, hub)] = hub["hubOffset"];
        }
    }
    std::size_t compared = 0;
    for (const auto& hub : raised["hubs"]) {
        const double h = hub["hubOffset"];
        if (hub["base"].get<bool>() || hub["ground"].get<bool>()) {
            largestRaisedBase = std::max(largestRaisedBase, h);
            continue;
        }
        INFO(hub["type"]);
        REQUIRE(offsets.count(key(raised, hub)) == 1);
        CHECK(h == offsets[key(raised, hub)]);
        CHECK(h < largestPlain + 1e-12);
        ++compared;
    }
    CHECK(compared >= 2);
    CHECK(largestRaisedBase > 1.5 * largestPlain); // the corner that used to grow every hub
}

TEST_CASE("input as people type it: suggestions, lengths, sheets, pressures (issue 26)") {
    // A mistyped option or command names the nearest; a missing argument says what the
    // command takes, with an example; "gd3" is split back.
    const Run radus = runGeodome("info gd 3 0 --radus 2m");
    CHECK(radus.code == 2);
    CHECK(lines(radus.err) == 1);
    CHECK(radus.err.find("unknown option --radus for info; did you mean --radius?") !=
          std::string::npos);
    const Run diameter = runGeodome("build gd 3 0 --strut-diamter 20mm -o x");
    CHECK(diameter.err.find("did you mean --strut-diameter?") != std::string::npos);
    const Run biuld = runGeodome("biuld gd 3 0");
    CHECK(biuld.code == 2);
    CHECK(biuld.err.find("did you mean build?") != std::string::npos);
    const Run joined = runGeodome("info gd3 0");
    CHECK(joined.code == 2);
    CHECK(lines(joined.err) == 1);
    CHECK(joined.err.find("write the kind and the numbers apart: geodome info gd 3 0") !=
          std::string::npos);
    const Run missing = runGeodome("cutlist gd 3");
    CHECK(missing.err.find("cutlist takes KIND M N") != std::string::npos);
    CHECK(missing.err.find("geodome cutlist gd 3 0") != std::string::npos);

    // One length, however it is typed: the same cut list, byte for byte.
    const Run metric = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 2m");
    REQUIRE(metric.code == 0);
    for (const char* r : {"\"2 m\"", "2 m", "2000mm", "2M", "\"2000 MM\"", "200cm"}) {
        const Run same =
            runGeodome(std::string("cutlist gd 3 0 --cut 5/8 --units m --radius ") + r);
        INFO(r << ": " << same.err);
        CHECK(same.code == 0);
        CHECK(same.out == metric.out);
    }
    // 6'6" is 78 in: the same struts as 78in, in inches.
    const Run inches = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 78in");
    REQUIRE(inches.code == 0);
    for (const char* r : {"\"6'6\\\"\" --units in", "6ft6in --units in", "6ft 6in --units in",
                          "\"6' 6\\\"\" --units in"}) {
        const Run same = runGeodome(std::string("cutlist gd 3 0 --cut 5/8 --radius ") + r);
        INFO(r << ": " << same.err);
        CHECK(same.code == 0);
        CHECK(same.out == inches.out);
    }
    // Fractions of an inch for a part: 1/8in of saw kerf is 3.175 mm.
    const Run kerf = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 2m --units mm --stock 6m "
                                "--saw-kerf 1/8in --hub-style plate");
    REQUIRE(kerf.code == 0);
    const auto k = nlohmann::json::parse(kerf.out);
    CHECK(k["options"]["kerf"].get<double>() == doctest::Approx(3.175).epsilon(1e-12));

    // Paper by name, true to size: A4 is 210 x 297 mm, Letter 8.5 x 11 in.
    struct Paper {
        const char* name;
        const char* w;
        const char* h;
    };
    for (const Paper& paper :
         {Paper{"A4", "210.000mm", "297.000mm"}, Paper{"letter", "215.900mm", "279.400mm"},
          Paper{"A3-landscape", "420.000mm", "297.000mm"}}) {
        const std::string sheet = paper.name, w = paper.w, h = paper.h;
        const fs::path dir = scratch() / (std::string("sheet-") + sheet);
        fs::remove_all(dir);
        const Run b = runGeodome(std::string("build gp 2 1 --radius 100mm --strut-diameter 2mm "
                                             "--tabs --sheet ") +
                                 sheet + " -o " + dir.string());
        INFO(sheet << ": " << b.err);
        REQUIRE(b.code == 0);
        const std::string svg = slurp(dir / "net-1.svg");
        CHECK(svg.find(std::string("width=\"") + w + "\" height=\"" + h + "\"") !=
              std::string::npos);
    }
    const Run a9 =
        runGeodome("build gp 2 1 --radius 100mm --sheet A9 -o " + (scratch() / "a9").string());
    CHECK(a9.code == 2);
    CHECK(a9.err.find("A0-A5, Letter, Legal, Tabloid") != std::string::npos);

    // Pressures in any case that cannot mislead: kpa is kPa; mpa is refused (milli, not mega).
    const fs::path json = scratch() / "pressure.json";
    const std::string analyze = "analyze gd 3 0 --cut 1/2 --radius 2m --section emt-1 "
                                "--material steel --json " +
                                json.string() + " --load ";
    REQUIRE(runGeodome(analyze + "snow=1kPa").code == 0);
    const auto kPa = nlohmann::json::parse(slurp(json));
    for (const char* load : {"snow=1kpa", "snow=1KPA", "\"snow=1 kPa\"", "snow=1 kPa"}) {
        const Run same = runGeodome(analyze + load);
        INFO(load << ": " << same.err);
        CHECK(same.code == 0);
        const auto a = nlohmann::json::parse(slurp(json));
        CHECK(a["cases"][0]["reactions"] == kPa["cases"][0]["reactions"]);
        CHECK(a["maxDisplacement"]["value"] == kPa["maxDisplacement"]["value"]);
    }
    CHECK(runGeodome("analyze gd 3 0 --cut 1/2 --radius 2m --section emt-1 "
                     "--material E=200000mpa,G=80GPa,fy=250MPa,density=7850 --load self")
              .code == 2);

    // A level base is called one; a door too high names the riser that holds it, which does.
    const Run level = runGeodome("info gd 3 0 --cut 0.05");
    CHECK(level.out.find("a level ring whose hubs keep 3 struts") != std::string::npos);
    CHECK(level.out.find("zigzag") == std::string::npos);
    const Run high = runGeodome("info gd 3 0 --cut 5/8 --radius 3m --door 2.3m");
    CHECK(high.code == 2);
    const auto at = high.err.find("add --riser ");
    REQUIRE(at != std::string::npos);
    const std::string riser = high.err.substr(at + 12, high.err.find(',', at) - at - 12);
    INFO(riser);
    CHECK(runGeodome("info gd 3 0 --cut 5/8 --radius 3m --door 2.3m --riser \"" + riser + "\"")
              .code == 0);
}

TEST_CASE("fit: the radius that wastes least stock, listed and built (issue 25)") {
    // The 2V 1/2 dome of test_fab's hand calculation, through the program, with plate hubs
    // on a 4 mm rod at a 20 mm offset: two B (0.618034 R - 40 mm) fill a 10 ft stick at
    // R = (1524 + 40) / 0.618034 = 2530.60 mm, 2530.6 mm first, 33 sticks; --apply builds it,
    // and the folder's cut list packs as fit said.
    const fs::path out = scratch() / "fit";
    fs::remove_all(out);
    const Run r = runGeodome("fit gd 2 0 --cut 1/2 --hub-style plate --strut-diameter 4mm "
                             "--hub-offset 20mm --saw-kerf 0 --stock 10ft --radius 2m..3m --best 3 "
                             "--apply -o " +
                             out.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("\n2.5306 m           33") != std::string::npos);
    CHECK(r.out.find("17 x B+B, 1 x B+A, 14 x A+A, 1 x A") != std::string::npos);
    const auto cut = nlohmann::json::parse(slurp(out / "cutlist.json"));
    CHECK(cut["radius"].get<double>() == doctest::Approx(2.5306).epsilon(1e-12));
    CHECK(cut["plan"]["pieces"].get<std::size_t>() == 33);
    // Refused: no range, no stock, a range no strut fits.
    CHECK(runGeodome("fit gd 2 0 --cut 1/2 --stock 10ft --radius 2m").code == 2);
    CHECK(runGeodome("fit gd 2 0 --cut 1/2 --radius 2m..3m").code == 2);
    CHECK(runGeodome("fit gd 2 0 --cut 1/2 --stock 1m --radius 2m..3m").code == 2);
    CHECK(runGeodome("fit gd 2 0 --cut 1/2 --stock 10ft --radius 3m..2m").code == 2);

    // Or the hub offset at one radius: at 2500 mm, two B (0.618034 R = 1545.085 mm) fill a
    // 10 ft stick at an offset of (1545.085 - 1524) / 2 = 10.54 mm, shown and built rounded
    // up to 10.6 mm so that no strut is cut too long.
    const fs::path off = scratch() / "fit-offset";
    fs::remove_all(off);
    const Run o = runGeodome(
        "fit gd 2 0 --cut 1/2 --radius 2500mm --units mm --stock 10ft "
        "--hub-offset 0..40 --bolt-circle 60mm --strut-diameter 4mm --saw-kerf 0 --apply -o " +
        off.string());
    INFO(o.err);
    REQUIRE(o.code == 0);
    CHECK(o.out.find("\n10.6 mm            33") != std::string::npos);
    const auto oc = nlohmann::json::parse(slurp(off / "cutlist.json"));
    CHECK(oc["options"]["hubOffset"].get<double>() == doctest::Approx(10.6).epsilon(1e-12));
    CHECK(oc["plan"]["pieces"].get<std::size_t>() == 33);
    CHECK(oc["struts"][1]["cutLength"].get<double>() ==
          doctest::Approx(2500 * 2 * std::sin(18 * 3.14159265358979323846 / 180) - 21.2));
    CHECK(runGeodome("fit gd 2 0 --cut 1/2 --stock 10ft --radius 2m..3m --hub-offset 0..40").code ==
          2);
    CHECK(runGeodome("fit gd 2 0 --cut 1/2 --stock 10ft --radius 2m --hub-offset 40..10").code ==
          2);
}

TEST_CASE("the bill of materials: counts, bolt lengths and costs by hand (issue 25)") {
    // 3V 5/8, socket hubs with a 6.5 mm bolt hole: 165 struts, 330 strut ends; 10% spare is
    // 363 bolts and nuts and 726 washers. A bolt across the socket clamps its outer
    // diameter, 21.3 + 2 x 0.3 + 2 x 1.8 = 25.5 mm (the default wall, 2 perimeters of
    // 0.45 mm lines from each face), with two 1.6 mm washers, a 5.2 mm nut and two 1 mm
    // threads: 35.9 mm, so M6 x 40. Priced: 363 x 0.25 = 90.75.
    const fs::path prices = scratch() / "prices.csv";
    writeFile(prices, "item,price\nstrut,1.5\nbolt,0.25\nnut M6,0.05\nwasher,0.03\nanchor,9\n");
    const fs::path out = scratch() / "bom";
    fs::remove_all(out);
    const Run b = runGeodome("build gd 3 0 --cut 5/8 --radius 2m --bolt-hole 6.5mm --prices " +
                             prices.string() + " -o " + out.string());
    INFO(b.err);
    REQUIRE(b.code == 0);
    const std::string csv = slurp(out / "bom.csv");
    INFO(csv);
    CHECK(csv.find("bolt M6 x 40,bolt,363,pcs,") != std::string::npos);
    CHECK(csv.find("35.9 mm; 330 strut ends and 10% spare") != std::string::npos);
    CHECK(csv.find(",0.25,90.75\n") != std::string::npos);
    CHECK(csv.find("nut M6,nut,363,pcs,") != std::string::npos);
    CHECK(csv.find("washer M6,washer,726,pcs,") != std::string::npos);
    CHECK(csv.find("anchor,anchor,15,pcs,") != std::string::npos);
    // The struts by type add up to the cut list's 165 at 1.50 each: 247.50; the total is
    // struts, bolts, nuts, washers and anchors: 247.5 + 90.75 + 18.15 + 21.78 + 135.
    CHECK(csv.find("total,,,,,,513.18\n") != std::string::npos);
    const std::string html = slurp(out / "index.html");
    CHECK(html.find("<table id=\"bom\">") != std::string::npos);
    // The prices are not in the manifest (it never names a file outside the folder), and a
    // rebuild from it works, its bill of materials unpriced.
    CHECK(slurp(out / "geodome.json").find("prices") == std::string::npos);
    const Run again = runGeodome("build --from " + (out / "geodome.json").string() + " --force");
    CHECK(again.code == 0);
    // 2V 1/2 with plate hubs and a 21.3 mm tube of 0.057 in walls: the bolt clamps the 5 mm
    // plate and the flattened end, 2 x 1.4478 mm: 7.90 mm, and so 18.3 mm: M6 x 20; 10 ft
    // sticks by the plan.
    const Run plate = runGeodome("info gd 2 0 --cut 1/2 --radius 2.4658m --hub-style plate "
                                 "--stock 10ft --section tube:21.3mm,1.4478mm --material steel "
                                 "--load self");
    CHECK(plate.out.find("bolt M6 x 20") != std::string::npos);
    CHECK(plate.out.find("stock 3.0480 m                    33 pcs") != std::string::npos);
    // A price file that is not item,price: one line naming the line.
    writeFile(prices, "item,price\nstrut,cheap\n");
    const Run bad = runGeodome("info gd 2 0 --cut 1/2 --prices " + prices.string());
    CHECK(bad.code == 2);
    CHECK(bad.err.find("--prices line 2") != std::string::npos);
}

TEST_CASE("flat hub plates in every file: cut list, sheets, DXF, SCAD, bill, report (issue 25)") {
    const fs::path out = scratch() / "flat";
    const std::string dome = "gd 2 0 --cut 1/2 --radius 1m --hub-style flat-plate "
                             "--strut-section rect:38x89 --units mm";
    const Run r = runGeodome("build " + dome + " --sheet 1220x610mm -o " + out.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("hub types (flat plates, cut from sheet)") != std::string::npos);
    // 2V 1/2: 26 hubs, so 52 plates, each drawn on a sheet, with a DXF beside it.
    std::size_t drawn = 0, holes = 0;
    for (int s = 1; fs::exists(out / ("plates-" + std::to_string(s) + ".svg")); ++s) {
        const std::string svg = slurp(out / ("plates-" + std::to_string(s) + ".svg"));
        CHECK(fs::exists(out / ("plates-" + std::to_string(s) + ".dxf")));
        for (std::size_t at = 0; (at = svg.find("<path id=\"plate-", at)) != std::string::npos;
             ++at) {
            ++drawn;
        }
        for (std::size_t at = 0; (at = svg.find("data-hole=\"", at)) != std::string::npos; ++at) {
            ++holes;
        }
    }
    CHECK(drawn == 52);
    // A bolt and two screws at each of the 65 struts' two ends, in each plate.
    CHECK(holes == 2 * 65 * 3 * 2);
    // No printed hubs; a SCAD plate for each hub type.
    CHECK_FALSE(fs::exists(out / "hub_H1.scad"));
    CHECK(slurp(out / "plate_H1.scad").find("linear_extrude(height = 12.0)") != std::string::npos);
    const std::string bom = slurp(out / "bom.csv");
    CHECK(bom.find("plate H1,plate,") != std::string::npos);
    CHECK(bom.find("plate sheet 1220.0 x 610.0 mm x 12.0 mm,plate sheet,") != std::string::npos);
    CHECK(bom.find("screw 5 x ") != std::string::npos);
    CHECK(bom.find("filament") == std::string::npos);
    // Four screws at each end: 65 struts, 130 ends, 520 and 10% spare.
    CHECK(bom.find(",screw,572,pcs,") != std::string::npos);
    const std::string html = slurp(out / "index.html");
    CHECK(html.find("id=\"plates\"") != std::string::npos);
    CHECK(html.find("plates-1.dxf") != std::string::npos);
    const Run info = runGeodome("info " + dome);
    CHECK(info.out.find("PLATES (two a hub") != std::string::npos);
    CHECK(info.out.find("STRUT ENDS on flat plates") != std::string::npos);
    // The cut list's cut lengths and the plates' radii are the same in every file.
    const std::string json = slurp(out / "cutlist.json");
    CHECK(json.find("\"plates\": {") != std::string::npos);

    // What flat plates refuse, each in one line.
    const std::pair<std::string, std::string> bad[] = {
        {"--hub-style flat-plate --bolt-circle 50mm", "--bolt-circle does not apply"},
        {"--hub-style flat-plate --hub-offset 20mm", "--hub-offset does not apply"},
        {"--strut-section rect:38x89", "add --hub-style flat-plate"},
        {"--hub-style flat-plate --strut-section rect:38", "rect takes WxH"},
        {"--hub-style flat-plate --strut-section square", "must be round or rect:WxH"},
        {"--hub-style flat-plate --strut-section rect:20x89", "needs struts at least 30 mm"},
        {"--hub-style flat-plate --strut-section rect:38x89 --cut 5/8 --riser 0.5m",
         "fall too steeply over its plates"},
    };
    for (const auto& bad1 : bad) {
        const std::string& opts = bad1.first;
        const std::string& words = bad1.second;
        const Run b = runGeodome("info gd 3 0 --radius 3m " + opts);
        INFO(opts << ": " << b.err);
        CHECK(b.code != 0);
        CHECK(b.err.find(words) != std::string::npos);
        CHECK(lines(b.err) == 1);
    }
}

TEST_CASE("a render fills the bill's filament line, and leaves an edited bill alone") {
    const fs::path dir = scratch() / "tiny-bom";
    fs::remove_all(dir);
    Run r = runGeodome("build gd 1 0 --radius 60mm --strut-diameter 3mm --wall 1.5mm -o " +
                       dir.string());
    REQUIRE(r.code == 0);
    const std::string built = slurp(dir / "bom.csv");
    CHECK(built.find("filament,filament,,,") != std::string::npos);
    // Edited by the user: render keeps the edit and says so.
    const std::string edited = built + "glue,glue,1,pcs,my own line,,\n";
    writeFile(dir / "bom.csv", edited);
    r = runGeodome("render " + dir.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.out.find("bom.csv was changed after the build") != std::string::npos);
    CHECK(slurp(dir / "bom.csv") == edited);
    // As built: the line takes print-list.csv's total.
    writeFile(dir / "bom.csv", built);
    r = runGeodome("render " + dir.string());
    REQUIRE(r.code == 0);
    const std::string bom = slurp(dir / "bom.csv");
    const std::string list = slurp(dir / "print-list.csv");
    const std::string total = list.substr(list.find("\ntotal,") + 1);
    std::vector<std::string> f;
    for (std::size_t at = 0;;) {
        const std::size_t c = total.find(',', at);
        f.push_back(total.substr(at, c == std::string::npos ? c : c - at));
        if (c == std::string::npos) {
            break;
        }
        at = c + 1;
    }
    REQUIRE(f.size() > 8);
    const double cm3 = std::stod(f[8]);
    const std::size_t at = bom.find("\nfilament,filament,");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(bom.substr(at + 19)) == doctest::Approx(cm3).epsilon(1e-3));
    // And the folder is still geodome's: a rebuild moves nothing aside.
    r = runGeodome("build gd 1 0 --radius 60mm --strut-diameter 3mm --wall 1.5mm -o " +
                   dir.string());
    CHECK(r.code == 0);
    CHECK(r.out.find("that were changed or not geodome's") == std::string::npos);
}

namespace {

// The vertical sum of the self-weight loads (N, negative) on a 3V half dome of 3 m in steel
// EMT, with more options.
double selfWeightOf(const std::string& options) {
    const Run a = runGeodome("analyze gd 3 0 --cut 1/2 --radius 3m" + options +
                             " --section emt-1 --material steel --load self");
    CHECK(a.code == 0);
    const std::size_t at = a.out.find("loads sum to (0, 0, ");
    REQUIRE(at != std::string::npos);
    return std::stod(a.out.substr(at + 20));
}

} // namespace

TEST_CASE("--method equal-arc reaches every output; flat stays the default (issue 27)") {
    // The full 3V sphere at radius 1 m: Antiprism's equal-arc struts (issue 27),
    // 0.366959 x 90, 0.404194 x 120 and 0.424063 x 60 hub to hub.
    const fs::path out = scratch() / "equalarc";
    const std::string dome = "gd 3 0 --radius 1m --method equal-arc --strut-diameter 20mm";
    Run r = runGeodome("build " + dome + " --sheet 1220x610mm -o " + out.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    const nlohmann::json cl = nlohmann::json::parse(slurp(out / "cutlist.json"));
    CHECK(cl["polyhedron"]["method"] == "equal-arc");
    // By length (two types may share one: their ends differ).
    std::vector<std::pair<double, int>> struts;
    for (const auto& s : cl["struts"]) {
        const double l = s["length"].get<double>();
        const auto same = std::find_if(struts.begin(), struts.end(),
                                       [&](const auto& x) { return std::abs(x.first - l) < 1e-9; });
        if (same == struts.end()) {
            struts.push_back({l, s["count"].get<int>()});
        } else {
            same->second += s["count"].get<int>();
        }
    }
    std::sort(struts.begin(), struts.end());
    REQUIRE(struts.size() == 3);
    const std::pair<double, int> want[] = {{0.366959, 90}, {0.404194, 120}, {0.424063, 60}};
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(std::abs(struts[i].first - want[i].first) < 5e-7);
        CHECK(struts[i].second == want[i].second);
    }
    // Named so in the report, the SCAD project, the net and the export.
    CHECK(slurp(out / "index.html").find("GD(3,0) equal-arc sphere") != std::string::npos);
    CHECK(slurp(out / "dome_data.scad").find("GD(3,0) equal-arc") != std::string::npos);
    r = runGeodome("export gd 3 0 --radius 1m --method equal-arc --format json");
    CHECK(r.out.find("\"method\":\"equal-arc\"") != std::string::npos);
    r = runGeodome("export gd 3 0 --format json");
    CHECK(r.out.find("\"method\"") == std::string::npos);
    // info puts the two methods side by side, so a maker can choose.
    r = runGeodome("info gd 6 0 --strut-diameter 2mm");
    CHECK(r.out.find("method    flat (--method): 9 lengths, longest/shortest 1.3325; "
                     "equal-arc: 10 lengths, longest/shortest 1.1706") != std::string::npos);
    // The analysis takes it too: the struts, so their weight, differ from flat's.
    const double arcs = selfWeightOf(" --method equal-arc"), flat = selfWeightOf(" --method flat");
    CHECK(arcs < 0);
    CHECK(std::abs(arcs - flat) > 1);
    r = runGeodome("info gd 3 0 --method spherical");
    CHECK(r.code == 2);
    CHECK(r.err == "geodome: error: --method must be flat or equal-arc: got 'spherical'\n");
}

TEST_CASE("--base octahedron and tetrahedron reach every output; the icosahedron stays the "
          "default (issue 27)") {
    // GD(2,0) on the octahedron at radius 1 m, by hand: each octahedron edge (90 degrees)
    // halved gives 24 struts of 2 sin(22.5 deg) = 0.765367; the 24 joining two edge
    // midpoints of a face, (1,1,0)/sqrt 2 to (1,0,1)/sqrt 2, are 1 long.
    const fs::path out = scratch() / "octahedron";
    Run r = runGeodome("build gd 2 0 --base octahedron --radius 1m --strut-diameter 20mm "
                       "--sheet 2440x1220mm -o " +
                       out.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    const nlohmann::json cl = nlohmann::json::parse(slurp(out / "cutlist.json"));
    CHECK(cl["polyhedron"]["base"] == "octahedron");
    std::map<long, int> byLength; // micrometres
    for (const auto& s : cl["struts"]) {
        byLength[std::lround(s["length"].get<double>() * 1e6)] += s["count"].get<int>();
    }
    CHECK(byLength ==
          std::map<long, int>{{std::lround(2e6 * std::sin(3.14159265358979323846 / 8)), 24},
                              {1000000, 24}});
    // 6 hubs of 4 struts (the octahedron's vertices) and 12 of 6.
    std::map<int, int> valences;
    for (const auto& h : cl["hubs"]) {
        valences[h["valence"].get<int>()] += h["count"].get<int>();
    }
    CHECK(valences == std::map<int, int>{{4, 6}, {6, 12}});
    CHECK(slurp(out / "index.html").find("GD(2,0) octahedral sphere") != std::string::npos);
    CHECK(slurp(out / "dome_data.scad").find("GD(2,0) octahedral") != std::string::npos);
    CHECK(nlohmann::json::parse(slurp(out / "geodome.json"))["options"]["base"] == "octahedron");
    // The octahedron's level equator: a half dome stands on 4 f hubs at one height.
    r = runGeodome("cutlist gd 4 0 --base octahedron --cut 1/2 --radius 2m");
    REQUIRE(r.code == 0);
    const nlohmann::json half = nlohmann::json::parse(r.out);
    CHECK(half["cut"]["baseHubs"] == 16);
    CHECK(std::abs(half["cut"]["baseSpread"].get<double>()) < 1e-12);
    CHECK(half["cut"]["kept"] == 0.5);
    r = runGeodome("export gp 2 1 --base octahedron --format json");
    CHECK(r.out.find("\"base\":\"octahedron\"") != std::string::npos);
    r = runGeodome("export gd 3 0 --format json");
    CHECK(r.out.find("\"base\"") == std::string::npos);
    // info names the faces: an octahedral GP has 6 squares among its hexagons.
    r = runGeodome("info gp 2 1 --base octahedron --strut-diameter 2mm");
    CHECK(r.out.find("GP(2,1) octahedral  class III  T = 7") != std::string::npos);
    CHECK(r.out.find("faces     30 (6 quadrilaterals, 24 hexagons)") != std::string::npos);
    // The analysis runs on it.
    r = runGeodome("analyze gd 3 0 --base octahedron --cut 1/2 --radius 3m --section emt-1 "
                   "--material steel --load self");
    CHECK(r.code == 0);
    // The walk-in parts on other bases: a riser and a door on the octahedral 4V half dome, a
    // flat base under a Class III octahedral dome, a door in a tetrahedral 3V one.
    r = runGeodome("cutlist gd 4 0 --base octahedron --cut 1/2 --radius 2m --riser 0.5m "
                   "--door 1.8m");
    REQUIRE(r.code == 0);
    const nlohmann::json walkIn = nlohmann::json::parse(r.out);
    CHECK(walkIn["riser"]["bays"] == 16);
    CHECK(walkIn["door"]["height"] == 1.8);
    r = runGeodome("cutlist gd 3 1 --base octahedron --cut 5/8 --radius 2m --flat-base");
    REQUIRE(r.code == 0);
    const nlohmann::json flat = nlohmann::json::parse(r.out);
    CHECK(flat["cut"]["flatBase"] == true);
    CHECK(flat["cut"]["baseSpread"] == 0.0);
    r = runGeodome("cutlist gd 3 0 --base tetrahedron --cut 1/2 --radius 2m --door 1.6m");
    REQUIRE(r.code == 0);
    CHECK(nlohmann::json::parse(r.out)["door"]["height"] == 1.6);
    // The whole tetrahedral 3V sphere keeps every hub, strut and panel, its 3-strut hubs too
    // (Antiprism's counts: 20 vertices, 54 edges; 4 x 9 faces).
    r = runGeodome("cutlist gd 3 0 --base tetrahedron");
    REQUIRE(r.code == 0);
    CHECK(nlohmann::json::parse(r.out)["counts"] ==
          nlohmann::json{{"struts", 54}, {"hubs", 20}, {"panels", 36}});
    // A tetrahedral 3V dome builds, with a 3-strut hub on top...
    r = runGeodome("cutlist gd 3 0 --base tetrahedron --cut 1/2 --radius 2m");
    REQUIRE(r.code == 0);
    CHECK(nlohmann::json::parse(r.out)["hubs"][0]["valence"] == 3);
    // ...but from 4V on it dimples inward, and nothing is built (the mesh still exports).
    const fs::path dimpled = scratch() / "tet40";
    fs::remove_all(dimpled);
    r = runGeodome("build gd 4 0 --base tetrahedron --cut 1/2 --radius 2m -o " + dimpled.string());
    CHECK(r.code == 2);
    // The half dome folds at the 3 struts around its top; the whole sphere at 12, 3 around
    // each tetrahedron vertex (an edge whose far neighbour rises over a face's plane).
    CHECK(r.err.find("geodome: error: GD(4,0) tetrahedral is not a convex dome: it folds inward "
                     "at 3 struts (by up to 0.46% of the radius)") == 0);
    CHECK(
        runGeodome("cutlist gd 4 0 --base tetrahedron").err.find("it folds inward at 12 struts") !=
        std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dimpled));
    CHECK(runGeodome("export gd 4 0 --base tetrahedron --format off").code == 0);
    r = runGeodome("info gd 3 0 --base cube");
    CHECK(r.code == 2);
    CHECK(r.err ==
          "geodome: error: --base must be icosahedron, octahedron or tetrahedron: got 'cube'\n");
}

TEST_CASE("--stretch c/a: every hub on the spheroid, cuts by its height, new types in every "
          "output (issue 27)") {
    // By hand: the octahedron (radius 1 m) stretched 1.25 keeps its 4 equator struts, sqrt 2,
    // and its 8 others run from (0, 0, 1.25) to (1, 0, 0): sqrt(1 + 1.25^2).
    Run r = runGeodome("cutlist gd 1 0 --base octahedron --radius 1m --stretch 1.25");
    INFO(r.err);
    REQUIRE(r.code == 0);
    nlohmann::json cl = nlohmann::json::parse(r.out);
    CHECK(cl["polyhedron"]["stretch"] == 1.25);
    std::map<long, int> byLength; // micrometres
    for (const auto& s : cl["struts"]) {
        byLength[std::lround(s["length"].get<double>() * 1e6)] += s["count"].get<int>();
    }
    CHECK(byLength == std::map<long, int>{{std::lround(std::sqrt(2.0) * 1e6), 4},
                                          {std::lround(std::sqrt(1 + 1.25 * 1.25) * 1e6), 8}});
    // Every vertex on x^2/a^2 + y^2/a^2 + z^2/c^2 = 1, a flat base's hubs too (moved along
    // the spheroid's meridians), all at one height.
    for (const char* dome : {"gd 3 0 --cut 5/8 --radius 2m --stretch 0.8 --flat-base",
                             "gd 2 1 --cut 1/2 --radius 2m --stretch 5/4"}) {
        INFO(dome);
        r = runGeodome(std::string("export ") + dome + " --format json");
        REQUIRE(r.code == 0);
        const nlohmann::json mesh = nlohmann::json::parse(r.out);
        const double a = 2, c = 2 * mesh["stretch"].get<double>();
        double worst = 0, lowest = INFINITY;
        for (const auto& v : mesh["vertices"]) {
            const double x = v[0], y = v[1], z = v[2];
            worst = std::max(worst, std::abs((x * x + y * y) / (a * a) + z * z / (c * c) - 1));
            lowest = std::min(lowest, z);
        }
        CHECK(worst < 1e-12);
        // The cut keeps its fraction of the spheroid's height, 2c.
        r = runGeodome(std::string("cutlist ") + dome);
        REQUIRE(r.code == 0);
        cl = nlohmann::json::parse(r.out);
        CHECK(cl["cut"]["kept"].get<double>() == doctest::Approx((c - lowest) / (2 * c)));
        CHECK(std::abs(cl["cut"]["kept"].get<double>() - cl["cut"]["requested"].get<double>()) <
              1.0 / 16);
    }
    // The symmetry is only about the axis now: the 3V 5/8 dome's 3 strut, 6 hub and 6 panel
    // types become 15, 13 and 21, and the report, the SCAD project and the SVGs say so. A
    // strut type is a chord class: counted here from the exported mesh, each strut's chord
    // and the angles it makes with the rays through its ends (the hubs' axes), to 1e-6.
    const fs::path out = scratch() / "stretched";
    r = runGeodome("build gd 3 0 --cut 5/8 --radius 2m --stretch 1.25 --sheet 2440x1220mm -o " +
                   out.string());
    REQUIRE(r.code == 0);
    cl = nlohmann::json::parse(slurp(out / "cutlist.json"));
    r = runGeodome("export gd 3 0 --cut 5/8 --radius 2m --stretch 1.25 --format json");
    REQUIRE(r.code == 0);
    const nlohmann::json built = nlohmann::json::parse(r.out);
    std::set<std::array<long, 3>> chords;
    for (const auto& e : built["edges"]) {
        const auto& p = built["vertices"][e[0].get<std::size_t>()];
        const auto& q = built["vertices"][e[1].get<std::size_t>()];
        const double d[3] = {q[0].get<double>() - p[0].get<double>(),
                             q[1].get<double>() - p[1].get<double>(),
                             q[2].get<double>() - p[2].get<double>()};
        const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        auto sine = [&](const nlohmann::json& at) { // |cos| of the strut to the ray at `at`
            const double x = at[0], y = at[1], z = at[2];
            return std::abs(d[0] * x + d[1] * y + d[2] * z) / length /
                   std::sqrt(x * x + y * y + z * z);
        };
        const long s1 = std::lround(sine(p) * 1e6), s2 = std::lround(sine(q) * 1e6);
        chords.insert({std::lround(length * 1e6), std::min(s1, s2), std::max(s1, s2)});
    }
    CHECK(chords.size() == 15);
    CHECK(cl["struts"].size() == chords.size());
    CHECK(cl["hubs"].size() == 13);
    CHECK(cl["panels"].size() == 21);
    CHECK(slurp(out / "index.html").find("3V 5/8 dome (GD(3,0) stretched 1.25, ") !=
          std::string::npos);
    CHECK(slurp(out / "dome_data.scad").find("GD(3,0) stretched 1.25") != std::string::npos);
    CHECK(slurp(out / "schematic.svg").find("GD(3,0) stretched 1.25") != std::string::npos);
    r = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 2m");
    CHECK(nlohmann::json::parse(r.out)["struts"].size() == 3);
    // A GD's panels stay flat; a planar GP's no longer are, and the cut list says by how much.
    auto flattest = [](const std::string& dome) {
        const Run c = runGeodome("cutlist " + dome);
        REQUIRE(c.code == 0);
        const nlohmann::json list = nlohmann::json::parse(c.out);
        double worst = 0;
        for (const auto& p : list["panels"]) {
            worst = std::max(worst, p["flatness"].get<double>());
        }
        return worst;
    };
    CHECK(flattest("gp 3 0 --radius 1m --cut 1/2") < 1e-9);
    CHECK(flattest("gp 3 0 --radius 1m --cut 1/2 --stretch 1.25") > 1e-3);
    // The analysis carries it: a taller dome's struts are longer, so it weighs more.
    CHECK(selfWeightOf(" --stretch 1.25") < selfWeightOf("") - 1);
    // A door on a stretched dome rises along the spheroid's meridian (this one allows 868 mm).
    r = runGeodome("export gd 4 0 --cut 1/2 --radius 2m --stretch 1.25 --door 0.85m --format json");
    INFO(r.err);
    REQUIRE(r.code == 0);
    const nlohmann::json withDoor = nlohmann::json::parse(r.out);
    double worst = 0;
    for (const auto& v : withDoor["vertices"]) {
        const double x = v[0], y = v[1], z = v[2];
        worst = std::max(worst, std::abs((x * x + y * y) / 4 + z * z / 6.25 - 1));
    }
    CHECK(worst < 1e-9);
    for (const std::string bad : {"0", "5", "abc"}) {
        r = runGeodome("cutlist gd 3 0 --stretch " + bad);
        CHECK(r.code == 2);
        CHECK(r.err.find("geodome: error: --stretch must be a ratio of height to width in "
                         "[0.25, 4]") == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
}

TEST_CASE("geodome paper: the net alone, net.pdf to print at 100%, a short page (issue 24)") {
    const fs::path dir = scratch() / "paper";
    fs::remove_all(dir);
    Run r = runGeodome("paper gd 5 2 --radius 120mm --sheet Letter -o " + dir.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    // Issue 24: at most a third of the 114 pieces it took before, on no more than 10 sheets.
    const std::size_t said = r.out.find("a paper model, ");
    REQUIRE(said != std::string::npos);
    const std::size_t pieces = std::stoul(r.out.substr(said + 15));
    const std::size_t on = r.out.find(" pieces on ", said);
    REQUIRE(on != std::string::npos);
    const std::size_t sheets = std::stoul(r.out.substr(on + 11));
    CHECK(pieces <= 38);
    CHECK(sheets <= 10);
    // Only the net: no hubs, struts, SCAD, bill or 3D model.
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        names.insert(e.path().filename().string());
    }
    CHECK(names.size() == 2 * sheets + 3);
    for (std::size_t k = 1; k <= sheets; ++k) {
        CHECK(names.count("net-" + std::to_string(k) + ".svg") == 1);
        CHECK(names.count("net-" + std::to_string(k) + ".dxf") == 1);
    }
    CHECK(names.count("net.pdf") == 1);
    CHECK(names.count("geodome.json") == 1);
    const std::string page = slurp(dir / "index.html");
    CHECK(page.find(std::to_string(pieces) + " pieces on " + std::to_string(sheets) +
                    " sheets of 215.9 x 279.4 mm") != std::string::npos);
    CHECK(page.find("strut") == std::string::npos);
    CHECK(page.find("hub") == std::string::npos);
    // poppler reads the PDF: a Letter page per sheet.
    const fs::path info = scratch() / "paper.pdfinfo";
    REQUIRE(std::system(
                ("pdfinfo " + (dir / "net.pdf").string() + " > " + info.string()).c_str()) == 0);
    const std::string pdf = slurp(info);
    CHECK(pdf.find("Pages:           " + std::to_string(sheets) + "\n") != std::string::npos);
    CHECK(pdf.find("Page size:       612 x 792 pts (letter)") != std::string::npos);
    // The manifest rebuilds it as a paper model, byte for byte.
    const std::string before = slurp(dir / "net.pdf");
    r = runGeodome("build --from " + (dir / "geodome.json").string());
    CHECK(r.code == 0);
    CHECK(r.out.find("a paper model") != std::string::npos);
    CHECK(slurp(dir / "net.pdf") == before);
    // What a paper model has no use for is refused in one line.
    for (const char* opts : {"--strut-diameter 2mm", "--stl", "--hub-style plate", "--net off",
                             "--load self --section emt-1 --material steel"}) {
        const Run b = runGeodome(std::string("paper gd 2 1 ") + opts + " -o " +
                                 (scratch() / "paper-bad").string());
        INFO(opts << ": " << b.err);
        CHECK(b.code == 2);
        CHECK(b.err.find("does not apply to a paper model") != std::string::npos);
        CHECK(lines(b.err) == 1);
        CHECK_FALSE(fs::exists(scratch() / "paper-bad"));
    }
}

TEST_CASE("options are read once, as the command line is parsed (issue 36)") {
    // Each option's text becomes its typed value while argv is read: a bad one is refused
    // before anything else is looked at, even before the missing KIND M N and -o.
    const Run method = runGeodome("build --method spherical");
    CHECK(method.code == 2);
    CHECK(lines(method.err) == 1);
    CHECK(method.err.find("--method must be flat or equal-arc: got 'spherical'") !=
          std::string::npos);
    const Run kerf = runGeodome("build --kerf 0.003");
    CHECK(kerf.code == 2);
    CHECK(kerf.err.find("--kerf 0.003 is read as 0.003 mm") != std::string::npos);
    // A dome-scale length typed with its unit is range-checked at once; a bare one waits for
    // the output units (--units mm makes "600" a 600 mm riser, in range).
    const Run radius = runGeodome("build --radius 2000m");
    CHECK(radius.err.find("--radius must be from 1 mm to 1000 m: got '2000m'") !=
          std::string::npos);
    const Run riser = runGeodome("info gd 2 0 --radius 2000 --units mm --cut 1/2 --riser 600");
    CHECK(riser.code == 0);
    CHECK(riser.out.find("riser") != std::string::npos);
    // fit's range is read as it is parsed too, side by side.
    const Run range = runGeodome("fit gd 2 0 --radius 2m..tall --stock 3m");
    CHECK(range.code == 2);
    CHECK(range.err.find("--radius must be a length") != std::string::npos);
    // The man page and the completion come from the same declarations: every word of a
    // choice is offered.
    const Run man = runGeodome("--help-man");
    CHECK(man.out.find("socket|insert|plate|flat\\-plate") != std::string::npos);
    const Run completion = runGeodome("--help-bash-completion");
    CHECK(completion.out.find("--hub-style") != std::string::npos);
}

TEST_CASE("plate hubs without --hub-offset: the least that keeps the flattened ends apart "
          "(issue 37)") {
    // GD(1,0): every hub five struts, 72 degrees apart in the plate. A 21.3 mm tube
    // flattened is pi 21.3 / 2 = 33.46 mm wide; two such ends 72 degrees apart clear each
    // other (and the 0.3 mm --clearance) from (33.46 / 2) / tan 36 + 0.3 / (2 sin 36)
    // = 23.026 + 0.255 = 23.28 mm out, 23.5 mm rounded up to the half millimetre.
    const Run least = runGeodome("cutlist gd 1 0 --radius 1000mm --hub-style plate");
    REQUIRE(least.code == 0);
    const auto j = nlohmann::json::parse(least.out);
    CHECK(j["options"]["hubOffset"].get<double>() == doctest::Approx(23.5).epsilon(1e-12));
    CHECK(j["options"]["hubOffsetIsLeast"].get<bool>());
    for (const auto& s : j["struts"]) {
        CHECK(s["cutLength"].get<double>() ==
              doctest::Approx(s["length"].get<double>() - 2 * 23.5).epsilon(1e-12));
    }
    const Run table = runGeodome("info gd 1 0 --radius 1000mm --hub-style plate");
    CHECK(table.out.find("every strut ends 23.5 mm from its hub centre, the least") !=
          std::string::npos);
    // Less than that is refused, naming the least; more is the maker's to choose.
    const Run tight =
        runGeodome("cutlist gd 1 0 --radius 1000mm --hub-style plate --hub-offset 20");
    CHECK(tight.code == 2);
    CHECK(lines(tight.err) == 1);
    CHECK(tight.err.find("the least that keeps every hub's ends 0.3 mm (--clearance) apart is "
                         "23.5 mm") != std::string::npos);
    const Run more = runGeodome("cutlist gd 1 0 --radius 1000mm --hub-offset 30");
    REQUIRE(more.code == 0);
    const auto k = nlohmann::json::parse(more.out);
    CHECK(k["options"]["hubOffset"].get<double>() == doctest::Approx(30.0).epsilon(1e-12));
    CHECK_FALSE(k["options"]["hubOffsetIsLeast"].get<bool>());
    // fit searches only offsets that assemble.
    const Run fit = runGeodome(
        "fit gd 1 0 --radius 1000mm --hub-offset 10mm..40mm --bolt-circle 60 --stock 3m");
    REQUIRE(fit.code == 0);
    CHECK(fit.out.find("hub offset 23.5 mm to 40.0 mm (a smaller offset lets the flattened ends "
                       "overlap)") != std::string::npos);
}

TEST_CASE("sheets by job: --plate-sheet for hub plates, --sheet for panels, info counts both "
          "(issue 37)") {
    // The issue's dome: its 0.93 m panels do not fit 600 x 400 mm, its plates do.
    const std::string dome = "gd 2 0 --cut 1/2 --radius 1.5m --hub-style flat-plate";
    const fs::path dir = scratch() / "plate-sheet";
    fs::remove_all(dir);
    const Run r = runGeodome("build " + dome + " --plate-sheet 600x400 -o " + dir.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    // The panels, on the default sheet they do not fit, are skipped with a note; the plates
    // are laid out on theirs.
    CHECK(r.out.find("no panel sheets or net: the panels do not fit the default") !=
          std::string::npos);
    std::size_t plateSheets = 0, panelSheets = 0;
    for (const auto& f : fs::directory_iterator(dir)) {
        const std::string name = f.path().filename().string();
        plateSheets += name.rfind("plates-", 0) == 0 && name.ends_with(".svg");
        panelSheets += name.rfind("panels-", 0) == 0 && name.ends_with(".svg");
    }
    CHECK(panelSheets == 0);
    REQUIRE(plateSheets > 0);
    CHECK(slurp(dir / "plates-1.svg").find("width=\"600.000mm\" height=\"400.000mm\"") !=
          std::string::npos);
    const std::string bomLine =
        fmt::format("plate sheet 0.6000 x 0.4000 m x 0.0120 m,plate sheet,{},pcs", plateSheets);
    CHECK(slurp(dir / "bom.csv").find(bomLine) != std::string::npos);
    // info, given the same sheet, counts the same sheets in its bill.
    const Run info = runGeodome("info " + dome + " --plate-sheet 600x400");
    REQUIRE(info.code == 0);
    CHECK(info.out.find(fmt::format("plate sheet 0.6000 x 0.4000 m x 0.0120 m{:>10} pcs",
                                    plateSheets)) != std::string::npos);
    // A --sheet for the panels is the maker's: too small, it is refused, naming the panel.
    const Run small = runGeodome("build " + dome + " --sheet 600x400 -o " + dir.string());
    CHECK(small.code == 2);
    CHECK(small.err.find("is smaller than panel P") != std::string::npos);
    // And info lays the panels out as build does.
    const fs::path big = scratch() / "panel-sheet";
    fs::remove_all(big);
    const std::string panels = "gd 2 0 --cut 1/2 --radius 1.5m --sheet 1200x1200";
    REQUIRE(runGeodome("build " + panels + " --net off -o " + big.string()).code == 0);
    std::size_t built = 0;
    for (const auto& f : fs::directory_iterator(big)) {
        const std::string name = f.path().filename().string();
        built += name.rfind("panels-", 0) == 0 && name.ends_with(".svg");
    }
    CHECK(runGeodome("info " + panels)
              .out.find(fmt::format("sheet 1.2000 x 1.2000 m{:>13} pcs", built)) !=
          std::string::npos);
    // Plates without flat plates are refused, not ignored.
    const Run socket = runGeodome("info gd 2 0 --plate-sheet 600x400");
    CHECK(socket.code == 2);
    CHECK(socket.err.find("--plate-sheet is for flat plates") != std::string::npos);
}

namespace {

// fit's rows: the value (radius or offset) as printed, and its sticks.
std::vector<std::pair<std::string, std::size_t>> fitRows(const std::string& out) {
    std::vector<std::pair<std::string, std::size_t>> rows;
    std::istringstream in(out);
    std::string line;
    std::getline(in, line); // the summary
    std::getline(in, line); // the header
    while (std::getline(in, line) && line.size() > 21) {
        std::string value = line.substr(0, 14);
        value.erase(value.find_last_not_of(' ') + 1);
        rows.emplace_back(value, std::stoul(line.substr(15, 6)));
    }
    return rows;
}

std::size_t planPieces(const std::string& infoOut) {
    const auto at = infoOut.find("CUTTING PLAN");
    const auto colon = infoOut.find(": ", infoOut.find("kerf", at));
    return std::stoul(infoOut.substr(colon + 2));
}

} // namespace

TEST_CASE("fit is exact when typed back: every row's value cuts its plan (issue 37)") {
    // The issue's flat-plate dome in feet and inches (its 8' 8 1/8" needed 59 sticks where
    // fit said 55), a metric socket dome with a kerf, and a plate hub offset search: each
    // printed value, typed into info, gives the printed number of sticks.
    const std::vector<std::pair<std::string, std::string>> searches = {
        {"gd 3 0 --cut 5/8 --hub-style flat-plate --strut-diameter 23.4mm --stock 10ft",
         "--radius 7ft..9ft"},
        {"gd 3 0 --cut 5/8 --stock 3m --kerf 3", "--radius 2m..3m"},
        {"gd 2 0 --cut 1/2 --radius 8ft --hub-style plate --bolt-circle 70mm --stock 10ft",
         "--hub-offset 30mm..60mm"},
    };
    for (const auto& search : searches) {
        const std::string& dome = search.first; // no structured bindings: clang 14's INFO
        const std::string& searched = search.second;
        const Run fit = runGeodome("fit " + dome + " " + searched + " --best 8");
        INFO(dome << " " << searched << ": " << fit.err);
        REQUIRE(fit.code == 0);
        const auto rows = fitRows(fit.out);
        REQUIRE(rows.size() >= 2);
        std::size_t previous = 0;
        for (const auto& row : rows) {
            const std::string& value = row.first;
            const std::size_t sticks = row.second;
            const std::string option = searched.substr(0, searched.find(' '));
            std::string quoted = "'"; // for the shell: 7' 8 13/16" has both quotes
            for (const char c : value) {
                quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
            }
            const Run back = runGeodome("info " + dome + " " + option + " " + quoted + "'");
            INFO(option << " " << value << ": " << back.err);
            REQUIRE(back.code == 0);
            CHECK(planPieces(back.out) == sticks);
            // The fewest sticks bought first.
            CHECK(sticks >= previous);
            previous = sticks;
        }
    }
}

TEST_CASE("--saw-kerf for the sticks (3 mm unless given), --kerf for the laser (issue 37)") {
    const fs::path dir = scratch() / "kerfs";
    fs::remove_all(dir);
    const std::string dome = "gd 2 0 --cut 1/2 --radius 1m --units mm --stock 3m";
    REQUIRE(runGeodome("build " + dome +
                       " --sheet 1200x1200 --saw-kerf 5 --kerf 0.2 --net off -o " + dir.string())
                .code == 0);
    const auto j = nlohmann::json::parse(slurp(dir / "cutlist.json"));
    CHECK(j["options"]["kerf"].get<double>() == doctest::Approx(5.0));
    CHECK(j["plan"]["kerf"].get<double>() == doctest::Approx(5.0));
    CHECK(slurp(dir / "panels-1.svg").find("kerf 0.200 mm") != std::string::npos);
    // A stick's cuts and kerfs fit it: every pattern's cut lengths plus a 5 mm kerf each.
    std::map<std::string, double> cutOf;
    for (const auto& t : j["struts"]) {
        cutOf[t["type"].get<std::string>()] = t["cutLength"].get<double>();
    }
    REQUIRE(!j["plan"]["patterns"].empty());
    for (const auto& pattern : j["plan"]["patterns"]) {
        double used = 0;
        for (const auto& c : pattern["cuts"]) {
            used += cutOf.at(c.get<std::string>()) + 5.0;
        }
        CHECK(pattern["used"].get<double>() == doctest::Approx(used).epsilon(1e-12));
        CHECK(used <= 3000.0 + 1e-9);
    }
    // Without --saw-kerf, the saw takes 3 mm; the laser, without --kerf, none.
    const auto d = nlohmann::json::parse(runGeodome("cutlist " + dome).out);
    CHECK(d["options"]["kerf"].get<double>() == doctest::Approx(3.0));
    // A rebuild from the manifest carries both.
    const fs::path again = scratch() / "kerfs-again";
    fs::remove_all(again);
    REQUIRE(runGeodome("build --from " + (dir / "geodome.json").string() + " -o " + again.string())
                .code == 0);
    CHECK(slurp(again / "cutlist.json") == slurp(dir / "cutlist.json"));
}

TEST_CASE("nothing non-finite is a verdict (issue 38)") {
    const std::string dome = "analyze gd 3 0 --cut 5/8 --radius 3m --material steel ";
    // 1e308 x the self weight overflows: refused, not "OK: worst utilization 0.00".
    for (const std::string& bad : {std::string("--section emt-3/4 --combine 1e308*self"),
                                   std::string("--section auto --combine 1e308*self")}) {
        const Run r = runGeodome(dome + bad);
        INFO(bad << ": " << r.out << r.err);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("the case '1e308*self' (--load or --combine) gives loads that are not "
                         "finite") != std::string::npos);
        CHECK(r.out.find("OK") == std::string::npos);
    }
    // An azimuth past a turn is the same direction within one: 1e308 degrees is
    // fmod(1e308, 360) degrees, and its verdict that one's.
    const Run far = runGeodome(dome + "--section emt-3/4 --load wind=1kPa@1e308");
    REQUIRE(far.code == 0);
    const std::string nearAzimuth = fmt::format("{:.17g}", std::fmod(1e308, 360.0));
    const Run near = runGeodome(dome + "--section emt-3/4 --load wind=1kPa@" + nearAzimuth);
    REQUIRE(near.code == 0);
    // The same verdict, but for the azimuth as each names its cases.
    const auto verdict = [&](std::string out) {
        out = out.substr(out.rfind("\nOK"));
        for (std::size_t at; (at = out.find("@1e308")) != std::string::npos;) {
            out.replace(at, 6, "@" + nearAzimuth);
        }
        return out;
    };
    CHECK(verdict(far.out) == verdict(near.out));
    CHECK(far.out.find("worst utilization 0.00") == std::string::npos);
}

TEST_CASE("uplift is never silently zero: a verdict without suction says it did not check it "
          "(issue 38)") {
    const std::string dome =
        "analyze gd 3 0 --cut 1/2 --radius 3m --section emt-3/4 --material steel ";
    // Self weight and snow press down: nothing could lift the dome, so its zero uplift is no
    // finding, and the line says how to check it.
    const Run down = runGeodome(dome + "--load self --load self+snow=1kPa");
    REQUIRE(down.code == 0);
    CHECK(down.out.find("anchors: uplift not checked: no case pulls the dome up") !=
          std::string::npos);
    CHECK(down.out.find("no anchor is pulled up") == std::string::npos);
    // The dome procedure's wind, with its suction at the crown, lifts the windward anchors.
    const Run wind = runGeodome(dome + "--load self+wind-a=26m/s@0 --wind-cp 0.8,-1.2,-0.4");
    REQUIRE(wind.code == 0);
    CHECK(wind.out.find("uplift not checked") == std::string::npos);
    CHECK(wind.out.find("anchors: each anchor must hold") != std::string::npos);
    // The build's summary and its report page say the same.
    const fs::path dir = scratch() / "uplift";
    fs::remove_all(dir);
    const Run build = runGeodome(
        "build gd 3 0 --cut 1/2 --radius 3m --section emt-3/4 --material steel --load self "
        "--riser 0.5m -o " +
        dir.string());
    INFO(build.err);
    REQUIRE(build.code == 0);
    CHECK(build.out.find("anchors: uplift not checked") != std::string::npos);
    CHECK(slurp(dir / "index.html").find("anchors: uplift not checked") != std::string::npos);
    // footing.csv: an anchor no case pulled up has an empty up column, not a zero, and each
    // row says whether uplift was checked; with suction it is, and the zeros are findings.
    const auto feet = [](const std::string& csv) {
        std::vector<std::vector<std::string>> rows;
        std::istringstream in(csv);
        for (std::string line; std::getline(in, line);) {
            std::vector<std::string> cells;
            std::istringstream l(line);
            for (std::string c; std::getline(l, c, ',');) {
                cells.push_back(c);
            }
            if (!line.empty() && line.back() == ',') {
                cells.emplace_back();
            }
            rows.push_back(cells);
        }
        return rows;
    };
    const auto unchecked = feet(slurp(dir / "footing.csv"));
    REQUIRE(unchecked.size() > 1);
    const auto upAt = std::find(unchecked[0].begin(), unchecked[0].end(), "most_up_N");
    REQUIRE(upAt != unchecked[0].end());
    const auto up = static_cast<std::size_t>(upAt - unchecked[0].begin());
    CHECK(unchecked[0].back() == "uplift");
    std::size_t empty = 0;
    for (std::size_t i = 1; i < unchecked.size(); ++i) {
        CHECK(unchecked[i].back().rfind("not checked: no case pulls the dome up", 0) == 0);
        CHECK(unchecked[i][up] != "0.0");
        empty += unchecked[i][up].empty();
    }
    CHECK(empty > 0);
    const fs::path csv = scratch() / "uplift-csv";
    fs::remove_all(csv);
    REQUIRE(runGeodome("info gd 3 0 --cut 1/2 --radius 3m --section emt-3/4 --material steel "
                       "--load self+wind-a=26m/s@0 --wind-cp 0.8,-1.2,-0.4 --csv " +
                       csv.string())
                .code == 0);
    const auto checked = feet(slurp(csv / "footing.csv"));
    for (std::size_t i = 1; i < checked.size(); ++i) {
        CHECK(checked[i].back() == "checked");
        CHECK_FALSE(checked[i][up].empty());
    }
}

TEST_CASE("the published part counts: one cut length per chord class, every hub style (issue 37)") {
    // The guides' tables (../shared/reference/class-I-published.md for 2V and 3V; 4V 1/2 has
    // 6 lengths, 5V 5/8 and 6V 1/2 have 9): a strut type per chord, whatever the hubs, and
    // letters by cut length (A the shortest). A hub whose own angles would let a strut end
    // nearer grows its socket instead, never below its own offset.
    struct Published {
        const char* dome;
        std::size_t types;
        std::multiset<std::pair<long, int>> counts; // chord factor x 1e5, struts; empty: unlisted
    };
    const std::vector<Published> published = {
        {"gd 2 0 --cut 1/2", 2, {{54653, 30}, {61803, 35}}},
        {"gd 3 0 --cut 3/8", 3, {{34862, 30}, {40355, 40}, {41241, 50}}},
        {"gd 3 0 --cut 5/8", 3, {{34862, 30}, {40355, 55}, {41241, 80}}},
        {"gd 4 0 --cut 1/2", 6, {}},
        {"gd 5 0 --cut 5/8", 9, {}},
        {"gd 6 0 --cut 1/2", 9, {}},
    };
    for (const Published& p : published) {
        for (const char* style : {"socket", "plate", "flat-plate"}) {
            const std::string command =
                std::string("cutlist ") + p.dome + " --radius 3m --hub-style " + style;
            INFO(command);
            const Run r = runGeodome(command);
            REQUIRE(r.code == 0);
            const nlohmann::json cl = nlohmann::json::parse(r.out);
            CHECK(cl["struts"].size() == p.types);
            std::multiset<std::pair<long, int>> counts;
            double last = 0;
            for (const auto& s : cl["struts"]) {
                CHECK(s["role"] == "dome");
                counts.insert({std::lround(s["chordFactor"].get<double>() * 1e5), s["count"]});
                CHECK(s["cutLength"].get<double>() >= last);
                last = s["cutLength"];
            }
            if (!p.counts.empty()) {
                CHECK(counts == p.counts);
            }
            for (const auto& h : cl["hubs"]) {
                double furthest = 0;
                for (const auto& s : h["struts"]) {
                    CHECK(s["end"].get<double>() >= h["hubOffset"].get<double>() - 1e-12);
                    furthest = std::max(furthest, s["end"].get<double>());
                }
                CHECK(h["growth"].get<double>() ==
                      doctest::Approx(furthest - h["hubOffset"].get<double>()));
            }
        }
    }
    // A riser's braces crowd its top hubs: the struts that meet them are types of their own,
    // so the dome's other hubs grow by at most a rounding step, and its other struts come in
    // the plain dome's three chords.
    const Run r = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 3m --strut-diameter 29.5mm "
                             "--riser 0.6m");
    REQUIRE(r.code == 0);
    const nlohmann::json cl = nlohmann::json::parse(r.out);
    std::set<long> plainChords;
    for (const auto& s : cl["struts"]) {
        if (s["role"] == "dome" && !s["atRiser"].get<bool>()) {
            plainChords.insert(std::lround(s["chordFactor"].get<double>() * 1e5));
        }
    }
    CHECK(plainChords == std::set<long>{34862, 40355, 41241});
    for (const auto& h : cl["hubs"]) {
        if (!h["base"].get<bool>() && !h["ground"].get<bool>()) {
            INFO(h["type"]);
            CHECK(h["growth"].get<double>() <= 0.0025 + 1e-12);
        }
    }
}

TEST_CASE("a mirror twin is named as the mirror of its pair (issue 37)") {
    // Independently of the cut list's rows: a hub type's mirror image runs its struts in the
    // other turn, so its (strut, elevation) sequence reversed, with the angles between
    // neighbours reversed, is its twin's, up to where the ring starts (a base fan starts at
    // one end). The 3V 5/8 base has one such pair; a hub that is its own mirror image is
    // named no one's mirror.
    for (const char* dome : {"gd 3 0 --cut 5/8", "gd 4 0 --cut 1/2", "gd 2 1 --cut 1/2"}) {
        INFO(dome);
        const Run r = runGeodome(std::string("cutlist ") + dome + " --radius 3m");
        REQUIRE(r.code == 0);
        const nlohmann::json cl = nlohmann::json::parse(r.out);
        using Seq = std::vector<std::pair<std::string, long>>; // strut, angle x 1e4 (deg)
        auto sequence = [](const nlohmann::json& h, bool mirrored) {
            const std::size_t k = h["struts"].size();
            Seq s;
            for (std::size_t j = 0; j < k; ++j) {
                const std::size_t i = !mirrored               ? j
                                      : h["base"].get<bool>() ? k - 1 - j
                                                              : (k - j) % k;
                // the angle to the next strut in this order
                const auto& angles = h["neighbourAngles"];
                double next = 0;
                if (!mirrored && j < angles.size()) {
                    next = angles[j];
                } else if (mirrored) {
                    const std::size_t before = (i + k - 1) % k;
                    if (h["base"].get<bool>() ? j + 1 < k : true) {
                        next = angles[before];
                    }
                }
                s.push_back({h["struts"][i]["strut"].get<std::string>() +
                                 std::to_string(
                                     std::lround(h["struts"][i]["elevation"].get<double>() * 1e4)),
                             std::lround(next * 1e4)});
            }
            return s;
        };
        auto sameUpToStart = [](const nlohmann::json& h, const Seq& a, const Seq& b) {
            if (a.size() != b.size()) {
                return false;
            }
            const std::size_t starts = h["base"].get<bool>() ? 1 : a.size();
            for (std::size_t s = 0; s < starts; ++s) {
                bool same = true;
                for (std::size_t i = 0; i < a.size() && same; ++i) {
                    same = a[(s + i) % a.size()] == b[i];
                }
                if (same) {
                    return true;
                }
            }
            return false;
        };
        std::size_t pairs = 0;
        for (std::size_t j = 0; j < cl["hubs"].size(); ++j) {
            const auto& h = cl["hubs"][j];
            std::string twin;
            for (std::size_t i = 0; i < j && twin.empty(); ++i) {
                const auto& g = cl["hubs"][i];
                if (g["base"] == h["base"] && g["door"] == h["door"] &&
                    !sameUpToStart(g, sequence(g, true), sequence(g, false)) &&
                    sameUpToStart(g, sequence(g, true), sequence(h, false))) {
                    twin = g["type"];
                }
            }
            INFO(h["type"]);
            CHECK(h["mirrorOf"] == (twin.empty() ? nlohmann::json(nullptr) : nlohmann::json(twin)));
            pairs += !twin.empty();
        }
        if (std::string(dome) == "gd 3 0 --cut 5/8") {
            CHECK(pairs == 1);
            const Run info = runGeodome(std::string("info ") + dome + " --radius 3m");
            CHECK(info.out.find("mirror of H1") != std::string::npos);
        }
    }
}

TEST_CASE("socket struts' insertion mark, in every file that lists the struts (issue 37)") {
    // The mark is the socket depth from each end: pushed home, it meets the socket's mouth.
    // A bolt across the socket goes through the strut at half the depth.
    const std::string dome = "gd 2 0 --cut 1/2 --radius 1.5m --socket-depth 25mm --bolt-hole 5";
    const Run r = runGeodome("cutlist " + dome);
    REQUIRE(r.code == 0);
    const nlohmann::json cl = nlohmann::json::parse(r.out); // kept: the loop runs over a part
    for (const auto& s : cl["struts"]) {
        CHECK(s["insertionMark"].get<double>() == doctest::Approx(0.025).epsilon(1e-12));
    }
    const fs::path csv = scratch() / "marks";
    fs::remove_all(csv);
    const Run info = runGeodome("info " + dome + " --csv " + csv.string());
    REQUIRE(info.code == 0);
    CHECK(info.out.find("mark 25.0 mm from each end, drill a 5.0 mm hole 12.5 mm from each end") !=
          std::string::npos);
    CHECK(slurp(csv / "struts.csv").find(",0.025000,") != std::string::npos);
    CHECK(info.out.find("); mark 25.0 mm from each end") != std::string::npos); // the bill
    // In inches to 1/32 on an imperial dome.
    const Run inches = runGeodome("info gd 2 0 --cut 1/2 --radius 5ft --socket-depth 1.25in");
    CHECK(inches.out.find("mark 1 1/4\" from each end") != std::string::npos);
    // Plate hubs have no socket to mark.
    const Run plates = runGeodome("cutlist gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate");
    CHECK(nlohmann::json::parse(plates.out)["struts"][0]["insertionMark"].is_null());
}

TEST_CASE("feet and inches as a tape reads them: 3' 0 1/2\", never 3' 1/2\"") {
    // 3V 5/8 of radius 8 ft on flat plates: strut C's holes are 36.5" apart, to 1/32.
    const Run r = runGeodome("info gd 3 0 --cut 5/8 --radius 8ft --hub-style flat-plate");
    REQUIRE(r.code == 0);
    CHECK(r.out.find("3' 0 1/2\"") != std::string::npos);
    CHECK(r.out.find("3' 1/2\"") == std::string::npos);
}

TEST_CASE("panels without struts: --hub-style none, and a panel job the default strut cannot "
          "reach (issue 37)") {
    // A 200 mm GD(5,2): the default 21.3 mm strut has no length left between socket hubs.
    const fs::path lamp = scratch() / "no-frame";
    fs::remove_all(lamp);
    const Run b = runGeodome("build gd 5 2 --radius 200mm -o " + lamp.string());
    REQUIRE(b.code == 0);
    CHECK(b.out.find("no struts or hubs: the default 21.3 mm strut is too thick") !=
          std::string::npos);
    CHECK(b.out.find("give --strut-diameter for them, or --hub-style none") != std::string::npos);
    CHECK(fs::exists(lamp / "panels-1.svg"));
    CHECK(fs::exists(lamp / "index.html"));
    CHECK_FALSE(fs::exists(lamp / "hub_H1.scad"));
    CHECK_FALSE(fs::exists(lamp / "frame.scad"));
    CHECK_FALSE(fs::exists(lamp / "strut_A.scad"));
    CHECK(slurp(lamp / "parts.csv").find(",hub,") == std::string::npos);
    CHECK(slurp(lamp / "bom.csv").find("strut") == std::string::npos);
    const std::string cutlist = slurp(lamp / "cutlist.json");
    const nlohmann::json cl = nlohmann::json::parse(cutlist);
    CHECK(cl["struts"].empty());
    CHECK(cl["hubs"].empty());
    CHECK(cl["counts"]["panels"] == 780);
    CHECK(cl["counts"]["struts"] == 0);
    CHECK_FALSE(cl["panels"][0]["edges"][0].contains("strut"));
    // A strut chosen, or a hub style, is still refused when it cannot reach.
    for (const char* chosen : {"--strut-diameter 21.3mm", "--hub-style socket"}) {
        const Run r = runGeodome(std::string("build gd 5 2 --radius 200mm ") + chosen + " -o " +
                                 (scratch() / "no-frame-refused").string());
        CHECK(r.code == 2);
        CHECK(r.err.find("is too thick for this dome's socket hubs") != std::string::npos);
        CHECK_FALSE(fs::exists(scratch() / "no-frame-refused"));
    }
    // A job that needs the struts says so, naming the option.
    const Run analyze = runGeodome("analyze gd 5 2 --radius 200mm --hub-style none "
                                   "--section tube:4mm,0.5mm --material steel --load self");
    CHECK(analyze.code == 2);
    CHECK(analyze.err.find("--hub-style none makes no struts or hubs") != std::string::npos);
    const Run stock = runGeodome("info gd 5 2 --radius 200mm --stock 1m");
    CHECK(stock.code == 2);
    // --hub-style none: the panels, nets and report alone, whatever the radius.
    const fs::path none = scratch() / "hub-style-none";
    fs::remove_all(none);
    const Run n =
        runGeodome("build gd 3 0 --cut 5/8 --radius 2m --hub-style none -o " + none.string());
    REQUIRE(n.code == 0);
    CHECK(n.out.find("no struts or hubs (--hub-style none)") != std::string::npos);
    CHECK_FALSE(fs::exists(none / "hub_H1.scad"));
    CHECK_FALSE(fs::exists(none / "footing.csv")); // no hubs to anchor
    CHECK(slurp(none / "index.html").find("Struts (") == std::string::npos);
    CHECK(slurp(none / "schematic.svg").find("no struts or hubs") != std::string::npos);
    const Run info = runGeodome("info gd 3 0 --cut 5/8 --radius 2m --hub-style none");
    CHECK(info.code == 0);
    CHECK(info.out.find("STRUTS") == std::string::npos);
    CHECK(info.out.find("HUBS") == std::string::npos);
    CHECK(info.out.find("PANELS") != std::string::npos);
    for (const char* frameOnly : {"--strut-diameter 20mm", "--hub-offset 30mm", "--stock 3m"}) {
        const Run r =
            runGeodome(std::string("info gd 3 0 --radius 2m --hub-style none ") + frameOnly);
        CHECK(r.code == 2);
        CHECK(r.err.find("does not apply to --hub-style none") != std::string::npos);
    }
    const Run fit = runGeodome("fit gd 3 0 --radius 2m..3m --hub-style none --stock 3m");
    CHECK(fit.code == 2);
}

TEST_CASE("plate hubs' bolt length without an analysis, from the tube's wall (issue 37)") {
    // An M6 bolt (ISO 4032 nut 5.2 mm, ISO 7089 washers 1.6 mm, pitch 1 mm) through the 5 mm
    // printed plate and a flattened 3/4 in EMT end, 2 x 0.049 in: 5 + 2.4892 + 3.2 + 5.2 + 2
    // = 17.889 mm, so the preferred M6 x 20.
    const std::string dome = "gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate ";
    const Run emt = runGeodome("cutlist " + dome + "--strut-diameter 23.4mm");
    REQUIRE(emt.code == 0);
    const nlohmann::json b = nlohmann::json::parse(emt.out)["bolt"];
    CHECK(b["size"] == "M6");
    CHECK(b["length"] == 20);
    CHECK(b["need"].get<double>() == doctest::Approx(17.8892).epsilon(1e-6));
    CHECK(b["wallFrom"] == "EMT 3/4");
    // A wall given: 5 + 6 + 10.4 = 21.4 mm, M6 x 25; in info's bench table and its bill.
    const Run wall = runGeodome("info " + dome + "--strut-diameter 23.4mm --strut-wall 3mm");
    CHECK(wall.out.find("at each end, bolt M6 x 25: through the 5 mm plate and the flattened "
                        "end, 2 x 3.00 mm of wall (--strut-wall)") != std::string::npos);
    CHECK(wall.out.find("bolt M6 x 25 ") != std::string::npos);
    // A tube nobody stocks at that diameter: no length, and the option that gives one.
    const Run odd = runGeodome("cutlist " + dome + "--strut-diameter 19mm");
    CHECK(nlohmann::json::parse(odd.out)["bolt"]["length"].is_null());
    const Run oddInfo = runGeodome("info " + dome + "--strut-diameter 19mm");
    CHECK(oddInfo.out.find("give --strut-wall, the tube's wall, for its length") !=
          std::string::npos);
    // Round struts on flat plates: both 12 mm plates and 1/2 in EMT's two 0.042 in walls,
    // 24 + 2.1336 + 10.4 = 36.53 mm: M6 x 40.
    const Run flat = runGeodome("cutlist gd 2 0 --cut 1/2 --radius 1.5m --hub-style flat-plate "
                                "--strut-diameter 17.9mm");
    const nlohmann::json fb = nlohmann::json::parse(flat.out)["bolt"];
    CHECK(fb["length"] == 40);
    CHECK(fb["need"].get<double>() == doctest::Approx(36.5336).epsilon(1e-6));
    // Socket hubs have no such bolt.
    CHECK(nlohmann::json::parse(runGeodome("cutlist gd 2 0 --radius 1.5m").out)["bolt"].is_null());
}

TEST_CASE("--merge-within cuts near lengths to one, the sockets reaching out (issue 37)") {
    // 5V 5/8 at 3 m has 9 dome-strut types; within 5 mm some cut lengths merge. Checked
    // against the unmerged cut list: each run of one kind within 5 mm of its shortest is cut
    // to the shortest, each other chord's ends move out by half its difference.
    const std::string dome = "cutlist gd 5 0 --cut 5/8 --radius 3m";
    const nlohmann::json plain = nlohmann::json::parse(runGeodome(dome).out);
    const Run r = runGeodome(dome + " --merge-within 5mm");
    REQUIRE(r.code == 0);
    const nlohmann::json merged = nlohmann::json::parse(r.out);
    std::vector<bool> taken(plain["struts"].size(), false);
    std::vector<std::pair<double, std::size_t>> expected; // cut, count
    for (std::size_t i = 0; i < taken.size(); ++i) {
        if (taken[i]) {
            continue;
        }
        const auto& t = plain["struts"][i];
        std::size_t count = t["count"].get<std::size_t>();
        for (std::size_t j = i + 1; j < taken.size(); ++j) {
            const auto& m = plain["struts"][j];
            if (!taken[j] && m["role"] == t["role"] && m["door"] == t["door"] &&
                m["atDoor"] == t["atDoor"] && m["atRiser"] == t["atRiser"] &&
                m["cutLength"].get<double>() - t["cutLength"].get<double>() < 0.005) {
                taken[j] = true;
                count += m["count"].get<std::size_t>();
            }
        }
        expected.emplace_back(t["cutLength"].get<double>(), count);
    }
    REQUIRE(merged["struts"].size() == expected.size());
    CHECK(expected.size() < plain["struts"].size());
    std::size_t mergedChords = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const auto& t = merged["struts"][i];
        CHECK(t["cutLength"].get<double>() == doctest::Approx(expected[i].first).epsilon(1e-12));
        CHECK(t["count"] == expected[i].second);
        for (const auto& m : t["merged"]) {
            ++mergedChords;
            CHECK(m["movedOut"].get<double>() ==
                  doctest::Approx((m["ownCutLength"].get<double>() - t["cutLength"].get<double>()) /
                                  2)
                      .epsilon(1e-12));
            CHECK(m["ownCutLength"].get<double>() - t["cutLength"].get<double>() < 0.005);
        }
        // What is left apart is at least 5 mm apart.
        if (i > 0 && merged["struts"][i - 1]["role"] == t["role"]) {
            CHECK(t["cutLength"].get<double>() -
                      merged["struts"][i - 1]["cutLength"].get<double>() >=
                  0.005 - 1e-12);
        }
    }
    CHECK(mergedChords == plain["struts"].size() - expected.size());
    // The sockets grow, none by more than half the difference more than it did.
    double grewBefore = 0, grewAfter = 0, grownBefore = 0, grownAfter = 0;
    for (const auto& h : plain["hubs"]) {
        grewBefore = std::max(grewBefore, h["growth"].get<double>());
        grownBefore += h["growth"].get<double>() * h["count"].get<double>();
    }
    for (const auto& h : merged["hubs"]) {
        grewAfter = std::max(grewAfter, h["growth"].get<double>());
        grownAfter += h["growth"].get<double>() * h["count"].get<double>();
    }
    CHECK(grownAfter > grownBefore);
    CHECK(grewAfter <= grewBefore + 0.0025 + 1e-12);
    // info says what each merge changed.
    const Run info = runGeodome("info gd 5 0 --cut 5/8 --radius 3m --merge-within 5mm");
    CHECK(info.out.find(" also: ") != std::string::npos);
    CHECK(info.out.find("further out") != std::string::npos);
    // Plate hubs drill each chord's own holes; fit plans each chord: both refuse.
    CHECK(runGeodome(dome + " --hub-style plate --merge-within 5mm").code == 2);
    CHECK(runGeodome("fit gd 3 0 --cut 5/8 --radius 2m..3m --stock 3m --merge-within 5mm").code ==
          2);
}

TEST_CASE("the seat jig: one timber end from the side, and every seat's taper, take and run "
          "(issue 37)") {
    const fs::path out = scratch() / "seat-jig";
    fs::remove_all(out);
    const Run r = runGeodome("build gd 2 0 --cut 1/2 --radius 1m --hub-style flat-plate "
                             "--strut-section rect:38x89 --units mm -o " +
                             out.string());
    REQUIRE(r.code == 0);
    REQUIRE(fs::exists(out / "seat-jig.svg"));
    CHECK(fs::exists(out / "seat-jig.dxf"));
    CHECK(slurp(out / "index.html").find("seat-jig.dxf") != std::string::npos);
    const std::string svg = slurp(out / "seat-jig.svg");
    CHECK(svg.find("seen from the side at 1:1") != std::string::npos);
    const nlohmann::json cl = nlohmann::json::parse(slurp(out / "cutlist.json"));
    // The table's cells, in order, after its head.
    std::vector<std::string> cells;
    for (std::size_t at = 0; (at = svg.find("</text>", at)) != std::string::npos; ++at) {
        const std::size_t open = svg.rfind('>', at - 1);
        cells.push_back(svg.substr(open + 1, at - open - 1));
    }
    const auto head = std::find(cells.begin(), cells.end(), "at hubs");
    REQUIRE(head != cells.end());
    std::size_t rows = 0;
    for (auto c = head + 1; c + 6 < cells.end() && c->size() <= 2; c += 7) {
        ++rows;
        const std::string strut = c[0], hubs = c[6];
        const double taper = std::stod(c[1]), outerTake = std::stod(c[2]),
                     outerRun = std::stod(c[3]), innerTake = std::stod(c[4]),
                     innerRun = std::stod(c[5]);
        // Each listed hub has such an end: its bend the taper, its seat's takes as the cut
        // list's plates give them, and each run take / tan(bend) in the plates' plane, at most
        // the seat's length there, then along the strut (/ cos(bend)).
        std::istringstream names(hubs);
        for (std::string hub; names >> hub;) {
            const auto h = std::find_if(cl["hubs"].begin(), cl["hubs"].end(),
                                        [&](const auto& x) { return x["type"] == hub; });
            const auto p = std::find_if(cl["plates"]["hubs"].begin(), cl["plates"]["hubs"].end(),
                                        [&](const auto& x) { return x["hub"] == hub; });
            REQUIRE(h != cl["hubs"].end());
            REQUIRE(p != cl["plates"]["hubs"].end());
            double furthest = 0;
            for (const auto& s : (*h)["struts"]) {
                furthest = std::max(furthest, s["end"].get<double>());
            }
            const double reach = (*p)["reachRadius"].get<double>() - furthest;
            bool found = false;
            for (std::size_t i = 0; i < (*h)["struts"].size(); ++i) {
                const auto& s = (*h)["struts"][i];
                const auto& seat = (*p)["seats"][i];
                const double e = s["elevation"].get<double>() * 3.14159265358979323846 / 180;
                const double o = seat["outerAtEnd"].get<double>(),
                             in = seat["innerAtReach"].get<double>();
                const auto run = [&](double take) {
                    return std::min(reach, take / std::tan(e)) / std::cos(e);
                };
                found |=
                    s["strut"] == strut && std::abs(s["elevation"].get<double>() - taper) <= 0.05 &&
                    std::abs(o - outerTake) <= 0.05 && std::abs(in - innerTake) <= 0.05 &&
                    std::abs(run(o) - outerRun) <= 0.05 && std::abs(run(in) - innerRun) <= 0.05;
            }
            INFO(strut << " at " << hub);
            CHECK(found);
        }
    }
    CHECK(rows > 0);
    // Socket hubs have no seat to cut.
    const fs::path sockets = scratch() / "seat-jig-sockets";
    fs::remove_all(sockets);
    REQUIRE(runGeodome("build gd 2 0 --cut 1/2 --radius 1m -o " + sockets.string()).code == 0);
    CHECK_FALSE(fs::exists(sockets / "seat-jig.svg"));
}

TEST_CASE("one strut: a tube --section sets the strut the hubs are made for, and an analysis "
          "needs no hub to fit (issue 38)") {
    // 3/4 in EMT is 0.922 in (23.42 mm) across: the sockets are made for it.
    const std::string dome = "gd 3 0 --cut 5/8 --radius 3m --material steel --load self ";
    const Run own = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 3m --strut-diameter 23.4188mm");
    const fs::path out = scratch() / "one-strut";
    fs::remove_all(out);
    const Run b = runGeodome("build " + dome + "--section emt-3/4 -o " + out.string());
    REQUIRE(b.code == 0);
    CHECK(slurp(out / "cutlist.json") == own.out);
    CHECK(slurp(out / "dome_data.scad").find("strut_diameter = 23.4188") != std::string::npos);
    // Another --strut-diameter beside it is refused, naming both; the same one is taken.
    const Run other = runGeodome("info " + dome + "--section emt-3/4 --strut-diameter 21.3mm");
    CHECK(other.code == 2);
    CHECK(other.err.find("--strut-diameter 21.3 mm is not the --section's 23.42 mm") !=
          std::string::npos);
    CHECK(runGeodome("info " + dome + "--section emt-3/4 --strut-diameter 23.42mm").code == 0);
    // A dome too fine for any socket of that strut is still analysed: the struts alone.
    const Run fine = runGeodome("analyze gd 20 0 --cut 1/2 --radius 1m --section emt-3/4 "
                                "--material steel --load self");
    CHECK(fine.code == 0);
    CHECK(fine.out.find("no socket hub fits a 23.42 mm strut on this dome") != std::string::npos);
    CHECK(fine.out.find("the struts are checked alone") != std::string::npos);
    // Asked to build the hubs, it refuses, naming the section.
    const Run build = runGeodome("build gd 20 0 --cut 1/2 --radius 1m --section emt-3/4 "
                                 "--material steel --load self -o " +
                                 (scratch() / "one-strut-fine").string());
    CHECK(build.code == 2);
    CHECK(build.err.find("the --section's 23.42 mm strut is too thick") != std::string::npos);
}
