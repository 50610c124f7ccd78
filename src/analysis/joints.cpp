// The joints: each strut end where its hub holds it. Bolted metal ends by EN 1993-1-8
// (Table 3.4: the bolt in shear, the flattened end in bearing and in net section), bolts in
// timber by EN 1995-1-1 8.2 (Johansen's modes for the plates and the strut), and printed
// hubs by a proof load, a tested capacity checking them when one is given.
#include "analysis.hpp"
#include "core/error.hpp"
#include "detail/quantity.hpp"
#include "fab/bolts.hpp"
#include "fab/hubs/flat_plate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <string>
#include <vector>

namespace geodome {
using detail::kPi;
namespace {

struct BoltGrade {
    const char* name;
    double fub, alphaV; // MPa; EN 1993-1-8 Table 3.4's alpha_v for a shear plane in the thread
};
constexpr BoltGrade kGrades[] = {
    {"4.6", 400, 0.6}, {"5.6", 500, 0.6}, {"8.8", 800, 0.6}, {"10.9", 1000, 0.5}};

// Characteristic densities, kg/m3: softwood plywood, and strength class C24 (EN 338).
constexpr double kPlywoodDensity = 410, kTimberDensity = 350;

BoltGrade boltGrade(const std::string& name) {
    for (const BoltGrade& g : kGrades) {
        if (name == g.name) {
            return g;
        }
    }
    throw Error(ErrorCode::InvalidInput,
                "--bolt-grade must be 4.6, 5.6, 8.8 or 10.9 (ISO 898-1): got '" + name + "'");
}

std::string kn(double n) {
    return fmt::format("{:.3g} kN", n / 1000);
}

// What the joints are made of, in mm and MPa: the bolt and its hole, the strut's metal.
struct Bolted {
    Metric bolt;
    BoltGrade grade;
    double hole = 0;
};

// The bolt in shear, EN 1993-1-8 Table 3.4: n alpha_v fub As / gamma_M2, both ways.
JointMode boltShear(const Bolted& b, int planes) {
    JointMode m;
    m.mode = "bolt shear";
    m.tension = m.compression =
        planes * b.grade.alphaV * b.grade.fub * b.bolt.stressArea / kGammaM2;
    m.inputs =
        fmt::format("M{} {} in {} shear plane{}: {} x {:g} x {:g} MPa x As {:g} mm2 / {:g}",
                    b.bolt.size, b.grade.name, planes == 1 ? "one" : "two", planes == 1 ? "" : "s",
                    planes, b.grade.alphaV, b.grade.fub, b.bolt.stressArea, kGammaM2);
    return m;
}

// A steel part bearing on the bolt, EN 1993-1-8 Table 3.4: k1 alpha_b fu d t / gamma_M2,
// with alpha_b = min(e1 / 3 d0, fub / fu, 1) toward an end e1 away (tension), and min(fub /
// fu, 1) toward the strut's body (compression, no end there); k1 = min(2.8 e2 / d0 - 1.7,
// 2.5) for an edge e2 away across the load (a tube's wall, with none: 2.5).
JointMode bearing(const Bolted& b, const std::string& part, double fu, double t, double e1,
                  double e2, bool compression) {
    JointMode m;
    m.mode = "bearing, " + part;
    const double k1 = e2 > 0 ? std::max(0.0, std::min(2.8 * e2 / b.hole - 1.7, 2.5)) : 2.5;
    const double alphaT = std::min({e1 / (3 * b.hole), b.grade.fub / fu, 1.0});
    const double alphaC = std::min(b.grade.fub / fu, 1.0);
    m.tension = k1 * alphaT * fu * b.bolt.size * t / kGammaM2;
    if (compression) {
        m.compression = k1 * alphaC * fu * b.bolt.size * t / kGammaM2;
    }
    m.inputs = fmt::format("k1 {:.3g} (e2 {:.1f} mm), alpha_b {:.3g} (e1 {:.1f} mm, d0 {:g} mm), "
                           "fu {:.0f} MPa, d {} mm, t {:.3g} mm, / {:g}",
                           k1, e2, alphaT, e1, b.hole, fu, b.bolt.size, t, kGammaM2);
    return m;
}

// A flattened end's net section in tension: 0.9 (w - d0) t fu / gamma_M2.
JointMode netSection(const Bolted& b, double fu, double width, double t) {
    JointMode m;
    m.mode = "net section, flattened end";
    m.tension = 0.9 * std::max(0.0, width - b.hole) * t * fu / kGammaM2;
    m.inputs = fmt::format("0.9 x ({:.1f} - {:g}) mm x {:.3g} mm x {:.0f} MPa / {:g}", width,
                           b.hole, t, fu, kGammaM2);
    return m;
}

// A bolt's yield moment, EN 1995-1-1 (8.30): 0.3 fu,k d^2.6, N mm.
double yieldMoment(const Bolted& b) {
    return 0.3 * b.grade.fub * std::pow(b.bolt.size, 2.6);
}

// A timber joint's capacity: its least Johansen mode per shear plane, two planes, over
// gamma_M (kmod applied by the caller for the case's duration).
template <std::size_t N>
JointMode leastMode(const std::pair<const char*, double> (&modes)[N], const char* what) {
    const auto* least =
        std::min_element(std::begin(modes), std::end(modes),
                         [](const auto& x, const auto& y) { return x.second < y.second; });
    JointMode m;
    m.timber = true;
    m.mode = fmt::format("{}, mode {}", what, least->first);
    m.tension = m.compression = 2 * least->second / kGammaTimberJoint;
    return m;
}

// A bolt through two plywood plates and a timber strut between them, in double shear: EN
// 1995-1-1 (8.7), modes g, h, j and k per shear plane, the rope effect left out; the plates'
// embedment (8.36) 0.11 (1 - 0.01 d) rho_k, the strut's along its grain (8.32) 0.082 (1 -
// 0.01 d) rho_k.
JointMode timberBolt(const Bolted& b, double t1, double t2) {
    const double d = b.bolt.size, my = yieldMoment(b);
    const double fh1 = 0.11 * (1 - 0.01 * d) * kPlywoodDensity;
    const double fh2 = 0.082 * (1 - 0.01 * d) * kTimberDensity;
    const double beta = fh2 / fh1;
    const std::pair<const char*, double> modes[] = {
        {"g", fh1 * t1 * d},
        {"h", 0.5 * fh2 * t2 * d},
        {"j",
         1.05 * fh1 * t1 * d / (2 + beta) *
             (std::sqrt(2 * beta * (1 + beta) + 4 * beta * (2 + beta) * my / (fh1 * d * t1 * t1)) -
              beta)},
        {"k", 1.15 * std::sqrt(2 * beta / (1 + beta)) * std::sqrt(2 * my * fh1 * d)}};
    JointMode m = leastMode(modes, "bolt in timber");
    m.inputs = fmt::format(
        "EN 1995-1-1 (8.7), M{} {} in two shear planes: plates t1 {:g} mm (plywood, rho_k "
        "{:g}, fh {:.3g} MPa), strut t2 {:.3g} mm (C24, rho_k {:g}, fh,0 {:.3g} MPa), My {:.4g} "
        "N mm; modes g {:.0f}, h {:.0f}, j {:.0f}, k {:.0f} N a plane; x 2 x kmod / {:g}; the "
        "screws not counted",
        b.bolt.size, b.grade.name, t1, kPlywoodDensity, fh1, t2, kTimberDensity, fh2, my,
        modes[0].second, modes[1].second, modes[2].second, modes[3].second, kGammaTimberJoint);
    return m;
}

// A flattened metal end between two plywood plates, in double shear: EN 1995-1-1 (8.11), a
// steel plate as the middle member, modes f, g and h per shear plane.
JointMode plywoodOnSteel(const Bolted& b, double t1) {
    const double d = b.bolt.size, my = yieldMoment(b);
    const double fh1 = 0.11 * (1 - 0.01 * d) * kPlywoodDensity;
    const std::pair<const char*, double> modes[] = {
        {"f", fh1 * t1 * d},
        {"g", fh1 * t1 * d * (std::sqrt(2 + 4 * my / (fh1 * d * t1 * t1)) - 1)},
        {"h", 2.3 * std::sqrt(my * fh1 * d)}};
    JointMode m = leastMode(modes, "bolt in the plywood plates");
    m.inputs = fmt::format("EN 1995-1-1 (8.11), M{} {} in two shear planes: plates t1 {:g} mm "
                           "(plywood, rho_k {:g}, fh {:.3g} MPa), My {:.4g} N mm; modes f {:.0f}, "
                           "g {:.0f}, h {:.0f} N a plane; x 2 x kmod / {:g}",
                           b.bolt.size, b.grade.name, t1, kPlywoodDensity, fh1, my, modes[0].second,
                           modes[1].second, modes[2].second, kGammaTimberJoint);
    return m;
}

// The strut's tube, mm: its outer diameter and wall (0: not known).
std::pair<double, double> strutTube(const CutList& cl, const AnalysisOptions& o) {
    const double mm = millimetresPer(cl.options.units);
    if (o.section.shape == "tube" && o.section.dims.size() == 2) {
        return {o.section.dims[0] * 1000, o.section.dims[1] * 1000};
    }
    return {cl.options.strutDiameter * mm, cl.options.strutWall * mm};
}

} // namespace

void checkBoltGrade(const std::string& grade) {
    boltGrade(grade);
}

double kmod(int serviceClass, LoadDuration d) {
    static constexpr double dry[] = {0.6, 0.7, 0.8, 0.9, 1.1}, wet[] = {0.5, 0.55, 0.65, 0.7, 0.9};
    const auto i = static_cast<std::size_t>(d);
    return serviceClass == 3 ? wet[i] : dry[i];
}

LoadDuration loadDuration(const LoadCase& c) {
    LoadDuration d = LoadDuration::Permanent;
    for (const LoadPart& p : c.parts) {
        if (p.factor == 0) {
            continue;
        }
        const LoadDuration q = p.kind == LoadPart::Self ? LoadDuration::Permanent
                               : p.kind == LoadPart::Wind || p.kind == LoadPart::DomeWindA ||
                                       p.kind == LoadPart::DomeWindB
                                   ? LoadDuration::Instantaneous
                                   : LoadDuration::Short;
        d = std::max(d, q);
    }
    return d;
}

JointPlan jointPlan(const CutList& cl, const AnalysisOptions& o) {
    const BoltGrade grade = boltGrade(o.jointOptions.boltGrade);
    const FabricationOptions& f = cl.options;
    const double mm = millimetresPer(f.units);
    JointPlan plan;
    if (!f.frame || cl.hubs.empty()) {
        plan.kind = "no hubs";
        plan.notChecked.push_back("the joints: no hub is made for these struts");
        return plan;
    }
    const bool insert = f.insertBore > 0;
    const bool socket = f.socketDepth > 0 && !insert, flat = f.flatPlates.has_value(),
               timber = flat && f.flatPlates->timber;
    const bool plate = !socket && !insert && !flat && f.boltCircle > 0;
    plan.printed = socket || plate || insert;
    plan.kind = insert   ? "printed inserts, a prong inside each tube strut"
                : socket ? "printed sockets"
                : plate  ? "printed plates, each strut's flattened end bolted to one"
                : timber ? "timber struts bolted between two plywood plates"
                         : "flattened tube ends bolted between two plywood plates";
    const auto [outer, wall] = strutTube(cl, o);
    const double fu = o.material.fu / 1e6;
    std::optional<Bolted> bolted;
    const double hole = (flat ? f.flatPlates->boltHole : f.boltHole) * mm;
    if (hole > 0) {
        if (const std::optional<Metric> m = boltFor(hole)) {
            bolted = Bolted{*m, grade, hole};
        } else {
            plan.notChecked.push_back(
                fmt::format("the bolts: no metric bolt passes a {:g} mm hole", hole));
        }
    }
    const bool metalEnd = !timber && !socket && bolted;
    if (metalEnd && !(fu > 0)) {
        plan.notChecked.push_back("the flattened ends in bearing and net section: the --material "
                                  "has no fu (EN 1993-1-8 is for metal; give fu= for one)");
    }
    if (metalEnd && fu > 0 && !(wall > 0)) {
        plan.notChecked.push_back("the flattened ends in bearing and net section: the tube's "
                                  "wall is not known (give --strut-wall, or a tube --section)");
    }
    if (socket && bolted && !(wall > 0 && fu > 0)) {
        plan.notChecked.push_back("the strut's walls on the socket's bolt: the tube's wall or fu "
                                  "is not known");
    }
    std::map<std::string, double> seat; // timber: per hub type, the strut between the plates
    if (timber) {
        for (const FlatPlate& p : flatPlates(cl)) {
            seat[cl.hubs[p.hub].name] = p.seatThickness * mm;
        }
    }
    std::map<std::string, const StrutType*> strutOf;
    for (const StrutType& t : cl.struts) {
        strutOf[t.name] = &t;
    }
    for (const HubType& h : cl.hubs) {
        std::vector<std::string> seen;
        for (const HubStrut& s : h.struts) {
            const StrutType& t = cl.struts[s.strutType];
            if (std::find(seen.begin(), seen.end(), t.name) != seen.end()) {
                continue;
            }
            seen.push_back(t.name);
            std::vector<JointMode> modes;
            if (bolted && socket) {
                // The bolt across the socket holds the strut in: two shear planes, and the
                // strut's two walls bear on it toward the strut's end, half the depth away.
                JointMode shear = boltShear(*bolted, 2);
                shear.compression = INFINITY; // pushed in, the strut bears on the socket
                modes.push_back(shear);
                if (wall > 0 && fu > 0) {
                    modes.push_back(bearing(*bolted, "the strut's walls", fu, 2 * wall,
                                            f.socketDepth * mm / 2, 0, false));
                    modes.back().compression = INFINITY;
                }
            } else if (bolted) {
                modes.push_back(boltShear(*bolted, flat ? 2 : 1));
                const double e1 = t.plateEnd ? t.plateEnd->holeFromEnd * mm : 0;
                if (timber) {
                    modes.push_back(
                        timberBolt(*bolted, f.flatPlates->thickness * mm, seat[h.name]));
                } else if (fu > 0 && wall > 0) {
                    const double width = kPi * outer / 2;
                    modes.push_back(
                        bearing(*bolted, "flattened end", fu, 2 * wall, e1, width / 2, true));
                    modes.push_back(netSection(*bolted, fu, width, 2 * wall));
                }
                if (flat && !timber) {
                    modes.push_back(plywoodOnSteel(*bolted, f.flatPlates->thickness * mm));
                }
            }
            if (plan.printed && o.jointOptions.hubCapacity) {
                JointMode m;
                m.mode = insert ? "printed insert" : socket ? "printed socket" : "printed plate";
                m.tension = m.compression = *o.jointOptions.hubCapacity / kPrintedFactor;
                m.inputs = fmt::format("--hub-capacity {} / {:g} (printed plastic)",
                                       kn(*o.jointOptions.hubCapacity), kPrintedFactor);
                modes.push_back(m);
            }
            plan.ends.push_back({{h.name, t.name}, std::move(modes)});
        }
    }
    if (plan.printed && !o.jointOptions.hubCapacity) {
        plan.notChecked.push_back(fmt::format(
            "the printed {}: pull-test one printed hub of each type to its proof load (the "
            "joints table), or give the tested capacity as --hub-capacity",
            insert   ? "inserts"
            : socket ? "sockets"
                     : "plates"));
    }
    return plan;
}

JointCheck checkJoints(const JointPlan& plan, const StructuralModel& m, const AnalysisOptions& o,
                       const std::vector<CaseResult>& cases) {
    JointCheck out;
    out.kind = plan.kind;
    out.notChecked = plan.notChecked;
    // Type names as small numbers, so that each strut end finds its modes at once.
    std::map<std::string, std::size_t> hubIndex, strutIndex;
    for (const std::string& t : m.nodeTypes) {
        hubIndex.emplace(t, hubIndex.size());
    }
    for (const std::string& t : m.memberTypes) {
        strutIndex.emplace(t, strutIndex.size());
    }
    std::vector<std::ptrdiff_t> planAt(hubIndex.size() * strutIndex.size(), -1);
    for (std::size_t i = 0; i < plan.ends.size(); ++i) {
        const auto& [key, modes] = plan.ends[i];
        const auto h = hubIndex.find(key.first);
        const auto s = strutIndex.find(key.second);
        if (h != hubIndex.end() && s != strutIndex.end()) {
            planAt[h->second * strutIndex.size() + s->second] = static_cast<std::ptrdiff_t>(i);
        }
    }
    std::vector<std::size_t> nodeHub(m.nodes.size()), memberStrut(m.members.size());
    for (std::size_t v = 0; v < m.nodes.size(); ++v) {
        nodeHub[v] = hubIndex.at(m.nodeTypes[v]);
    }
    for (std::size_t e = 0; e < m.members.size(); ++e) {
        memberStrut[e] = strutIndex.at(m.memberTypes[e]);
    }
    std::map<std::pair<std::size_t, std::size_t>, JointResult> worst; // (plan end, mode)
    std::vector<ProofLoad> proof(hubIndex.size());
    std::vector<bool> proofSeen(hubIndex.size(), false);
    for (std::size_t c = 0; c < cases.size(); ++c) {
        const CaseResult& r = cases[c];
        if (r.use == CaseUse::Deflection) {
            continue;
        }
        const double k = kmod(o.jointOptions.serviceClass, r.duration);
        for (std::size_t e = 0; e < m.members.size(); ++e) {
            const double n = r.forces[e];
            for (std::uint32_t node : m.members[e]) {
                const std::size_t h = nodeHub[node];
                ProofLoad& p = proof[h];
                proofSeen[h] = true;
                p.tension = std::max(p.tension, n);
                p.compression = std::max(p.compression, -n);
                const std::ptrdiff_t at = planAt[h * strutIndex.size() + memberStrut[e]];
                if (at < 0) {
                    continue;
                }
                const auto& [key, modes] = plan.ends[static_cast<std::size_t>(at)];
                for (std::size_t i = 0; i < modes.size(); ++i) {
                    const JointMode& md = modes[i];
                    const double rd = (n >= 0 ? md.tension : md.compression) * (md.timber ? k : 1);
                    const double u = std::isfinite(rd) ? (rd > 0 ? std::abs(n) / rd : INFINITY) : 0;
                    JointResult& w = worst[{static_cast<std::size_t>(at), i}];
                    if (w.mode.empty() || u * o.safety > w.utilization) {
                        w = {key.first,    key.second, md.mode,
                             std::abs(n),  n >= 0,     std::isfinite(rd) ? rd : 0,
                             u * o.safety, c,          md.inputs};
                    }
                }
            }
        }
    }
    for (auto& [key, r] : worst) {
        if (r.resistance > 0 || r.utilization > 0) {
            out.results.push_back(std::move(r));
        }
    }
    // In the cut list's order of names (H2 before H10), each end's modes as the plan has them.
    const auto before = [](const std::string& a, const std::string& b) {
        return a.size() != b.size() ? a.size() < b.size() : a < b;
    };
    std::stable_sort(out.results.begin(), out.results.end(),
                     [&](const JointResult& a, const JointResult& b) {
                         if (a.hub != b.hub) {
                             return before(a.hub, b.hub);
                         }
                         return a.strut != b.strut && before(a.strut, b.strut);
                     });
    if (plan.printed) {
        std::vector<std::string> names(hubIndex.size());
        for (const auto& [name, i] : hubIndex) {
            names[i] = name;
        }
        for (std::size_t i = 0; i < proof.size(); ++i) {
            if (proofSeen[i]) {
                proof[i].hub = names[i];
                proof[i].proof =
                    kPrintedFactor * std::max(proof[i].tension, proof[i].compression) * o.safety;
                out.proofs.push_back(proof[i]);
            }
        }
        std::stable_sort(
            out.proofs.begin(), out.proofs.end(),
            [&](const ProofLoad& a, const ProofLoad& b) { return before(a.hub, b.hub); });
    }
    return out;
}

} // namespace geodome
