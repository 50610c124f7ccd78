// geodome build: the dome's OpenSCAD project, cut list and SVGs in one folder, and with
// --stl its rendered parts.
#include "args.hpp"
#include "build_folder.hpp"
#include "emit/analysis_writer.hpp"
#include "emit/bom_writer.hpp"
#include "emit/cutlist_writer.hpp"
#include "emit/dxf_writer.hpp"
#include "emit/file_names.hpp"
#include "emit/gltf_writer.hpp"
#include "emit/pdf_writer.hpp"
#include "emit/report_writer.hpp"
#include "emit/scad_project.hpp"
#include "emit/svg_writer.hpp"
#include "emit/templates.hpp"
#include "folder.hpp"
#include "openscad_runner.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fmt/core.h>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace geodome::cli {
namespace {

constexpr std::size_t kAutoNetSheets = 20; // --net auto writes a net on at most this many

// --net: the foldable net always, never, or when it fits on kAutoNetSheets.
enum class NetMode { Auto, On, Off };

// The OpenSCAD project's options, each read as the command line is parsed.
struct BuildArgs {
    std::unique_ptr<Declarations> declared; // what a manifest may carry comes from them
    PolyhedronArgs poly;
    FabricationArgs fab;
    Length tabHeight, minTab;
    SheetArgs sheets;
    bool cylinderCore = false, supportFree = true;
    NetMode net = NetMode::Auto;
    std::string out;
    std::string from;   // a manifest to rebuild from
    std::string prices; // --prices FILE, for the bill of materials (not in the manifest)
    bool labels = false, stl = false, tabs = false, force = false, paper = false;
    int frameSides = 16;
    double nodeSize = 1.25;
    RenderArgs render;
    AnalysisArgs analysis;

    void addTo(CLI::App* cmd) {
        declared = std::make_unique<Declarations>(cmd);
        Declarations& d = *declared;
        poly.addTo(d, false); // not with --from
        d.whereOrHow(cmd->add_option("--from", from,
                                     "rebuild from a build folder's manifest, DIR/geodome.json "
                                     "(into DIR unless -o is given)"));
        d.whereOrHow(cmd->add_flag("--force", force,
                                   "replace files edited since geodome wrote them, and files "
                                   "geodome did not write"));
        fab.addTo(d);
        analysis.addTo(d, false);
        d.choice<bool>("--core", cylinderCore, {{"sphere", false}, {"cylinder", true}},
                       "hub core: sphere or cylinder", "sphere");
        d.choice<bool>("--support-free", supportFree, {{"on", true}, {"off", false}},
                       "on (the default): socket hubs that print without support (teardrop "
                       "bores, each socket built down to the bed, a flat-bottomed core), written "
                       "standing on the bed; off: round hubs in the hub's own frame",
                       "on");
        d.plain(cmd->add_flag("--labels", labels,
                              "engrave hub and strut names on the hubs (slower to render)"),
                ValueShape::Flag);
        d.plain(
            cmd->add_option("--frame-sides", frameSides, "sides of each strut in the fused frame")
                ->check(CLI::Range(3, 256))
                ->capture_default_str(),
            ValueShape::Number);
        d.plain(cmd->add_option("--node-size", nodeSize,
                                "frame node size, as a multiple of the least that keeps struts "
                                "apart")
                    ->capture_default_str(),
                ValueShape::Number);
        sheets.addTo(d);
        d.plain(cmd->add_flag("--paper", paper,
                              "a paper model (also: geodome paper ...): only the net, with glue "
                              "tabs, its sheets as SVG and DXF, net.pdf to print, and a short "
                              "page; no hubs or struts"),
                ValueShape::Flag);
        d.plain(cmd->add_flag("--tabs", tabs, "glue tabs on the net"), ValueShape::Flag);
        d.partLength("--tab-height", tabHeight, ranges::kTab,
                     "a glue tab's height where there is room (mm if bare)", "6mm");
        d.partLength("--min-tab", minTab, ranges::kTab,
                     "no glue tab is lower: where one has no room, the net is cut apart "
                     "there instead",
                     "4mm");
        d.choice<NetMode>("--net", net,
                          {{"auto", NetMode::Auto}, {"on", NetMode::On}, {"off", NetMode::Off}},
                          "write the foldable net: on, off, or auto (the default: only when it "
                          "fits on at most 20 sheets)",
                          "auto");
        d.whereOrHow(cmd->add_option("-o,--output", out, "the project folder to write"));
        d.whereOrHow(cmd->add_option("--prices", prices,
                                     "a CSV of item,price (an item of bom.csv, or a kind: strut, "
                                     "bolt): bom.csv and the report cost each line and total "
                                     "them"));
        d.whereOrHow(cmd->add_flag("--stl", stl,
                                   "also render every hub, panel and the frame to STL with "
                                   "openscad"));
        render.addTo(d);
    }
    bool isWhereOrHow(const CLI::Option* o) const { return declared->isWhereOrHow(o); }
};

// For the manifest's "command", which people paste into a shell: quoted as needed, and a
// name that is not UTF-8 (a folder called lat\xe9) in bash's $'...' form, so that the JSON
// stays valid UTF-8 and the bytes are not lost.
std::string shellQuoted(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789-_./=:,+@%") == std::string::npos) {
        return s;
    }
    const bool control = std::any_of(s.begin(), s.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (!isUtf8(s) || control) {
        std::string q = "$'";
        for (char c : s) {
            const auto u = static_cast<unsigned char>(c);
            if (u < 0x20 || u >= 0x7f || c == '\'' || c == '\\') {
                q += fmt::format("\\x{:02x}", u);
            } else {
                q += c;
            }
        }
        return q + "'";
    }
    std::string q = "'";
    for (char c : s) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

// The manifest's record of what this build was asked: the arguments as given, and every
// option's value, given or default.
Manifest describe(const CLI::App& cmd, const BuildArgs& b) {
    Manifest m;
    m.version = GEODOME_VERSION;
    m.options = nlohmann::json::object();
    for (const CLI::Option* o : cmd.get_options()) {
        if (b.isWhereOrHow(o)) {
            continue;
        }
        const bool flag = o->get_items_expected_max() == 0;
        const std::string key = o->get_positional() ? o->get_name() : o->get_lnames().front();
        // A repeatable option (--load) keeps every value, in order.
        const bool many = o->get_expected_max() > 1;
        if (flag) {
            m.options[key] = o->count() > 0;
        } else if (many) {
            m.options[key] = o->results();
        } else {
            m.options[key] = o->count() > 0 ? o->results().front() : o->get_default_str();
        }
        if (o->count() == 0) {
            continue;
        }
        if (flag) {
            m.arguments.push_back("--" + o->get_lnames().front());
            continue;
        }
        for (const std::string& value : o->results()) {
            if (!o->get_positional()) {
                m.arguments.push_back("--" + o->get_lnames().front());
            }
            m.arguments.push_back(value);
            if (!many) {
                break;
            }
        }
    }
    m.command = "geodome build";
    for (const std::string& a : m.arguments) {
        if (!isUtf8(a)) {
            throw Error(ErrorCode::InvalidInput,
                        "an argument is not UTF-8 text: " + shellQuoted(a));
        }
        m.command += " " + shellQuoted(a);
    }
    m.command += " -o " + shellQuoted(b.out);
    return m;
}

// The net's options on `sheet`: --tabs, --tab-height and --min-tab, checked.
NetOptions netOf(const BuildArgs& b, Unit units, const SheetOptions& sheet) {
    NetOptions n;
    n.sheet = sheet;
    n.tabs = b.tabs || b.paper;
    n.tabHeight = b.tabHeight.in(units);
    n.minTabHeight = b.minTab.in(units);
    if (!(n.tabHeight > 0)) {
        throw Error(ErrorCode::InvalidInput, "--tab-height must be a length > 0");
    }
    if (!(n.minTabHeight > 0) || n.minTabHeight > n.tabHeight) {
        throw Error(ErrorCode::InvalidInput,
                    "--min-tab must be a length > 0 and at most --tab-height (" +
                        formatLength(n.tabHeight, units) + "): got " +
                        formatLength(n.minTabHeight, units));
    }
    return n;
}

// A paper model's files: its net's sheets as SVG and DXF, net.pdf, and the short page.
std::vector<ProjectFile> paperFiles(const CutListView& view, const Net& net,
                                    const NetOptions& netOptions) {
    const Dome& dome = view.dome;
    const Unit units = view.units;
    const SheetOptions& sheet = netOptions.sheet;
    std::vector<SvgFile> svgs = netSvg(view, net, netOptions);
    const std::string name = polyhedronName(dome.sphere);
    std::vector<std::string> sheets;
    std::string list;
    for (const SvgFile& f : svgs) {
        sheets.push_back(f.text);
        const std::string stem = f.name.substr(0, f.name.size() - 4);
        list += fmt::format("<h3>{}: <a href=\"{}\">SVG</a>, <a href=\"{}.dxf\">DXF</a></h3>\n"
                            "<img src=\"{}\" alt=\"net sheet {}\">\n",
                            stem, f.name, stem, f.name, stem.substr(4));
    }
    const std::string summary = fmt::format(
        "{} of radius {}: {} faces in {} pieces on {} sheets of {} x {}, a glue tab on each of "
        "its {} glued pairs.",
        name, humanLengthWithUnit(dome.sphere.radius, units), dome.panels.size(), net.pieces.size(),
        net.sheetCount, humanLength(sheet.width, units), humanLengthWithUnit(sheet.height, units),
        net.gluedPairs);
    std::vector<ProjectFile> files;
    files.push_back({"net.pdf", pdfFromSvgs(sheets, name + " net")});
    files.push_back({"index.html", fillTemplate(templateText("paper.html.in"),
                                                {{"TITLE", name + ": a paper model"},
                                                 {"SUMMARY", summary},
                                                 {"SHEETS", list}})});
    for (SvgFile& f : svgs) {
        files.push_back({f.name.substr(0, f.name.size() - 4) + ".dxf", dxfFromSvg(f.text)});
        files.push_back({std::move(f.name), std::move(f.text)});
    }
    return files;
}

// build --paper (geodome paper): a paper model, its net alone (issue 24). The net's sheets
// as SVG and DXF, net.pdf, and a short page, in a folder kept as build keeps its own.
void runPaper(const BuildArgs& b, const CLI::App& cmd) {
    // What makes no sense for paper is refused, not ignored.
    for (const auto& [given, what] :
         {std::pair{b.stl, "--stl"},
          {b.analysis.given() || b.analysis.section, "--load and --section"},
          {b.fab.hubStyleOption && b.fab.hubStyleOption->count() > 0, "--hub-style"},
          {b.fab.strutDiameterOption && b.fab.strutDiameterOption->count() > 0, "--strut-diameter"},
          {!b.prices.empty(), "--prices"},
          {b.sheets.plateSheet.given(), "--plate-sheet"},
          {b.net == NetMode::Off, "--net off"}}) {
        if (given) {
            throw Error(ErrorCode::InvalidInput,
                        std::string(what) + " does not apply to a paper model (--paper), which is "
                                            "its net alone");
        }
    }
    const Unit units = b.fab.outputUnits(b.poly);
    const SheetOptions sheet = b.sheets.panels(units, "A4", 0);
    const NetOptions netOptions = netOf(b, units, sheet);
    const Polyhedron p = b.poly.build(units, kMaxBuildTriangulationNumber);
    const Dome dome = makeDome(p, b.fab.dome(units));
    FabricationOptions fo; // paper: no hubs and no offsets, only the faces
    fo.units = units;
    const CutList cl = makeCutList(dome, fo);
    const CutListView view{dome, cl, units};
    const Net net = unfoldNet(dome, netOptions);
    const std::vector<ProjectFile> files = paperFiles(view, net, netOptions);
    Manifest manifest = describe(cmd, b);
    const Folder dir = Folder::open(b.out, true);
    dir.lock(b.render.wait);
    const RebuildPlan plan = planRebuild(dir, files, b.force);
    const InterruptGuard guard;
    const std::string aside = writeBuild(dir, files, plan, manifest);
    fmt::print("wrote {} files to {}: a paper model, {} pieces on {} sheets; print net.pdf at "
               "100% and glue the pieces in number order, N1 first\n",
               files.size() + 1, dir.path(), net.pieces.size(), net.sheetCount);
    if (plan.stale.size() > 0) {
        fmt::print("removed {} file(s) of the previous build that this one does not make\n",
                   plan.stale.size());
    }
    if (!aside.empty()) {
        fmt::print("moved {} file(s) that were changed or not geodome's into {}\n",
                   plan.replaced.size(), dir.shown(aside));
    }
}

// build, as its stages: the plan (every option read, before any work), the dome and its cut
// list, the parts (the OpenSCAD project), the drawings (sheets, net, plates, anchor plan),
// the structural check, the report and the rest of the folder's files, the write, and the
// render. Each stage is a function below, in that order.

// Every option of a build, read and checked once, before any geometry is made.
struct BuildPlan {
    Unit units = Unit::Metre;
    std::map<std::string, double> prices; // --prices, read first: a bad file costs no time
    ScadOptions scad;                     // the parts; the strut and hub sizes join it later
    SheetOptions sheet;                   // panels, nets, plates and the anchor plan
    NetOptions net;
    SheetOptions plateSheet;  // flat hub plates
    bool defaultSheet = true; // no --sheet: a dome too big for it skips its drawings
    bool defaultPlateSheet = true;
    RenderOptions render;
    std::optional<AnalysisOptions> analysis; // with --load
    std::vector<LoadCase> loadCases;
};

BuildPlan readPlan(const BuildArgs& b) {
    BuildPlan plan;
    plan.prices =
        b.prices.empty() ? std::map<std::string, double>{} : parsePrices(readPrices(b.prices));
    const Unit units = plan.units = b.fab.outputUnits(b.poly);
    ScadOptions& so = plan.scad;
    so.labels = b.labels;
    so.supportFree = b.supportFree;
    so.cylinderCore = b.cylinderCore;
    if (b.fab.hubStyle == HubStyle::Insert && (b.labels || !b.supportFree || b.cylinderCore)) {
        throw Error(ErrorCode::InvalidInput,
                    std::string(b.labels         ? "--labels"
                                : !b.supportFree ? "--support-free off"
                                                 : "--core cylinder") +
                        " is for socket hubs: an insert hub is prongs and collars, printed as "
                        "they stand");
    }
    so.frameSides = b.frameSides;
    so.nodeFactor = b.nodeSize;
    plan.sheet = b.sheets.panels(units, "600x400", b.fab.kerf.in(units));
    plan.plateSheet = b.sheets.plates(units, "600x400", b.fab.kerf.in(units));
    plan.defaultSheet = b.sheets.panelsByDefault();
    plan.defaultPlateSheet = b.sheets.platesByDefault();
    b.sheets.checkPlates(b.fab.flatPlates());
    plan.net = netOf(b, units, plan.sheet);
    plan.render = b.render.options();
    if (b.stl) {
        findOpenscad(plan.render.openscad); // fail before writing anything
        if (plan.render.slice) {
            findSlicer();
        }
    } else if (plan.render.slice) {
        throw Error(ErrorCode::InvalidInput, "--slice slices the rendered hubs: add --stl");
    }
    b.analysis.checkUnused();
    if (b.analysis.given()) {
        plan.analysis = b.analysis.options();
        plan.loadCases = b.analysis.cases();
    }
    return plan;
}

// The dome and its cut list, with the parts' options the cut list completes (the strut and
// hub sizes set the hub offsets).
struct BuiltModel {
    Dome dome;
    CutList cutList;
    ScadOptions scad;
};

BuiltModel makeModel(const BuildArgs& b, const BuildPlan& plan) {
    const Polyhedron p = b.poly.build(plan.units, kMaxBuildTriangulationNumber);
    BuiltModel m{makeDome(p, b.fab.dome(plan.units)), {}, plan.scad};
    FabricationOptions fo = b.fab.fabrication(
        plan.units, m.dome, &m.scad,
        {b.analysis.strutOuter(), b.analysis.strutRect(), false, b.analysis.tubeWall()},
        plan.render.printProfile());
    m.cutList = makeCutList(m.dome, fo);
    return m;
}

// The drawings to cut and print, and what the build says of them.
struct Drawings {
    std::vector<SvgFile> svgs;
    std::string note;     // "; 3 panel sheet(s), ..." after the build's summary line
    std::string sentence; // the report's word on the net
};

// On the default sheet, a drawing that does not fit is skipped with a note; on a --sheet
// the maker chose, it is an error.
template <typename Draw>
void drawOrSkip(bool defaultSheet, Drawings& d, const std::string& skipped, Draw draw) {
    try {
        draw();
    } catch (const Error&) {
        if (!defaultSheet) {
            throw;
        }
        d.note += skipped;
    }
}

// The panel sheets and, by --net, the foldable net.
void drawPanelsAndNet(const CutListView& view, const BuildPlan& plan, NetMode netMode,
                      Drawings& d) {
    const SheetLayout layout = layOutPanels(view.dome, view.cutList, plan.sheet);
    for (SvgFile& f : panelSheetsSvg(view, layout, plan.sheet)) {
        d.svgs.push_back(std::move(f));
    }
    d.note = fmt::format("; {} panel sheet(s), {:.0f}% of their area used", layout.sheetCount,
                         100 * layout.usedFraction);
    if (netMode == NetMode::Off) {
        return;
    }
    const NetOptions& no = plan.net;
    const Net net = unfoldNet(view.dome, no);
    if (netMode != NetMode::On && net.sheetCount > kAutoNetSheets) {
        d.note += fmt::format("; no net: it would take {} sheets in {} pieces, more "
                              "than the {} of --net auto (--net on writes it)",
                              net.sheetCount, net.pieces.size(), kAutoNetSheets);
        return;
    }
    for (SvgFile& f : netSvg(view, net, no)) {
        d.svgs.push_back(std::move(f));
    }
    d.note +=
        fmt::format("; a net on {} sheet(s) in {} piece(s)", net.sheetCount, net.pieces.size());
    d.sentence = fmt::format(
        "The net: {} pieces on {} sheets{} (net.pdf: print it at 100%); glue them in "
        "number "
        "order, N1 first.",
        net.pieces.size(), net.sheetCount,
        no.tabs ? fmt::format(", a tab on each of its {} glued pairs", net.gluedPairs) : "");
    if (no.tabs && net.tabsShort > 0) {
        d.note += fmt::format(" ({} glued pairs' edges are too short for a {} tab: "
                              "they get the tallest that fits)",
                              net.tabsShort, formatLength(no.minTabHeight, plan.units));
    }
}

// Flat hub plates, both of every hub, on the plate sheet.
void drawPlates(const CutListView& view, const BuildPlan& plan, Drawings& d) {
    const std::vector<FlatPlate> plates = flatPlates(view.cutList);
    const PlateLayout layout = layOutFlatPlates(view.cutList, plates, plan.plateSheet);
    for (SvgFile& f : plateSheetsSvg(view, plates, layout, plan.plateSheet)) {
        d.svgs.push_back(std::move(f));
    }
    d.note += fmt::format("; {} hub plate sheet(s), {:.0f}% of their area used", layout.sheetCount,
                          100 * layout.usedFraction);
    if (view.cutList.options.flatPlates->timber) { // the seats' jig, on the plate sheet
        d.svgs.push_back(seatJigSvg(view, plates, plan.plateSheet));
    }
}

Drawings makeDrawings(const CutListView& view, const BuildPlan& plan, NetMode netMode) {
    // Panel sheets and nets need panels that fit the sheet: a --sheet that is too small is an
    // error; the default sheet is only skipped, with a note, for a dome too big to cut from it.
    checkSheetOptions(plan.sheet);
    checkSheetOptions(plan.plateSheet);
    Drawings d{{schematicSvg(view, plan.sheet)}, {}, {}};
    try {
        drawPanelsAndNet(view, plan, netMode, d);
    } catch (const Error&) {
        if (!plan.defaultSheet) {
            throw;
        }
        d.note = "; no panel sheets or net: the panels do not fit the default 600x400 mm sheet "
                 "(set --sheet)";
    }
    if (view.cutList.options.flatPlates) {
        drawOrSkip(plan.defaultPlateSheet, d,
                   "; no hub plate sheets: the plates do not fit the default 600x400 mm "
                   "sheet (set --plate-sheet)",
                   [&] { drawPlates(view, plan, d); });
    }
    // The anchor plan, for a dome with a ground ring, on the sheet as the rest.
    if (!view.dome.groundHubs.empty() && view.cutList.options.frame) {
        drawOrSkip(plan.defaultSheet, d,
                   "; no footing.svg: the anchor plan does not fit the default 600x400 mm "
                   "sheet at 1:100 (set --sheet)",
                   [&] { d.svgs.push_back(footingSvg(view, plan.sheet)); });
    }
    return d;
}

// With --load, the structural check (a mechanism stops the build before a file), and its
// files: analysis.json and forces.svg.
struct Checked {
    std::optional<Analysis> analysis;
    std::optional<AnalysisView> view;
    std::vector<ProjectFile> files;
    std::string note; // the verdict and the anchors, for the build's summary
};

Checked checkStructure(const CutListView& view, const BuildPlan& plan) {
    Checked c;
    if (!plan.analysis) {
        return c;
    }
    requireFrame(view.cutList.options);
    c.analysis = analyze(view.dome, view.cutList, *plan.analysis, plan.loadCases);
    c.view.emplace(AnalysisView{view, c.analysis->model, c.analysis->options, c.analysis->cases,
                                c.analysis->hubs, c.analysis->joints});
    c.files.push_back({"analysis.json", analysisJson(*c.view).dump(2) + "\n"});
    c.files.push_back({"forces.svg", forcesSvg(*c.view, plan.sheet).text});
    c.note = "\n" + summarize(*c.view).verdict;
    if (!view.dome.groundHubs.empty()) {
        c.note += "\nanchors: " + anchorDemand(*c.view).text;
    }
    return c;
}

// The bill of materials, from the same cut list and the sheets as laid out.
std::vector<BomLine> billOf(const CutListView& view, const BuildPlan& plan, const ScadOptions& so,
                            const Drawings& d) {
    BomInputs in;
    in.scad = so;
    for (const SvgFile& f : d.svgs) {
        in.sheets += f.name.rfind("panels-", 0) == 0;
        in.plateSheets += f.name.rfind("plates-", 0) == 0;
    }
    in.sheetWidth = plan.sheet.width;
    in.sheetHeight = plan.sheet.height;
    in.plateSheetWidth = plan.plateSheet.width;
    in.plateSheetHeight = plan.plateSheet.height;
    in.prices = plan.prices;
    return billOfMaterials(view, in);
}

// Every file of the folder but the manifest and the STLs: the project, the cut list, the bill
// of materials, the report page over every other file, the glTF, the anchors, the net's PDF
// and each drawing as SVG and DXF.
std::vector<ProjectFile> folderFiles(const CutListView& view, const ScadProject& project,
                                     const ScadOptions& so, Drawings& d, Checked& checked,
                                     const std::vector<BomLine>& bom, bool stl) {
    std::vector<ProjectFile> files = project.files;
    files.push_back({"cutlist.json", cutListJson(view).dump(2) + "\n"});
    files.push_back({"bom.csv", bomCsv(bom)});
    const AnalysisView* analysis = checked.view ? &*checked.view : nullptr;
    ReportView report{view, project.parts, {}, stl, analysis, d.sentence};
    report.bom = &bom;
    for (const SvgFile& f : d.svgs) {
        report.drawings.emplace_back(f.name, f.text);
    }
    for (ProjectFile& f : checked.files) {
        if (f.name.ends_with(".svg")) {
            report.drawings.emplace_back(f.name, f.text);
            // Each drawing as DXF beside it, for laser software and cutting services.
            files.push_back({f.name.substr(0, f.name.size() - 4) + ".dxf", dxfFromSvg(f.text)});
        }
        files.push_back(std::move(f));
    }
    files.push_back({"index.html", reportHtml(report)});
    for (auto& [name, text] : reportScripts()) {
        files.push_back({name, std::move(text)});
    }
    files.push_back({"dome.glb", domeGlb(view, so.strutDiameter)});
    if (!view.dome.groundHubs.empty() && view.cutList.options.frame) {
        files.push_back({"footing.csv", analysis ? footingCsv(*analysis) : footingCsv(view)});
    }
    // The net as one PDF to print at 100%, its sheets in order (issue 24).
    std::vector<std::string> netSheets;
    for (const SvgFile& f : d.svgs) {
        if (f.name.rfind("net-", 0) == 0) {
            netSheets.push_back(f.text);
        }
    }
    if (!netSheets.empty()) {
        files.push_back(
            {"net.pdf", pdfFromSvgs(netSheets, polyhedronName(view.dome.sphere) + " net")});
    }
    for (SvgFile& f : d.svgs) {
        files.push_back({f.name.substr(0, f.name.size() - 4) + ".dxf", dxfFromSvg(f.text)});
        files.push_back({std::move(f.name), std::move(f.text)});
    }
    return files;
}

// The build's summary line: what it wrote, and where the struts end.
void printSummary(const CutListView& view, const ScadProject& project, std::size_t files,
                  const Folder& dir, const std::string& drawingsNote) {
    const CutList& cl = view.cutList;
    std::size_t hubs = 0, panels = 0;
    for (const ProjectPart& part : project.parts) {
        hubs += part.kind == "hub";
        panels += part.kind == "panel";
    }
    if (!cl.options.frame) {
        fmt::print("wrote {} files to {}: {} panel types; {}{}\n", files + 1, dir.path(), panels,
                   cl.options.noFrame, drawingsNote);
        return;
    }
    double nearest = INFINITY, furthest = 0;
    for (const HubType& h : cl.hubs) {
        for (const HubStrut& s : h.struts) {
            nearest = std::min(nearest, s.end);
            furthest = std::max(furthest, s.end);
        }
    }
    const Unit units = view.units;
    const std::string ends =
        cl.hubs.empty() || nearest == furthest
            ? humanLengthWithUnit(furthest, units)
            : humanLength(nearest, units) + " to " + humanLengthWithUnit(furthest, units);
    fmt::print("wrote {} files to {}: {} hub types{}, {} panel types, {} strut types, the frame; "
               "struts end {} from hub centres{}{}\n",
               files + 1, dir.path(), cl.options.flatPlates ? cl.hubs.size() : hubs,
               cl.options.flatPlates ? " (flat plates, cut from sheet)" : "", panels,
               cl.struts.size(), ends,
               cl.options.leastHubOffset ? " (plate hubs: the least that keeps the flattened ends "
                                           "apart; --hub-offset sets more)"
                                         : "",
               drawingsNote);
}

// The folder written (as writeBuild writes it, the STLs' names claimed first), and what
// was done to it said.
void writeFolder(const Folder& dir, const std::vector<ProjectFile>& files, const RebuildPlan& plan,
                 Manifest& manifest, const std::vector<ProjectPart>& parts, bool force,
                 const std::function<void()>& summary) {
    if (!parts.empty()) {
        // The STLs land after the build's files, but a maker's own STL of that name is in the
        // way as any other file would be: found before anything is written (issue 35).
        const std::string stlAside =
            claimOutputs(dir, plan.previous, renderedFiles(dir, parts), force, "build again");
        if (!stlAside.empty()) {
            fmt::print("moved the files in the way of the STLs into {}\n", dir.shown(stlAside));
        }
    }
    const InterruptGuard guard; // until the folder and its manifest agree
    const std::string aside = writeBuild(dir, files, plan, manifest);
    summary();
    std::fflush(stdout);
    if (plan.stale.size() > 0) {
        fmt::print("removed {} file(s) of the previous build that this one does not make\n",
                   plan.stale.size());
    }
    if (!aside.empty()) {
        std::string names;
        for (const std::string& n : plan.replaced) {
            names += (names.empty() ? "" : ", ") + n;
        }
        fmt::print("moved {} file(s) that were changed or not geodome's into {}: {}\n",
                   plan.replaced.size(), dir.shown(aside), names);
    }
    std::fflush(stdout);
}

// --stl: the parts rendered into the folder, each recorded in its manifest as it lands, and
// the bill of materials' filament line filled when every part was.
void renderBuilt(const Folder& dir, const std::vector<ProjectPart>& parts, const BuildPlan& plan,
                 Manifest& manifest, bool allParts) {
    const PrintTotals t = renderParts(dir, parts, plan.render, std::cout,
                                      [&](const std::string& name, const std::string& bytes) {
                                          writeOwned(dir, manifest, name, bytes);
                                      });
    removeUnwritten(dir, &manifest, plateFilesIn(dir), t.plateFiles);
    if (allParts) {
        updateBomFilament(dir, manifest, t.filament, t.mass, t.material, t.sliced, t.tooBig,
                          std::cout);
    }
}

void runBuild(const BuildArgs& b, const CLI::App& cmd) {
    if (!b.poly.given()) {
        throw Usage("build needs KIND M N (gd 3 0), or --from DIR/geodome.json");
    }
    if (b.out.empty()) {
        throw Usage("build needs -o DIR, the folder to write");
    }
    if (b.paper) {
        runPaper(b, cmd);
        return;
    }
    const BuildPlan plan = readPlan(b);
    const BuiltModel model = makeModel(b, plan);
    const CutListView view{model.dome, model.cutList, plan.units};
    const ScadProject project = makeScadProject(view, model.scad);
    if (b.stl) {
        selectParts(project.parts, b.render.only); // a bad --only, before a file is written
    } else if (!b.render.only.empty()) {
        throw Error(ErrorCode::InvalidInput, "--only picks the parts --stl renders: add --stl");
    }
    Drawings drawings = makeDrawings(view, plan, b.net);
    Checked checked = checkStructure(view, plan);
    const std::vector<BomLine> bom = billOf(view, plan, model.scad, drawings);
    const std::vector<ProjectFile> files =
        folderFiles(view, project, model.scad, drawings, checked, bom, b.stl);
    Manifest manifest = describe(cmd, b);
    const Folder dir = Folder::open(b.out, true);
    dir.lock(b.render.wait); // one writer at a time, until the renders are done too
    const RebuildPlan rebuild = planRebuild(dir, files, b.force);
    const std::vector<ProjectPart> parts =
        b.stl ? selectParts(project.parts, b.render.only) : std::vector<ProjectPart>{};
    writeFolder(dir, files, rebuild, manifest, parts, b.force, [&] {
        printSummary(view, project, files.size(), dir, drawings.note);
        if (!checked.note.empty()) {
            fmt::print("analysis.json, forces.svg: {}\n", checked.note.substr(1));
        }
    });
    if (b.stl) {
        renderBuilt(dir, parts, plan, manifest, b.render.only.empty());
    }
}

// What build --from takes from a manifest (issue 21: the manifest is data): the dome's and
// the parts' options, each with the shape of value its declaration gives it. Never a where-
// or-how option (a program path, an output, a job count, --force, --from, --stl, --slice):
// those come from the command line.

// A value from a manifest, for a message: printable ASCII, at most 40 bytes.
std::string shownValue(std::string_view v) {
    std::string out;
    for (char c : v.substr(0, 40)) {
        out += c >= 0x20 && c < 0x7f ? c : '?';
    }
    return v.size() > 40 ? out + "..." : out;
}

// The manifest's arguments, checked against build's declarations: KIND M N, then options.
// Throws Error(InvalidInput) naming the first that is not allowed.
void checkManifestArguments(const Declarations& declared, const std::string& file,
                            const std::vector<std::string>& args) {
    auto refuse = [&](const std::string& why) {
        throw Error(ErrorCode::InvalidInput, file + ": " + why);
    };
    std::size_t positional = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (!a.starts_with("-")) {
            const bool ok = positional == 0 ? (a == "gd" || a == "gp" || a == "GD" || a == "GP")
                                            : onlyOf(a, "0123456789") && a.size() <= 10;
            if (positional >= 3 || !ok) {
                refuse("its arguments hold '" + shownValue(a) +
                       "', which is not KIND M N (gd 3 0) or an option's value");
            }
            ++positional;
            continue;
        }
        const std::optional<ValueShape> shape = declared.manifestShape(a);
        if (!shape) {
            refuse("its arguments hold " + shownValue(a) +
                   ", which a manifest may not carry: it holds only the dome's and the parts' "
                   "options; program paths, -o, -j, --force, --from, --stl and --slice come "
                   "from your command line");
        }
        if (*shape == ValueShape::Flag) {
            continue;
        }
        if (i + 1 >= args.size() || !hasShape(args[i + 1], *shape)) {
            refuse("its arguments give " + a + " the value '" +
                   (i + 1 < args.size() ? shownValue(args[i + 1]) : std::string()) +
                   "', which is not a value of that option");
        }
        ++i;
    }
    if (positional != 3) {
        refuse("its arguments do not start with KIND M N (gd 3 0)");
    }
}

// build --from DIR/geodome.json: the manifest's arguments, into its folder unless -o says
// otherwise; only the where and how options (-o, --force, --stl, --slice, -j, --openscad,
// --wait, --no-sandbox) may join it, from the command line.
void rebuildFrom(const BuildArgs& b, const CLI::App& cmd) {
    for (const CLI::Option* o : cmd.get_options()) {
        const std::string n = o->get_name();
        if (o->count() > 0 && !b.isWhereOrHow(o)) {
            throw Usage("--from rebuilds what the manifest says; give " + n +
                        " in a build without --from");
        }
    }
    const std::filesystem::path file(b.from);
    if (file.filename() != "geodome.json") {
        throw Error(ErrorCode::InvalidInput,
                    "--from takes a build folder's manifest, DIR/geodome.json: got " + b.from);
    }
    const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
    const std::optional<Manifest> m = [&] {
        try {
            return readManifest(Folder::open(folder.string(), false));
        } catch (const OutputError& e) {
            throw Error(ErrorCode::InvalidInput, "--from " + b.from + ": " + e.what());
        }
    }();
    if (!m) {
        throw Error(ErrorCode::InvalidInput, b.from + " does not exist");
    }
    checkManifestArguments(*b.declared, b.from, m->arguments);
    std::vector<std::string> args{"geodome", "build"};
    args.insert(args.end(), m->arguments.begin(), m->arguments.end());
    args.insert(args.end(), {"-o", b.out.empty() ? folder.string() : b.out});
    for (const CLI::Option* o : cmd.get_options()) {
        const std::string n = o->get_name();
        if (o->count() == 0 || !b.isWhereOrHow(o) || n == "--from" || n == "--output") {
            continue;
        }
        if (o->get_items_expected_max() == 0) {
            args.push_back(n);
        } else {
            args.push_back(n);
            args.push_back(o->results().front());
        }
    }
    std::vector<const char*> argv;
    for (const std::string& a : args) {
        argv.push_back(a.c_str());
    }
    CLI::App app;
    const Command rebuild = addBuildCommand(app);
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        throw Error(ErrorCode::InvalidInput,
                    b.from + " has arguments geodome cannot read: " + std::string(e.what()));
    }
    rebuild.run();
}

} // namespace

Command addBuildCommand(CLI::App& app) {
    auto b = std::make_shared<BuildArgs>();
    CLI::App* cmd = app.add_subcommand(
        "build", "write an OpenSCAD project for the dome (hubs, struts, frame, panels, cut list) "
                 "and with --stl render it");
    b->addTo(cmd);
    return {cmd, [b, cmd] { b->from.empty() ? runBuild(*b, *cmd) : rebuildFrom(*b, *cmd); }};
}

} // namespace geodome::cli
