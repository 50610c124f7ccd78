// The structural check against closed forms (a tripod, a cantilever, a tetrahedron), against
// a real engine (CalculiX on the 3V 5/8 dome), and against the symmetry and equilibrium any
// answer must have.
#include "analysis/analysis.hpp"
#include "analysis/detail/frame.hpp"
#include "cli_harness.hpp"
#include "core/core.hpp"
#include "fab/fab.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using namespace geodome;
using namespace geodome::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

AnalysisOptions steelRod(double d, Joints joints = Joints::Pinned) {
    AnalysisOptions o;
    o.section = parseSection("rod:" + std::to_string(d * 1000) + "mm");
    o.material = parseMaterial("steel");
    o.joints = joints;
    return o;
}

StructuralModel model(std::vector<Vec3> nodes, std::vector<std::array<std::uint32_t, 2>> members,
                      std::vector<std::uint32_t> supports) {
    StructuralModel m;
    m.nodes = std::move(nodes);
    m.members = std::move(members);
    m.memberTypes.assign(m.members.size(), "A");
    m.nodeTypes.assign(m.nodes.size(), "H1");
    m.supports = std::move(supports);
    return m;
}

} // namespace

TEST_CASE("a tripod under a vertical load: each leg carries F L / (3 h)") {
    const double h = 1.7, a = 0.9, F = 1234.5;
    std::vector<Vec3> nodes{{0, 0, h}};
    for (int i = 0; i < 3; ++i) {
        nodes.push_back({a * std::cos(2 * kPi * i / 3), a * std::sin(2 * kPi * i / 3), 0});
    }
    const StructuralModel m = model(nodes, {{0, 1}, {0, 2}, {0, 3}}, {1, 2, 3});
    const CaseResult r = solveCase(m, steelRod(0.01), parseLoadCase("point=1234.5N"));
    const double L = std::hypot(a, h);
    for (double f : r.forces) {
        CHECK(f == doctest::Approx(-F * L / (3 * h)).epsilon(1e-12)); // compression
    }
    // Each foot takes a third of the load up, and the legs' thrust outward.
    for (const Vec3& q : r.reactions) {
        CHECK(q.z == doctest::Approx(F / 3).epsilon(1e-12));
        CHECK(std::hypot(q.x, q.y) == doctest::Approx(F / 3 * a / h).epsilon(1e-12));
    }
    CHECK(r.equilibrium < 1e-12);
    // The apex sinks by the legs' shortening over the cosine: delta = N L / (E A) / (h / L).
    const AnalysisOptions o = steelRod(0.01);
    const double shorten = F * L / (3 * h) * L / (o.material.E * o.section.area);
    CHECK(-r.displacements[0].z == doctest::Approx(shorten * L / h).epsilon(1e-9));
}

TEST_CASE("a rigid-jointed cantilever: tip deflection F L^3 / (3 E I), rotation F L^2 / (2 E I)") {
    const double L = 1.3, F = 250;
    const AnalysisOptions o = steelRod(0.02, Joints::Rigid);
    const double EI = o.material.E * o.section.Iy;
    const StructuralModel m = model({{1, 0, 0}, {1 + L, 0, 0}}, {{0, 1}}, {0});
    const CaseResult r = solveLoads(m, o, "tip", {{0, 0, 0}, {0, 0, -F}});
    CHECK(-r.displacements[1].z == doctest::Approx(F * L * L * L / (3 * EI)).epsilon(1e-9));
    CHECK(std::abs(r.rotations[1].y) == doctest::Approx(F * L * L / (2 * EI)).epsilon(1e-9));
    CHECK(std::abs(r.displacements[1].x) < 1e-15);
    // And sideways, in the other bending plane.
    const CaseResult s = solveLoads(m, o, "side", {{0, 0, 0}, {0, F, 0}});
    CHECK(s.displacements[1].y == doctest::Approx(F * L * L * L / (3 * EI)).epsilon(1e-9));
    CHECK(std::abs(s.rotations[1].z) == doctest::Approx(F * L * L / (2 * EI)).epsilon(1e-9));
    CHECK(r.moments[0] == doctest::Approx(F * L).epsilon(1e-9));
    // Without the rigid joint it is a mechanism.
    CHECK_THROWS_AS(solveLoads(m, steelRod(0.02), "tip", {{0, 0, 0}, {0, 0, -F}}), Mechanism);
}

TEST_CASE("a regular tetrahedron on its base: legs F / sqrt(6) in compression, base unloaded") {
    const double s = 2.0, F = 900;
    const double R = s / std::sqrt(3.0), h = s * std::sqrt(2.0 / 3);
    std::vector<Vec3> nodes{{0, 0, h}};
    for (int i = 0; i < 3; ++i) {
        nodes.push_back({R * std::cos(2 * kPi * i / 3), R * std::sin(2 * kPi * i / 3), 0});
    }
    const StructuralModel m =
        model(nodes, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {2, 3}, {1, 3}}, {1, 2, 3});
    const CaseResult r = solveCase(m, steelRod(0.015), parseLoadCase("point=900"));
    for (int e = 0; e < 3; ++e) {
        CHECK(r.forces[static_cast<std::size_t>(e)] ==
              doctest::Approx(-F / std::sqrt(6.0)).epsilon(1e-12));
    }
    for (int e = 3; e < 6; ++e) {
        CHECK(std::abs(r.forces[static_cast<std::size_t>(e)]) < 1e-9);
    }
    // Utilization: a compressed leg is the larger of yield and Euler buckling.
    const AnalysisOptions o = steelRod(0.015);
    const double N = F / std::sqrt(6.0);
    const double ncr = kPi * kPi * o.material.E * o.section.Iy / (s * s);
    CHECK(r.utilization[0] ==
          doctest::Approx(std::max(N / (o.section.area * o.material.fy), N / ncr)).epsilon(1e-12));
}

TEST_CASE("sections and materials: the stated values") {
    // ANSI C80.3 EMT 3/4: OD 0.922 in, wall 0.049 in.
    const Section emt = parseSection("emt-3/4");
    const double od = 0.922 * 0.0254, id = od - 2 * 0.049 * 0.0254;
    CHECK(emt.area == doctest::Approx(kPi / 4 * (od * od - id * id)).epsilon(1e-12));
    CHECK(emt.Iy == doctest::Approx(kPi / 64 * (std::pow(od, 4) - std::pow(id, 4))).epsilon(1e-12));
    const Section tube = parseSection("tube:1in,2mm");
    CHECK(tube.dims[0] == doctest::Approx(0.0254));
    CHECK(tube.dims[1] == doctest::Approx(0.002));
    const Section board = parseSection("2x4"); // 1.5 x 3.5 in, the depth along the radius
    CHECK(board.Iy == doctest::Approx(0.0381 * std::pow(0.0889, 3) / 12).epsilon(1e-12));
    CHECK(board.Iz == doctest::Approx(0.0889 * std::pow(0.0381, 3) / 12).epsilon(1e-12));
    const Material custom = parseMaterial("E=70GPa,G=26GPa,fy=200MPa,density=2700");
    CHECK(custom.E == 70e9);
    CHECK(custom.fy == 200e6);
    CHECK(parseLoadCase("snow=20psf").parts[0].value == doctest::Approx(957.6052).epsilon(1e-6));
    CHECK(parseLoadCase("point=100lbf").parts[0].value == doctest::Approx(444.82216).epsilon(1e-6));
}

TEST_CASE("equilibrium on every dome of the test set, and snow's 5-fold symmetry") {
    struct Dome_ {
        const char* kind;
        int m, n;
        double cut;
        double riser;
        bool braced;
        double door;
        Joints joints;
    };
    const std::vector<Dome_> domes{
        {"gd", 2, 0, 0.5, 0, true, 0, Joints::Pinned},
        {"gd", 3, 0, 5.0 / 8, 0, true, 0, Joints::Pinned},
        {"gd", 2, 1, 0.5, 0, true, 0, Joints::Pinned},
        {"gd", 2, 2, 0.5, 0, true, 0, Joints::Pinned},
        {"gd", 4, 0, 0.5, 0, true, 0, Joints::Rigid},
        {"gd", 3, 0, 5.0 / 8, 0.5, true, 2.0, Joints::Pinned},
        {"gd", 3, 0, 5.0 / 8, 0.5, false, 0, Joints::Rigid},
        {"gp", 2, 1, 0.5, 0, true, 0, Joints::Rigid},
        {"gp", 3, 0, 0.5, 0.3, true, 0, Joints::Rigid},
    };
    for (const Dome_& c : domes) {
        INFO(c.kind << "(" << c.m << "," << c.n << ") riser " << c.riser << " door " << c.door);
        const Polyhedron p = std::string(c.kind) == "gd" ? buildGeodesic(c.m, c.n, {2.5})
                                                         : buildGoldberg(c.m, c.n, {2.5});
        DomeOptions o;
        o.cut = c.cut;
        if (c.riser > 0) {
            o.riser = c.riser;
        }
        o.riserBracing = c.braced;
        if (c.door > 0) {
            o.door = c.door;
        }
        const Dome d = makeDome(p, o);
        const CutList cl = makeCutList(d, {});
        const StructuralModel m = structuralModel(d, cl);
        AnalysisOptions ao;
        ao.section = parseSection("emt-3/4");
        ao.material = parseMaterial("steel");
        ao.joints = c.joints;
        for (const char* load : {"self", "snow=1kPa", "wind=0.8kPa@30", "point=2kN",
                                 "self+snow=1kPa+wind=0.5kPa@200"}) {
            const CaseResult r = solveCase(m, ao, parseLoadCase(load));
            INFO(load);
            CHECK(r.equilibrium < 1e-9);
            CHECK(norm(r.loadSum) > 0);
        }
        // Under snow a vertex-up dome without a door is 5-fold symmetric: a strut turned
        // by 72 degrees about the vertical lands on a strut that carries the same force.
        if (c.door == 0) {
            const CaseResult r = solveCase(m, ao, parseLoadCase("snow=1kPa"));
            std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> byEnds;
            for (std::size_t e = 0; e < m.members.size(); ++e) {
                byEnds[{m.members[e][0], m.members[e][1]}] = e;
            }
            const double turn = 2 * kPi / 5, cs = std::cos(turn), sn = std::sin(turn);
            auto image = [&](std::uint32_t v) {
                const Vec3 q = m.nodes[v], t{cs * q.x - sn * q.y, sn * q.x + cs * q.y, q.z};
                std::uint32_t best = 0;
                for (std::uint32_t w = 1; w < m.nodes.size(); ++w) {
                    if (norm(m.nodes[w] - t) < norm(m.nodes[best] - t)) {
                        best = w;
                    }
                }
                CHECK(norm(m.nodes[best] - t) < 1e-9);
                return best;
            };
            double biggest = 0, worst = 0;
            for (double f : r.forces) {
                biggest = std::max(biggest, std::abs(f));
            }
            for (std::size_t e = 0; e < m.members.size(); ++e) {
                std::uint32_t a = image(m.members[e][0]), b = image(m.members[e][1]);
                if (a > b) {
                    std::swap(a, b);
                }
                REQUIRE(byEnds.count({a, b}) == 1);
                worst = std::max(worst, std::abs(r.forces[byEnds[{a, b}]] - r.forces[e]));
            }
            CHECK(worst < 1e-9 * biggest);
        }
    }
}

TEST_CASE("CalculiX agrees: the 3V 5/8 dome as a T3D2 truss under self-weight and snow") {
    const fs::path dir = scratch() / "ccx";
    fs::create_directories(dir);
    const Run r = runGeodome("analyze gd 3 0 --cut 5/8 --radius 2.5m --section emt-3/4 "
                             "--material steel --load self+snow=1kPa --json " +
                             (dir / "analysis.json").string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    const auto a = nlohmann::json::parse(slurp(dir / "analysis.json"));
    const auto& nodes = a["nodes"];
    const auto& members = a["members"];
    const auto& c = a["cases"][0];
    const double area = a["section"]["area"];
    // The deck: coordinates rounded to 1e-9 m (ccx reads 20 characters a number, and a
    // direction component of 1e-14 stops it), Poisson's ratio 0 for a pure axial member.
    std::ostringstream inp;
    inp.precision(12);
    inp << "*NODE\n";
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        inp << i + 1;
        for (int k = 0; k < 3; ++k) {
            inp << ", " << std::round(nodes[i][k].get<double>() * 1e9) / 1e9;
        }
        inp << "\n";
    }
    inp << "*ELEMENT, TYPE=T3D2, ELSET=EALL\n";
    for (std::size_t e = 0; e < members.size(); ++e) {
        inp << e + 1 << ", " << members[e][0].get<int>() + 1 << ", " << members[e][1].get<int>() + 1
            << "\n";
    }
    inp << "*MATERIAL, NAME=M\n*ELASTIC\n"
        << a["material"]["E"].get<double>() << ", 0\n*SOLID SECTION, ELSET=EALL, MATERIAL=M\n"
        << area << "\n*BOUNDARY\n";
    std::vector<bool> held(nodes.size(), false);
    for (const auto& s : a["supports"]) {
        held[s.get<std::size_t>()] = true;
        inp << s.get<int>() + 1 << ", 1, 3\n";
    }
    inp << "*STEP\n*STATIC\n*CLOAD\n";
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const double f = c["loads"][i][k];
            if (!held[i] && f != 0) {
                inp << i + 1 << ", " << k + 1 << ", " << f << "\n";
            }
        }
    }
    inp << "*EL PRINT, ELSET=EALL\nS\n*END STEP\n";
    std::ofstream(dir / "dome.inp") << inp.str();
    const std::string cmd = "cd " + dir.string() + " && ccx dome > ccx.log 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    // Its stresses are the expanded solid's, in global axes at each integration point: the
    // axial stress is u^T S u along the member, the force that times the area.
    std::map<std::size_t, std::vector<double>> axial;
    std::ifstream dat(dir / "dome.dat");
    for (std::string line; std::getline(dat, line);) {
        std::istringstream in(line);
        std::size_t e = 0, point = 0;
        double s[6];
        if (!(in >> e >> point >> s[0] >> s[1] >> s[2] >> s[3] >> s[4] >> s[5])) {
            continue;
        }
        const auto& m = members[e - 1];
        Vec3 u{};
        for (int k = 0; k < 3; ++k) {
            const double d = nodes[m[1].get<std::size_t>()][k].get<double>() -
                             nodes[m[0].get<std::size_t>()][k].get<double>();
            (k == 0 ? u.x : k == 1 ? u.y : u.z) = d;
        }
        u = normalized(u);
        axial[e - 1].push_back(u.x * u.x * s[0] + u.y * u.y * s[1] + u.z * u.z * s[2] +
                               2 * (u.x * u.y * s[3] + u.x * u.z * s[4] + u.y * u.z * s[5]));
    }
    REQUIRE(axial.size() == members.size());
    double biggest = 0, worst = 0;
    for (const auto& f : c["forces"]) {
        biggest = std::max(biggest, std::abs(f.get<double>()));
    }
    for (const auto& [e, stresses] : axial) {
        double mean = 0;
        for (double x : stresses) {
            mean += x / static_cast<double>(stresses.size());
        }
        worst = std::max(worst, std::abs(mean * area - c["forces"][e].get<double>()));
    }
    INFO("largest difference " << worst << " N of " << biggest << " N");
    CHECK(worst < 1e-6 * biggest);
}

TEST_CASE("mechanisms: a GP dome and an unbraced riser need rigid joints") {
    const std::string opts = " --radius 2.5m --section emt-3/4 --material steel --load self";
    for (const char* dome :
         {"gp 2 1 --cut 1/2", "gd 3 0 --cut 5/8 --riser 0.5 --riser-bracing none"}) {
        INFO(dome);
        const Run pinned = runGeodome(std::string("analyze ") + dome + opts);
        CHECK(pinned.code == 6);
        CHECK(lines(pinned.err) == 1);
        CHECK(pinned.err.find("mechanism") != std::string::npos);
        CHECK(pinned.err.find("free motion") != std::string::npos);
        CHECK(pinned.err.find("hubs ") != std::string::npos);
        CHECK(pinned.err.find("--joints rigid") != std::string::npos);
        const Run rigid = runGeodome(std::string("analyze ") + dome + opts + " --joints rigid");
        INFO(rigid.err);
        CHECK(rigid.code == 0);
        CHECK(rigid.out.find("OK: worst utilization") != std::string::npos);
    }
}

TEST_CASE("analyze: bad input is one line and exit 2, and no file") {
    const fs::path out = scratch() / "rejected-analysis.json";
    const std::string dome = "analyze gd 3 0 --cut 5/8 --radius 2.5m ";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"--section pipe:1 --material steel --load self", "--section must be"},
        {"--section emt-3/4 --material gold --load self", "--material must be"},
        {"--section tube:20mm,10mm --material steel --load self", "wall is as thick"},
        {"--section emt-3/4 --material steel --load snow=-1kPa", "pressure >= 0"},
        {"--section emt-3/4 --material steel --load point=-5N", "force >= 0"},
        {"--section emt-3/4 --material steel --load wind=1kPa@north", "in degrees"},
        {"--section emt-3/4 --material steel --load rain=1", "each part is"},
        {"--section emt-3/4 --material steel --load self --joints welded", "pinned or rigid"},
        {"--section emt-3/4 --material steel --load self --safety 0.5", "--safety"},
        {"--section emt-3/4 --material E=1GPa --load self", "give all of E, G, fy"},
    };
    for (const auto& c : cases) {
        const auto& [args, says] = c;
        INFO(c.first);
        const Run r = runGeodome(dome + args + " --json " + out.string());
        INFO(r.err);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find(says) != std::string::npos);
        CHECK(r.out.empty());
        CHECK(!fs::exists(out));
    }
    const Run sphere = runGeodome("analyze gd 3 0 --section emt-3/4 --material steel --load self");
    CHECK(sphere.code == 2);
    CHECK(sphere.err.find("no support") != std::string::npos);
}

TEST_CASE("the JSON validates against schema/analysis.schema.json; build writes it too") {
    const fs::path dir = scratch() / "analysis-build";
    const Run b = runGeodome("build gd 3 0 --cut 5/8 --radius 2.5m --strut-diameter 23.42mm "
                             "--section emt-3/4 --material steel --load self+snow=1kPa "
                             "--load wind=0.6kPa@90 -o " +
                             dir.string());
    INFO(b.err);
    REQUIRE(b.code == 0);
    REQUIRE(fs::exists(dir / "analysis.json"));
    REQUIRE(fs::exists(dir / "forces.svg"));
    const auto a = nlohmann::json::parse(slurp(dir / "analysis.json"));
    // Each --load as given (for deflection) and its EN 1990 design combinations (strength).
    REQUIRE(a["cases"].size() == 4);
    CHECK(a["cases"][0]["name"] == "self+snow=1kPa");
    CHECK(a["cases"][0]["use"] == "deflection");
    CHECK(a["cases"][1]["name"] == "1.35*self+1.5*snow=1kPa");
    CHECK(a["cases"][1]["use"] == "strength");
    CHECK(a["cases"][3]["name"] == "1.5*wind=0.6kPa@90");
    CHECK(a["members"].size() == 165);
    CHECK(a["nodes"].size() == 61);
    CHECK(a["supports"].size() == 15);
    const std::string svg = slurp(dir / "forces.svg");
    CHECK(svg.find("#1f4fd8") != std::string::npos); // compression
    CHECK(svg.find("#d82020") != std::string::npos); // tension
    const fs::path rigid = scratch() / "rigid.json";
    REQUIRE(runGeodome("analyze gp 2 1 --cut 1/2 --section 2x2 --material wood --joints rigid "
                       "--load self+point=200N --json " +
                       rigid.string())
                .code == 0);
    const std::string cmd =
        std::string("/usr/bin/python3 ") + GEODOME_SOURCE_DIR + "/tests/validate_schema.py " +
        GEODOME_SOURCE_DIR + "/schema/analysis.schema.json " + (dir / "analysis.json").string() +
        " " + rigid.string() + " > " + (scratch() / "schema.log").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    INFO(slurp(scratch() / "schema.log"));
    CHECK(status == 0);
    CHECK(slurp(scratch() / "schema.log") == "2 valid\n");
}

TEST_CASE("snow by EN 1991-1-3: mu1 by slope on the plan area, Ce and Ct, the drifted half") {
    // Table 5.2: mu1 = 0.8 to 30 degrees, 0.8 (60 - a) / 30 to 60, then 0.
    CHECK(snowShape(0) == 0.8);
    CHECK(snowShape(30) == 0.8);
    CHECK(snowShape(45) == doctest::Approx(0.4));
    CHECK(snowShape(60) == 0.0);
    CHECK(snowShape(75) == 0.0);
    // Two panels, each a right triangle of legs 2 m (plan area 2 m^2): one level, one
    // pitched 45 degrees about the x axis, and one facing down that carries none.
    const double c = std::cos(kPi / 4);
    StructuralModel m = model({{0, 0, 0},
                               {2, 0, 0},
                               {0, 2, 0},
                               {4, 0, 0},
                               {6, 0, 0},
                               {4, 2 * c, 2 * c},
                               {0, 0, -1},
                               {0, 2, -1},
                               {2, 0, -1}},
                              {}, {});
    m.panels = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
    AnalysisOptions o = steelRod(0.01);
    auto total = [&](const std::string& load) {
        double z = 0;
        for (const Vec3& f : caseLoads(m, o, parseLoadCase(load))) {
            z += f.z;
        }
        return z;
    };
    // Level: 0.8 x 1 kPa x 2 m^2; pitched: 0.4 x 1 kPa x (2 m^2 x cos 45).
    CHECK(total("snow=1kPa") == doctest::Approx(-(0.8 * 1000 * 2 + 0.4 * 1000 * 2 * c)));
    // The old rule: the value on every upward panel's plan area, whatever its slope.
    CHECK(total("snow-uniform=1kPa") == doctest::Approx(-(1000 * 2 + 1000 * 2 * c)));
    o.snowExposure = 0.8;
    o.snowThermal = 1.25;
    CHECK(total("snow=1kPa") == doctest::Approx(-(0.8 * 1000 * 2 + 0.4 * 1000 * 2 * c)));
    o.snowExposure = 1.2;
    CHECK(total("snow=1kPa") == doctest::Approx(-1.5 * (0.8 * 1000 * 2 + 0.4 * 1000 * 2 * c)));
    o.snowExposure = o.snowThermal = 1;
    // The drifted case: full on the half toward the azimuth (the pitched panel, at x > 3),
    // half on the other.
    CHECK(total("snow-half=1kPa@0") ==
          doctest::Approx(-(0.5 * 0.8 * 1000 * 2 + 0.4 * 1000 * 2 * c)));
    CHECK(total("snow-half=1kPa@180") ==
          doctest::Approx(-(0.8 * 1000 * 2 + 0.5 * 0.4 * 1000 * 2 * c)));
    // A combination's factors multiply their parts; a panel weight rides with self.
    CHECK(total("1.5*snow=1kPa") == doctest::Approx(1.5 * total("snow=1kPa")));
    o.panelWeight = 10; // kg/m^2 over the three panels' 2 + 2 + 2 m^2 of surface
    CHECK(total("self") == doctest::Approx(-10 * kGravity * 6));
    CHECK(total("1.35*self") == doctest::Approx(-1.35 * 10 * kGravity * 6));
    CHECK_THROWS_AS(parseLoadCase("-1*self"), Error);
    CHECK_THROWS_AS(parseLoadCase("snow-half=1kPa"), Error);
}

TEST_CASE("the verdict: a deflection over the limit, or a hub the frame barely holds, fails") {
    // The shelter of examples/: pinned, its door's top hub sits on nearly coplanar struts.
    const std::string dome = "analyze gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m "
                             "--strut-diameter 29.54mm --section emt-1 --material steel "
                             "--load self+snow=1kPa";
    const Run pinned = runGeodome(dome);
    REQUIRE(pinned.code == 0);
    CHECK(pinned.out.find("\nFAILS: ") != std::string::npos);
    CHECK(pinned.out.find("over the limit of 29.4 mm") != std::string::npos);
    CHECK(pinned.out.find("the door frame") != std::string::npos);
    // Nearly a mechanism, it buckles below its own loads (linear factor under 1).
    CHECK(pinned.out.find("global buckling factor 0.") != std::string::npos);
    // Without the door the same dome stands, well within the limit.
    const Run plain = runGeodome("analyze gd 3 0 --cut 5/8 --radius 3m --riser 0.6m "
                                 "--strut-diameter 29.54mm --section emt-1 --material steel "
                                 "--load self+snow=1kPa");
    REQUIRE(plain.code == 0);
    CHECK(plain.out.find("\nOK: ") != std::string::npos);
    // A limit the dome's 0.5 mm cannot meet fails it, and says which limit.
    const Run tight = runGeodome("analyze gd 3 0 --cut 5/8 --radius 3m --riser 0.6m "
                                 "--strut-diameter 29.54mm --section emt-1 --material steel "
                                 "--load self+snow=1kPa --deflection-limit 0.1mm");
    CHECK(tight.out.find("\nFAILS: largest deflection") != std::string::npos);
    CHECK(tight.out.find("(--deflection-limit)") != std::string::npos);
    CHECK(runGeodome("analyze gd 2 0 --cut 1/2 --radius 2m --section emt-1 --material steel "
                     "--load self --deflection-limit 5")
              .code == 2); // a bare number has no unit
}

TEST_CASE("the frame's stiffness at a hub: two tripods by hand, against the median") {
    // A tripod's apex, h above three feet at radius a (legs L = sqrt(a^2 + h^2)), is held by
    // K = EA/L (3/2 (a/L)^2 across, 3 (h/L)^2 up); its least stiffness is the smaller. One
    // tripod of a = h = 1 m: EA/sqrt 2 x 0.75; one of a = 1, h = 2 m: EA/sqrt 5 x 0.3, the
    // weaker, at 0.3 / sqrt 5 / (0.75 / sqrt 2) = 0.25298 of the other (the median of two
    // is the stronger).
    std::vector<Vec3> nodes{{0, 0, 1}, {10, 0, 2}};
    std::vector<std::array<std::uint32_t, 2>> members;
    std::vector<std::uint32_t> supports;
    for (int t = 0; t < 2; ++t) {
        for (int i = 0; i < 3; ++i) {
            const double phi = 2 * kPi * i / 3 + 0.1;
            nodes.push_back({10.0 * t + std::cos(phi), std::sin(phi), 0});
            members.push_back(
                {static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(nodes.size() - 1)});
            supports.push_back(static_cast<std::uint32_t>(nodes.size() - 1));
        }
    }
    const StructuralModel m = model(nodes, members, supports);
    const AnalysisOptions o = steelRod(0.01);
    const auto hubs = hubStiffness(m, o);
    REQUIRE(hubs.size() == 2);
    CHECK(hubs[0].node == 1);
    CHECK(hubs[0].ratio == doctest::Approx(0.3 / std::sqrt(5.0) / (0.75 / std::sqrt(2.0))));
    CHECK(hubs[1].node == 0);
    CHECK(hubs[1].ratio == doctest::Approx(1.0));
    // The floor's diameter: the widest pair of feet, from one tripod to the other.
    double widest = 0;
    for (std::uint32_t i : supports) {
        for (std::uint32_t j : supports) {
            widest = std::max(widest, norm(nodes[i] - nodes[j]));
        }
    }
    CHECK(floorDiameter(m) == doctest::Approx(widest));
    CHECK(deflectionLimit(m, o) == doctest::Approx(widest / 200));
}

TEST_CASE("--section auto: the lightest of the catalogue that passes, and why the lighter fails") {
    // Catalogues lightest first, by area (ANSI C80.3 EMT: 1/2" < 3/4" < 1").
    const auto emt = sectionCatalogue("auto:emt");
    REQUIRE(emt.size() == 3);
    CHECK(emt[0].text == "emt-1/2");
    CHECK(emt[2].text == "emt-1");
    for (const char* name : {"auto", "auto:tube", "auto:timber"}) {
        const auto c = sectionCatalogue(name);
        for (std::size_t i = 1; i < c.size(); ++i) {
            CHECK(c[i - 1].area <= c[i].area);
        }
    }
    CHECK_THROWS_AS(sectionCatalogue("auto:wood"), Error);
    // Under 3 kPa of snow, 1/2" EMT buckles (utilization 1.2) and 3/4" stands: auto picks
    // 3/4", the same answer as asking for it, and names what failed the lighter one.
    const std::string dome = "analyze gd 3 0 --cut 5/8 --radius 3m --riser 0.6m "
                             "--strut-diameter 29.54mm --material steel --load self+snow=3kPa";
    const Run sized = runGeodome(dome + " --section auto:emt");
    REQUIRE(sized.code == 0);
    CHECK(sized.out.find("sized (--section auto): emt-3/4, the lightest") != std::string::npos);
    CHECK(sized.out.find("the next lighter, emt-1/2, FAILS: worst utilization") !=
          std::string::npos);
    // A fixed tube --section is the strut the hubs are made for: no --strut-diameter beside.
    const std::string fixed = "analyze gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --material steel "
                              "--load self+snow=3kPa";
    const Run half = runGeodome(fixed + " --section emt-1/2");
    CHECK(half.out.find("\nFAILS: worst utilization") != std::string::npos);
    const Run three = runGeodome(fixed + " --section emt-3/4");
    const auto verdict = [](const std::string& out) { return out.substr(out.rfind("\nOK: ")); };
    REQUIRE(three.out.find("\nOK: ") != std::string::npos);
    CHECK(verdict(sized.out) == verdict(three.out));
    // Nothing in the catalogue mends a door frame that is nearly a mechanism: refused.
    const Run door = runGeodome("analyze gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m "
                                "--strut-diameter 29.54mm --material steel --load self "
                                "--section auto");
    CHECK(door.code == 2);
    CHECK(door.err.find("no section of the catalogue") != std::string::npos);
}

TEST_CASE("global buckling: a shallow tripod's snap-through and a column by hand") {
    // The tripod of the first case, made shallow: its apex drops through when
    // 3 EA/L (h/L)^2 (its vertical stiffness) meets lambda P/h (a/L)^2 (what the legs' thrust
    // takes away), lambda = 3 EA h^3 / (P a^2 L); sideways it is far stiffer.
    const double h = 0.1, a = 1.0, P = 1000;
    std::vector<Vec3> nodes{{0, 0, h}};
    for (int i = 0; i < 3; ++i) {
        nodes.push_back({a * std::cos(2 * kPi * i / 3), a * std::sin(2 * kPi * i / 3), 0});
    }
    const StructuralModel tripod = model(nodes, {{0, 1}, {0, 2}, {0, 3}}, {1, 2, 3});
    const AnalysisOptions o = steelRod(0.01);
    const CaseResult r = solveCase(tripod, o, parseLoadCase("point=1kN"));
    const double L = std::hypot(a, h), EA = o.material.E * o.section.area;
    CHECK(r.buckling == doctest::Approx(3 * EA * h * h * h / (P * a * a * L)).epsilon(1e-9));
    // Pulled up instead, nothing is in compression: it cannot buckle.
    const CaseResult up = solveLoads(tripod, o, "up", {{0, 0, 1000}, {}, {}, {}});
    CHECK(std::isinf(up.buckling));
    // A cantilever column of n rigid segments, 2 m tall, loaded on top: Euler's
    // pi^2 EI / (4 L^2), which the segments' string stiffness approaches as 1/n^2.
    auto column = [&](int n) {
        std::vector<Vec3> pts;
        std::vector<std::array<std::uint32_t, 2>> bars;
        for (int i = 0; i <= n; ++i) {
            pts.push_back({0, 0, 2.0 * i / n});
            if (i > 0) {
                bars.push_back({static_cast<std::uint32_t>(i - 1), static_cast<std::uint32_t>(i)});
            }
        }
        const StructuralModel c = model(pts, bars, {0});
        return solveCase(c, steelRod(0.02, Joints::Rigid), parseLoadCase("point=1kN")).buckling;
    };
    const AnalysisOptions rod = steelRod(0.02, Joints::Rigid);
    const double euler = kPi * kPi * rod.material.E * rod.section.minI() / (4 * 2.0 * 2.0) / 1000;
    const double e10 = column(10) / euler - 1, e20 = column(20) / euler - 1;
    MESSAGE("column: 10 segments " << 100 * e10 << "%, 20 segments " << 100 * e20 << "%");
    CHECK(std::abs(e20) < 0.005);
    CHECK(std::abs(e10 / e20) == doctest::Approx(4).epsilon(0.1)); // second order
}

TEST_CASE("global buckling agrees with a dense generalized eigen-solve on small domes") {
    // K and K_G assembled here, densely and on their own, from the forces geodome found;
    // Eigen's dense solver for -K_G x = mu K x, lambda = 1 / the largest mu.
    for (const auto& [m, n, cut] :
         std::vector<std::tuple<int, int, double>>{{2, 0, 0.5}, {3, 0, 5.0 / 8}, {2, 1, 0.5}}) {
        const int mm = m, nn = n;
        INFO("GD(" << mm << "," << nn << ")");
        DomeOptions opt;
        opt.cut = cut;
        const Dome d = makeDome(buildGeodesic(m, n, {2.5}), opt);
        const StructuralModel sm = structuralModel(d, makeCutList(d, {}));
        AnalysisOptions o;
        o.section = parseSection("emt-3/4");
        o.material = parseMaterial("steel");
        const CaseResult r = solveCase(sm, o, parseLoadCase("self+snow=1kPa"));
        std::vector<int> eq(sm.nodes.size() * 3, -1);
        std::vector<bool> held(sm.nodes.size(), false);
        for (std::uint32_t s : sm.supports) {
            held[s] = true;
        }
        int free = 0;
        for (std::size_t v = 0; v < sm.nodes.size(); ++v) {
            for (int k = 0; k < 3 && !held[v]; ++k) {
                eq[3 * v + static_cast<std::size_t>(k)] = free++;
            }
        }
        Eigen::MatrixXd K = Eigen::MatrixXd::Zero(free, free), G = K;
        for (std::size_t e = 0; e < sm.members.size(); ++e) {
            const auto ab = sm.members[e];
            const Vec3 dv = sm.nodes[ab[1]] - sm.nodes[ab[0]];
            const double L = norm(dv);
            const Eigen::Vector3d u(dv.x / L, dv.y / L, dv.z / L);
            const Eigen::Matrix3d ke = o.material.E * o.section.area / L * u * u.transpose();
            const Eigen::Matrix3d ge =
                r.forces[e] / L * (Eigen::Matrix3d::Identity() - u * u.transpose());
            for (int i = 0; i < 2; ++i) {
                for (int j = 0; j < 2; ++j) {
                    for (int p = 0; p < 3; ++p) {
                        for (int q = 0; q < 3; ++q) {
                            const int gi = eq[3 * ab[static_cast<std::size_t>(i)] +
                                              static_cast<std::size_t>(p)];
                            const int gj = eq[3 * ab[static_cast<std::size_t>(j)] +
                                              static_cast<std::size_t>(q)];
                            if (gi >= 0 && gj >= 0) {
                                K(gi, gj) += (i == j ? 1 : -1) * ke(p, q);
                                G(gi, gj) += (i == j ? 1 : -1) * ge(p, q);
                            }
                        }
                    }
                }
            }
        }
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(-G, K);
        const double mu = dense.eigenvalues().maxCoeff();
        REQUIRE(mu > 0);
        CHECK(r.buckling == doctest::Approx(1 / mu).epsilon(1e-6));
    }
}

TEST_CASE("the factor's halves on both cores, a hub's block of K^-1 and buckling's Lanczos "
          "agree with CHOLMOD's solve and with Spectra") {
    // GD(16,0)'s hemisphere: a factor large enough to be split between the cores.
    DomeOptions opt;
    opt.cut = 0.5;
    const Dome d = makeDome(buildGeodesic(16, 0, {3.0}), opt);
    const StructuralModel sm = structuralModel(d, makeCutList(d, {}));
    AnalysisOptions o;
    o.section = parseSection("emt-3/4");
    o.material = parseMaterial("steel");
    const detail::Stiffness st = detail::stiffness(sm, o);
    REQUIRE(st.llt->halves() != nullptr);
    CHECK(st.llt->halves()->split());
    Eigen::VectorXd b(st.free);
    for (Eigen::Index i = 0; i < b.size(); ++i) {
        b(i) = std::sin(0.37 * static_cast<double>(i)) + 0.1;
    }
    // P^T L^-T (L^-1 P b) = K^-1 b, and K x = b.
    const Eigen::VectorXd cholmod = st.llt->solve(b);
    const Eigen::VectorXd halves = st.llt->backward(st.llt->forward(b));
    CHECK((halves - cholmod).norm() <= 1e-10 * cholmod.norm());
    const detail::SparseMatrix K = st.K.selfadjointView<Eigen::Lower>();
    CHECK((K * halves - b).norm() <= 1e-9 * b.norm());
    // A hub's 3 x 3 block of K^-1 from its sparse paths, against three full solves.
    for (std::uint32_t v : {5u, 200u, 611u}) {
        if (st.held[v]) {
            continue;
        }
        const std::vector<std::int64_t> dofs = {st.eq[3 * v], st.eq[3 * v + 1], st.eq[3 * v + 2]};
        Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(st.free, 3);
        for (int k = 0; k < 3; ++k) {
            unit(dofs[static_cast<std::size_t>(k)], k) = 1;
        }
        const Eigen::MatrixXd full = st.llt->solve(unit);
        const Eigen::MatrixXd block = st.llt->inverseBlock(dofs);
        for (int i = 0; i < 3; ++i) {
            for (int k = 0; k < 3; ++k) {
                CHECK(block(i, k) == doctest::Approx(full(dofs[static_cast<std::size_t>(i)], k))
                                         .epsilon(1e-9)
                                         .scale(full.cwiseAbs().maxCoeff()));
            }
        }
    }
    // Buckling under snow: our Lanczos, and Spectra's on the same operator.
    const CaseResult r = solveCase(sm, o, parseLoadCase("self+snow=1kPa"));
    const double ours = detail::bucklingFactor(sm, st, r.forces, detail::EigenMethod::Lanczos);
    const double spectra = detail::bucklingFactor(sm, st, r.forces, detail::EigenMethod::Spectra);
    CHECK(std::isfinite(ours));
    CHECK(ours == doctest::Approx(spectra).epsilon(1e-5));
    CHECK(ours == doctest::Approx(r.buckling).epsilon(1e-12));
}

TEST_CASE("wind by EN 1991-1-4's dome procedure: qp by hand, A-B-C along the wind, suction "
          "and uplift on a hemisphere") {
    // qp(z) of (4.8), worked by hand: vb 26 m/s over terrain II (z0 0.05 m, kr 0.19) at
    // 5 m: ln(100) = 4.60517, vm = 0.19 x 4.60517 x 26 = 22.750 m/s, Iv = 0.21715,
    // qp = 2.52003 x 0.625 x 517.54 = 815.14 Pa. Terrain III (z0 0.3, kr 0.21537) at 10 m:
    // 722.13 Pa; below zmin (5 m) the value at zmin: 541.16 Pa at 3 m.
    CHECK(peakVelocityPressure(26, 5, terrainCategory(2)) == doctest::Approx(815.14).epsilon(1e-4));
    CHECK(peakVelocityPressure(26, 10, terrainCategory(3)) ==
          doctest::Approx(722.13).epsilon(1e-4));
    CHECK(peakVelocityPressure(26, 3, terrainCategory(3)) == doctest::Approx(541.16).epsilon(1e-4));
    CHECK_THROWS_AS(terrainCategory(5), Error);

    // A hemisphere of radius 3 m on the ground (8V, 1/2): f/d = 0.5, h/d = 0.
    DomeOptions half;
    half.cut = 0.5;
    const Dome dome = makeDome(buildGeodesic(8, 0, {3.0}), half);
    const CutList cl = makeCutList(dome, {});
    const StructuralModel m = structuralModel(dome, cl);
    const DomeShape shape = domeShape(m);
    CHECK(shape.f == doctest::Approx(3).epsilon(1e-9));
    CHECK(shape.h == doctest::Approx(0).scale(1));
    CHECK(shape.d == doctest::Approx(6).epsilon(1e-9));
    // The coefficients, by the figure's notes, at hand-picked points (A, B, C are test
    // inputs here, not the figure's values): A at the windward springline, B at the crown,
    // C at the leeward springline, linear in theta between; Case B keeps A to 25 degrees.
    const std::array<double, 3> abc{0.5, -1.0, -0.4};
    const double R = 3;
    CHECK(domeWindCoefficient(m, abc, -R, false) == doctest::Approx(0.5));
    CHECK(domeWindCoefficient(m, abc, 0, false) == doctest::Approx(-1.0));
    CHECK(domeWindCoefficient(m, abc, R, false) == doctest::Approx(-0.4));
    // theta 45 windward (u = -R cos 45): halfway from A to B; on the leeward side 30
    // degrees past the crown (u = R sin 30): a third of the way from B to C.
    CHECK(domeWindCoefficient(m, abc, -R * std::cos(kPi / 4), false) == doctest::Approx(-0.25));
    CHECK(domeWindCoefficient(m, abc, R * std::sin(kPi / 6), false) ==
          doctest::Approx(-1.0 + 0.6 / 3));
    CHECK(domeWindCoefficient(m, abc, -R * std::cos(20 * kPi / 180), true) == doctest::Approx(0.5));
    CHECK(domeWindCoefficient(m, abc, -R * std::cos(57.5 * kPi / 180), true) ==
          doctest::Approx(-0.25));

    // The loads: qp (cpe - cpi) on each panel. Their resultant against the same integral
    // over the smooth hemisphere, worked on its plan: Fz = -qp \int\int cpe(u) dx dy
    // = -qp \int_{-R}^{R} cpe(u) 2 sqrt(R^2 - u^2) du (Simpson's rule, 20000 steps), and
    // Fx the same with the projection on the wind, -qp \int cpe dA_x, dA_x = dy dz.
    AnalysisOptions o = steelRod(0.02);
    o.windCp = abc;
    auto resultant = [&](const std::string& load) {
        Vec3 total{};
        for (const Vec3& f : caseLoads(m, o, parseLoadCase(load))) {
            total = total + f;
        }
        return total;
    };
    const double qp = 800;
    auto plan = [&](bool caseB) {
        const int n = 20000;
        double sum = 0;
        for (int i = 0; i <= n; ++i) {
            const double u = -R + 2 * R * i / n;
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            sum += w * domeWindCoefficient(m, abc, u, caseB) * 2 * std::sqrt(R * R - u * u);
        }
        return sum * (2 * R / n) / 3;
    };
    for (const bool caseB : {false, true}) {
        INFO("case B: " << caseB);
        // Wind from azimuth 180 (from -x): downwind is +x, as u.
        const Vec3 f = resultant(std::string(caseB ? "wind-b" : "wind-a") + "=800Pa@180");
        const double uplift = -qp * plan(caseB);
        CHECK(uplift > 0); // the crown's suction lifts the dome
        CHECK(f.z == doctest::Approx(uplift).epsilon(0.01));
        CHECK(std::abs(f.y) < 1e-6 * std::abs(f.z)); // symmetric across the wind
        CHECK(f.x > 0);                              // the windward side is pushed downwind
    }
    // The crown panel is sucked outward: its load points up.
    const std::vector<Vec3> loads = caseLoads(m, o, parseLoadCase("wind-a=800Pa@180"));
    std::uint32_t top = 0;
    for (std::uint32_t v = 0; v < m.nodes.size(); ++v) {
        top = m.nodes[v].z > m.nodes[top].z ? v : top;
    }
    CHECK(loads[top].z > 0);
    // An internal pressure (cpi > 0) pushes the skin outward everywhere: more uplift, by
    // qp cpi x the plan area; an internal suction (cpi < 0) less.
    o.windCpi = 0.2;
    CHECK(resultant("wind-a=800Pa@180").z ==
          doctest::Approx(-qp * plan(false) + qp * 0.2 * kPi * R * R).epsilon(0.01));
    o.windCpi = -0.3;
    CHECK(resultant("wind-a=800Pa@180").z ==
          doctest::Approx(-qp * plan(false) - qp * 0.3 * kPi * R * R).epsilon(0.01));
    o.windCpi = 0;
    // A speed is turned into qp at h + f = 3 m (terrain II, zmin 2 m).
    const Vec3 bySpeed = resultant("wind-a=26m/s@180");
    CHECK(bySpeed.z / resultant("wind-a=800Pa@180").z ==
          doctest::Approx(peakVelocityPressure(26, 3, terrainCategory(2)) / 800).epsilon(1e-9));

    // Refused: no coefficients (the message names f/d and h/d to read them at), a dome
    // taller than a hemisphere.
    o.windCp.reset();
    try {
        caseLoads(m, o, parseLoadCase("wind-a=26m/s@0"));
        CHECK(false);
    } catch (const Error& e) {
        CHECK(std::string(e.what()).find("f/d = 0.500 and h/d = 0.000") != std::string::npos);
        CHECK(std::string(e.what()).find("--wind-cp A,B,C") != std::string::npos);
    }
    o.windCp = abc;
    DomeOptions tall;
    tall.cut = 5.0 / 8;
    const Dome high = makeDome(buildGeodesic(4, 0, {3.0}), tall);
    // Past Figure 7.12's range (f/d 0.625 here) the user's coefficients are taken, and
    // every output says the figure does not cover the dome (issue 38).
    const StructuralModel highModel = structuralModel(high, makeCutList(high, {}));
    CHECK(!windInRange(domeShape(highModel)));
    const CaseResult highWind = solveCase(highModel, o, parseLoadCase("self+wind-a=26m/s@0"));
    CHECK(highWind.loadSum.z > 0); // suction lifts it more than its weight holds it
    AnalysisOptions highOptions = o;
    const AnalysisSummary highVerdict = summarize(highModel, highOptions, {highWind}, {});
    CHECK(highVerdict.verdict.find("lies outside EN 1991-1-4 Figure 7.12's range") !=
          std::string::npos);
    CHECK_THROWS_AS(parseLoadCase("wind-a=26m/s"), Error);
    CHECK_THROWS_AS(parseLoadCase("wind-b=fast@0"), Error);

    // At the command line: the anchors are pulled up, and say by how much; without the
    // coefficients, one line naming where to read them.
    const std::string cmd = "analyze gd 4 0 --cut 1/2 --radius 3m --section emt-1 "
                            "--material steel --load wind-a=26m/s@0 --load wind-b=26m/s@0";
    const Run ok = runGeodome(cmd + " --wind-cp 0.5,-1.0,-0.4 --terrain III");
    CHECK(ok.code == 0);
    CHECK(ok.out.find("anchors: each anchor must hold") != std::string::npos);
    CHECK(ok.out.find(" up (anchor ") != std::string::npos);
    const Run refused = runGeodome(cmd);
    CHECK(refused.code == 2);
    CHECK(lines(refused.err) == 1);
    CHECK(refused.err.find("f/d = 0.500 and h/d = 0.000") != std::string::npos);
    CHECK(runGeodome(cmd + " --wind-cp 0.5,-1.0").code == 2);
    CHECK(runGeodome(cmd + " --wind-cp 0.5,-1,-0.4 --terrain V").code == 2);
}

namespace {

// The joint results of an analysis.json for one mode: each one's resistance and force.
std::vector<nlohmann::json> jointRows(const nlohmann::json& a, const std::string& mode) {
    std::vector<nlohmann::json> out;
    for (const auto& r : a["jointChecks"]["results"]) {
        if (r["mode"] == mode) {
            out.push_back(r);
        }
    }
    return out;
}

nlohmann::json analysisOf(const std::string& args, const std::string& name) {
    const fs::path json = scratch() / (name + ".json");
    const Run r = runGeodome("analyze " + args + " --json " + json.string());
    INFO(args << ": " << r.err);
    REQUIRE(r.code == 0);
    return nlohmann::json::parse(slurp(json));
}

} // namespace

TEST_CASE("EN 1990 6.10 by default: each combination's factors by hand on the load sums") {
    // self, snow and wind: each variable part leading in turn (1.5, the others 1.5 psi0:
    // snow 0.5, wind 0.6), and the wind with self weight holding the dome down (1.0).
    const LoadCase c = parseLoadCase("self+snow=1kPa+wind=0.7kPa@0");
    std::vector<std::string> names;
    for (const LoadCase& d : designCombinations(c)) {
        names.push_back(d.name);
        CHECK(d.use == CaseUse::Strength);
    }
    CHECK(names == std::vector<std::string>{"1.35*self+1.5*snow=1kPa+0.9*wind=0.7kPa@0",
                                            "1.35*self+0.75*snow=1kPa+1.5*wind=0.7kPa@0",
                                            "self+1.5*wind=0.7kPa@0"});
    CHECK(designCombinations(parseLoadCase("self")).front().name == "1.35*self");
    // A point load (category H, psi0 = 0) does not accompany snow.
    CHECK(designCombinations(parseLoadCase("self+snow=1kPa+point=1kN")).front().name ==
          "1.35*self+1.5*snow=1kPa");

    DomeOptions cut;
    cut.cut = 5.0 / 8;
    const Dome d = makeDome(buildGeodesic(3, 0, {3.0}), cut);
    const StructuralModel m = structuralModel(d, makeCutList(d, {}));
    AnalysisOptions o;
    o.section = parseSection("emt-3/4");
    o.material = parseMaterial("steel");
    o.buckling = false;
    const Vec3 self = solveCase(m, o, parseLoadCase("self")).loadSum;
    const Vec3 snow = solveCase(m, o, parseLoadCase("snow=1kPa")).loadSum;
    const Vec3 wind = solveCase(m, o, parseLoadCase("wind=0.7kPa@0")).loadSum;
    const std::vector<Vec3> byHand = {1.35 * self + 1.5 * snow + 0.9 * wind,
                                      1.35 * self + 0.75 * snow + 1.5 * wind, self + 1.5 * wind};
    const std::vector<LoadCase> combos = designCombinations(c);
    for (std::size_t i = 0; i < combos.size(); ++i) {
        const Vec3 sum = solveCase(m, o, combos[i]).loadSum;
        INFO(combos[i].name);
        CHECK(norm(sum - byHand[i]) < 1e-9 * norm(byHand[i]));
    }

    // At the command line: strength under the combinations, deflection under the --load as
    // given, and the verdict names the combination that governs.
    const auto a = analysisOf("gd 3 0 --cut 5/8 --radius 3m --section emt-3/4 --material steel "
                              "--load self+snow=1kPa",
                              "en1990");
    REQUIRE(a["cases"].size() == 2);
    CHECK(a["cases"][0]["use"] == "deflection");
    CHECK(a["cases"][1]["name"] == "1.35*self+1.5*snow=1kPa");
    CHECK(a["worst"]["case"] == "1.35*self+1.5*snow=1kPa");
    CHECK(a["maxDisplacement"]["case"] == "self+snow=1kPa");
    CHECK(a["verdict"].get<std::string>().find("(EN 1990 6.10, snow leading)") !=
          std::string::npos);
    // The design forces are the characteristic ones times 1.35 and 1.5, strut by strut.
    const auto& f0 = a["cases"][0]["forces"];
    const auto& f1 = a["cases"][1]["forces"];
    const auto g = analysisOf("gd 3 0 --cut 5/8 --radius 3m --section emt-3/4 --material steel "
                              "--load self --load snow=1kPa --safety 1",
                              "en1990-parts");
    for (std::size_t e = 0; e < f0.size(); ++e) {
        const double self_ = g["cases"][0]["forces"][e], snow_ = g["cases"][1]["forces"][e];
        CHECK(f0[e].get<double>() == doctest::Approx(self_ + snow_).epsilon(1e-9));
        CHECK(f1[e].get<double>() == doctest::Approx(1.35 * self_ + 1.5 * snow_).epsilon(1e-9));
    }
    CHECK(g["loadBasis"].get<std::string>().find("unfactored") != std::string::npos);
}

TEST_CASE("joints by hand: an M8 8.8 bolt in single shear and a 3/4 in EMT end in bearing") {
    // Plate hubs with 8.5 mm holes take M8 bolts: Fv,Rd = alpha_v fub As / gamma_M2 =
    // 0.6 x 800 MPa x 36.6 mm2 / 1.25 = 14054.4 N in one shear plane (EN 1993-1-8 Table 3.4).
    const std::string dome = "gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate --bolt-hole 8.5mm "
                             "--section emt-3/4 --material steel --load self+snow=1kPa";
    const auto a = analysisOf(dome, "plate-joints");
    const auto shear = jointRows(a, "bolt shear");
    REQUIRE(!shear.empty());
    for (const auto& r : shear) {
        CHECK(r["resistance"].get<double>() == doctest::Approx(14054.4).epsilon(1e-9));
    }
    // The flattened end of 3/4 in EMT (0.922 in OD, 0.049 in walls): two walls, t = 2 x
    // 1.2446 mm, half the flat's width e2 = pi 23.42 / 4 mm across the load, so k1 = min(2.8
    // e2 / d0 - 1.7, 2.5) = 2.5; toward the end, alpha_b = e1 / (3 d0) with the hole's real
    // distance from the end, e1 from the cut list; fu 48 ksi (ANSI C80.3). Fb,Rd = k1
    // alpha_b fu d t / 1.25; in compression alpha_b = min(fub / fu, 1) = 1.
    const fs::path cl = scratch() / "plate-joints-cutlist.json";
    REQUIRE(runGeodome("cutlist gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate --bolt-hole 8.5mm "
                       "--strut-diameter 23.42mm -o " +
                       cl.string())
                .code == 0);
    const auto cut = nlohmann::json::parse(slurp(cl));
    std::map<std::string, double> e1;
    for (const auto& s : cut["struts"]) {
        e1[s["type"]] = s["plateEnd"]["holeFromEnd"].get<double>() * 1000;
    }
    const double fu = 48000 * 6894.757 / 1e6, t = 2 * 0.049 * 25.4, d0 = 8.5;
    CHECK(std::min(2.8 * (3.14159265358979 * 23.42 / 4) / d0 - 1.7, 2.5) == 2.5);
    const auto bear = jointRows(a, "bearing, flattened end");
    REQUIRE(!bear.empty());
    for (const auto& r : bear) {
        const double alpha = r["force"].get<double>() >= 0
                                 ? std::min({e1.at(r["strut"]) / (3 * d0), 800 / fu, 1.0})
                                 : 1.0;
        INFO(r.dump());
        CHECK(r["resistance"].get<double>() ==
              doctest::Approx(2.5 * alpha * fu * 8 * t / 1.25).epsilon(1e-9));
    }
    // Net section: 0.9 (pi 0.922 in / 2 - 8.5 mm) x t x fu / 1.25.
    for (const auto& r : jointRows(a, "net section, flattened end")) {
        CHECK(r["resistance"].get<double>() ==
              doctest::Approx(0.9 * (3.14159265358979 * 0.922 * 25.4 / 2 - 8.5) * t * fu / 1.25)
                  .epsilon(1e-9));
    }
    // The printed plates are not checked without a tested capacity, and the verdict says so.
    CHECK(a["verdict"].get<std::string>().find("not checked: the printed plates") !=
          std::string::npos);
    CHECK(!a["jointChecks"]["proofLoads"].empty());
}

TEST_CASE("joints by hand: a 2x4 on 12 mm plywood plates with an M10 bolt (EN 1995-1-1)") {
    // Double shear, plates outside (8.7): d = 10 mm, t1 = 12 mm; fh1 = 0.11 (1 - 0.01 d) 410
    // = 40.59 MPa (plywood, 8.36), fh2 = 0.082 (1 - 0.01 d) 350 = 25.83 MPa (C24 along the
    // grain, 8.32), beta = 0.6364, My = 0.3 x 800 x 10^2.6 = 95546 N mm. Per plane: g =
    // fh1 t1 d = 4870.8 N; j = 5774 N; k = 8932 N; h = 0.5 fh2 t2 d is over 7.7 kN for any
    // seat the plates allow (t2 > 60 mm). So g: 2 x 4870.8 x kmod / 1.3, kmod 0.9 under snow
    // (short-term, service class 2).
    const auto a = analysisOf("gd 3 0 --cut 5/8 --radius 3m --hub-style flat-plate --bolt-hole "
                              "10.5mm --section 2x4 --material wood --load self+snow=1kPa",
                              "timber-joints");
    const auto rows = jointRows(a, "bolt in timber, mode g");
    REQUIRE(!rows.empty());
    for (const auto& r : rows) {
        CHECK(r["resistance"].get<double>() ==
              doctest::Approx(2 * 4870.8 * 0.9 / 1.3).epsilon(1e-6));
    }
    // Service class 3 (exposed): kmod 0.7 for short-term loads.
    const auto wet = analysisOf("gd 3 0 --cut 5/8 --radius 3m --hub-style flat-plate --bolt-hole "
                                "10.5mm --section 2x4 --material wood --load self+snow=1kPa "
                                "--service-class 3",
                                "timber-joints-wet");
    for (const auto& r : jointRows(wet, "bolt in timber, mode g")) {
        CHECK(r["resistance"].get<double>() ==
              doctest::Approx(2 * 4870.8 * 0.7 / 1.3).epsilon(1e-6));
    }
}

TEST_CASE("a joint fails the verdict by name; printed hubs by a tested capacity") {
    const std::string dome = "analyze gd 3 0 --cut 5/8 --radius 3m --section emt-3/4 "
                             "--material steel --load self+snow=1kPa";
    // A tested socket of 100 N: each strut end's design force x 2 must stay under it.
    const Run weak = runGeodome(dome + " --hub-capacity 100N");
    CHECK(weak.code == 0);
    CHECK(weak.out.find("FAILS: ") != std::string::npos);
    CHECK(weak.out.find("a joint printed socket at hub H") != std::string::npos);
    const Run strong = runGeodome(dome + " --hub-capacity 20kN");
    CHECK(strong.out.find("\nOK: ") != std::string::npos);
    CHECK(strong.out.find("not checked: the printed sockets") == std::string::npos);
    // Without one, OK says what it did not check, and the proof load is 2 x the larger force.
    const auto a = analysisOf("gd 3 0 --cut 5/8 --radius 3m --section emt-3/4 --material steel "
                              "--load self+snow=1kPa",
                              "proof");
    CHECK(a["verdict"].get<std::string>().find("not checked: the printed sockets") !=
          std::string::npos);
    for (const auto& p : a["jointChecks"]["proofLoads"]) {
        CHECK(p["proof"].get<double>() ==
              doctest::Approx(
                  2 * std::max(p["tension"].get<double>(), p["compression"].get<double>())));
    }
    for (const std::string& bad :
         {std::string(" --bolt-grade 9.9"), std::string(" --hub-capacity -1kN"),
          std::string(" --service-class 4")}) {
        const Run r = runGeodome(dome + bad);
        INFO(bad << ": " << r.err);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
    }
}
