// geodome info: the polyhedron's summary, then the cut list as tables (and CSV).
#include "args.hpp"
#include "build_folder.hpp"
#include "emit/analysis_writer.hpp"
#include "emit/bom_writer.hpp"
#include "emit/cutlist_writer.hpp"
#include "interrupt.hpp"

#include <fmt/core.h>
#include <map>
#include <memory>

namespace geodome::cli {
namespace {

struct InfoArgs {
    PolyhedronArgs poly;
    FabricationArgs fab;
    AnalysisArgs analysis; // with --load, footing.csv carries the anchors' reactions
    SheetArgs sheets;      // with --sheet or --plate-sheet, the bill counts sheets
    std::string csvDir, prices;
    bool force = false, wait = false; // for --csv's folder, as build takes them
};

void printSummary(const Polyhedron& p) {
    const Adjacency adj = computeAdjacency(p);
    fmt::print("{}  class {}  T = {}\n", polyhedronName(p), polyhedronClass(p.m, p.n),
               p.triangulationNumber());
    std::map<std::size_t, std::size_t> valences, sides;
    for (std::uint32_t v = 0; v < p.vertexCount(); ++v) {
        ++valences[adj.valence(v)];
    }
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        ++sides[p.face(f).size()];
    }
    std::string valenceText, sideText;
    for (const auto& [k, count] : valences) {
        valenceText += fmt::format("{}{} of valence {}", valenceText.empty() ? "" : ", ", count, k);
    }
    static const std::map<std::size_t, std::string> names = {
        {3, "triangles"}, {4, "quadrilaterals"}, {5, "pentagons"}, {6, "hexagons"}};
    for (const auto& [k, count] : sides) {
        const auto it = names.find(k);
        sideText += fmt::format("{}{} {}", sideText.empty() ? "" : ", ", count,
                                it != names.end() ? it->second : fmt::format("{}-gons", k));
    }
    fmt::print("vertices  {} ({})\n", p.vertexCount(), valenceText);
    fmt::print("edges     {}\n", p.edgeCount());
    fmt::print("faces     {} ({})\n", p.faceCount(), sideText);
    const auto classes = lengthClasses(edgeLengths(p, adj), 1e-9 * p.radius);
    fmt::print("edge lengths (radius {}): {} distinct, shortest {:.6f}, longest {:.6f}, "
               "longest/shortest {:.6f}\n",
               p.radius, classes.size(), classes.front().value, classes.back().value,
               classes.back().value / classes.front().value);
    // Both subdivisions side by side (issue 27), so a maker can choose: the other one is
    // built too, up to T = 250,000.
    auto spreadOf = [](const Polyhedron& q) {
        const auto c = lengthClasses(edgeLengths(q, computeAdjacency(q)), 1e-9 * q.radius);
        return fmt::format("{} lengths, longest/shortest {:.4f}", c.size(),
                           c.back().value / c.front().value);
    };
    constexpr std::int64_t kMostCompared = 250'000;
    const bool flat = p.method == Subdivision::Flat;
    std::string other = "not built above T = 250,000";
    if (p.triangulationNumber() <= kMostCompared) {
        const Subdivision how = flat ? Subdivision::EqualArc : Subdivision::Flat;
        other = spreadOf(p.kind == PolyhedronKind::Geodesic
                             ? buildGeodesic(p.m, p.n, {p.radius, how, p.base})
                             : buildGoldberg(p.m, p.n, {p.radius, p.dual, how, p.base}));
    }
    fmt::print("method    {} (--method): {}; {}: {}\n", flat ? "flat" : "equal-arc", spreadOf(p),
               flat ? "equal-arc" : "flat", other);
    if (p.kind == PolyhedronKind::Goldberg) {
        fmt::print("faces {} ({} dual): largest corner distance from a face's plane {:.3g}\n",
                   p.dual == DualMode::Planar ? "planar" : "not planar",
                   p.dual == DualMode::Planar ? "planar" : "centroid", maxFaceDeviation(p));
    }
}

// The CSV files into dir through the folder's owner, as build writes (issue 35): under its
// lock, replacing only files a manifest owns unchanged (the maker's are refused, or with
// --force moved aside), each recorded in the manifest as it lands. A folder without one gets
// one of its own (with no build arguments: build --from refuses it), so that a second
// info --csv there knows its files.
void writeCsvFiles(const InfoArgs& a, const CutListView& view, const AnalysisView* analysis) {
    // Made before the folder is touched, so a failure leaves it as it was.
    std::vector<ProjectFile> files{{"struts.csv", strutsCsv(view)},
                                   {"hubs.csv", hubsCsv(view)},
                                   {"panels.csv", panelsCsv(view)}};
    if (!view.dome.groundHubs.empty() && view.cutList.options.frame) {
        files.push_back({"footing.csv", analysis ? footingCsv(*analysis) : footingCsv(view)});
    }
    const Folder dir = Folder::open(a.csvDir, true);
    dir.lock(a.wait);
    std::optional<Manifest> manifest = readManifest(dir);
    std::vector<std::string> names;
    for (const ProjectFile& f : files) {
        names.push_back(f.name);
    }
    const std::string aside = claimOutputs(dir, manifest, names, a.force, "run info --csv again");
    if (!aside.empty()) {
        fmt::print("moved the files in the way into {}\n", dir.shown(aside));
    }
    if (!manifest) {
        manifest.emplace();
        manifest->version = GEODOME_VERSION;
        manifest->command = "geodome info --csv";
        manifest->options = nlohmann::json::object();
    }
    const InterruptGuard guard; // the folder and its manifest agree before a signal acts
    for (const ProjectFile& f : files) {
        writeOwned(dir, *manifest, f.name, f.text);
    }
}

// With --sheet, the panel sheets the build lays out; with --plate-sheet (or --sheet), the
// flat hub plates' sheets: counted for the bill as build counts them.
void countSheets(const InfoArgs& a, const CutListView& view, BomInputs& in) {
    const CutList& cl = view.cutList;
    const double laser = a.fab.kerf.in(view.units); // the sheets' kerf, not the saw's
    const SheetOptions panels = a.sheets.panels(view.units, "600x400", laser);
    const SheetOptions plates = a.sheets.plates(view.units, "600x400", laser);
    a.sheets.checkPlates(cl.options.flatPlates.has_value());
    if (!a.sheets.panelsByDefault()) {
        checkSheetOptions(panels);
        in.sheets = layOutPanels(view.dome, cl, panels).sheetCount;
        in.sheetWidth = panels.width;
        in.sheetHeight = panels.height;
    }
    if (cl.options.flatPlates && !a.sheets.platesByDefault()) {
        checkSheetOptions(plates);
        in.plateSheets = layOutFlatPlates(cl, flatPlates(cl), plates).sheetCount;
        in.plateSheetWidth = plates.width;
        in.plateSheetHeight = plates.height;
    }
}

void runInfo(const InfoArgs& a) {
    // A file read before any heavy work: a bad one is refused at once (issue 35).
    const std::map<std::string, double> prices =
        a.prices.empty() ? std::map<std::string, double>{} : parsePrices(readPrices(a.prices));
    a.analysis.checkUnused();
    const Unit units = a.fab.outputUnits(a.poly);
    const Polyhedron p = a.poly.build(units, a.analysis.given() ? kMaxAnalysisTriangulationNumber
                                                                : kMaxPartsTriangulationNumber);
    const Dome dome = makeDome(p, a.fab.dome(units));
    FabricationOptions fo = a.fab.fabrication(
        units, dome, nullptr,
        {a.analysis.strutOuter(), a.analysis.strutRect(), false, a.analysis.tubeWall()});
    const CutList cl = makeCutList(dome, fo);
    const CutListView view{dome, cl, units};
    std::optional<Analysis> analysis;
    std::optional<AnalysisView> analysisView;
    if (a.analysis.given()) {
        requireFrame(cl.options);
        analysis = analyze(dome, cl, a.analysis.options(), a.analysis.cases());
        analysisView.emplace(AnalysisView{view, analysis->model, analysis->options, analysis->cases,
                                          analysis->hubs, analysis->joints});
    }
    if (!a.csvDir.empty()) {
        writeCsvFiles(a, view, analysisView ? &*analysisView : nullptr);
    }
    printSummary(p);
    fmt::print("\n{}", cutListTables(view));
    BomInputs bomIn;
    a.fab.fabrication(
        units, dome, &bomIn.scad,
        {a.analysis.strutOuter(), a.analysis.strutRect(), false, a.analysis.tubeWall()});
    countSheets(a, view, bomIn);
    bomIn.prices = prices;
    fmt::print("\n{}", bomTable(billOfMaterials(view, bomIn)));
    if (analysisView) {
        fmt::print("\nANALYSIS\n{}", analysisReport(*analysisView));
    }
}

} // namespace

Command addInfoCommand(CLI::App& app) {
    auto a = std::make_shared<InfoArgs>();
    CLI::App* cmd = app.add_subcommand(
        "info", "print a summary (T, class, counts, edge lengths, planarity) and the cut list "
                "as tables");
    Declarations d(cmd);
    a->poly.addTo(d);
    a->fab.addTo(d);
    a->analysis.addTo(d, false);
    a->sheets.addTo(d);
    d.whereOrHow(cmd->add_option(
        "--csv", a->csvDir,
        "also write struts.csv, hubs.csv, panels.csv (and for a dome, footing.csv) here"));
    d.whereOrHow(
        cmd->add_flag("--force", a->force,
                      "with --csv: replace files in the way that geodome did not write, or that "
                      "were changed since (each is moved into .geodome-replaced/<UTC time>/)"));
    d.whereOrHow(
        cmd->add_flag("--wait", a->wait,
                      "with --csv: wait for another geodome writing that folder, instead of "
                      "stopping"));
    d.whereOrHow(
        cmd->add_option("--prices", a->prices,
                        "a CSV of item,price (an item of the bill of materials, or a kind: strut, "
                        "bolt): each line costed and totalled"));
    return {cmd, [a] { runInfo(*a); }};
}

} // namespace geodome::cli
