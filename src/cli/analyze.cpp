// geodome analyze: will the dome as built stand under its loads?
#include "args.hpp"
#include "emit/analysis_writer.hpp"
#include "emit/svg_writer.hpp"
#include "folder.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <memory>

namespace geodome::cli {

void AnalysisArgs::addTo(CLI::App* cmd, bool required) {
    auto* s =
        cmd->add_option("--section", section,
                        "strut section: tube:OD,WALL, rod:D, rect:W,H (bare numbers in mm), "
                        "emt-1/2, emt-3/4, emt-1, 2x2, 2x3, 2x4, or auto, auto:emt, "
                        "auto:tube, auto:timber (the lightest that passes)")
            ->option_text("emt-1/2|emt-3/"
                          "4|emt-1|2x2|2x3|2x4|tube:OD,WALL|rod:D|rect:W,H|auto[:emt|tube|timber]");
    auto* m = cmd->add_option("--material", material,
                              "steel, aluminium, wood, pvc, or E=..,G=..,fy=..,density=..")
                  ->option_text("steel|aluminium|wood|pvc|E=..,G=..,fy=..,density=..");
    auto* l = cmd->add_option("--load", loads,
                              "a load case, parts joined by +: self, snow=SK (EN 1991-1-3), "
                              "snow-half=SK@AZ, snow-uniform=P, wind=Q@AZ (pressure on the "
                              "windward panels), wind-a=V@AZ and wind-b=V@AZ (EN 1991-1-4's "
                              "dome procedure, Cases A and B, with --wind-cp; V a wind speed vb "
                              "or the pressure qp), point=F (repeat for more cases)");
    auto* c = cmd->add_option("--combine", combinations,
                              "a combination: a case whose parts have factors, as "
                              "1.35*self+1.5*snow=1kPa (repeatable)");
    if (required) {
        s->required();
        m->required();
    }
    l->needs(s);
    c->needs(s);
    cmd->add_option("--deflection-limit", deflectionLimit,
                    "the largest deflection that passes (default: the floor diameter / 200)");
    cmd->add_option("--snow-exposure", snowExposure, "EN 1991-1-3's exposure coefficient Ce")
        ->capture_default_str();
    cmd->add_option("--snow-thermal", snowThermal, "EN 1991-1-3's thermal coefficient Ct")
        ->capture_default_str();
    cmd->add_option("--buckling-factor", bucklingFactor,
                    "the linear (global) buckling factor each case must reach")
        ->capture_default_str();
    cmd->add_option("--panel-weight", panelWeight,
                    "the cladding's weight per area, kg/m2, carried with self")
        ->capture_default_str();
    cmd->add_option("--wind-cp", windCp,
                    "wind-a and wind-b: the external coefficients cpe,10 at A (windward "
                    "springline), B (crown) and C (leeward springline), read from EN 1991-1-4 "
                    "Figure 7.12 at the dome's f/d and h/d (a wind case without them names "
                    "both)")
        ->option_text("A,B,C");
    cmd->add_option("--wind-cpi", windCpi,
                    "the internal pressure coefficient cpi (EN 1991-1-4 7.2.9: +0.2 and -0.3 "
                    "when the openings are not known)")
        ->capture_default_str();
    cmd->add_option("--terrain", terrain,
                    "EN 1991-1-4 terrain category for qp from a wind speed: 0 (sea), I, II, "
                    "III or IV (Table 4.1)")
        ->option_text("0|I|II|III|IV")
        ->capture_default_str();
    cmd->add_option("--joints", joints,
                    "pinned (a space truss, the default) or rigid (a space frame of beams)")
        ->option_text("pinned|rigid")
        ->capture_default_str();
    cmd->add_option("--safety", safety, "factor the utilizations are multiplied by")
        ->capture_default_str();
}

AnalysisOptions AnalysisArgs::options() const {
    if (section.empty() || material.empty()) {
        throw Error(ErrorCode::InvalidInput, "--load needs a --section and a --material");
    }
    AnalysisOptions o;
    if (section.rfind("auto", 0) == 0) {
        // Plain auto sizes in the material's own kind of stock: boards for wood.
        o.candidates =
            sectionCatalogue(section == "auto" && material == "wood" ? "auto:timber" : section);
        o.section = o.candidates.front();
    } else {
        o.section = parseSection(section);
    }
    o.material = parseMaterial(material);
    if (joints != "pinned" && joints != "rigid") {
        throw Error(ErrorCode::InvalidInput,
                    "--joints must be pinned or rigid: got '" + joints + "'");
    }
    o.joints = joints == "rigid" ? Joints::Rigid : Joints::Pinned;
    double f = 0;
    const auto* end = safety.data() + safety.size();
    const auto [ptr, ec] = std::from_chars(safety.data(), end, f);
    if (ec != std::errc() || ptr != end || !(f >= 1) || !std::isfinite(f)) {
        throw Error(ErrorCode::InvalidInput,
                    "--safety must be a number >= 1: got '" + safety + "'");
    }
    o.safety = f;
    auto factor = [](const std::string& text, const char* what, double low, double high) {
        double x = 0;
        const auto* e = text.data() + text.size();
        const auto [p, err] = std::from_chars(text.data(), e, x);
        if (err != std::errc() || p != e || !(x >= low && x <= high)) {
            throw Error(ErrorCode::InvalidInput, fmt::format("{} must be a number from {} to {}: "
                                                             "got '{}'",
                                                             what, low, high, text));
        }
        return x;
    };
    o.snowExposure = factor(snowExposure, "--snow-exposure", 0.1, 5);
    o.snowThermal = factor(snowThermal, "--snow-thermal", 0.1, 5);
    o.panelWeight = factor(panelWeight, "--panel-weight (kg/m2)", 0, 1000);
    o.requiredBuckling = factor(bucklingFactor, "--buckling-factor", 1, 100);
    if (!windCp.empty()) {
        std::array<double, 3> abc{};
        std::size_t from = 0, i = 0;
        for (; i < 3; ++i) {
            const std::size_t comma = windCp.find(',', from);
            const std::string part = windCp.substr(from, comma - from);
            abc[i] = factor(part, "each of --wind-cp A,B,C", -3, 3);
            if (comma == std::string::npos) {
                break;
            }
            from = comma + 1;
        }
        if (i != 2 || windCp.find(',', from) != std::string::npos) {
            throw Error(ErrorCode::InvalidInput,
                        "--wind-cp takes three coefficients, A,B,C, like 0.8,-1.2,-0.4: got '" +
                            windCp + "'");
        }
        o.windCp = abc;
    }
    o.windCpi = factor(windCpi, "--wind-cpi", -1, 1);
    {
        const char* names[] = {"0", "I", "II", "III", "IV"};
        int category = -1;
        for (int k = 0; k < 5; ++k) {
            std::string upper = terrain;
            for (char& ch : upper) {
                ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
            }
            if (upper == names[k] || terrain == std::to_string(k)) {
                category = k;
            }
        }
        if (category < 0) {
            throw Error(ErrorCode::InvalidInput,
                        "--terrain must be 0, I, II, III or IV (EN 1991-1-4 Table 4.1): got '" +
                            terrain + "'");
        }
        o.terrain = terrainCategory(category);
    }
    if (!deflectionLimit.empty()) {
        const double l = std::isdigit(static_cast<unsigned char>(deflectionLimit.back()))
                             ? -1
                             : parseLength(deflectionLimit, Unit::Metre, "--deflection-limit");
        if (!(l > 0) || l > 100) {
            throw Error(ErrorCode::InvalidInput,
                        "--deflection-limit must be a length > 0 with its unit, like 25mm: got '" +
                            deflectionLimit + "'");
        }
        o.deflectionLimit = l;
    }
    return o;
}

std::optional<double> tubeWall(const std::string& section) {
    if (section.empty() || section.rfind("auto", 0) == 0) {
        return std::nullopt;
    }
    const Section s = parseSection(section);
    return s.shape == "tube" && s.dims.size() == 2 ? std::optional<double>(s.dims[1])
                                                   : std::nullopt;
}

std::string readPrices(const std::string& file) {
    return readInputFile(file, kMaxPricesFile, "--prices");
}

std::vector<LoadCase> AnalysisArgs::cases() const {
    std::vector<LoadCase> out;
    for (const std::string& l : loads) {
        out.push_back(parseLoadCase(l));
    }
    for (const std::string& l : combinations) {
        out.push_back(parseLoadCase(l));
    }
    if (out.empty()) {
        throw Error(ErrorCode::InvalidInput, "give a --load or a --combine to analyze");
    }
    return out;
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
    const CutListView view{dome, cl, cl.options.units};
    std::string lighter, name;
    for (const Section& s : options.candidates) {
        r.options.section = s;
        r.cases.clear();
        for (const LoadCase& c : cases) {
            r.cases.push_back(solveCase(r.model, r.options, c));
        }
        r.hubs = hubStiffness(r.model, r.options);
        const AnalysisSummary sum = summarize({view, r.model, r.options, r.cases, r.hubs});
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

namespace {

struct AnalyzeArgs {
    PolyhedronArgs poly;
    FabricationArgs fab;
    AnalysisArgs analysis;
    std::string json, svg, sheet;
};

void runAnalyze(const AnalyzeArgs& a) {
    const Unit units = a.fab.outputUnits(a.poly);
    // Read every option before the work, so a typo costs no time.
    const AnalysisOptions options = a.analysis.options();
    const std::vector<LoadCase> cases = a.analysis.cases();
    const auto [sw, sh] = parseSheet(a.sheet.empty() ? "600x400" : a.sheet, units);
    const Polyhedron p = a.poly.build(units, kMaxAnalysisTriangulationNumber);
    const Dome dome = makeDome(p, a.fab.dome(units));
    const CutList cl = makeCutList(dome, a.fab.fabrication(units, dome));
    const Analysis r = analyze(dome, cl, options, cases);
    const CutListView dv{dome, cl, units};
    const AnalysisView view{dv, r.model, r.options, r.cases, r.hubs};
    // Both files are made before either is written.
    const std::string json = a.json.empty() ? "" : analysisJson(view).dump(2) + "\n";
    SheetOptions sheet;
    sheet.width = sw;
    sheet.height = sh;
    sheet.units = units;
    const std::string svg = a.svg.empty() ? "" : forcesSvg(view, sheet).text;
    if (!a.json.empty()) {
        writeOutput(a.json, json);
    }
    if (!a.svg.empty()) {
        writeOutput(a.svg, svg);
    }
    fmt::print("{}", analysisReport(view));
}

} // namespace

Command addAnalyzeCommand(CLI::App& app) {
    auto a = std::make_shared<AnalyzeArgs>();
    CLI::App* cmd = app.add_subcommand(
        "analyze", "check that the dome as built stands: strut forces, utilization, deflection "
                   "and reactions under each load case");
    a->poly.addTo(cmd);
    a->fab.addTo(cmd);
    a->analysis.addTo(cmd, true);
    cmd->add_option("--json", a->json, "also write the analysis as JSON (geodome.analysis/1)");
    cmd->add_option("--svg", a->svg, "also write the force map as SVG");
    cmd->add_option("--sheet", a->sheet,
                    "the force map's page, WxH (mm unless a unit follows) or a paper size: A3, "
                    "Letter (default 600x400 mm)");
    return {cmd, [a] { runAnalyze(*a); }};
}

} // namespace geodome::cli
