// The verdict on a dome's analysis, and --section auto's sizing: the lightest section of a
// catalogue whose verdict passes.
#include "analysis.hpp"
#include "core/error.hpp"
#include "core/measure.hpp"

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

} // namespace

AnalysisSummary summarize(const StructuralModel& model, const AnalysisOptions& options,
                          const std::vector<CaseResult>& cases,
                          const std::vector<HubStiffness>& hubs) {
    const View v{model, options, cases, hubs};
    AnalysisSummary s;
    s.worstUtilization = -1;
    for (std::size_t c = 0; c < v.cases.size(); ++c) {
        const CaseResult& r = v.cases[c];
        for (std::size_t e = 0; e < r.utilization.size(); ++e) {
            if (r.utilization[e] > s.worstUtilization) {
                s.worstUtilization = r.utilization[e];
                s.worstCase = c;
                s.worstMember = e;
            }
        }
        for (std::size_t n = 0; n < r.displacements.size(); ++n) {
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
                    several ? ", under " + r.name : "");
    s.floorDiameter = floorDiameter(v.model);
    s.deflectionLimit = deflectionLimit(v.model, v.options);
    const std::string limitWhy =
        v.options.deflectionLimit > 0
            ? "--deflection-limit"
            : fmt::format("the floor diameter {:.3f} m / 200", s.floorDiameter);
    const std::string deflection = fmt::format(
        "largest deflection {:.1f} mm at hub {}{}, {} {:.1f} mm ({})", s.deflection * 1000,
        s.deflectionNode, several ? " under " + v.cases[s.deflectionCase].name : "",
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
        buckling = fmt::format("global buckling factor {:.3g}{} ({} {:.3g}, the --buckling-factor)",
                               s.buckling, several ? " under " + v.cases[s.bucklingCase].name : "",
                               s.buckling >= v.options.requiredBuckling ? "at least" : "under",
                               v.options.requiredBuckling);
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
    s.ok = fails.empty();
    if (s.ok) {
        s.verdict =
            "OK: " + strength + "; " + deflection + (buckling.empty() ? "" : "; " + buckling);
    } else {
        s.verdict = "FAILS: ";
        for (std::size_t i = 0; i < fails.size(); ++i) {
            s.verdict += (i ? "; " : "") + fails[i];
        }
    }
    return s;
}

Analysis analyze(const Dome& dome, const CutList& cl, const AnalysisOptions& options,
                 const std::vector<LoadCase>& cases) {
    Analysis r{structuralModel(dome, cl), options, {}, {}};
    if (options.candidates.empty()) {
        for (const LoadCase& c : cases) {
            r.cases.push_back(solveCase(r.model, r.options, c));
        }
        r.hubs = hubStiffness(r.model, r.options);
        return r;
    }
    // --section auto: the lightest section of the catalogue whose verdict passes every
    // case (strength, deflection and hub stiffness), and what failed the one before it.
    std::string lighter, name;
    for (const Section& s : options.candidates) {
        r.options.section = s;
        r.cases.clear();
        for (const LoadCase& c : cases) {
            r.cases.push_back(solveCase(r.model, r.options, c));
        }
        r.hubs = hubStiffness(r.model, r.options);
        const AnalysisSummary sum = summarize(r.model, r.options, r.cases, r.hubs);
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
