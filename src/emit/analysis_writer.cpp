#include "analysis_writer.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <string>

namespace geodome {
namespace {

using Json = nlohmann::ordered_json;

Json xyz(Vec3 v) {
    return Json::array({v.x, v.y, v.z});
}

// Per hub type: the largest axial force in a strut at a hub of that type (a socket's load).
std::map<std::string, double> hubSummary(const AnalysisView& v) {
    std::map<std::string, double> out;
    for (const std::string& t : v.model.nodeTypes) {
        out[t];
    }
    for (const CaseResult& c : v.cases) {
        for (std::size_t e = 0; e < c.forces.size() && c.use != CaseUse::Deflection; ++e) {
            for (std::uint32_t node : v.model.members[e]) {
                double& f = out[v.model.nodeTypes[node]];
                f = std::max(f, std::abs(c.forces[e]));
            }
        }
    }
    return out;
}

// Type names in cut-list order (A, B, ..., Z, AA; H1, H2, ..., H10).
template <class Map> std::vector<std::string> ordered(const Map& m) {
    std::vector<std::string> k;
    for (const auto& [name, value] : m) {
        k.push_back(name);
    }
    std::sort(k.begin(), k.end(), [](const std::string& a, const std::string& b) {
        return a.size() != b.size() ? a.size() < b.size() : a < b;
    });
    return k;
}

} // namespace

// Per strut type over the design cases: the largest tension and compression and utilization.
std::map<std::string, StrutTypeResult> strutTypeResults(const AnalysisView& v) {
    std::map<std::string, StrutTypeResult> out;
    for (const std::string& t : v.model.memberTypes) {
        out[t];
    }
    for (const CaseResult& c : v.cases) {
        for (std::size_t e = 0; e < c.forces.size() && c.use != CaseUse::Deflection; ++e) {
            StrutTypeResult& s = out[v.model.memberTypes[e]];
            s.tension = std::max(s.tension, c.forces[e]);
            s.compression = std::max(s.compression, -c.forces[e]);
            if (c.utilization[e] > s.utilization) {
                s.utilization = c.utilization[e];
                s.mode = c.modes[e];
            }
        }
    }
    return out;
}

namespace {

// Each anchor's support index in the model, in footing.csv's order (anchorPlan's numbers).
std::vector<std::pair<std::size_t, std::size_t>> anchorSupports(const AnalysisView& v) {
    std::vector<std::pair<std::size_t, std::size_t>> out; // anchor number, support index
    const Dome& dome = v.dome.dome;
    for (const Anchor& a : anchorPlan(dome, v.dome.cutList)) {
        const auto hub = static_cast<std::uint32_t>(
            std::lower_bound(dome.hubs.begin(), dome.hubs.end(), a.vertex) - dome.hubs.begin());
        const auto it = std::lower_bound(v.model.supports.begin(), v.model.supports.end(), hub);
        if (it != v.model.supports.end() && *it == hub) {
            out.push_back({a.number, static_cast<std::size_t>(it - v.model.supports.begin())});
        }
    }
    return out;
}

std::string kilonewtons(double n) {
    return fmt::format("{:.2f} kN", n / 1000);
}

} // namespace

AnchorDemand anchorDemand(const AnalysisView& v) {
    AnchorDemand d;
    for (const auto& [number, support] : anchorSupports(v)) {
        for (std::size_t c = 0; c < v.cases.size(); ++c) {
            if (v.cases[c].use == CaseUse::Deflection) {
                continue; // anchors are designed for the design loads
            }
            const Vec3 r = v.cases[c].reactions[support];
            if (-r.z > d.uplift) {
                d.uplift = -r.z;
                d.upliftAnchor = number;
                d.upliftCase = c;
            }
            if (std::hypot(r.x, r.y) > d.shear) {
                d.shear = std::hypot(r.x, r.y);
                d.shearAnchor = number;
                d.shearCase = c;
            }
        }
    }
    const std::string shear =
        fmt::format("{} sideways (anchor {}, case {})", kilonewtons(d.shear), d.shearAnchor,
                    v.cases.empty() ? "" : v.cases[d.shearCase].name);
    // No case with a load that pulls up (suction) cannot lift the dome: its zero uplift is
    // no finding, and is not said as one (issue 38).
    for (const CaseResult& c : v.cases) {
        for (const Vec3& f : c.loads) {
            d.upliftChecked = d.upliftChecked || f.z > 0;
        }
    }
    if (d.uplift > 0) {
        d.text =
            fmt::format("each anchor must hold {} up (anchor {}, case {}) and {}",
                        kilonewtons(d.uplift), d.upliftAnchor, v.cases[d.upliftCase].name, shear);
    } else if (d.upliftChecked) {
        d.text = "no anchor is pulled up in any case; each must hold " + shear;
    } else {
        d.text = "uplift not checked: no case pulls the dome up (self weight and snow press "
                 "down, wind= pushes the windward panels in); a wind case with suction checks it, "
                 "--load self+wind-a=V@AZ with --wind-cp (EN 1991-1-4 7.2.8); each anchor must "
                 "hold " +
                 shear;
    }
    return d;
}

std::string footingCsv(const AnalysisView& v) {
    const std::string base = footingCsv(v.dome);
    std::map<std::size_t, std::size_t> supportOf;
    for (const auto& [number, support] : anchorSupports(v)) {
        supportOf[number] = support;
    }
    // A case with no load that pulls up (suction) has not checked uplift: where it found
    // none, its up column is left empty, never a zero (issue 38), and the last column says so.
    std::vector<bool> pulls(v.cases.size(), false);
    bool anyPulls = false;
    for (std::size_t c = 0; c < v.cases.size(); ++c) {
        for (const Vec3& f : v.cases[c].loads) {
            pulls[c] = pulls[c] || f.z > 0;
        }
        anyPulls = anyPulls || pulls[c];
    }
    const bool outside = v.options.windCp && !windInRange(domeShape(v.model));
    const std::string checked =
        anyPulls ? outside ? "checked; with --wind-cp coefficients of the user's own for a dome "
                             "outside EN 1991-1-4 Figure 7.12's range"
                           : "checked"
                 : "not checked: no case pulls the dome up; a wind case with suction checks it "
                   "(--load self+wind-a=V@AZ with --wind-cp)";
    std::string out;
    std::size_t at = 0;
    bool header = true;
    while (at < base.size()) {
        const std::size_t eol = base.find('\n', at);
        const std::string line = base.substr(at, eol - at);
        at = eol + 1;
        out += line;
        if (header) {
            for (std::size_t c = 1; c <= v.cases.size(); ++c) {
                out += fmt::format(",up_N_{0},down_N_{0},shear_N_{0}", c);
            }
            out += ",most_up_N,most_down_N,most_shear_N,uplift\n";
            header = false;
            continue;
        }
        const std::size_t number = std::stoul(line.substr(0, line.find(',')));
        double up = 0, down = 0, shear = 0;
        for (std::size_t c = 0; c < v.cases.size(); ++c) {
            const Vec3 r = v.cases[c].reactions[supportOf.at(number)];
            const double u = std::max(0.0, -r.z), dn = std::max(0.0, r.z), s = std::hypot(r.x, r.y);
            const bool shown = pulls[c] || u >= 0.05; // a pull found is shown, checked or not
            out += (shown ? fmt::format(",{:.1f}", u) : std::string(",")) +
                   fmt::format(",{:.1f},{:.1f}", dn, s);
            if (v.cases[c].use != CaseUse::Deflection) {
                // The most, as the anchor's design: over the design cases, never over a
                // characteristic one that is there for deflection.
                up = std::max(up, u);
                down = std::max(down, dn);
                shear = std::max(shear, s);
            }
        }
        out += (anyPulls || up >= 0.05 ? fmt::format(",{:.1f}", up) : std::string(",")) +
               fmt::format(",{:.1f},{:.1f},{}\n", down, shear, checked);
    }
    return out;
}

std::string analysisReport(const AnalysisView& v) {
    const Section& sec = v.options.section;
    const Material& mat = v.options.material;
    const bool rigid = v.options.joints == Joints::Rigid;
    std::string s;
    s += fmt::format("analysis: {}, {} hubs, {} struts, {} supports (the ground hubs, held in x, "
                     "y and z{})\n",
                     rigid ? "space frame (rigid joints)" : "space truss (pinned joints)",
                     v.model.nodes.size(), v.model.members.size(), v.model.supports.size(),
                     rigid ? " and bolted against turning" : "");
    std::string dims;
    for (double d : sec.dims) {
        dims += fmt::format("{}{:.4g} mm", dims.empty() ? "" : " x ", d * 1000);
    }
    s += fmt::format("section {} ({} {}): A = {:.4g} mm^2, I = {:.4g} mm^4 (least), J = {:.4g} "
                     "mm^4\n",
                     sec.text, sec.shape, dims, sec.area * 1e6, sec.minI() * 1e12, sec.J * 1e12);
    if (!v.options.sizing.empty()) {
        s += "sized (--section auto): " + v.options.sizing + "\n";
    }
    s += fmt::format("material {}: E = {:.4g} GPa, G = {:.4g} GPa, fy = {:.4g} MPa, density {:.4g} "
                     "kg/m^3\n",
                     mat.name, mat.E / 1e9, mat.G / 1e9, mat.fy / 1e6, mat.density);
    if (!v.options.loadBasis.empty()) {
        s += "loads: " + v.options.loadBasis + "\n";
    }
    bool wind = false;
    for (const CaseResult& c : v.cases) {
        wind = wind || c.name.find("wind") != std::string::npos;
    }
    if (wind) {
        s += "wind: a simplified pressure model (Q on each windward panel, along its normal), "
             "not a building-code wind analysis\n";
    }
    for (const CaseResult& c : v.cases) {
        s += fmt::format("\ncase {}: loads sum to ({:.4g}, {:.4g}, {:.4g}) N; the reactions "
                         "balance them to {:.1e}{}\n",
                         caseTitle(c), c.loadSum.x, c.loadSum.y, c.loadSum.z, c.equilibrium,
                         c.buckling > 0 ? std::isfinite(c.buckling)
                                              ? fmt::format("; buckles at {:.4g} times", c.buckling)
                                              : "; nothing in compression to buckle it"
                                        : "");
    }
    const auto struts = strutTypeResults(v);
    s += fmt::format(
        "\nSTRUT TYPES (over the design cases; N, tension positive)\n{:<5}{:>14}{:>14}{:>"
        "13}  {}\n",
        "type", "tension", "compression", "utilization", "governs");
    for (const std::string& t : ordered(struts)) {
        const StrutTypeResult& x = struts.at(t);
        s += fmt::format("{:<5}{:>14.1f}{:>14.1f}{:>13.3f}  {}\n", t, x.tension, x.compression,
                         x.utilization, x.mode);
    }
    s += jointsText(v);
    const AnalysisSummary sum = summarize(v);
    s += fmt::format("\nlargest deflection {:.3f} mm at hub {}{}; the limit {:.3f} mm\n",
                     sum.deflection * 1000, sum.deflectionNode,
                     v.cases.size() > 1 ? " under " + v.cases[sum.deflectionCase].name : "",
                     sum.deflectionLimit * 1000);
    if (sum.weakestHub) {
        s += fmt::format("weakest hub {}: the frame holds it with {:.3g}% of the median hub's "
                         "stiffness (below {:.0f}% fails)\n",
                         sum.weakestHub->node, 100 * sum.weakestHub->ratio, 100 * kWeakHubRatio);
    }
    if (!v.model.supports.empty()) {
        s += "anchors: " + anchorDemand(v).text + "\n";
    }
    if (const std::string w = windText(v); !w.empty()) {
        s += "wind: " + w + "\n";
    }
    s += sum.verdict + "\n";
    return s;
}

std::string jointsText(const AnalysisView& v) {
    const JointCheck& j = v.joints;
    std::string s;
    if (!j.proofs.empty()) {
        s += fmt::format("\nHUB TYPES ({}: the largest design tension and compression in a strut "
                         "at the hub, and the proof load to pull-test one printed hub of the type "
                         "to, {:g} x the larger; N)\n{:<5}{:>12}{:>14}{:>12}\n",
                         j.kind, kPrintedFactor, "type", "tension", "compression", "proof");
        for (const ProofLoad& p : j.proofs) {
            s += fmt::format("{:<5}{:>12.1f}{:>14.1f}{:>12.1f}\n", p.hub, p.tension, p.compression,
                             p.proof);
        }
    } else {
        const auto hubs = hubSummary(v);
        s += "\nHUB TYPES (the largest strut force at a hub)\n";
        for (const std::string& t : ordered(hubs)) {
            s += fmt::format("{:<5}{:>14.1f} N\n", t, hubs.at(t));
        }
    }
    s += fmt::format("\nJOINTS ({}; each strut end where its hub holds it, over the design "
                     "cases; N)\n",
                     j.kind);
    if (!j.results.empty()) {
        s += fmt::format("{:<5}{:<7}{:<40}{:>12}{:>13}{:>13}\n", "hub", "strut", "mode", "force",
                         "resistance", "utilization");
    }
    std::vector<std::string> how;
    for (const JointResult& r : j.results) {
        s += fmt::format("{:<5}{:<7}{:<40}{:>12.1f}{:>13.1f}{:>13.3f}\n", r.hub, r.strut, r.mode,
                         r.tension ? r.force : -r.force, r.resistance, r.utilization);
        const std::string line = r.mode + ": " + r.inputs;
        if (std::find(how.begin(), how.end(), line) == how.end()) {
            how.push_back(line);
        }
    }
    for (const std::string& h : how) {
        s += "  " + h + "\n";
    }
    for (const std::string& n : j.notChecked) {
        s += "not checked: " + n + "\n";
    }
    return s;
}

Json jointsJson(const JointCheck& j, const std::vector<CaseResult>& cases) {
    Json results = Json::array(), proofs = Json::array();
    for (const JointResult& r : j.results) {
        results.push_back({{"hub", r.hub},
                           {"strut", r.strut},
                           {"mode", r.mode},
                           {"force", r.tension ? r.force : -r.force},
                           {"resistance", r.resistance},
                           {"utilization", r.utilization},
                           {"case", cases[r.caseIndex].name},
                           {"inputs", r.inputs}});
    }
    for (const ProofLoad& p : j.proofs) {
        proofs.push_back({{"hub", p.hub},
                          {"tension", p.tension},
                          {"compression", p.compression},
                          {"proof", p.proof}});
    }
    return {{"kind", j.kind},
            {"results", std::move(results)},
            {"proofLoads", std::move(proofs)},
            {"printedFactor", kPrintedFactor},
            {"notChecked", j.notChecked}};
}

std::string windText(const AnalysisView& v) {
    if (!v.options.windCp) {
        return "";
    }
    const DomeShape shape = domeShape(v.model);
    const auto [a, b, c] = *v.options.windCp;
    const double fd = shape.f / shape.d, hd = shape.h / shape.d;
    return fmt::format("EN 1991-1-4's dome procedure with cpe A {:g}, B {:g}, C {:g} (--wind-cp, "
                       "read at f/d = {:.3f}, h/d = {:.3f}), cpi {:g}, terrain z0 {:g} m{}",
                       a, b, c, fd, hd, v.options.windCpi, v.options.terrain.z0,
                       windInRange(shape) ? ""
                                          : "; this dome lies outside Figure 7.12's range (f/d "
                                            "up to 0.5, h/d up to 1): the coefficients are the "
                                            "user's own, for a shape the figure does not cover");
}

Json analysisJson(const AnalysisView& v) {
    const StructuralModel& m = v.model;
    const Section& sec = v.options.section;
    const Material& mat = v.options.material;
    Json j;
    j["schema"] = "geodome.analysis/1";
    j["units"] = {{"length", "m"}, {"force", "N"}, {"stress", "Pa"}, {"density", "kg/m3"}};
    j["joints"] = v.options.joints == Joints::Rigid ? "rigid" : "pinned";
    j["safety"] = v.options.safety;
    j["loadBasis"] = v.options.loadBasis;
    j["section"] = {{"name", sec.text}, {"shape", sec.shape}, {"dims", sec.dims},
                    {"area", sec.area}, {"I", sec.minI()},    {"Iy", sec.Iy},
                    {"Iz", sec.Iz},     {"J", sec.J}};
    j["material"] = {
        {"name", mat.name}, {"E", mat.E}, {"G", mat.G}, {"fy", mat.fy}, {"density", mat.density}};
    Json nodes = Json::array(), members = Json::array(), panels = Json::array();
    for (const Vec3& q : m.nodes) {
        nodes.push_back(xyz(q));
    }
    for (const auto& [a, b] : m.members) {
        members.push_back({a, b});
    }
    for (const auto& p : m.panels) {
        panels.push_back(p);
    }
    j["nodes"] = std::move(nodes);
    j["members"] = std::move(members);
    j["strutTypes"] = m.memberTypes;
    j["hubTypes"] = m.nodeTypes;
    j["panels"] = std::move(panels);
    j["supports"] = m.supports;
    Json cases = Json::array();
    for (const CaseResult& c : v.cases) {
        Json loads = Json::array(), disp = Json::array(), reactions = Json::array();
        for (const Vec3& f : c.loads) {
            loads.push_back(xyz(f));
        }
        for (const Vec3& u : c.displacements) {
            disp.push_back(xyz(u));
        }
        for (const Vec3& r : c.reactions) {
            reactions.push_back(xyz(r));
        }
        cases.push_back(
            {{"name", c.name},
             {"use", c.use == CaseUse::Both       ? "both"
                     : c.use == CaseUse::Strength ? "strength"
                                                  : "deflection"},
             {"basis", c.basis},
             {"loads", std::move(loads)},
             {"forces", c.forces},
             {"moments", c.moments},
             {"displacements", std::move(disp)},
             {"reactions", std::move(reactions)},
             {"utilization", c.utilization},
             {"governs", c.modes},
             {"loadSum", xyz(c.loadSum)},
             {"reactionSum", xyz(c.reactionSum)},
             {"equilibrium", c.equilibrium},
             {"buckling",
              c.buckling > 0 && std::isfinite(c.buckling) ? Json(c.buckling) : Json(nullptr)}});
    }
    j["cases"] = std::move(cases);
    Json st = Json::array(), ht = Json::array();
    const auto struts = strutTypeResults(v);
    for (const std::string& t : ordered(struts)) {
        const StrutTypeResult& x = struts.at(t);
        st.push_back({{"type", t},
                      {"maxTension", x.tension},
                      {"maxCompression", x.compression},
                      {"utilization", x.utilization},
                      {"governs", x.mode}});
    }
    const auto hubs = hubSummary(v);
    for (const std::string& t : ordered(hubs)) {
        ht.push_back({{"type", t}, {"maxStrutForce", hubs.at(t)}});
    }
    j["strutTypeSummary"] = std::move(st);
    j["hubTypeSummary"] = std::move(ht);
    j["jointChecks"] = jointsJson(v.joints, v.cases);
    const AnalysisSummary s = summarize(v);
    j["worst"] = {{"case", v.cases[s.worstCase].name},
                  {"member", s.worstMember},
                  {"hubs", m.members[s.worstMember]},
                  {"type", m.memberTypes[s.worstMember]},
                  {"utilization", s.worstUtilization},
                  {"governs", v.cases[s.worstCase].modes[s.worstMember]}};
    j["maxDisplacement"] = {{"case", v.cases[s.deflectionCase].name},
                            {"node", s.deflectionNode},
                            {"value", s.deflection}};
    j["deflectionLimit"] = s.deflectionLimit;
    j["requiredBuckling"] = v.options.requiredBuckling;
    if (v.options.windCp) {
        // The dome wind procedure's inputs: where the coefficients were read, and what.
        const DomeShape shape = domeShape(m);
        j["wind"] = {{"cp", *v.options.windCp},       {"cpi", v.options.windCpi},
                     {"z0", v.options.terrain.z0},    {"zmin", v.options.terrain.zmin},
                     {"fOverD", shape.f / shape.d},   {"hOverD", shape.h / shape.d},
                     {"inRange", windInRange(shape)}, {"text", windText(v)}};
    } else {
        j["wind"] = nullptr;
    }
    j["weakestHub"] = s.weakestHub ? Json{{"node", s.weakestHub->node},
                                          {"ratio", s.weakestHub->ratio},
                                          {"limit", kWeakHubRatio}}
                                   : Json(nullptr);
    j["sizing"] = v.options.sizing.empty() ? Json(nullptr) : Json(v.options.sizing);
    j["ok"] = s.ok;
    j["verdict"] = s.verdict;
    return j;
}

} // namespace geodome
