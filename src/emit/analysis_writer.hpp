// The structural analysis as a report for people, as JSON (schema geodome.analysis/1,
// schema/analysis.schema.json, SI units) and, in svg_writer.hpp, as a force map.
#pragma once

#include "analysis/analysis.hpp"
#include "cutlist_writer.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace geodome {

struct AnalysisView {
    const CutListView& dome;
    const StructuralModel& model;
    const AnalysisOptions& options;
    const std::vector<CaseResult>& cases;
    const std::vector<HubStiffness>& hubs; // hubStiffness(model, options), computed once
    const JointCheck& joints;
};

/// The verdict on the view's cases (analysis.hpp's summarize).
inline AnalysisSummary summarize(const AnalysisView& v) {
    return summarize(v.model, v.options, v.cases, v.hubs, &v.joints);
}

/// Per strut type, over the design cases: the largest tension and compression (N), and the
/// largest utilization with what governs it.
struct StrutTypeResult {
    double tension = 0, compression = 0, utilization = 0;
    std::string mode;
};
std::map<std::string, StrutTypeResult> strutTypeResults(const AnalysisView& v);

/// What the anchors must hold, over the design cases: the largest uplift (the frame pulling a
/// support up) and the largest shear (sideways), N, each with its anchor number (as
/// footing.csv numbers them) and case.
struct AnchorDemand {
    double uplift = 0, shear = 0;
    std::size_t upliftAnchor = 0, shearAnchor = 0, upliftCase = 0, shearCase = 0;
    bool upliftChecked = false; // some case pulls a node up: its uplift is a finding
    /// "each anchor must hold 1.9 kN up (anchor 4, case wind=...) and 1.6 kN sideways
    /// (anchor 9, case ...)", or "no anchor is pulled up; each must hold ..."
    std::string text;
};
AnchorDemand anchorDemand(const AnalysisView& v);

/// footing.csv with, per case k (the --load cases, then the --combine ones), each anchor's
/// reaction: up_N_k (what it must hold up against), down_N_k (what it bears), shear_N_k
/// (sideways), and over the design cases most_up_N, most_down_N, most_shear_N.
std::string footingCsv(const AnalysisView& v);

std::string analysisReport(const AnalysisView& v);
nlohmann::ordered_json analysisJson(const AnalysisView& v);

/// With --wind-cp: the dome wind procedure's inputs in a sentence (what the coefficients
/// are and the f/d, h/d they were read at); empty otherwise.
std::string windText(const AnalysisView& v);

/// The joints' check as a report's part: the hub types (printed: each one's proof load), and
/// each hub type, strut type and mode with its force, resistance and utilization, how each
/// resistance was worked out, and what was not checked.
std::string jointsText(const AnalysisView& v);
/// The same for analysis.json.
nlohmann::ordered_json jointsJson(const JointCheck& joints, const std::vector<CaseResult>& cases);

} // namespace geodome
