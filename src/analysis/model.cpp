// The structural model of the dome as built: its strut sections and materials as typed
// (presets from ANSI C80.3 for EMT, dressed timber sizes), and the nodes, members, panels
// and supports in metres, numbered as `geodome export` writes them.
#include "analysis/analysis.hpp"
#include "core/measure.hpp"
#include "detail/frame.hpp"
#include "detail/quantity.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace geodome {
using namespace detail;
namespace {

Section tube(double od, double wall) {
    Section s;
    s.shape = "tube";
    s.dims = {od, wall};
    const double id = od - 2 * wall;
    s.area = kPi / 4 * (od * od - id * id);
    s.Iy = s.Iz = kPi / 64 * (std::pow(od, 4) - std::pow(id, 4));
    s.J = 2 * s.Iy;
    s.Wy = s.Wz = s.Iy / (od / 2);
    return s;
}

Section rod(double d) {
    Section s;
    s.shape = "rod";
    s.dims = {d};
    s.area = kPi / 4 * d * d;
    s.Iy = s.Iz = kPi / 64 * std::pow(d, 4);
    s.J = 2 * s.Iy;
    s.Wy = s.Wz = s.Iy / (d / 2);
    return s;
}

// W across the strut (local y), H along the dome's radius (local z).
Section rect(double w, double h) {
    Section s;
    s.shape = "rect";
    s.dims = {w, h};
    s.area = w * h;
    s.Iy = w * h * h * h / 12;
    s.Iz = h * w * w * w / 12;
    const double a = std::max(w, h), b = std::min(w, h); // Saint-Venant torsion constant
    s.J = a * b * b * b * (1.0 / 3 - 0.21 * (b / a) * (1 - std::pow(b / a, 4) / 12));
    s.Wy = s.Iy / (h / 2);
    s.Wz = s.Iz / (w / 2);
    return s;
}
} // namespace

namespace detail {

// Triangle-free normal and area of a planar (or nearly) polygon: Newell's method.
std::pair<Vec3, double> normalAndArea(const StructuralModel& m,
                                      const std::vector<std::uint32_t>& f) {
    Vec3 n{};
    for (std::size_t i = 0; i < f.size(); ++i) {
        const Vec3 a = m.nodes[f[i]], b = m.nodes[f[(i + 1) % f.size()]];
        n = n + cross(a, b);
    }
    const double twice = norm(n);
    return {twice > 0 ? n / twice : n, twice / 2};
}

} // namespace detail

Section parseSection(std::string_view text) {
    const std::string t(text);
    Section s;
    if (t == "emt-1/2") { // ANSI C80.3 trade size 1/2: OD 0.706 in, wall 0.042 in
        s = tube(0.706 * 0.0254, 0.042 * 0.0254);
    } else if (t == "emt-3/4") { // OD 0.922 in, wall 0.049 in
        s = tube(0.922 * 0.0254, 0.049 * 0.0254);
    } else if (t == "emt-1") { // OD 1.163 in, wall 0.057 in
        s = tube(1.163 * 0.0254, 0.057 * 0.0254);
    } else if (t == "2x2") { // dressed 1.5 x 1.5 in
        s = rect(1.5 * 0.0254, 1.5 * 0.0254);
    } else if (t == "2x3") { // 1.5 x 2.5 in, the depth along the radius
        s = rect(1.5 * 0.0254, 2.5 * 0.0254);
    } else if (t == "2x4") { // 1.5 x 3.5 in
        s = rect(1.5 * 0.0254, 3.5 * 0.0254);
    } else {
        const std::size_t colon = t.find(':');
        const std::string shape = t.substr(0, colon);
        std::vector<double> v;
        if (colon != std::string::npos) {
            for (std::string_view part : split(std::string_view(t).substr(colon + 1), ',')) {
                std::optional<double> q;
                try { // a bare number is mm
                    const LengthReading r = readLength(part, "--section");
                    q = r.value * millimetresPer(r.unit.value_or(Unit::Millimetre)) * 1e-3;
                } catch (const Error&) {
                }
                if (!q || !(*q >= 1e-6 && *q <= 100)) {
                    throw bad("--section " + t + ": '" + std::string(part) +
                              "' is not a length from 1 um to 100 m (like 25mm or 1in; a bare "
                              "number is mm)");
                }
                v.push_back(*q);
            }
        }
        if (shape == "tube" && v.size() == 2) {
            if (v[1] * 2 >= v[0]) {
                throw bad("--section " + t +
                          ": the wall is as thick as the tube's radius or "
                          "more; use rod:D for a solid bar");
            }
            s = tube(v[0], v[1]);
        } else if (shape == "rod" && v.size() == 1) {
            s = rod(v[0]);
        } else if (shape == "rect" && v.size() == 2) {
            s = rect(v[0], v[1]);
        } else {
            throw bad("--section must be tube:OD,WALL, rod:D, rect:W,H, emt-1/2, emt-3/4, emt-1, "
                      "2x2, 2x3 or 2x4: got '" +
                      t + "'");
        }
    }
    s.text = t;
    return s;
}

std::vector<Section> sectionCatalogue(std::string_view text) {
    const std::vector<std::string> emt{"emt-1/2", "emt-3/4", "emt-1"};
    const std::vector<std::string> tube{"tube:21.3mm,2mm",   "tube:26.9mm,2mm",
                                        "tube:33.7mm,2.6mm", "tube:42.4mm,2.6mm",
                                        "tube:48.3mm,2.9mm", "tube:60.3mm,3.2mm"};
    const std::vector<std::string> timber{"2x2", "2x3", "2x4"};
    std::vector<std::string> names;
    if (text == "auto" || text == "auto:emt") {
        names.insert(names.end(), emt.begin(), emt.end());
    }
    if (text == "auto" || text == "auto:tube") {
        names.insert(names.end(), tube.begin(), tube.end());
    }
    if (text == "auto:timber") {
        names.insert(names.end(), timber.begin(), timber.end());
    }
    if (names.empty()) {
        throw bad("--section auto sizes from a catalogue: auto, auto:emt, auto:tube or "
                  "auto:timber: got '" +
                  std::string(text) + "'");
    }
    std::vector<Section> out;
    for (const std::string& n : names) {
        out.push_back(parseSection(n));
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Section& a, const Section& b) { return a.area < b.area; });
    return out;
}

Material parseMaterial(std::string_view text) {
    const std::string t(text);
    // Typical values, for a first check (state them to the user): structural steel (EMT is
    // mild steel; fu the least ANSI C80.3 allows EMT, 48 ksi), 6061-T6 aluminium, softwood
    // along the grain, rigid PVC. fu only for the metals, whose bolted ends EN 1993-1-8 checks.
    static const std::map<std::string, Material> presets{
        {"steel", {"steel", 200e9, 79.3e9, 250e6, 7850, 48000 * 6894.757}},
        {"aluminium", {"aluminium", 68.9e9, 26e9, 240e6, 2700, 260e6}},
        {"wood", {"wood", 11e9, 0.69e9, 20e6, 450, 0}},
        {"pvc", {"pvc", 3.0e9, 1.1e9, 45e6, 1400, 0}},
    };
    if (const auto it = presets.find(t); it != presets.end()) {
        return it->second;
    }
    if (t == "aluminum") {
        return presets.at("aluminium");
    }
    Material m{"custom", 0, 0, 0, 0, 0};
    std::map<std::string, double*> fields{
        {"E", &m.E}, {"G", &m.G}, {"fy", &m.fy}, {"density", &m.density}, {"fu", &m.fu}};
    std::map<std::string, bool> seen;
    for (std::string_view part : split(t, ',')) {
        const std::size_t eq = part.find('=');
        const std::string key(part.substr(0, eq));
        const auto f = fields.find(key);
        if (eq == std::string_view::npos || f == fields.end() || seen[key]) {
            throw bad("--material must be steel, aluminium, wood, pvc or "
                      "E=..,G=..,fy=..,density=..[,fu=..]: got '" +
                      t + "'");
        }
        seen[key] = true;
        const std::string_view value = part.substr(eq + 1);
        const auto q = key == "density" ? quantity(value, {{"kg/m3", 1.0}}, 1.0)
                                        : quantity(value, kPressures, 1.0);
        if (!q || !(*q > 0)) {
            throw bad("--material " + key + " must be a number > 0" +
                      (key == "density" ? " in kg/m3" : " in Pa, kPa, MPa or GPa") + ": got '" +
                      std::string(value) + "'");
        }
        *f->second = *q;
    }
    if (seen.size() - seen.count("fu") != 4) {
        throw bad("--material " + t + ": give all of E, G, fy and density");
    }
    return m;
}
double floorDiameter(const StructuralModel& m) {
    double d = 0;
    for (std::size_t i = 0; i < m.supports.size(); ++i) {
        for (std::size_t j = i + 1; j < m.supports.size(); ++j) {
            d = std::max(d, norm(m.nodes[m.supports[i]] - m.nodes[m.supports[j]]));
        }
    }
    return d;
}

double deflectionLimit(const StructuralModel& m, const AnalysisOptions& o) {
    return o.deflectionLimit > 0 ? o.deflectionLimit : floorDiameter(m) / 200;
}

StructuralModel structuralModel(const Dome& dome, const CutList& cl) {
    if (dome.groundHubs.empty()) {
        throw bad("a whole sphere has no support: give a --cut, so the dome stands on its "
                  "ground hubs");
    }
    const BuiltDome b = builtDome(dome, cl);
    const double metres = millimetresPer(cl.options.units) / 1000;
    StructuralModel m;
    for (const Vec3& q : b.mesh.positions) {
        m.nodes.push_back(metres * q);
    }
    m.members = b.edges;
    m.memberTypes = b.strutTypes;
    m.nodeTypes = b.hubTypes;
    for (std::size_t f = 0; f < b.mesh.faceCount(); ++f) {
        const auto c = b.mesh.face(f);
        m.panels.emplace_back(c.begin(), c.end());
    }
    for (std::uint32_t v : dome.groundHubs) {
        const auto it = std::lower_bound(dome.hubs.begin(), dome.hubs.end(), v);
        m.supports.push_back(static_cast<std::uint32_t>(it - dome.hubs.begin()));
    }
    m.doorNodes.assign(dome.hubs.size(), 0);
    if (!dome.doorHub.empty()) {
        for (std::size_t i = 0; i < dome.hubs.size(); ++i) {
            m.doorNodes[i] = dome.doorHub[dome.hubs[i]];
        }
    }
    std::sort(m.supports.begin(), m.supports.end());
    m.sphereRadius = dome.sphere.radius * metres;
    m.ground = INFINITY;
    for (std::uint32_t v : m.supports) {
        m.ground = std::min(m.ground, m.nodes[v].z);
    }
    m.springline = dome.cut ? dome.cut->baseHeight * metres : m.ground;
    if (dome.riser) {
        m.springline = m.ground + dome.riser->height * metres;
    }
    m.baseDiameter = floorDiameter(m);
    return m;
}
} // namespace geodome
