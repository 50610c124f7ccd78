// geodome analyze: will the dome as built stand under its loads?
#include "args.hpp"
#include "emit/analysis_writer.hpp"
#include "emit/svg_writer.hpp"
#include "folder.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <memory>

namespace geodome::cli {

namespace {

SectionArg readSection(const std::string& text) {
    SectionArg s;
    if (text.rfind("auto", 0) == 0) {
        sectionCatalogue(text); // a catalogue it knows, or refused now
        s.catalogue = text;
        s.byMaterial = text == "auto";
    } else {
        s.fixed = parseSection(text);
    }
    return s;
}

double readSafety(const std::string& text) {
    double f = 0;
    const auto* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, f);
    if (ec != std::errc() || ptr != end || !(f >= 1) || !std::isfinite(f)) {
        throw Error(ErrorCode::InvalidInput, "--safety must be a number >= 1: got '" + text + "'");
    }
    return f;
}

std::array<double, 3> readWindCp(const std::string& text) {
    std::array<double, 3> abc{};
    std::size_t from = 0, i = 0;
    for (; i < 3; ++i) {
        const std::size_t comma = text.find(',', from);
        abc[i] = readNumber(text.substr(from, comma - from), "each of --wind-cp A,B,C", -3, 3);
        if (comma == std::string::npos) {
            break;
        }
        from = comma + 1;
    }
    if (i != 2 || text.find(',', from) != std::string::npos) {
        throw Error(ErrorCode::InvalidInput,
                    "--wind-cp takes three coefficients, A,B,C, like 0.8,-1.2,-0.4: got '" + text +
                        "'");
    }
    return abc;
}

int readTerrain(const std::string& text) {
    const char* names[] = {"0", "I", "II", "III", "IV"};
    std::string upper = text;
    for (char& ch : upper) {
        ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    for (int k = 0; k < 5; ++k) {
        if (upper == names[k] || text == std::to_string(k)) {
            return k;
        }
    }
    throw Error(ErrorCode::InvalidInput,
                "--terrain must be 0, I, II, III or IV (EN 1991-1-4 Table 4.1): got '" + text +
                    "'");
}

double readDeflectionLimit(const std::string& text) {
    const double l = std::isdigit(static_cast<unsigned char>(text.back()))
                         ? -1
                         : parseLength(text, Unit::Metre, "--deflection-limit");
    if (!(l > 0) || l > 100) {
        throw Error(ErrorCode::InvalidInput,
                    "--deflection-limit must be a length > 0 with its unit, like 25mm: got '" +
                        text + "'");
    }
    return l;
}

} // namespace

void AnalysisArgs::addTo(Declarations& d, bool required) {
    auto* s =
        d.value<std::optional<SectionArg>>(
             "--section", section,
             [](const std::string& t) { return std::optional(readSection(t)); }, ValueShape::Text,
             "strut section: tube:OD,WALL, rod:D, rect:W,H (bare numbers in mm), "
             "emt-1/2, emt-3/4, emt-1, 2x2, 2x3, 2x4, or auto, auto:emt, "
             "auto:tube, auto:timber (the lightest that passes)")
            ->option_text("emt-1/2|emt-3/"
                          "4|emt-1|2x2|2x3|2x4|tube:OD,WALL|rod:D|rect:W,H|auto[:emt|tube|timber]");
    auto* m = d.value<std::optional<Material>>(
                   "--material", material,
                   [](const std::string& t) { return std::optional(parseMaterial(t)); },
                   ValueShape::Word, "steel, aluminium, wood, pvc, or E=..,G=..,fy=..,density=..")
                  ->option_text("steel|aluminium|wood|pvc|E=..,G=..,fy=..,density=..");
    auto* l = d.values<LoadCase>(
        "--load", loads, [](const std::string& t) { return parseLoadCase(t); }, ValueShape::Text,
        "a load case, parts joined by +: self, snow=SK (EN 1991-1-3), "
        "snow-half=SK@AZ, snow-uniform=P, wind=Q@AZ (pressure on the "
        "windward panels), wind-a=V@AZ and wind-b=V@AZ (EN 1991-1-4's "
        "dome procedure, Cases A and B, with --wind-cp; V a wind speed vb "
        "or the pressure qp), point=F (repeat for more cases)");
    auto* c = d.values<LoadCase>(
        "--combine", combinations, [](const std::string& t) { return parseLoadCase(t); },
        ValueShape::Text,
        "a combination: a case whose parts have factors, as "
        "1.35*self+1.5*snow=1kPa (repeatable)");
    if (required) {
        s->required();
        m->required();
    }
    l->needs(s);
    c->needs(s);
    d.value<std::optional<double>>(
        "--deflection-limit", deflectionLimit,
        [](const std::string& t) { return std::optional(readDeflectionLimit(t)); },
        ValueShape::Length,
        "the largest deflection that passes (default: the floor diameter / 200)");
    d.number("--snow-exposure", snowExposure, 0.1, 5, "EN 1991-1-3's exposure coefficient Ce", "1");
    d.number("--snow-thermal", snowThermal, 0.1, 5, "EN 1991-1-3's thermal coefficient Ct", "1");
    d.number("--buckling-factor", bucklingFactor, 1, 100,
             "the linear (global) buckling factor each case must reach", "5");
    d.number("--panel-weight", panelWeight, 0, 1000,
             "the cladding's weight per area, kg/m2, carried with self", "0",
             "--panel-weight (kg/m2)");
    d.value<std::optional<std::array<double, 3>>>(
         "--wind-cp", windCp, [](const std::string& t) { return std::optional(readWindCp(t)); },
         ValueShape::Numbers,
         "wind-a and wind-b: the external coefficients cpe,10 at A (windward "
         "springline), B (crown) and C (leeward springline), read from EN 1991-1-4 "
         "Figure 7.12 at the dome's f/d and h/d (a wind case without them names "
         "both)")
        ->option_text("A,B,C");
    d.number("--wind-cpi", windCpi, -1, 1,
             "the internal pressure coefficient cpi (EN 1991-1-4 7.2.9: +0.2 and -0.3 "
             "when the openings are not known)",
             "0");
    d.value<int>("--terrain", terrain, readTerrain, ValueShape::Text,
                 "EN 1991-1-4 terrain category for qp from a wind speed: 0 (sea), I, II, "
                 "III or IV (Table 4.1)",
                 "II")
        ->option_text("0|I|II|III|IV");
    d.choice<Joints>("--joints", jointKind, {{"pinned", Joints::Pinned}, {"rigid", Joints::Rigid}},
                     "pinned (a space truss, the default) or rigid (a space frame of beams)",
                     "pinned");
    d.value<std::string>(
         "--bolt-grade", joints.boltGrade,
         [](const std::string& t) {
             checkBoltGrade(t);
             return t;
         },
         ValueShape::Word, "the bolts' property class (ISO 898-1), for their shear (EN 1993-1-8)",
         "8.8")
        ->option_text("4.6|5.6|8.8|10.9");
    d.value<int>(
         "--service-class", joints.serviceClass,
         [](const std::string& t) {
             return static_cast<int>(readNumber(t, "--service-class", 1, 3));
         },
         ValueShape::Number,
         "EN 1995-1-1's service class for timber joints' kmod: 1 heated indoors, 2 "
         "covered outdoors, 3 exposed",
         "2")
        ->option_text("1|2|3");
    d.value<std::optional<double>>(
         "--hub-capacity", joints.hubCapacity,
         [](const std::string& t) {
             const std::optional<double> f = parseForce(t);
             if (!f || !(*f > 0)) {
                 throw Error(ErrorCode::InvalidInput,
                             "--hub-capacity must be a force > 0 with its unit, like 2.5kN: got '" +
                                 t + "'");
             }
             return f;
         },
         ValueShape::Text,
         "printed hubs: the least force one socket (or plate arm) held in a pull test; the "
         "joints check it against twice the design force (default: not checked, and the "
         "proof load to test to is given)")
        ->option_text("F");
    d.value<std::optional<double>>(
        "--safety", safety, [](const std::string& t) { return std::optional(readSafety(t)); },
        ValueShape::Number,
        "check the --load cases unfactored, the utilizations multiplied by this, instead of by "
        "EN 1990's design combinations (the default)");
}

void AnalysisArgs::checkUnused() const {
    if (!given() && (section || material)) {
        throw Error(ErrorCode::InvalidInput,
                    "--section and --material are for the structural check: add a --load");
    }
}

AnalysisOptions AnalysisArgs::options() const {
    if (!section || !material) {
        throw Error(ErrorCode::InvalidInput, "--load needs a --section and a --material");
    }
    AnalysisOptions o;
    if (!section->fixed) {
        // Plain auto sizes in the material's own kind of stock: boards for wood.
        o.candidates = sectionCatalogue(
            section->byMaterial && material->name == "wood" ? "auto:timber" : section->catalogue);
        o.section = o.candidates.front();
    } else {
        o.section = *section->fixed;
    }
    o.material = *material;
    o.joints = jointKind;
    o.jointOptions = joints;
    o.safety = safety.value_or(1.0);
    o.loadBasis = loadBasis();
    o.snowExposure = snowExposure;
    o.snowThermal = snowThermal;
    o.panelWeight = panelWeight;
    o.requiredBuckling = bucklingFactor;
    o.windCp = windCp;
    o.windCpi = windCpi;
    o.terrain = terrainCategory(terrain);
    if (deflectionLimit) {
        o.deflectionLimit = *deflectionLimit;
    }
    return o;
}

std::optional<double> AnalysisArgs::strutOuter() const {
    if (!section || !section->fixed) {
        return std::nullopt;
    }
    const Section& s = *section->fixed;
    return (s.shape == "tube" || s.shape == "rod") && !s.dims.empty()
               ? std::optional<double>(s.dims[0])
               : std::nullopt;
}

std::optional<std::array<double, 2>> AnalysisArgs::strutRect() const {
    if (!section || !section->fixed || section->fixed->shape != "rect") {
        return std::nullopt;
    }
    const Section& s = *section->fixed;
    return std::array<double, 2>{s.dims[0], s.dims[1]};
}

std::optional<double> AnalysisArgs::tubeWall() const {
    if (!section || !section->fixed) {
        return std::nullopt;
    }
    const Section& s = *section->fixed;
    return s.shape == "tube" && s.dims.size() == 2 ? std::optional<double>(s.dims[1])
                                                   : std::nullopt;
}

std::string readPrices(const std::string& file) {
    return readInputFile(file, kMaxPricesFile, "--prices");
}

namespace {

// A --load with a factor in it is a combination as the user wrote it.
bool factored(const LoadCase& c) {
    return std::any_of(c.parts.begin(), c.parts.end(),
                       [](const LoadPart& p) { return p.factor != 1; });
}

} // namespace

bool AnalysisArgs::byEurocode() const {
    return !safety && combinations.empty();
}

std::string AnalysisArgs::loadBasis() const {
    if (!byEurocode()) {
        return safety ? fmt::format("the cases as given, unfactored, each utilization times the "
                                    "--safety {:g}",
                                    *safety)
                      : "the cases as given: the --combine factors, and the --load cases "
                        "unfactored";
    }
    return "strength and buckling under EN 1990 (6.10) design combinations (1.35 on self "
           "weight, 1.0 where it holds the dome down; 1.5 on the leading variable load, 1.5 "
           "psi0 on the others: snow 0.5, wind 0.6, a point load 0), deflection under the "
           "characteristic loads; --safety or --combine to check otherwise";
}

std::vector<LoadCase> AnalysisArgs::cases() const {
    std::vector<LoadCase> out;
    for (const LoadCase& c : loads) {
        if (!byEurocode() || factored(c)) {
            out.push_back(c);
            continue;
        }
        LoadCase characteristic = c;
        characteristic.use = CaseUse::Deflection;
        characteristic.basis = "characteristic, for deflection";
        out.push_back(std::move(characteristic));
        for (LoadCase& d : designCombinations(c)) {
            out.push_back(std::move(d));
        }
    }
    out.insert(out.end(), combinations.begin(), combinations.end());
    if (out.empty()) {
        throw Error(ErrorCode::InvalidInput, "give a --load or a --combine to analyze");
    }
    return out;
}

namespace {

struct AnalyzeArgs {
    PolyhedronArgs poly;
    FabricationArgs fab;
    AnalysisArgs analysis;
    std::string json, svg;
    Sizes sheet;
};

void runAnalyze(const AnalyzeArgs& a) {
    const Unit units = a.fab.outputUnits(a.poly);
    // Read every option before the work, so a typo costs no time.
    const AnalysisOptions options = a.analysis.options();
    const std::vector<LoadCase> cases = a.analysis.cases();
    const std::vector<double> page = a.sheet.in(units);
    const Polyhedron p = a.poly.build(units, kMaxAnalysisTriangulationNumber);
    const Dome dome = makeDome(p, a.fab.dome(units));
    const FabricationOptions fo = a.fab.fabrication(
        units, dome, nullptr,
        {a.analysis.strutOuter(), a.analysis.strutRect(), true, a.analysis.tubeWall()});
    if (a.fab.hubStyle == HubStyle::None) {
        requireFrame(fo); // the struts are what is analysed
    }
    const CutList cl = makeCutList(dome, fo);
    const Analysis r = analyze(dome, cl, options, cases);
    const CutListView dv{dome, cl, units};
    const AnalysisView view{dv, r.model, r.options, r.cases, r.hubs, r.joints};
    // Both files are made before either is written.
    const std::string json = a.json.empty() ? "" : analysisJson(view).dump(2) + "\n";
    SheetOptions sheet;
    sheet.width = page[0];
    sheet.height = page[1];
    sheet.units = units;
    const std::string svg = a.svg.empty() ? "" : forcesSvg(view, sheet).text;
    if (!a.json.empty()) {
        writeOutput(a.json, json);
    }
    if (!a.svg.empty()) {
        writeOutput(a.svg, svg);
    }
    if (!fo.frame) {
        fmt::print("{}\n", fo.noFrame);
    }
    fmt::print("{}", analysisReport(view));
}

} // namespace

Command addAnalyzeCommand(CLI::App& app) {
    auto a = std::make_shared<AnalyzeArgs>();
    CLI::App* cmd = app.add_subcommand(
        "analyze", "check that the dome as built stands: strut forces, utilization, deflection "
                   "and reactions under each load case");
    Declarations d(cmd);
    a->poly.addTo(d);
    a->fab.addTo(d);
    a->analysis.addTo(d, true);
    d.whereOrHow(
        cmd->add_option("--json", a->json, "also write the analysis as JSON (geodome.analysis/1)"));
    d.whereOrHow(cmd->add_option("--svg", a->svg, "also write the force map as SVG"));
    a->sheet = readSheet("600x400");
    d.value<Sizes>("--sheet", a->sheet, readSheet, ValueShape::Sheet,
                   "the force map's page, WxH (mm unless a unit follows) or a paper size: A3, "
                   "Letter (default 600x400 mm)");
    return {cmd, [a] { runAnalyze(*a); }};
}

} // namespace geodome::cli
