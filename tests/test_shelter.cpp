// The walk-in dome: riser wall, raised-hub door and anchor plan. Expected counts and
// lengths are computed here from the cut dome's hub positions by the rules of the issue (a
// vertical from each base hub to a level ring, the ring by azimuth, a brace to the next
// ground hub, the door hub moved up its meridian), not read from the code under test.
#include "cli_harness.hpp"
#include "core/core.hpp"
#include "emit/scad_project.hpp"
#include "emit/stl.hpp"
#include "fab/fab.hpp"
#include "stl_probe.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace geodome;
using namespace geodome::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

double azimuth(Vec3 q) {
    const double a = std::atan2(q.y, q.x) * 180 / kPi;
    return a < 0 ? a + 360 : a;
}

// The base hubs of a cut dome (no riser, no door), in increasing azimuth.
std::vector<Vec3> baseRing(const Dome& d) {
    std::vector<Vec3> ring;
    for (std::uint32_t v : d.hubs) {
        if (d.baseHub[v]) {
            ring.push_back(d.sphere.positions[v]);
        }
    }
    std::sort(ring.begin(), ring.end(), [](Vec3 a, Vec3 b) { return azimuth(a) < azimuth(b); });
    return ring;
}

// Every strut of these roles, one length per strut, ascending.
std::vector<double> lengths(const CutList& cl, const std::vector<StrutRole>& roles,
                            bool doorOnly = false) {
    std::vector<double> out;
    for (const StrutType& t : cl.struts) {
        if (std::find(roles.begin(), roles.end(), t.role) != roles.end() && (!doorOnly || t.door)) {
            out.insert(out.end(), t.count, t.length);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

void checkSame(std::vector<double> want, const std::vector<double>& got, double tol) {
    std::sort(want.begin(), want.end());
    REQUIRE(want.size() == got.size());
    double worst = 0;
    for (std::size_t i = 0; i < want.size(); ++i) {
        worst = std::max(worst, std::abs(want[i] - got[i]));
    }
    CHECK(worst < tol);
}

struct DoorHub {
    std::uint32_t v = 0;
    Vec3 raised;
    std::vector<Vec3> neighbours; // the kept ones
};

// The rule, on the cut dome: of the kept hubs off the base on a panel with a base
// strut, the highest, ties to the smallest azimuth; raised up its meridian to z.
DoorHub doorHub(const Dome& d, double z) {
    const Adjacency& adj = d.adjacency;
    std::vector<std::uint32_t> cands;
    for (std::uint32_t e : d.struts) {
        const auto f = adj.edgeFaces[e];
        if (d.panelKept[f[0]] + d.panelKept[f[1]] != 1) {
            continue;
        }
        for (std::uint32_t w : d.sphere.face(d.panelKept[f[0]] ? f[0] : f[1])) {
            if (!d.baseHub[w]) {
                cands.push_back(w);
            }
        }
    }
    REQUIRE(!cands.empty());
    const double tol = 1e-9 * d.sphere.radius;
    std::uint32_t best = cands[0];
    for (std::uint32_t c : cands) {
        const Vec3 q = d.sphere.positions[c], b = d.sphere.positions[best];
        if (q.z > b.z + tol || (std::abs(q.z - b.z) <= tol && azimuth(q) < azimuth(b))) {
            best = c;
        }
    }
    DoorHub h;
    h.v = best;
    const Vec3 q = d.sphere.positions[best];
    const double R = norm(q), rho = std::sqrt(R * R - z * z), rho0 = std::hypot(q.x, q.y);
    h.raised = {q.x / rho0 * rho, q.y / rho0 * rho, z};
    for (std::uint32_t i = 0; i < adj.valence(best); ++i) {
        if (d.strutKept[adj.ringEdge(best, i)]) {
            h.neighbours.push_back(d.sphere.positions[adj.ring(best)[i]]);
        }
    }
    return h;
}

struct Case {
    int m, n;
    double cut, radius, riser;
    bool braced;
    double door; // 0: none
};

} // namespace

TEST_CASE("riser and door: counts and lengths by the rules, Class I and III") {
    const std::vector<Case> cases{
        {3, 0, 5.0 / 8, 3.0, 0.6, true, 0},   {3, 0, 5.0 / 8, 3.0, 0.6, false, 0},
        {3, 0, 5.0 / 8, 3.0, 0.6, true, 2.0}, {3, 0, 5.0 / 8, 3.0, 0.6, false, 2.0},
        {3, 0, 5.0 / 8, 3.0, 0, true, 1.5},   {2, 1, 0.5, 2.0, 0.4, true, 0},
        {2, 1, 0.5, 2.0, 0.4, false, 1.7},    {4, 1, 0.5, 3.0, 0.5, true, 2.0},
    };
    for (const Case& c : cases) {
        INFO("GD(" << c.m << "," << c.n << ") riser " << c.riser << (c.braced ? " braced" : "")
                   << " door " << c.door);
        const Polyhedron p = buildGeodesic(c.m, c.n, {c.radius});
        DomeOptions plainOptions;
        plainOptions.cut = c.cut;
        const Dome plain = makeDome(p, plainOptions);
        DomeOptions o = plainOptions;
        if (c.riser > 0) {
            o.riser = c.riser;
        }
        o.riserBracing = c.braced;
        if (c.door > 0) {
            o.door = c.door;
        }
        const Dome d = makeDome(p, o);
        const CutList cl = makeCutList(d, {});
        const std::vector<Vec3> ring = baseRing(plain);
        const std::size_t k = ring.size();
        double lowest = INFINITY;
        for (const Vec3& b : ring) {
            lowest = std::min(lowest, b.z);
        }
        const double ground = lowest - c.riser;
        const double tol = 1e-9 * c.radius;

        // Counts: k hubs, 2k or 3k struts and k panels more; the door takes a panel and its
        // base strut, and with a riser the bay below, its ground strut and its brace.
        const bool riser = c.riser > 0, door = c.door > 0;
        const std::size_t strutsMore = riser ? (c.braced ? 3 : 2) * k : 0;
        const std::size_t strutsLess = door ? (riser ? (c.braced ? 3 : 2) : 1) : 0;
        CHECK(d.hubs.size() == plain.hubs.size() + (riser ? k : 0));
        CHECK(d.struts.size() == plain.struts.size() + strutsMore - strutsLess);
        CHECK(d.panels.size() ==
              plain.panels.size() + (riser ? k : 0) - (door ? (riser ? 2 : 1) : 0));

        if (riser) {
            // Verticals from each base hub to the level ring; the ring by azimuth; a brace
            // from each base hub to the next one's ground hub. The door bay loses its ground
            // strut and brace: they are the ones whose ends are the door's jambs.
            std::vector<double> verticals, groundStruts, braces;
            std::size_t doorBay = k;
            if (door) {
                const DoorHub h = doorHub(plain, ground + c.door);
                for (std::size_t i = 0; i < k; ++i) {
                    const Vec3 a = ring[i], b = ring[(i + 1) % k];
                    bool hasA = false, hasB = false;
                    for (const Vec3& q : h.neighbours) {
                        hasA = hasA || norm(q - a) < tol;
                        hasB = hasB || norm(q - b) < tol;
                    }
                    if (hasA && hasB) {
                        doorBay = i;
                    }
                }
                REQUIRE(doorBay < k);
            }
            for (std::size_t i = 0; i < k; ++i) {
                const Vec3 a = ring[i], b = ring[(i + 1) % k];
                verticals.push_back(a.z - ground);
                if (i != doorBay) {
                    groundStruts.push_back(std::hypot(b.x - a.x, b.y - a.y));
                    if (c.braced) {
                        braces.push_back(norm(Vec3{b.x, b.y, ground} - a));
                    }
                }
            }
            checkSame(verticals, lengths(cl, {StrutRole::Vertical}), tol);
            checkSame(groundStruts, lengths(cl, {StrutRole::Ground}), tol);
            checkSame(braces, lengths(cl, {StrutRole::Brace}), tol);
            REQUIRE(d.riser.has_value());
            CHECK(d.riser->groundHeight == doctest::Approx(ground).epsilon(1e-12));
            for (std::uint32_t g : d.groundHubs) {
                CHECK(std::abs(d.sphere.positions[g].z - ground) < tol);
                CHECK(d.hubKept[g]);
            }
            // Every bay panel is a planar quadrilateral, and types say "wall".
            for (const PanelType& t : cl.panels) {
                if (t.wall) {
                    CHECK(t.sides == 4);
                    CHECK(t.flatness < tol);
                }
            }
        }
        if (door) {
            const DoorHub h = doorHub(plain, ground + c.door);
            std::vector<double> want;
            for (const Vec3& q : h.neighbours) {
                want.push_back(norm(q - h.raised));
            }
            checkSame(want, lengths(cl, {StrutRole::Dome}, true), tol);
            REQUIRE(d.door.has_value());
            CHECK(norm(d.sphere.positions[d.door->hub] - h.raised) < tol);
            CHECK(d.door->height == doctest::Approx(c.door));
        }
    }
}

TEST_CASE("riser and door: bad input is one line, exit 2 and no file") {
    const fs::path out = scratch() / "rejected.json";
    const fs::path dir = scratch() / "rejected-build";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"gd 3 0 --riser 0.5", "--riser needs a --cut"},
        {"gd 3 0 --door 1.5", "--door needs a --cut"},
        {"gd 3 0 --cut 5/8 --riser 0", "--riser must be from 1 mm to 100 m"},
        {"gd 3 0 --cut 5/8 --riser -0.5", "--riser must be from 1 mm to 100 m"},
        {"gd 3 0 --cut 5/8 --door -2", "--door must be from 1 mm to 100 m"},
        {"gp 3 0 --cut 1/2 --door 1", "it is for GD domes"},
        // 3V 5/8 of radius 3 m: the door hub stands 1.1256 m over the base and can rise to
        // 1.8434 m before a panel folds (the 0.6145 R of a unit dome).
        {"gd 3 0 --cut 5/8 --radius 3m --door 1m", "already stands, 1.126 m above the ground"},
        {"gd 3 0 --cut 5/8 --radius 3m --door 2m", "allows a door up to 1.843 m"},
        {"gd 3 0 --cut 5/8 --riser-bracing none", "--riser-bracing needs a --riser"},
        {"gd 3 0 --cut 5/8 --riser 1 --riser-bracing cross", "diagonal or none"},
        {"gd 3 0 --cut 5/8 --door-azimuth 90", "--door-azimuth needs a --door"},
    };
    for (const auto& [args, says] : cases) {
        for (const std::string& cmd :
             {"cutlist " + args + " -o " + out.string(), "build " + args + " -o " + dir.string()}) {
            INFO(cmd);
            const Run r = runGeodome(cmd);
            INFO(r.err);
            CHECK(r.code == 2);
            CHECK(lines(r.err) == 1);
            CHECK(r.err.find(says) != std::string::npos);
            CHECK(!fs::exists(out));
            CHECK(!fs::exists(dir));
        }
    }
}

TEST_CASE("the shelter example: export as built, anchor plan and schematic agree") {
    const std::string dome = "gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m";
    const fs::path dir = scratch() / "shelter";
    const Run b = runGeodome("build " + dome + " -o " + dir.string());
    INFO(b.err);
    REQUIRE(b.code == 0);
    const Run e = runGeodome("export " + dome + " --format json");
    REQUIRE(e.code == 0);
    const auto mesh = nlohmann::json::parse(e.out);
    const auto cut = nlohmann::json::parse(slurp(dir / "cutlist.json"));

    // The ground hubs are the exported vertices on the lowest level, 15 of them.
    std::vector<std::array<double, 3>> ground;
    double low = INFINITY;
    for (const auto& v : mesh["vertices"]) {
        low = std::min(low, v[2].get<double>());
    }
    for (const auto& v : mesh["vertices"]) {
        if (v[2].get<double>() < low + 1e-9) {
            ground.push_back({v[0], v[1], v[2]});
        }
    }
    CHECK(ground.size() == 15);
    // footing.csv: one row per ground hub, at an exported ground hub's x and y.
    std::istringstream csv(slurp(dir / "footing.csv"));
    std::string row;
    std::getline(csv, row);
    CHECK(row == "number,hub_type,x,y,height,distance,azimuth,to_next,units,hub");
    std::size_t rows = 0;
    double lastAzimuth = -1;
    while (std::getline(csv, row)) {
        std::vector<std::string> f;
        std::stringstream ss(row);
        for (std::string x; std::getline(ss, x, ',');) {
            f.push_back(x);
        }
        REQUIRE(f.size() == 10);
        CHECK(std::stoul(f[0]) == ++rows);
        const double x = std::stod(f[2]), y = std::stod(f[3]), az = std::stod(f[6]);
        double nearest = INFINITY;
        for (const auto& g : ground) {
            nearest = std::min(nearest, std::hypot(g[0] - x, g[1] - y));
        }
        CHECK(nearest < 1e-6);
        CHECK(std::stod(f[4]) == doctest::Approx(0)); // a level ring
        CHECK(std::stod(f[5]) == doctest::Approx(std::hypot(x, y)).epsilon(1e-6));
        CHECK(az > lastAzimuth);
        lastAzimuth = az;
        CHECK(f[8] == "m");
    }
    CHECK(rows == 15);
    CHECK(cut["anchors"].size() == 15);

    // Verticals in the export: an edge between two hubs one above the other.
    std::size_t verticals = 0;
    for (const auto& edge : mesh["edges"]) {
        const auto& a = mesh["vertices"][edge[0].get<std::size_t>()];
        const auto& c = mesh["vertices"][edge[1].get<std::size_t>()];
        if (std::hypot(a[0].get<double>() - c[0].get<double>(),
                       a[1].get<double>() - c[1].get<double>()) < 1e-9) {
            ++verticals;
        }
    }
    CHECK(verticals == 15);

    // The plan: at 1:20, the largest of the site scales at which a 5.9 m ring fits the
    // 380 x 332 mm left of the default 600 x 400 mm sheet (1:10 would need 591 mm).
    const std::string svg = slurp(dir / "footing.svg");
    CHECK(svg.find("scale 1:20") != std::string::npos);
    std::size_t anchors = 0;
    for (std::size_t at = svg.find("data-anchor="); at != std::string::npos;
         at = svg.find("data-anchor=", at + 1)) {
        ++anchors;
    }
    CHECK(anchors == 15);
    CHECK(svg.find("door 1.2106 m between hub centres") != std::string::npos);
    // The schematic shows the door and the wall's struts.
    const std::string schematic = slurp(dir / "schematic.svg");
    CHECK(schematic.find("id=\"door\"") != std::string::npos);
    CHECK(schematic.find("riser wall") != std::string::npos);
    // Every type of the wall and the door is named in the tables too.
    const Run info = runGeodome("info " + dome);
    CHECK(info.out.find("riser: 0.6000 m under the lowest base hub, 15 bays") != std::string::npos);
    CHECK(info.out.find("door: hub") != std::string::npos);
    CHECK(info.out.find("  vertical") != std::string::npos);
    CHECK(info.out.find("  brace") != std::string::npos);
    CHECK(info.out.find("  wall") != std::string::npos);
    const Run loose = runGeodome("info gd 3 0 --cut 5/8 --riser 0.3 --riser-bracing none");
    CHECK(loose.out.find("the wall can rack") != std::string::npos);
}

TEST_CASE("the riser panels are on the panel sheets, planar, as quadrilaterals") {
    const fs::path dir = scratch() / "model";
    const Run b = runGeodome("build gd 3 0 --cut 5/8 --radius 300mm --riser 60mm --door 200mm "
                             "--strut-diameter 3mm -o " +
                             dir.string());
    INFO(b.err);
    REQUIRE(b.code == 0);
    const auto cut = nlohmann::json::parse(slurp(dir / "cutlist.json"));
    std::map<std::string, std::size_t> wall;
    for (const auto& t : cut["panels"]) {
        if (t["wall"].get<bool>()) {
            wall[t["type"]] = t["count"];
            CHECK(t["sides"] == 4);
            CHECK(t["flatness"].get<double>() < 1e-9);
        }
    }
    std::size_t onSheets = 0;
    for (const auto& f : fs::directory_iterator(dir)) {
        if (f.path().filename().string().rfind("panels-", 0) == 0) {
            const std::string s = slurp(f.path());
            for (const auto& [type, count] : wall) {
                for (std::size_t at = s.find("data-type=\"" + type + "\""); at != std::string::npos;
                     at = s.find("data-type=\"" + type + "\"", at + 1)) {
                    ++onSheets;
                }
            }
        }
    }
    std::size_t bays = 0;
    for (const auto& [type, count] : wall) {
        bays += count;
    }
    CHECK(bays == 14); // 15 bays, less the door's
    CHECK(onSheets == bays);
}

TEST_CASE("the shelter's frame renders as one closed shell; its vertical sockets point down") {
    const fs::path dir = scratch() / "shelter-stl";
    // Round hubs, in the hub frame the probes below are written in (print orientation is
    // checked in test_scad).
    const Run b = runGeodome("build gd 3 0 --cut 5/8 --radius 3000mm --riser 600mm --door 2000mm "
                             "--strut-diameter 21.3mm --support-free off -o " +
                             dir.string());
    INFO(b.err);
    REQUIRE(b.code == 0);
    // Render what is checked here, the frame and the hubs with a vertical socket, the way a
    // maker renders part of a folder: parts.csv cut down, then `geodome render`.
    const auto built = nlohmann::json::parse(slurp(dir / "cutlist.json"));
    std::set<std::string> verticals, withVertical;
    for (const auto& t : built["struts"]) {
        if (t["role"] == "vertical") {
            verticals.insert(t["type"].get<std::string>());
        }
    }
    for (const auto& h : built["hubs"]) {
        for (const auto& s : h["struts"]) {
            if (verticals.count(s["strut"].get<std::string>())) {
                withVertical.insert(h["type"].get<std::string>());
            }
        }
    }
    {
        std::istringstream in(slurp(dir / "parts.csv"));
        std::string kept, row;
        std::getline(in, row);
        kept = row + "\n";
        while (std::getline(in, row)) {
            std::vector<std::string> f;
            std::stringstream ss(row);
            for (std::string x; std::getline(ss, x, ',');) {
                f.push_back(x);
            }
            if (f.size() >= 4 && (f[2] == "frame" || (f[2] == "hub" && withVertical.count(f[3])))) {
                kept += row + "\n";
            }
        }
        std::ofstream(dir / "parts.csv") << kept;
    }
    const Run render = runGeodome("render " + dir.string());
    INFO(render.err);
    REQUIRE(render.code == 0);
    const auto soup = parseStl(slurp(dir / "frame.stl"));
    REQUIRE(soup.has_value());
    const MeshCheck frame = checkMesh(*soup);
    CHECK(frame.closed());
    CHECK(frame.shells == 1);
    const auto cut = nlohmann::json::parse(slurp(dir / "cutlist.json"));
    const long long V = cut["counts"]["hubs"], E = cut["counts"]["struts"];
    CHECK(frame.euler() == 2 - 2 * (E - V + 1));

    // The same dome through the library: at a hub with a vertical, the socket the cut list
    // gives (azimuth, elevation about the hub's axis, from its first strut) turned into the
    // dome's frame is straight down (or, at a ground hub, straight up); and the rendered
    // hub is open along that socket and walled around it.
    DomeOptions o;
    o.cut = 5.0 / 8;
    o.riser = 600;
    o.door = 2000;
    const Dome d = makeDome(buildGeodesic(3, 0, {3000}), o);
    // The build's hub offsets (each hub its own, as the build's sockets), so that the
    // types are the build's and each hub's sockets start where its STL has them.
    ScadOptions so;
    so.strutDiameter = 21.3;
    so.clearance = 0.3;
    so.wall = 1.8; // the default: 2 perimeters a face, 0.45 mm lines (the generic profile)
    FabricationOptions fo;
    fo.hubOffsets = socketHubOffsets(d, so.socket(), Unit::Millimetre);
    const CutList cl = makeCutList(d, fo);
    std::size_t checked = 0;
    for (std::uint32_t v : d.hubs) {
        const HubType& t = cl.hubs[static_cast<std::size_t>(cl.hubTypeOfVertex[v])];
        const Vec3 z = d.hubAxis(v);
        const auto ring = d.adjacency.ring(v);
        const Vec3 hub = d.sphere.positions[v];
        const Vec3 first = normalized(d.sphere.positions[ring[cl.hubFirstStrut[v]]] - hub);
        const Vec3 x = normalized(first - dot(first, z) * z), y = cross(z, x);
        for (const HubStrut& s : t.struts) {
            if (cl.struts[s.strutType].role != StrutRole::Vertical) {
                continue;
            }
            const double az = s.azimuth * kPi / 180, el = s.elevation * kPi / 180;
            const Vec3 local{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                             -std::sin(el)};
            const Vec3 world = local.x * x + local.y * y + local.z * z;
            const Vec3 want{0, 0, t.ground ? 1.0 : -1.0};
            CHECK(norm(world - want) < 1e-9);
            const auto hubStl = parseStl(slurp(dir / ("hub_" + t.name + ".stl")));
            REQUIRE(hubStl.has_value());
            const Vec3 side = normalized(cross(local, Vec3{0.3, -0.7, 0.64}));
            INFO(t.name);
            CHECK(t.hubOffset == cut["hubs"][&t - cl.hubs.data()]["hubOffset"].get<double>());
            // mid-depth of the default socket, 21.5 mm: the 21.3 mm strut's diameter rounded up
            const Vec3 mid = (t.hubOffset + 21.5 / 2) * local;
            CHECK_FALSE(insideSolid(*hubStl, mid));
            CHECK(insideSolid(*hubStl, mid + (21.3 / 2 + 0.3 + 0.9) * side));
            ++checked;
        }
    }
    CHECK(checked == 30); // a vertical at each of 15 base hubs and 15 ground hubs
}

TEST_CASE("riser feet a maker would print: no hub of the riser dome over 3 times the median "
          "hub's volume (issue 39)") {
    // The dome: a brace meets a post at a shallow angle, so that hub's struts end far
    // out; its core is at most 2.5 outer socket radii, its sockets reach out as tubes. The
    // volumes are the STLs' own, summed here by the divergence theorem.
    const fs::path dir = scratch() / "riser-feet";
    fs::remove_all(dir);
    const Run b = runGeodome("build gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m "
                             "--strut-diameter 29.54mm --stl --only hubs -o " +
                             dir.string());
    INFO(b.err);
    REQUIRE(b.code == 0);
    const auto cut = nlohmann::json::parse(slurp(dir / "cutlist.json"));
    std::vector<double> each; // every hub of the dome
    double largest = 0;
    std::string largestName;
    for (const auto& h : cut["hubs"]) {
        const std::string name = h["type"];
        const auto soup = parseStl(slurp(dir / ("hub_" + name + ".stl")));
        REQUIRE(soup.has_value());
        double v = 0;
        for (const auto& t : *soup) {
            v += dot(t[0], cross(t[1], t[2])) / 6;
        }
        each.insert(each.end(), h["count"].get<std::size_t>(), v);
        if (v > largest) {
            largest = v;
            largestName = name;
        }
    }
    std::sort(each.begin(), each.end());
    const double median = each.size() % 2 ? each[each.size() / 2]
                                          : (each[each.size() / 2 - 1] + each[each.size() / 2]) / 2;
    MESSAGE("riser dome: median hub " << median / 1000 << " cm3, largest " << largestName << " "
                                      << largest / 1000 << " cm3");
    CHECK(largest <= 3 * median);
}

TEST_CASE("the raised door hub is a door hub; the base is the dome's base ring") {
    // Issue 22: the raised hub was flagged base, and the base hubs on top of a riser were not.
    for (const std::string& args :
         {std::string("gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m"),
          std::string("gd 4 0 --cut 5/8 --radius 3m --riser 0.8m --door 2m"),
          std::string("gd 3 0 --cut 5/8 --radius 3m --door 1.8m")}) {
        INFO(args);
        const Run r = runGeodome("cutlist " + args);
        REQUIRE(r.code == 0);
        const auto j = nlohmann::json::parse(r.out);
        const bool riser = !j["riser"].is_null();
        long base = 0, ground = 0;
        for (const auto& h : j["hubs"]) {
            const long n = h["count"].get<long>();
            base += h["base"].get<bool>() ? n : 0;
            ground += h["ground"].get<bool>() ? n : 0;
            if (h["type"] == j["door"]["hub"]) {
                CHECK(h["door"] == true);
                CHECK(h["base"] == false);
                CHECK(h["ground"] == false);
            }
            // The ring on top of a riser is the base; the ring at its foot, the ground.
            CHECK(!(h["base"].get<bool>() && h["ground"].get<bool>()));
        }
        // One base hub per anchor: over each ground hub (a riser's verticals), or on the
        // ground itself; no ground ring without a riser.
        CHECK(base == static_cast<long>(j["anchors"].size()));
        CHECK(ground == (riser ? base : 0));
    }
}

TEST_CASE("the door's clear opening: the largest upright rectangle and the width at head heights") {
    // By hand: without a riser the opening is the door panel, a triangle on the threshold
    // (width W at the ground, on a flat base) with its apex, the raised hub, H above it. Its
    // width at height z is W (1 - z/H), so the rectangle of height h has area h W (1 - h/H),
    // largest at h = H/2: W/2 wide and H/2 high. At 1.0, 1.5 and 1.8 m: W (1 - z/H).
    const Run r = runGeodome("cutlist gd 3 0 --cut 5/8 --radius 3m --flat-base --door 1.8m");
    REQUIRE(r.code == 0);
    const auto door = nlohmann::json::parse(r.out)["door"];
    const double w = door["width"].get<double>(), h = door["height"].get<double>();
    CHECK(h == doctest::Approx(1.8));
    CHECK(door["clear"]["width"].get<double>() == doctest::Approx(w / 2).epsilon(1e-3));
    CHECK(door["clear"]["height"].get<double>() == doctest::Approx(h / 2).epsilon(1e-3));
    const double heights[] = {1.0, 1.5, 1.8};
    for (int k = 0; k < 3; ++k) {
        const auto& at = door["widthAt"][static_cast<std::size_t>(k)];
        CHECK(at["height"].get<double>() == doctest::Approx(heights[k]));
        CHECK(at["width"].get<double>() ==
              doctest::Approx(w * (1 - heights[k] / h)).epsilon(1e-9).scale(w));
    }
    // With a riser the opening is the bay (upright sides) under the panel: the issue's
    // greenhouse narrows to 0.41 m at 1.5 m and 0.16 m at 1.8 m between strut centres. The
    // bay is as wide as the threshold W up to the riser's top; above it the triangle to the
    // apex at 2 m narrows as W (2 - z) / (2 - top), so the best rectangle is 1 m high.
    const Run g = runGeodome("cutlist gd 4 0 --cut 5/8 --radius 3m --riser 0.8m --door 2m");
    REQUIRE(g.code == 0);
    const auto gd = nlohmann::json::parse(g.out)["door"];
    CHECK(gd["widthAt"][1]["width"].get<double>() == doctest::Approx(0.41).epsilon(0.02));
    CHECK(gd["widthAt"][2]["width"].get<double>() == doctest::Approx(0.16).epsilon(0.03));
    CHECK(gd["clear"]["height"].get<double>() == doctest::Approx(1.0).epsilon(1e-3));
    // info says it in words, and so does the report (the same text).
    const Run info = runGeodome("info gd 4 0 --cut 5/8 --radius 3m --riser 0.8m --door 2m");
    CHECK(info.out.find("door clear opening: 812.3 mm wide x 1 m high") != std::string::npos);
    CHECK(info.out.find("406.1 mm at 1.5 m, 162.5 mm at 1.8 m") != std::string::npos);
}

TEST_CASE("--door-clear raises the door hub as little as lets the rectangle stand in the opening") {
    // By hand: the triangle's width at z is W (1 - z/Hd) (see above), so a w x h rectangle
    // stands in it once the door hub stands Hd = h / (1 - w/W) above the ground.
    const Run r =
        runGeodome("cutlist gd 3 0 --cut 5/8 --radius 3m --flat-base --door-clear 0.3x1.2m");
    INFO(r.err);
    REQUIRE(r.code == 0);
    const auto door = nlohmann::json::parse(r.out)["door"];
    const double w = door["width"].get<double>();
    CHECK(door["height"].get<double>() == doctest::Approx(1.2 / (1 - 0.3 / w)).epsilon(1e-9));
    // Millimetres unless a unit follows, like --sheet.
    const auto mm = nlohmann::json::parse(
        runGeodome("cutlist gd 3 0 --cut 5/8 --radius 3m --flat-base --door-clear 300x1200").out);
    CHECK(mm["door"]["height"].get<double>() == doctest::Approx(door["height"].get<double>()));
    // One that no door of this dome holds: refused, with the best there is and what helps.
    const Run no =
        runGeodome("cutlist gd 4 0 --cut 5/8 --radius 3m --riser 0.8m --door-clear 0.8x1.9m");
    CHECK(no.code == 2);
    CHECK(lines(no.err) == 1);
    CHECK(no.err.find("does not fit") != std::string::npos);
    CHECK(no.err.find("at best 792.1 mm x 1.04 m") != std::string::npos);
    // It names the riser that makes room, the lowest in hundredths of the radius: with it
    // the rectangle fits, with 3 cm less it does not.
    const auto at = no.err.find("; --riser ");
    REQUIRE(at != std::string::npos);
    const std::string riser = no.err.substr(at + 10, no.err.find(" makes room") - at - 10);
    INFO(riser);
    CHECK(riser.back() == 'm');
    const double metres = std::stod(riser) * (riser.find(" mm") != std::string::npos ? 1e-3 : 1);
    CHECK(metres > 0.8);
    const std::string rest = " --door-clear 0.8x1.9m";
    CHECK(
        runGeodome(fmt::format("cutlist gd 4 0 --cut 5/8 --radius 3m --riser {}m{}", metres, rest))
            .code == 0);
    CHECK(runGeodome(fmt::format("cutlist gd 4 0 --cut 5/8 --radius 3m --riser {}m{}",
                                 metres - 0.03, rest))
              .code == 2);
    const Run both =
        runGeodome("cutlist gd 3 0 --cut 5/8 --radius 3m --door 1.8m --door-clear 0.3x1.2m");
    CHECK(both.code == 2);
    CHECK(both.err.find("not both") != std::string::npos);
}
