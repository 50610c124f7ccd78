// The verdict on a dome's analysis, and --section auto's sizing: the lightest section of a
// catalogue whose verdict passes.
#include "analysis.hpp"
#include "core/error.hpp"
#include "core/measure.hpp"
#include "detail/frame.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

namespace geodome {
namespace {

struct View {
    const StructuralModel& model;
    const AnalysisOptions& options;
    const std::vector<CaseResult>& cases;
    const std::vector<HubStiffness>& hubs;
};

// Past Figure 7.12's range, what the wind cases rest on: the user's own coefficients.
std::string windRange(const View& v, bool first) {
    if (!v.options.windCp) {
        return "";
    }
    const DomeShape shape = domeShape(v.model);
    if (windInRange(shape)) {
        return "";
    }
    return fmt::format("{}wind: this dome (f/d {:.3f}, h/d {:.3f}) lies outside EN 1991-1-4 "
                       "Figure 7.12's range (f/d up to 0.5, h/d up to 1), so the --wind-cp "
                       "coefficients are the user's own",
                       first ? "" : "; ", shape.f / shape.d, shape.h / shape.d);
}

} // namespace

std::string caseTitle(const CaseResult& c) {
    return c.basis.empty() ? c.name : c.name + " (" + c.basis + ")";
}

AnalysisSummary summarize(const StructuralModel& model, const AnalysisOptions& options,
                          const std::vector<CaseResult>& cases,
                          const std::vector<HubStiffness>& hubs, const JointCheck* joints) {
    const View v{model, options, cases, hubs};
    AnalysisSummary s;
    s.worstUtilization = -1;
    for (std::size_t c = 0; c < v.cases.size(); ++c) {
        const CaseResult& r = v.cases[c];
        // Strength under design loads, deflection under characteristic ones.
        for (std::size_t e = 0; e < r.utilization.size() && r.use != CaseUse::Deflection; ++e) {
            if (r.utilization[e] > s.worstUtilization) {
                s.worstUtilization = r.utilization[e];
                s.worstCase = c;
                s.worstMember = e;
            }
        }
        for (std::size_t n = 0; n < r.displacements.size() && r.use != CaseUse::Strength; ++n) {
            if (norm(r.displacements[n]) > s.deflection) {
                s.deflection = norm(r.displacements[n]);
                s.deflectionCase = c;
                s.deflectionNode = n;
            }
        }
    }
    const CaseResult& r = v.cases[s.worstCase];
    const auto [a, b] = v.model.members[s.worstMember];
    const bool several = v.cases.size() > 1;
    const std::string strength =
        fmt::format("worst utilization {:.2f} (strut {} at hubs {}-{}, {}{})", s.worstUtilization,
                    v.model.memberTypes[s.worstMember], a, b, r.modes[s.worstMember],
                    several ? ", under " + caseTitle(r) : "");
    s.floorDiameter = floorDiameter(v.model);
    s.deflectionLimit = deflectionLimit(v.model, v.options);
    const std::string limitWhy =
        v.options.deflectionLimit > 0
            ? "--deflection-limit"
            : fmt::format("the floor diameter {:.3f} m / 200", s.floorDiameter);
    const std::string deflection = fmt::format(
        "largest deflection {:.1f} mm at hub {}{}, {} {:.1f} mm ({})", s.deflection * 1000,
        s.deflectionNode, several ? " under " + caseTitle(v.cases[s.deflectionCase]) : "",
        s.deflection <= s.deflectionLimit ? "within" : "over the limit of",
        s.deflectionLimit * 1000, limitWhy);
    std::string weak;
    if (!hubs.empty()) {
        s.weakestHub = hubs.front();
        if (hubs.front().ratio < kWeakHubRatio) {
            const HubStiffness& h = hubs.front();
            const bool door = !v.model.doorNodes.empty() && v.model.doorNodes[h.node];
            weak = fmt::format(
                "the frame holds hub {} with {:.2g}% of the median hub's stiffness (under "
                "{:.0f}%): its struts are nearly coplanar and the frame is close to a mechanism "
                "there{}",
                h.node, 100 * h.ratio, 100 * kWeakHubRatio,
                door ? ": the door frame; brace the door (a strut across its head, or a lower "
                       "--door), or use --joints rigid with struts that take bending"
                     : "; brace it, or use --joints rigid with struts that take bending");
        }
    }
    std::string buckling;
    for (std::size_t c = 0; c < v.cases.size(); ++c) {
        if (v.cases[c].buckling > 0 && v.cases[c].buckling < s.buckling) {
            s.buckling = v.cases[c].buckling;
            s.bucklingCase = c;
        }
    }
    if (std::isfinite(s.buckling)) {
        buckling =
            fmt::format("global buckling factor {:.3g} ({} {:.3g}, the --buckling-factor){}",
                        s.buckling, s.buckling >= v.options.requiredBuckling ? "at least" : "under",
                        v.options.requiredBuckling,
                        several ? " under " + caseTitle(v.cases[s.bucklingCase]) : "");
    }
    std::vector<std::string> fails;
    if (s.worstUtilization > 1.0) {
        fails.push_back(strength);
    }
    if (!buckling.empty() && s.buckling < v.options.requiredBuckling) {
        fails.push_back(buckling);
    }
    if (s.deflection > s.deflectionLimit) {
        fails.push_back(deflection);
    }
    if (!weak.empty()) {
        fails.push_back(weak);
    }
    std::string joint, unchecked;
    if (joints) {
        const auto worst = std::max_element(joints->results.begin(), joints->results.end(),
                                            [](const JointResult& x, const JointResult& y) {
                                                return x.utilization < y.utilization;
                                            });
        if (worst != joints->results.end()) {
            s.worstJoint = static_cast<std::size_t>(worst - joints->results.begin());
            joint = fmt::format("{} joint {} at hub {}, strut {}: {:.2f} of {:.3g} kN ({}{})",
                                worst->utilization > 1 ? "a" : "worst", worst->mode, worst->hub,
                                worst->strut, worst->utilization, worst->resistance / 1000,
                                worst->tension ? "tension" : "compression",
                                several ? ", under " + caseTitle(v.cases[worst->caseIndex]) : "");
            if (worst->utilization > 1.0) {
                fails.push_back(joint);
            }
        }
        for (const std::string& n : joints->notChecked) {
            unchecked += (unchecked.empty() ? "not checked: " : "; ") + n;
        }
    }
    unchecked += windRange(v, unchecked.empty());
    s.ok = fails.empty();
    if (s.ok) {
        s.verdict =
            "OK: " + strength + "; " + deflection + (buckling.empty() ? "" : "; " + buckling) +
            (joint.empty() ? "" : "; " + joint) + (unchecked.empty() ? "" : "; " + unchecked);
    } else {
        s.verdict = "FAILS: ";
        for (std::size_t i = 0; i < fails.size(); ++i) {
            s.verdict += (i ? "; " : "") + fails[i];
        }
        s.verdict += unchecked.empty() ? "" : "; " + unchecked;
    }
    return s;
}

namespace {

// Every case on one factorization of the frame, buckling only where strength is checked
// (a characteristic case is for deflection), and the hubs' stiffness on the same.
void solveAll(Analysis& r, const CutList& cl, const std::vector<LoadCase>& cases) {
    const JointPlan plan = jointPlan(cl, r.options);
    const detail::Stiffness st = detail::stiffness(r.model, r.options);
    r.cases.clear();
    for (const LoadCase& c : cases) {
        CaseResult k =
            detail::solveLoads(r.model, r.options, st, c.name, caseLoads(r.model, r.options, c),
                               r.options.buckling && c.use != CaseUse::Deflection);
        k.use = c.use;
        k.basis = c.basis;
        k.duration = loadDuration(c);
        r.cases.push_back(std::move(k));
    }
    r.hubs = detail::hubStiffness(r.model, r.options, st);
    r.joints = checkJoints(plan, r.model, r.options, r.cases);
}

} // namespace

Analysis analyze(const Dome& dome, const CutList& cl, const AnalysisOptions& options,
                 const std::vector<LoadCase>& cases) {
    Analysis r{structuralModel(dome, cl), options, {}, {}, {}};
    if (options.candidates.empty()) {
        solveAll(r, cl, cases);
        return r;
    }
    // --section auto: the lightest section of the catalogue whose verdict passes every
    // case (strength, deflection and hub stiffness), and what failed the one before it.
    std::string lighter, name;
    for (const Section& s : options.candidates) {
        r.options.section = s;
        solveAll(r, cl, cases);
        const AnalysisSummary sum = summarize(r.model, r.options, r.cases, r.hubs, &r.joints);
        if (sum.ok) {
            r.options.sizing = fmt::format(
                "{}, the lightest of the {} sections tried ({} to {}) that passes every case; "
                "what governs it: {}{}",
                s.text, options.candidates.size(), options.candidates.front().text,
                options.candidates.back().text, sum.verdict.substr(4),
                lighter.empty() ? "" : "; the next lighter, " + name + ", " + lighter);
            return r;
        }
        lighter = sum.verdict;
        name = s.text;
    }
    throw Error(ErrorCode::InvalidInput, "--section auto: no section of the catalogue (" +
                                             options.candidates.front().text + " to " + name +
                                             ") passes; the heaviest " + lighter);
}

} // namespace geodome
