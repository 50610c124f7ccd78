// The fabrication layer against the published dome tables, exact formulas and its own
// bookkeeping.
#include "core/core.hpp"
#include "emit/bom_writer.hpp"
#include "emit/cutlist_writer.hpp"
#include "fab/detail/row_grouper.hpp"
#include "fab/fab.hpp"
#include "invariants.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <map>
#include <numeric>

using namespace geodome;

namespace {

constexpr double kPi = 3.14159265358979323846;

Dome gdDome(int m, int n, std::optional<double> cut, double radius = 1.0, Up up = Up::Vertex,
            bool flatBase = false) {
    DomeOptions o;
    o.cut = cut;
    o.up = up;
    o.flatBase = flatBase;
    return makeDome(buildGeodesic(m, n, {radius}), o);
}

std::map<std::size_t, std::size_t> hubsByValence(const CutList& cl) {
    std::map<std::size_t, std::size_t> out;
    for (const HubType& h : cl.hubs) {
        out[h.valence] += h.count;
    }
    return out;
}

// Sums and Euler: what every dome's cut list must satisfy.
void checkBookkeeping(const Dome& d, const CutList& cl) {
    std::size_t struts = 0, hubs = 0, panels = 0;
    for (const auto& t : cl.struts) {
        struts += t.count;
        CHECK(t.count == t.edges.size());
    }
    for (const auto& t : cl.hubs) {
        hubs += t.count;
    }
    for (const auto& t : cl.panels) {
        panels += t.count;
    }
    CHECK(struts == d.struts.size());
    CHECK(hubs == d.hubs.size());
    CHECK(panels == d.panels.size());
    const auto euler = static_cast<std::int64_t>(d.hubs.size()) -
                       static_cast<std::int64_t>(d.struts.size()) +
                       static_cast<std::int64_t>(d.panels.size());
    CHECK(euler == (d.cut && d.panels.size() < d.sphere.faceCount() ? 1 : 2));
    // Each panel matches its type's outline edge for edge, in the 3D positions.
    const Polyhedron& p = d.sphere;
    double worst = 0;
    for (std::uint32_t f : d.panels) {
        const PanelType& t = cl.panels[static_cast<std::size_t>(cl.panelTypeOfFace[f])];
        const auto c = p.face(f);
        const std::size_t k = c.size(), first = cl.panelFirstCorner[f];
        REQUIRE(t.sides == k);
        for (std::size_t j = 0; j < k; ++j) {
            const double in3d =
                norm(p.positions[c[(first + j + 1) % k]] - p.positions[c[(first + j) % k]]);
            const auto& a = t.outline[j];
            const auto& b = t.outline[(j + 1) % k];
            worst = std::max(worst, std::abs(std::hypot(b[0] - a[0], b[1] - a[1]) - in3d));
        }
    }
    CHECK(worst <= 1e-9 * p.radius);
    // A clean base: every GD hub keeps four struts (three in a zigzag base), so none is a
    // spike and no strut hangs without a panel.
    if (p.kind == PolyhedronKind::Geodesic) {
        for (const HubType& h : cl.hubs) {
            CHECK(h.valence >= static_cast<std::size_t>(d.cut ? d.cut->minBaseStruts : 5));
        }
    }
    for (std::uint32_t e : d.struts) {
        CHECK(d.panelsOn(e) >= 1);
    }
}

} // namespace

TEST_CASE("the published Class I domes and spheres") {
    // ../shared/reference/class-I-published.md; radius 1, compared by length and count.
    struct Row {
        int m;
        std::optional<double> cut;
        std::vector<std::pair<double, std::size_t>> struts;
        std::map<std::size_t, std::size_t> hubs;
    };
    const Row rows[] = {
        {1, std::nullopt, {{1.05146, 30}}, {{5, 12}}},
        {2, std::nullopt, {{0.54653, 60}, {0.61803, 60}}, {{5, 12}, {6, 30}}},
        {3, std::nullopt, {{0.34862, 60}, {0.40355, 90}, {0.41241, 120}}, {{5, 12}, {6, 80}}},
        {1, 0.72, {{1.05146, 25}}, {{4, 5}, {5, 6}}},
        {2, 0.5, {{0.54653, 30}, {0.61803, 35}}, {{4, 10}, {5, 6}, {6, 10}}},
        {3, 3.0 / 8, {{0.34862, 30}, {0.40355, 40}, {0.41241, 50}}, {{4, 15}, {5, 6}, {6, 25}}},
        {3, 5.0 / 8, {{0.34862, 30}, {0.40355, 55}, {0.41241, 80}}, {{4, 15}, {5, 6}, {6, 40}}},
    };
    for (const Row& row : rows) {
        INFO(row.m << "V cut " << (row.cut ? *row.cut : 1.0));
        const Dome d = gdDome(row.m, 0, row.cut);
        const CutList cl = makeCutList(d, {});
        REQUIRE(cl.struts.size() == row.struts.size());
        for (std::size_t i = 0; i < cl.struts.size(); ++i) {
            CHECK(std::abs(cl.struts[i].chordFactor - row.struts[i].first) < 5e-6);
            CHECK(cl.struts[i].count == row.struts[i].second);
            CHECK(cl.struts[i].name == std::string(1, static_cast<char>('A' + i)));
        }
        CHECK(hubsByValence(cl) == row.hubs);
        CHECK((!d.cut || d.cut->minBaseStruts == 4));
        checkBookkeeping(d, cl);
    }
    // The guides' 3/8 keeps about 0.414 of the height, their 5/8 about 0.594, with base hubs
    // at 0.1716 and 0.1876 of the radius: 0.016 R out of level.
    const Dome d38 = gdDome(3, 0, 3.0 / 8), d58 = gdDome(3, 0, 5.0 / 8);
    CHECK(d38.cut->kept == doctest::Approx(0.414).epsilon(1e-3));
    CHECK(d58.cut->kept == doctest::Approx(0.594).epsilon(1e-3));
    CHECK(d38.cut->baseSpread == doctest::Approx(0.1876 - 0.1716).epsilon(1e-2));
    CHECK(d58.cut->baseHubs == 15);
    CHECK(gdDome(2, 0, 0.5).cut->baseSpread < 1e-12);
}

TEST_CASE("bend angles are asin(chord / 2R) on a sphere; axial angles their complement") {
    for (const auto& mn : std::vector<std::pair<int, int>>{{3, 0}, {2, 2}, {3, 1}, {4, 0}}) {
        const int m = mn.first, n = mn.second;
        const Dome d = gdDome(m, n, 5.0 / 8, 2.5);
        const CutList cl = makeCutList(d, {});
        for (const StrutType& s : cl.struts) {
            const double want = std::asin(s.length / (2 * 2.5)) * 180 / kPi;
            CHECK(s.bend[0] == doctest::Approx(want).epsilon(1e-12));
            CHECK(s.bend[1] == doctest::Approx(want).epsilon(1e-12));
            CHECK(s.axial[0] == doctest::Approx(90 - want).epsilon(1e-12));
        }
        // 3V: 10.04, 11.64 and 11.90 degrees in the guides.
        if (m == 3 && n == 0) {
            CHECK(cl.struts[0].bend[0] == doctest::Approx(10.04).epsilon(5e-4));
            CHECK(cl.struts[1].bend[0] == doctest::Approx(11.64).epsilon(5e-4));
            CHECK(cl.struts[2].bend[0] == doctest::Approx(11.90).epsilon(5e-4));
        }
        // A hub's elevations are its struts' bends.
        for (const HubType& h : cl.hubs) {
            for (const HubStrut& x : h.struts) {
                CHECK(x.elevation == doctest::Approx(cl.struts[x.strutType].bend[0]).epsilon(1e-9));
            }
        }
    }
}

// Corner angle at hub v of face f, from the panel type (not from the 3D positions).
double cornerAngleAt(const Dome& d, const CutList& cl, std::uint32_t f, std::uint32_t v) {
    const auto c = d.sphere.face(f);
    const std::size_t k = c.size();
    const std::size_t at = static_cast<std::size_t>(std::find(c.begin(), c.end(), v) - c.begin());
    const PanelType& t = cl.panels[static_cast<std::size_t>(cl.panelTypeOfFace[f])];
    return t.cornerAngles[(at + k - cl.panelFirstCorner[f]) % k];
}

TEST_CASE("dihedral and corner angles at each hub are consistent") {
    // GP hubs are trihedral: with corner angles a, b, c, the dihedral on the edge between the
    // faces with a and b is acos((cos c - cos a cos b) / (sin a sin b)) (spherical law of
    // cosines on the hub's vertex figure).
    for (const auto& mn : std::vector<std::pair<int, int>>{{2, 0}, {2, 1}, {3, 3}}) {
        const int m = mn.first, n = mn.second;
        DomeOptions o;
        const Dome d = makeDome(buildGoldberg(m, n), o);
        const CutList cl = makeCutList(d, {});
        checkBookkeeping(d, cl);
        const Adjacency& adj = d.adjacency;
        double worst = 0;
        for (std::uint32_t v : d.hubs) {
            const auto faces = adj.ringOfFaces(v);
            REQUIRE(faces.size() == 3);
            double a[3];
            for (int i = 0; i < 3; ++i) {
                a[i] = cornerAngleAt(d, cl, faces[static_cast<std::size_t>(i)], v) * kPi / 180;
            }
            // Ring edge i lies between ring faces i - 1 and i.
            for (int i = 0; i < 3; ++i) {
                const double x = a[(i + 2) % 3], y = a[i], opposite = a[(i + 1) % 3];
                const double want = std::acos((std::cos(opposite) - std::cos(x) * std::cos(y)) /
                                              (std::sin(x) * std::sin(y)));
                // The dihedral of that edge, from the panel type of face i.
                const std::uint32_t f = faces[static_cast<std::size_t>(i)];
                const auto c = d.sphere.face(f);
                const std::size_t k = c.size();
                const std::size_t at =
                    static_cast<std::size_t>(std::find(c.begin(), c.end(), v) - c.begin());
                const PanelType& t = cl.panels[static_cast<std::size_t>(cl.panelTypeOfFace[f])];
                // Face f's edges at v: (v -> next) and (prev -> v); edge i is v -> ring vertex i,
                // which is f's outgoing edge at v.
                const PanelEdge& e = t.edges[(at + k - cl.panelFirstCorner[f]) % k];
                REQUIRE(e.dihedral.has_value());
                worst = std::max(worst, std::abs(*e.dihedral * kPi / 180 - want));
            }
        }
        INFO("GP(" << m << "," << n << ")");
        CHECK(worst < 1e-9);
    }
    // Descartes: the angle defects of a closed polyhedron's hubs add up to 720 degrees.
    for (const auto& mn : std::vector<std::pair<int, int>>{{3, 0}, {2, 2}, {4, 1}}) {
        const int m = mn.first, n = mn.second;
        const Dome d = gdDome(m, n, std::nullopt);
        const CutList cl = makeCutList(d, {});
        double defect = 0;
        for (std::uint32_t v : d.hubs) {
            double sum = 0;
            for (std::uint32_t f : d.adjacency.ringOfFaces(v)) {
                sum += cornerAngleAt(d, cl, f, v);
            }
            defect += 360 - sum;
        }
        CHECK(defect == doctest::Approx(720).epsilon(1e-12));
    }
}

TEST_CASE("GP domes keep whole panels: 12 pentagons and 10(T-1) hexagons on the sphere") {
    for (const auto& mn :
         std::vector<std::pair<int, int>>{{1, 0}, {2, 1}, {3, 0}, {2, 2}, {5, 2}}) {
        const int m = mn.first, n = mn.second;
        const std::int64_t t = m * m + m * n + n * n;
        DomeOptions whole;
        const Dome sphere = makeDome(buildGoldberg(m, n), whole);
        const CutList cl = makeCutList(sphere, {});
        std::map<std::size_t, std::int64_t> sides;
        for (const PanelType& p : cl.panels) {
            sides[p.sides] += static_cast<std::int64_t>(p.count);
            CHECK(p.flatness < 1e-12);
        }
        CHECK(sides[5] == 12);
        CHECK(sides[6] == 10 * (t - 1));
        checkBookkeeping(sphere, cl);
        DomeOptions half;
        half.cut = 0.5;
        const Dome dome = makeDome(buildGoldberg(m, n), half);
        const CutList dl = makeCutList(dome, {});
        INFO("GP(" << m << "," << n << ") 1/2");
        checkBookkeeping(dome, dl);
        for (std::uint32_t f : dome.panels) {
            for (std::uint32_t v : dome.sphere.face(f)) {
                CHECK(dome.hubKept[v]);
            }
        }
    }
}

TEST_CASE("Class II and III domes are self-consistent, and mirror images agree") {
    for (const auto& mn :
         std::vector<std::pair<int, int>>{{2, 2}, {2, 1}, {1, 2}, {3, 2}, {4, 1}, {5, 2}}) {
        const int m = mn.first, n = mn.second;
        for (double cut : {0.5, 5.0 / 8, 3.0 / 8, 0.8}) {
            INFO("GD(" << m << "," << n << ") cut " << cut);
            const Dome d = gdDome(m, n, cut);
            const CutList cl = makeCutList(d, {});
            checkBookkeeping(d, cl);
            CHECK(std::abs(d.cut->kept - cut) < 0.07);
            const Dome mirror = gdDome(n, m, cut);
            const CutList ml = makeCutList(mirror, {});
            REQUIRE(ml.struts.size() == cl.struts.size());
            for (std::size_t i = 0; i < cl.struts.size(); ++i) {
                CHECK(ml.struts[i].count == cl.struts[i].count);
                CHECK(ml.struts[i].length == doctest::Approx(cl.struts[i].length).epsilon(1e-12));
            }
            CHECK(ml.hubs.size() == cl.hubs.size());
            CHECK(mirror.cut->kept == doctest::Approx(d.cut->kept).epsilon(1e-12));
        }
    }
}

TEST_CASE("each option changes only what it should") {
    const Dome d = gdDome(3, 0, 5.0 / 8, 2500);
    const CutList plain = makeCutList(d, {});
    FabricationOptions offset;
    offset.hubOffset = 30;
    const CutList shorter = makeCutList(d, offset);
    FabricationOptions overlap;
    overlap.overlap = 12.5;
    const CutList longer = makeCutList(d, overlap);
    for (std::size_t i = 0; i < plain.struts.size(); ++i) {
        CHECK(plain.struts[i].cutLength - shorter.struts[i].cutLength ==
              doctest::Approx(60).epsilon(1e-12));
        CHECK(longer.struts[i].cutLength - plain.struts[i].cutLength ==
              doctest::Approx(25).epsilon(1e-12));
        CHECK(shorter.struts[i].length == plain.struts[i].length);
    }
    // The radius scales lengths and areas; angles and counts stay.
    const CutList small = makeCutList(gdDome(3, 0, 5.0 / 8, 1.0), {});
    for (std::size_t i = 0; i < plain.struts.size(); ++i) {
        CHECK(plain.struts[i].length ==
              doctest::Approx(2500 * small.struts[i].length).epsilon(1e-12));
        CHECK(plain.struts[i].bend[0] == doctest::Approx(small.struts[i].bend[0]).epsilon(1e-12));
        CHECK(plain.struts[i].dihedralMin.value() ==
              doctest::Approx(small.struts[i].dihedralMin.value()).epsilon(1e-12));
        CHECK(plain.struts[i].count == small.struts[i].count);
    }
    CHECK(plain.panelArea == doctest::Approx(2500.0 * 2500.0 * small.panelArea).epsilon(1e-12));
    CHECK(plain.hubs.size() == small.hubs.size());
    // Inches are millimetres / 25.4.
    const double inches = parseLength("2500mm", Unit::Inch, "r");
    CHECK(inches == doctest::Approx(2500 / 25.4).epsilon(1e-15));
    const CutList inch = makeCutList(gdDome(3, 0, 5.0 / 8, inches), {});
    for (std::size_t i = 0; i < plain.struts.size(); ++i) {
        CHECK(inch.struts[i].length ==
              doctest::Approx(plain.struts[i].length / 25.4).epsilon(1e-12));
    }
    CHECK(parseLength("2.5m", Unit::Millimetre, "r") == 2500);
    CHECK(parseLength("8ft", Unit::Inch, "r") == doctest::Approx(96).epsilon(1e-15));
    CHECK(parseLength("42", Unit::Centimetre, "r") == 42);
}

TEST_CASE("panel bevels: half the outside angle, inner outline offset by t tan(bevel)") {
    const Dome d = gdDome(3, 0, 5.0 / 8, 2500);
    FabricationOptions o;
    o.panelThickness = 12;
    const CutList cl = makeCutList(d, o);
    for (const PanelType& t : cl.panels) {
        REQUIRE(t.innerOutline.size() == t.sides);
        for (std::size_t j = 0; j < t.sides; ++j) {
            const PanelEdge& e = t.edges[j];
            CHECK(e.bevel ==
                  doctest::Approx(e.dihedral ? (180 - *e.dihedral) / 2 : 0.0).epsilon(1e-12));
            // Distance of both inner corners of edge j from the outer edge line.
            const auto& a = t.outline[j];
            const auto& b = t.outline[(j + 1) % t.sides];
            const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
            for (const auto& q : {t.innerOutline[j], t.innerOutline[(j + 1) % t.sides]}) {
                const double dist =
                    ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])) / len;
                CHECK(dist == doctest::Approx(12 * std::tan(e.bevel * kPi / 180)).epsilon(1e-9));
            }
        }
    }
    // A base panel's base edge is cut square: more panel types than without thickness.
    CHECK(cl.panels.size() > makeCutList(d, {}).panels.size());
}

TEST_CASE("the cutting plan fits every stock piece and uses every strut once") {
    const Dome d = gdDome(3, 0, 5.0 / 8, 2500);
    FabricationOptions o;
    o.hubOffset = 30;
    o.stock = 6000;
    o.kerf = 3;
    const CutList cl = makeCutList(d, o);
    REQUIRE(cl.plan.has_value());
    std::map<std::size_t, std::size_t> used;
    double need = 0;
    for (const StockPiece& s : cl.plan->pieces) {
        double sum = 0;
        for (std::size_t t : s.cuts) {
            ++used[t];
            sum += cl.struts[t].cutLength + o.kerf;
        }
        CHECK(sum == doctest::Approx(s.used).epsilon(1e-12));
        CHECK(sum <= 6000 + 1e-6);
        CHECK(s.offcut == doctest::Approx(6000 - sum).epsilon(1e-9));
        need += sum;
    }
    for (std::size_t t = 0; t < cl.struts.size(); ++t) {
        CHECK(used[t] == cl.struts[t].count);
    }
    // First fit decreasing is within 11/9 OPT + 1 of the lower bound.
    const double lower = std::ceil(need / 6000);
    CHECK(static_cast<double>(cl.plan->pieces.size()) <= 11.0 / 9 * lower + 1);
}

TEST_CASE("flat base: base hubs level and on the sphere, changed struts typed apart") {
    const Dome d = gdDome(3, 0, 5.0 / 8, 1.0, Up::Vertex, true);
    CHECK(d.cut->baseSpread == 0);
    for (std::uint32_t v : d.hubs) {
        if (d.baseHub[v]) {
            CHECK(d.sphere.positions[v].z == doctest::Approx(d.cut->baseHeight).epsilon(1e-15));
            CHECK(norm(d.sphere.positions[v]) == doctest::Approx(1.0).epsilon(1e-14));
        }
    }
    const CutList flat = makeCutList(d, {});
    const CutList raw = makeCutList(gdDome(3, 0, 5.0 / 8), {});
    checkBookkeeping(d, flat);
    CHECK(flat.struts.size() > raw.struts.size());
    std::size_t total = 0;
    for (const auto& s : flat.struts) {
        total += s.count;
    }
    CHECK(total == 165);
}

TEST_CASE("--up face and edge put an icosahedron face or edge centre on top") {
    const Dome face = gdDome(3, 0, std::nullopt, 1.0, Up::Face);
    const Dome edge = gdDome(2, 0, std::nullopt, 1.0, Up::Edge);
    const Vec3 top{0, 0, 1};
    // GD(3,0) has a hub at each icosahedron face centre; GD(2,0) at each edge midpoint.
    double best = 0;
    for (const Vec3& v : face.sphere.positions) {
        best = std::max(best, dot(v, top));
    }
    CHECK(best == doctest::Approx(1.0).epsilon(1e-14));
    best = 0;
    for (const Vec3& v : edge.sphere.positions) {
        best = std::max(best, dot(v, top));
    }
    CHECK(best == doctest::Approx(1.0).epsilon(1e-14));
    // With a vertex up, the top hub is 5-valent.
    const Dome vtx = gdDome(3, 0, 0.5);
    const CutList cl = makeCutList(vtx, {});
    std::uint32_t topHub = 0;
    for (std::uint32_t v : vtx.hubs) {
        if (vtx.sphere.positions[v].z > vtx.sphere.positions[topHub].z) {
            topHub = v;
        }
    }
    CHECK(cl.hubs[static_cast<std::size_t>(cl.hubTypeOfVertex[topHub])].valence == 5);
}

TEST_CASE("bad fabrication input is rejected with a typed error") {
    const Polyhedron gd = buildGeodesic(3, 0, {2500});
    for (double cut : {0.0, -0.1, 1.5, double(NAN)}) {
        DomeOptions o;
        o.cut = cut;
        CHECK_THROWS_AS(makeDome(gd, o), Error);
    }
    const Dome d = gdDome(3, 0, 5.0 / 8, 2500);
    FabricationOptions o;
    o.kerf = -1;
    CHECK_THROWS_AS(makeCutList(d, o), Error);
    o = {};
    o.hubOffset = 500; // the shortest strut is 871.5: 2 x 500 leaves nothing
    CHECK_THROWS_AS(makeCutList(d, o), Error);
    o = {};
    o.stock = 900; // the longest strut is 1031
    CHECK_THROWS_AS(makeCutList(d, o), Error);
    o = {};
    o.panelThickness = 5000;
    CHECK_THROWS_AS(makeCutList(d, o), Error);
    CHECK_THROWS_AS(parseLength("3furlong", Unit::Millimetre, "--stock"), Error);
    CHECK_THROWS_AS(parseLength("abc", Unit::Millimetre, "--stock"), Error);
    DomeOptions flat;
    flat.flatBase = true;
    flat.cut = 0.5;
    CHECK_THROWS_AS(makeDome(buildGoldberg(2, 1), flat), Error);
}

// ---- grouping rows into types -----------------------------------------------------------

namespace {

using detail::groupRows;
using detail::RowTable;

RowTable table(const std::vector<std::vector<double>>& rows) {
    std::size_t width = 0;
    for (const auto& r : rows) {
        width = std::max(width, r.size());
    }
    RowTable t(rows.size(), width);
    for (const auto& r : rows) {
        t.values().insert(t.values().end(), r.begin(), r.end());
        t.endRow();
    }
    return t;
}

// The definition, written plainly: sort the rows by a component, cut where the next value
// is more than the tolerance above the last, and do the same with each chain by the next
// component; groups numbered in the order they are finished.
void referenceSplit(const RowTable& t, std::vector<std::uint32_t> ids, std::size_t c,
                    const std::vector<double>& tol, std::vector<std::uint32_t>& group,
                    std::uint32_t& next) {
    if (ids.size() == 1 || c == t.width()) {
        for (std::uint32_t i : ids) {
            group[i] = next;
        }
        ++next;
        return;
    }
    const double tc = tol[std::min(c, tol.size() - 1)];
    std::stable_sort(ids.begin(), ids.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return t.at(a, c) < t.at(b, c); });
    std::vector<std::uint32_t> chain{ids[0]};
    for (std::size_t k = 1; k <= ids.size(); ++k) {
        if (k == ids.size() || t.at(ids[k], c) - t.at(ids[k - 1], c) > tc) {
            referenceSplit(t, chain, c + 1, tol, group, next);
            chain.clear();
        }
        if (k < ids.size()) {
            chain.push_back(ids[k]);
        }
    }
}

std::vector<std::uint32_t> referenceGroups(const RowTable& t, const std::vector<double>& tol) {
    std::vector<std::uint32_t> ids(t.size()), group(t.size());
    std::iota(ids.begin(), ids.end(), 0U);
    std::uint32_t next = 0;
    referenceSplit(t, ids, 0, tol, group, next);
    return group;
}

} // namespace

TEST_CASE("rows group into chains within tolerance, the same sorted or bucketed") {
    // bucketedFrom 1 cuts every group by buckets, SIZE_MAX every group by sorting.
    const std::vector<std::size_t> ways{1, 2, SIZE_MAX};
    SUBCASE("by hand") {
        // Gaps of 0.6 chain 0 .. 1.2 although its ends differ by more than the tolerance 1;
        // 3 and 3.9 are a chain; 10 stands alone. Groups count up with the values.
        const RowTable one = table({{10}, {1.2}, {3.9}, {0}, {3}, {0.6}});
        // Equal first components (within 0.6) leave the second to part the rows: (0.5, 1)
        // comes first; the shorter row sorts before a longer one it agrees with.
        const RowTable two = table({{0, 5}, {0.5, 1}, {1.0, 5}, {0.2}});
        for (std::size_t way : ways) {
            CAPTURE(way);
            CHECK(groupRows(one, {1.0}, way) == std::vector<std::uint32_t>{2, 0, 1, 0, 1, 0});
            CHECK(groupRows(two, {0.6}, way) == std::vector<std::uint32_t>{2, 1, 2, 0});
        }
    }
    SUBCASE("against the definition, on rows made to sit on bucket edges") {
        // Components near a few centres, with noise up to a third of the tolerance; values
        // on exact multiples of the tolerance (the bucket edges) and gaps of exactly the
        // tolerance; and runs of steps of 0.9 tolerance, chains across many buckets.
        const double tol = 1e-3;
        std::uint64_t seed = 12345;
        auto uniform = [&seed] { // [0, 1), a fixed LCG: the same rows every run
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            return static_cast<double>(seed >> 11) * 0x1p-53;
        };
        std::vector<std::vector<double>> rows;
        for (int i = 0; i < 30000; ++i) {
            std::vector<double> r;
            const int width = 1 + static_cast<int>(uniform() * 4);
            for (int c = 0; c < width; ++c) {
                const double kind = uniform();
                const double centre = std::floor(uniform() * 5) * 0.01;
                if (kind < 0.5) {
                    r.push_back(centre + (uniform() - 0.5) * tol / 1.5);
                } else if (kind < 0.7) {
                    r.push_back(std::floor(uniform() * 40) * tol);
                } else if (kind < 0.9) {
                    r.push_back(0.5 + std::floor(uniform() * 200) * 0.9 * tol);
                } else {
                    r.push_back(-centre);
                }
            }
            rows.push_back(std::move(r));
        }
        const RowTable t = table(rows);
        const auto expected = referenceGroups(t, {tol});
        CHECK(*std::max_element(expected.begin(), expected.end()) > 100);
        for (std::size_t way : ways) {
            CAPTURE(way);
            CHECK(groupRows(t, {tol}, way) == expected);
        }
    }
}

TEST_CASE("lengths as people write them (issue 26), worked by hand") {
    // Feet and inches, 12 to 1 exactly: 6 ft 6 in is 78 in, 6.5 ft, 1981.2 mm.
    for (const char* t : {"6ft6in", "6' 6\"", "6'6\"", "6'6", "6 ft 6 in", "6FT 6IN",
                          "6 feet 6 inches", "6\u20326\u2033", " 6'6\" "}) {
        INFO(t);
        CHECK(parseLength(t, Unit::Inch, "r") == 78);
        CHECK(parseLength(t, Unit::Foot, "r") == 6.5);
        CHECK(parseLength(t, Unit::Millimetre, "r") == doctest::Approx(1981.2).epsilon(1e-15));
        CHECK(typedUnit(t) == Unit::Foot);
    }
    // Fractions of an inch, and mixed numbers: 3/4 in = 19.05 mm, 1 1/2 in = 38.1 mm,
    // 1/8 in = 3.175 mm; what the tables print, 7' 10 1/2", is 94.5 in.
    CHECK(parseLength("3/4in", Unit::Millimetre, "r") == doctest::Approx(19.05).epsilon(1e-15));
    CHECK(parseLength("1 1/2in", Unit::Inch, "r") == 1.5);
    CHECK(parseLength("1 1/2 in", Unit::Millimetre, "r") == doctest::Approx(38.1).epsilon(1e-15));
    CHECK(parseLength("1/8in", Unit::Millimetre, "r") == doctest::Approx(3.175).epsilon(1e-15));
    CHECK(parseLength("1/8\"", Unit::Inch, "r") == 0.125);
    CHECK(parseLength("7' 10 1/2\"", Unit::Inch, "r") == 94.5);
    CHECK(parseLength("-7' 10 1/2\"", Unit::Inch, "r") == -94.5);
    CHECK(parseLength("1 1/2", Unit::Inch, "r") == 1.5); // bare: in the output units
    // Metric, with one space or none, in any letter case (M is not mega for a length).
    CHECK(parseLength("2.5m", Unit::Millimetre, "r") == 2500);
    CHECK(parseLength("2500mm", Unit::Metre, "r") == 2.5);
    CHECK(parseLength("2.5 m", Unit::Millimetre, "r") == 2500);
    CHECK(parseLength("2.5M", Unit::Millimetre, "r") == 2500);
    CHECK(parseLength("30MM", Unit::Metre, "r") == doctest::Approx(0.03).epsilon(1e-15));
    CHECK(parseLength("25 cm", Unit::Millimetre, "r") == 250);
    CHECK(parseLength("3 metres", Unit::Millimetre, "r") == 3000);
    CHECK(parseLength("1e3mm", Unit::Metre, "r") == 1);
    CHECK(typedUnit("2.5 m") == Unit::Metre);
    CHECK(!typedUnit("2.5").has_value());
    // Refused, each with a reason: inches after metres, a unit twice, a zero denominator,
    // two bare numbers, a unit alone, nothing.
    for (const char* t : {"2m 3cm", "6'6cm", "2mm mm", "1/0in", "2 3", "m", "", "   ", "3furlong",
                          "6' 6' ", "--2m", "1/2/3in", "inf", "nan"}) {
        INFO(t);
        CHECK_THROWS_AS(parseLength(t, Unit::Millimetre, "--radius"), Error);
    }
    try {
        parseLength("2m 3cm", Unit::Metre, "--radius");
    } catch (const Error& e) {
        CHECK(std::string(e.what()).find("only feet may be followed by inches") !=
              std::string::npos);
    }
}

TEST_CASE("every length the program prints parses back to it (issue 26)") {
    // A deterministic sweep over six decades in every unit: the printed forms are read
    // back to their printed precision (humanLength: 0.1 mm, 0.01 cm, 0.0001 m, 1/16 in;
    // formatLength: four significant digits).
    std::uint64_t state = 0x9e3779b97f4a7c15ULL;
    auto next = [&] {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return static_cast<double>(state >> 11) / 9007199254740992.0;
    };
    for (const Unit u : {Unit::Millimetre, Unit::Centimetre, Unit::Metre, Unit::Inch, Unit::Foot}) {
        const double step = u == Unit::Millimetre   ? 0.05
                            : u == Unit::Centimetre ? 0.005
                            : u == Unit::Metre      ? 0.00005
                            : u == Unit::Inch       ? 1.0 / 32
                                                    : 1.0 / 384;
        for (int i = 0; i < 2000; ++i) {
            const double mm = std::pow(10.0, 6 * next()) * (i % 7 == 0 ? -1 : 1);
            const double v = mm / millimetresPer(u);
            for (const std::string& text : {humanLength(v, u), humanLengthWithUnit(v, u)}) {
                INFO(text);
                CHECK(std::abs(parseLength(text, u, "x") - v) <= step * (1 + 1e-9));
            }
            const std::string shown = formatLength(v, u);
            INFO(shown);
            CHECK(std::abs(parseLength(shown, u, "x") - v) <= 5.01e-4 * std::abs(v));
        }
    }
    // The tables' forms, by hand.
    CHECK(humanLengthWithUnit(94.5, Unit::Inch) == "94 1/2\"");
    CHECK(humanLengthWithUnit(7.875, Unit::Foot) == "7' 10 1/2\"");
    CHECK(humanLengthWithUnit(2.5, Unit::Metre) == "2.5000 m");
}

TEST_CASE("fit to stock: the radius where struts fill a stick exactly, by hand for 2V and 3V") {
    // 2V 1/2 dome, plate hubs, no offset: 30 A (chord factor 0.546533) and 35 B (0.618034,
    // 2 sin 18 deg) from 10 ft (3048 mm) sticks, no kerf. Two B fill a stick at
    // r = 3048 / (2 x 0.618034) = 2465.89 mm, shown and built rounded down to 2465.8 mm:
    // then every stick holds two struts, 33 sticks, and the waste is
    // 33 x 3048 - 2465.8 (35 x 0.618034 + 30 x 0.546533) mm.
    const double a2 = 0.5465330578, b2 = 2 * std::sin(18 * 3.14159265358979323846 / 180);
    const std::vector<AffineStrut> v2{{a2, 0, 30}, {b2, 0, 35}};
    const auto fits = fitRadius(v2, 3048, 0, 2000, 3000, 0.1, 5);
    REQUIRE(!fits.empty());
    CHECK(fits.front().radius == doctest::Approx(2465.8).epsilon(1e-12));
    CHECK(fits.front().plan.pieces.size() == 33);
    CHECK(fits.front().plan.waste ==
          doctest::Approx(33 * 3048 - 2465.8 * (35 * b2 + 30 * a2)).epsilon(1e-9));
    // A + B fill a stick at 3048 / (0.546533 + 0.618034) = 2617.3 mm: 30 sticks of A + B and
    // 5 of B alone; 2A at 2788.5 mm. Both are candidates, behind 2465.8.
    auto has = [&](double r) {
        return std::any_of(fits.begin(), fits.end(),
                           [&](const RadiusFit& f) { return std::abs(f.radius - r) < 1e-6; });
    };
    CHECK(has(std::floor(3048 / (a2 + b2) * 10) / 10));
    CHECK(has(std::floor(3048 / (2 * a2) * 10) / 10));
    // 3V 5/8, plate hubs: three C (0.412411) fill a 20 ft pipe with three 3 mm kerfs at
    // r = (6096 - 9) / (3 x 0.412411) = 4919.8 mm; the A, B and C counts of the 5/8 dome
    // are 30, 55 and 80.
    const std::vector<AffineStrut> v3{{0.3486155, 0, 30}, {0.4035482, 0, 55}, {0.4124108, 0, 80}};
    const auto fits3 = fitRadius(v3, 6096, 3, 4500, 5500, 0.1, 100);
    const double r3c = std::floor((6096 - 9) / (3 * 0.4124108) * 10) / 10;
    const auto it = std::find_if(fits3.begin(), fits3.end(), [&](const RadiusFit& f) {
        return std::abs(f.radius - r3c) < 1e-6;
    });
    REQUIRE(it != fits3.end());
    CHECK(it->plan.pieces.front().cuts == std::vector<std::size_t>{2, 2, 2});
    CHECK(fits3.front().plan.waste <= it->plan.waste);
    // Every listed radius is in the range and packs every strut.
    for (const RadiusFit& f : fits3) {
        CHECK(f.radius >= 4500);
        CHECK(f.radius <= 5500);
        std::size_t n = 0;
        for (const StockPiece& s : f.plan.pieces) {
            n += s.cuts.size();
            CHECK(s.used <= 6096 * (1 + 1e-9));
        }
        CHECK(n == 165);
    }
    CHECK_THROWS_AS(fitRadius(v2, 3048, 0, 3000, 2000, 0.1, 5), Error);
    CHECK_THROWS_AS(fitRadius(v2, 1000, 0, 2000, 3000, 0.1, 5), Error); // B never fits
}

namespace {

struct FlatDome {
    Dome dome;
    CutList cutList;
};

// A 3V 5/8 dome of radius 3000 mm with flat plates: 2x4 timber on edge (38 x 89 mm) and
// 5 mm screws, or a 21.3 mm tube flattened; M6 bolts in 6.5 mm holes, 0.3 mm between ends.
FlatDome flatDome(bool timber) {
    FlatDome f{gdDome(3, 0, 0.625, 3000), {}};
    FlatPlateOptions fp;
    fp.timber = timber;
    fp.width = timber ? 38 : kPi * 21.3 / 2;
    fp.depth = timber ? 89 : 0;
    fp.boltHole = 6.5;
    fp.screw = timber ? 5 : 0;
    fp.thickness = 12;
    fp.gap = 0.3;
    fp.units = Unit::Millimetre;
    FabricationOptions o;
    o.units = Unit::Millimetre;
    f.cutList = makeCutList(f.dome, withFlatPlates(o, f.dome, fp));
    return f;
}

} // namespace

TEST_CASE("flat hub plates (issue 25): ends as close in as the angles allow, by hand") {
    const FlatDome f = flatDome(true);
    const CutList& cl = f.cutList;
    checkBookkeeping(f.dome, cl);
    const double w = 38, gap = 0.3;
    // The fixings, EN 1995-1-1 along the grain: screws at 12 d and 17 d (60, 85 mm), the
    // bolt at max(7 d, 80 mm, 85 + 5 x 6.5) = 117.5 mm, the plate's edge 3 x 6.5 past it.
    const PlateFixings fx = plateFixings(*cl.options.flatPlates);
    CHECK(fx.screws == std::vector<double>{60, 85});
    CHECK(fx.bolt == doctest::Approx(117.5));
    CHECK(fx.reach == doctest::Approx(137));
    for (const StrutType& t : cl.struts) {
        REQUIRE(t.plateEnd);
        CHECK(t.plateEnd->holeFromEnd == doctest::Approx(117.5));
        CHECK(t.plateEnd->seat);
        // The saw: each end a mitre of its bend; the outer face longer than the centre line
        // by (89 / 2) tan(bend) at each end, the inner shorter by as much.
        REQUIRE(t.saw);
        CHECK(t.saw->mitre == t.bend);
        CHECK(t.saw->longPoint - t.saw->shortPoint ==
              doctest::Approx(89 *
                              (std::tan(t.bend[0] * kPi / 180) + std::tan(t.bend[1] * kPi / 180))));
        CHECK(t.saw->longPoint + t.saw->shortPoint == doctest::Approx(2 * t.cutLength));
    }
    // Strut A by hand: bend asin(0.348615 / 2) = 10.040 deg both ends, tan 10.040 = 0.17706:
    // the long point 89 x 0.17706 = 15.76 mm past the centre-line cut, the short point as
    // much short of it.
    CHECK(cl.struts.front().saw->longPoint - cl.struts.front().cutLength ==
          doctest::Approx(15.76).epsilon(1e-3));
    const std::vector<FlatPlate> plates = flatPlates(cl);
    REQUIRE(plates.size() == cl.hubs.size());
    for (const FlatPlate& p : plates) {
        const HubType& h = cl.hubs[p.hub];
        INFO(h.name);
        // The smallest step between two struts' azimuths sets where the ends are: a
        // pentagonal hub (72 deg) 19 / tan 36 + 0.3 / (2 sin 36) = 26.41 -> 26.5 mm.
        std::vector<double> az;
        for (const HubStrut& s : h.struts) {
            az.push_back(s.azimuth);
        }
        double step = 360 - az.back() + az.front();
        for (std::size_t i = 1; i < az.size(); ++i) {
            step = std::min(step, az[i] - az[i - 1]);
        }
        const double t = step * kPi / 360;
        const double need = w / 2 / std::tan(t) + gap / (2 * std::sin(t));
        CHECK(h.hubOffset >= need);
        CHECK(h.hubOffset < need + 0.5);
        CHECK(std::fmod(h.hubOffset, 0.5) == doctest::Approx(0).epsilon(1e-9));
        if (h.valence == 5 && !h.base) {
            CHECK(h.hubOffset == 26.5);
        }
        // One cut length a strut type: each arm ends where its type ends along the strut
        // (its nearer or further end, or their mean), r = offset cos e in the plates'
        // plane; never nearer than the hub's own.
        REQUIRE(p.ends.size() == h.valence);
        for (std::size_t i = 0; i < h.valence; ++i) {
            const HubStrut& s = h.struts[i];
            const auto& ends = cl.struts[s.strutType].hubOffsets;
            const double along = p.ends[i] / std::cos(s.elevation * kPi / 180);
            CHECK(std::min({std::abs(along - ends[0]), std::abs(along - ends[1]),
                            std::abs(along - (ends[0] + ends[1]) / 2)}) < 1e-9);
            CHECK(p.ends[i] >= h.hubOffset - 1e-12);
        }
        // Every hole on the plate, clear of its edge by 1.5 diameters, and of each other.
        for (const PlateHole& a : p.holes) {
            for (std::size_t i = 0; i < p.outline.size(); ++i) {
                const Vec2 e0 = p.outline[i], e1 = p.outline[(i + 1) % p.outline.size()];
                const double inside = cross(e1 - e0, a.at - e0) / norm(e1 - e0);
                CHECK(inside >= 1.5 * a.diameter - 1e-9);
            }
            for (const PlateHole& b : p.holes) {
                if (&a != &b) {
                    CHECK(norm(a.at - b.at) > (a.diameter + b.diameter) / 2);
                }
            }
        }
        CHECK(p.holes.size() == 3 * h.valence);
        // The seat, by hand where every strut falls alike (e = asin(chord / 2R)), arm i from
        // r0_i to r1_i = r0_i + 137: the plates are H / cos e - (max r1 - min r0) tan e
        // apart, and arm i's outer face loses (max r1 - r0_i) tan e at its end, its inner
        // face (r1_i - min r0) tan e where it leaves the plates.
        const double e = h.struts.front().elevation * kPi / 180;
        const bool alike = std::all_of(h.struts.begin(), h.struts.end(), [&](const HubStrut& s) {
            return std::abs(s.elevation - h.struts.front().elevation) < 1e-9;
        });
        if (alike) {
            const double r0 = *std::min_element(p.ends.begin(), p.ends.end());
            const double r1 = *std::max_element(p.ends.begin(), p.ends.end()) + 137;
            CHECK(p.seatThickness == doctest::Approx(89 / std::cos(e) - (r1 - r0) * std::tan(e)));
            for (std::size_t i = 0; i < p.seats.size(); ++i) {
                CHECK(p.seats[i].outerAtEnd == doctest::Approx((r1 - p.ends[i]) * std::tan(e)));
                CHECK(p.seats[i].innerAtReach ==
                      doctest::Approx((p.ends[i] + 137 - r0) * std::tan(e)));
            }
        }
    }
    // A strut's cut length at its centre line: the chord less r0 / cos e at each end. Strut
    // A of the 3V dome (chord 0.348615 R, e = 10.04 deg) joins a pentagonal hub (26.5 mm)
    // and a hexagonal one whose narrowest step is 55.69 deg: 19 / tan 27.845 + 0.3 /
    // (2 sin 27.845) = 36.28 -> 36.5 mm. Every A joins one of each, so one cut length
    // ends each A there, and no plate grows: 1045.85 - 63.0 / cos 10.04 = 981.87 mm.
    const StrutType& a = cl.struts.front();
    const double ea = std::asin(a.length / 6000);
    CHECK(a.bend[0] == doctest::Approx(ea * 180 / kPi));
    CHECK(a.cutLength == doctest::Approx(a.length - (26.5 + 36.5) / std::cos(ea)));
    CHECK(a.cutLength == doctest::Approx(981.87).epsilon(1e-4));
    for (const HubType& h : cl.hubs) {
        if (h.valence == 5 && !h.base) {
            CHECK(h.growth < 1e-9);
        }
    }
}

TEST_CASE("flat plates for a flattened tube: bent flat at the plate's edge, by hand") {
    const FlatDome f = flatDome(false);
    const CutList& cl = f.cutList;
    checkBookkeeping(f.dome, cl);
    // One bolt 1.5 holes from the end and the plate's edge 1.5 holes past it.
    for (const StrutType& t : cl.struts) {
        REQUIRE(t.plateEnd);
        CHECK(t.plateEnd->holeFromEnd == doctest::Approx(9.75));
        CHECK(t.plateEnd->flatLength == doctest::Approx(19.5));
        CHECK_FALSE(t.plateEnd->seat);
    }
    // Flat from r0 to r1 in the plates' plane, then straight: the cut length is the chord
    // less r1 cos e at each end, plus the two flats r1 - r0. Strut A: pentagonal hub 16.73 / tan 36
    // + 0.3 / (2 sin 36) = 23.28 -> 23.5 mm, the hexagonal one 16.73 / tan 27.845 + 0.32 = 32.0 mm;
    // r1 = r0 + 19.5.
    const StrutType& a = cl.struts.front();
    const double e = std::asin(a.length / 6000);
    const double w2 = kPi * 21.3 / 4;
    CHECK(std::ceil(2 * (w2 / std::tan(36 * kPi / 180) + 0.3 / (2 * std::sin(36 * kPi / 180)))) /
              2 ==
          23.5);
    const double straight = a.length - (23.5 + 19.5) * std::cos(e) - (32.0 + 19.5) * std::cos(e);
    CHECK(a.cutLength == doctest::Approx(straight + 2 * 19.5).epsilon(1e-9));
    const std::vector<FlatPlate> plates = flatPlates(cl);
    for (const FlatPlate& p : plates) {
        CHECK(p.seatThickness == 0);
        CHECK(p.seats.empty());
        CHECK(p.holes.size() == cl.hubs[p.hub].valence);
    }
}

TEST_CASE("hub plates nest without overlap, both plates of every hub") {
    const FlatDome f = flatDome(true);
    const std::vector<FlatPlate> plates = flatPlates(f.cutList);
    std::vector<Polygon2> outlines;
    std::vector<std::size_t> counts;
    std::vector<std::string> names;
    std::size_t hubs = 0;
    for (const FlatPlate& p : plates) {
        outlines.push_back(p.outline);
        counts.push_back(f.cutList.hubs[p.hub].count);
        names.push_back(f.cutList.hubs[p.hub].name);
        hubs += counts.back();
    }
    SheetOptions so;
    so.width = 2440;
    so.height = 1220;
    so.gap = 3;
    so.kerf = 0.2;
    const PlateLayout layout = layOutPlates(outlines, counts, names, so);
    CHECK(layout.plates.size() == 2 * hubs);
    CHECK(hubs == f.dome.hubs.size());
    std::size_t inner = 0;
    for (const PlacedPlate& a : layout.plates) {
        inner += a.inner;
        CHECK(area(a.outline) == doctest::Approx(area(outlines[a.plate])));
        for (const Vec2& c : a.cut) {
            CHECK(c.x >= so.margin - 1e-9);
            CHECK(c.y >= so.margin - 1e-9);
            CHECK(c.x <= so.width - so.margin + 1e-9);
            CHECK(c.y <= so.height - so.margin + 1e-9);
        }
        // An inner plate is the outer one mirrored: its first hole is where the mirror puts it.
        const Vec2 h = plates[a.plate].holes.front().at;
        const Vec2 placed = a.place(h);
        const Vec2 back = transformed({a.inner ? Vec2{h.x, -h.y} : h}, a.angle, a.shift).front();
        CHECK(norm(placed - back) < 1e-9);
        for (const PlacedPlate& b : layout.plates) {
            if (&a < &b && a.sheet == b.sheet) {
                CHECK_FALSE(convexOverlap(a.cut, b.cut, 1e-9));
            }
        }
    }
    CHECK(inner == hubs);
    SheetOptions small = so;
    small.width = small.height = 200;
    CHECK_THROWS_AS(layOutPlates(outlines, counts, names, small), Error);
}

TEST_CASE("the bill's filament line takes a render's total; every other line stays as it was") {
    std::vector<BomLine> bom{{"strut stock", "length", 185.4321, "m", "cut lengths", 2.5},
                             {"bolt M6 x 40", "bolt", 363, "pcs", "two washers, a nut", 0.1},
                             {"filament", "filament", 0, "", "filled in when rendered", 0.03}};
    const std::string csv = bomCsv(bom);
    // Cost by hand: 185.4321 x 2.50 + 363 x 0.10 = 463.58 + 36.30 = 499.88, filament 0.
    REQUIRE(csv.find("total,,,,,,499.88\n") != std::string::npos);
    const auto with = bomCsvWithFilament(csv, 412.5, 511.5, "pla", false, 1);
    REQUIRE(with);
    // 412.5 cm3 at 0.03 a cm3 is 12.375, so the total is 512.26 (499.8803 + 12.375).
    CHECK(with->find("filament,filament,412.5,cm3,\"512 g of pla, estimated for the hubs as "
                     "print-list.csv counts them; 1 part(s) too big for --bed not counted\","
                     "0.03,12.38\n") != std::string::npos);
    CHECK(with->find("total,,,,,,512.26\n") != std::string::npos);
    // The other lines, byte for byte (the stock's cost is not recomputed from 185.4).
    CHECK(with->substr(0, csv.find("filament,")) == csv.substr(0, csv.find("filament,")));
    CHECK_FALSE(bomCsvWithFilament("item,kind\nx,y\n", 1, 1, "pla", false, 0));
    CHECK_FALSE(bomCsvWithFilament(csv + "a stray line\n", 1, 1, "pla", false, 0));
}
