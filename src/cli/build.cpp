// geodome build: the dome's OpenSCAD project, cut list and SVGs in one folder, and with
// --stl its rendered parts.
#include "args.hpp"
#include "build_folder.hpp"
#include "emit/analysis_writer.hpp"
#include "emit/cutlist_writer.hpp"
#include "emit/gltf_writer.hpp"
#include "emit/report_writer.hpp"
#include "emit/scad_project.hpp"
#include "emit/svg_writer.hpp"
#include "openscad_runner.hpp"
#include "output_file.hpp"

#include <cmath>
#include <cstdio>
#include <fmt/core.h>
#include <iostream>
#include <memory>
#include <optional>

namespace geodome::cli {
namespace {

constexpr std::size_t kAutoNetSheets = 20; // --net auto writes a net on at most this many

// The OpenSCAD project's options.
struct BuildArgs {
    PolyhedronArgs poly;
    FabricationArgs fab;
    std::string strutDiameter = "21.3mm", clearance = "0.3mm", socketDepth = "30mm", wall = "3mm",
                boltHole = "0", core = "sphere", hubStyle = "socket", out, sheet, margin = "10mm",
                gap = "3mm", tabHeight = "6mm", minTab = "4mm", net = "auto", supportFree = "on";
    std::string from; // a manifest to rebuild from
    bool labels = false, stl = false, tabs = false, force = false;
    int frameSides = 16;
    double nodeSize = 1.25;
    RenderArgs render;
    AnalysisArgs analysis;

    void addTo(CLI::App* cmd) {
        poly.addTo(cmd, false); // not with --from
        cmd->add_option("--from", from,
                        "rebuild from a build folder's manifest, DIR/geodome.json (into DIR "
                        "unless -o is given)");
        cmd->add_flag("--force", force,
                      "replace files edited since geodome wrote them, and files geodome did not "
                      "write");
        fab.addTo(cmd);
        analysis.addTo(cmd, false);
        cmd->add_option("--strut-diameter", strutDiameter, "outer diameter of the struts")
            ->capture_default_str();
        cmd->add_option("--clearance", clearance, "added to each socket's radius")
            ->capture_default_str();
        cmd->add_option("--socket-depth", socketDepth, "how far a strut goes into its socket")
            ->capture_default_str();
        cmd->add_option("--wall", wall, "socket wall thickness")->capture_default_str();
        cmd->add_option("--bolt-hole", boltHole,
                        "diameter of a bolt hole across each socket; 0 for none")
            ->capture_default_str();
        cmd->add_option("--core", core, "hub core: sphere or cylinder")
            ->option_text("sphere|cylinder")
            ->capture_default_str();
        cmd->add_option("--support-free", supportFree,
                        "on (the default): socket hubs that print without support (teardrop bores, "
                        "each socket "
                        "built down to the bed, a flat-bottomed core), written standing on the "
                        "bed; off: round hubs in the hub's own frame")
            ->option_text("on|off")
            ->capture_default_str();
        cmd->add_flag("--labels", labels,
                      "engrave hub and strut names on the hubs (slower to render)");
        cmd->add_option("--hub-style", hubStyle,
                        "socket (printed sockets) or plate (bolted plates, "
                        "flattened conduit)")
            ->option_text("socket|plate")
            ->capture_default_str();
        cmd->add_option("--frame-sides", frameSides, "sides of each strut in the fused frame")
            ->capture_default_str();
        cmd->add_option("--node-size", nodeSize,
                        "frame node size, as a multiple of the least that keeps struts apart")
            ->capture_default_str();
        cmd->add_option("--sheet", sheet,
                        "sheet size WxH for panel sheets and nets, in mm unless a unit "
                        "follows: 600x400, 24x12in (default 600x400)");
        cmd->add_option("--margin", margin, "no cut nearer the sheet's edge than this")
            ->capture_default_str();
        cmd->add_option("--gap", gap, "space between panels on a sheet")->capture_default_str();
        cmd->add_flag("--tabs", tabs, "glue tabs on the net");
        cmd->add_option("--tab-height", tabHeight, "a glue tab's height where there is room")
            ->capture_default_str();
        cmd->add_option("--min-tab", minTab,
                        "no glue tab is lower: where one has no room, the net is cut apart "
                        "there instead")
            ->capture_default_str();
        cmd->add_option(
               "--net", net,
               "write the foldable net: on, off, or auto (the default: only when it fits on at "
               "most 20 sheets)")
            ->option_text("auto|on|off")
            ->capture_default_str();
        cmd->add_option("-o,--output", out, "the project folder to write");
        cmd->add_flag("--stl", stl,
                      "also render every hub, panel and the frame to STL with openscad");
        render.addTo(cmd);
    }
};

// Options that say where and how, not what: a manifest does not record them.
bool isWhereOrHow(const CLI::Option* o) {
    const std::string n = o->get_name();
    return n == "--help" || n == "--output" || n == "--force" || n == "--from" || n == "--jobs" ||
           n == "--openscad";
}

std::string shellQuoted(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789-_./=:,+@%") == std::string::npos) {
        return s;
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
        if (isWhereOrHow(o)) {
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
        m.command += " " + shellQuoted(a);
    }
    m.command += " -o " + shellQuoted(b.out);
    return m;
}

void runBuild(const BuildArgs& b, const CLI::App& cmd) {
    if (b.poly.kind.empty() || b.poly.m.empty() || b.poly.n.empty()) {
        throw Usage("build needs KIND M N (gd 3 0), or --from DIR/geodome.json");
    }
    if (b.out.empty()) {
        throw Usage("build needs -o DIR, the folder to write");
    }
    const Unit units = b.fab.outputUnits(b.poly);
    ScadOptions so;
    so.strutDiameter = parseLength(b.strutDiameter, units, "--strut-diameter");
    so.clearance = parseLength(b.clearance, units, "--clearance");
    so.socketDepth = parseLength(b.socketDepth, units, "--socket-depth");
    so.wall = parseLength(b.wall, units, "--wall");
    so.boltHole = parseLength(b.boltHole, units, "--bolt-hole");
    so.labels = b.labels;
    if (b.supportFree != "on" && b.supportFree != "off") {
        throw Error(ErrorCode::InvalidInput,
                    "--support-free must be on or off: got '" + b.supportFree + "'");
    }
    so.supportFree = b.supportFree == "on";
    if (b.core != "sphere" && b.core != "cylinder") {
        throw Error(ErrorCode::InvalidInput,
                    "--core must be sphere or cylinder: got '" + b.core + "'");
    }
    so.cylinderCore = b.core == "cylinder";
    if (b.hubStyle != "socket" && b.hubStyle != "plate") {
        throw Error(ErrorCode::InvalidInput,
                    "--hub-style must be socket or plate: got '" + b.hubStyle + "'");
    }
    so.plateHubs = b.hubStyle == "plate";
    so.frameSides = b.frameSides;
    so.nodeFactor = b.nodeSize;
    FabricationOptions fo = b.fab.fabrication(units);
    so.panelThickness =
        fo.panelThickness > 0 ? fo.panelThickness : parseLength("3mm", units, "--panel-thickness");
    fo.panelThickness = so.panelThickness;
    SheetOptions sheet;
    const auto [sw, sh] = parseSheet(b.sheet.empty() ? "600x400" : b.sheet, units);
    sheet.width = sw;
    sheet.height = sh;
    sheet.margin = parseLength(b.margin, units, "--margin");
    sheet.gap = parseLength(b.gap, units, "--gap");
    sheet.kerf = fo.kerf;
    sheet.units = units;
    NetOptions netOptions;
    netOptions.sheet = sheet;
    netOptions.tabs = b.tabs;
    netOptions.tabHeight = parseLength(b.tabHeight, units, "--tab-height");
    netOptions.minTabHeight = parseLength(b.minTab, units, "--min-tab");
    if (!(netOptions.tabHeight > 0)) {
        throw Error(ErrorCode::InvalidInput, "--tab-height must be a length > 0");
    }
    if (!(netOptions.minTabHeight > 0) || netOptions.minTabHeight > netOptions.tabHeight) {
        throw Error(ErrorCode::InvalidInput,
                    "--min-tab must be a length > 0 and at most --tab-height (" +
                        formatLength(netOptions.tabHeight, units) + "): got " +
                        formatLength(netOptions.minTabHeight, units));
    }
    if (b.net != "auto" && b.net != "on" && b.net != "off") {
        throw Error(ErrorCode::InvalidInput, "--net must be auto, on or off: got '" + b.net + "'");
    }
    const RenderOptions ro = b.render.options();
    if (b.stl) {
        findOpenscad(ro.openscad); // fail before writing anything
        if (ro.slice) {
            findSlicer();
        }
    } else if (ro.slice) {
        throw Error(ErrorCode::InvalidInput, "--slice slices the rendered hubs: add --stl");
    }

    // The structural check's options, read before the work.
    std::optional<AnalysisOptions> analysisOptions;
    std::vector<LoadCase> loadCases;
    if (b.analysis.given()) {
        analysisOptions = b.analysis.options();
        loadCases = b.analysis.cases();
    } else if (!b.analysis.section.empty() || !b.analysis.material.empty()) {
        throw Error(ErrorCode::InvalidInput,
                    "--section and --material are for the structural check: add a --load");
    }

    const Polyhedron p = b.poly.build(units);
    const Dome dome = makeDome(p, b.fab.dome(units));
    if (!so.plateHubs) {
        if (fo.hubOffset > 0) {
            throw Error(ErrorCode::InvalidInput, "--hub-offset does not apply to socket hubs, "
                                                 "whose sockets set it; use --hub-style plate");
        }
        fo.hubOffset = socketHubOffset(dome, so);
        const double limit = largestSocketStrutDiameter(dome, so, fo.overlap);
        if (so.strutDiameter >= limit) {
            double widest = limit; // rounded down to 4 digits, so the number shown fits
            if (widest > 0) {
                const double step = std::pow(10.0, std::floor(std::log10(widest)) - 3);
                widest = std::floor(widest / step) * step;
            }
            throw Error(ErrorCode::InvalidInput,
                        "--strut-diameter " + formatLength(so.strutDiameter, units) +
                            " is too thick for this dome's socket hubs: the shortest strut would "
                            "have no length left between them; " +
                            (widest > 0 ? "at most " + formatLength(widest, units) + " fits"
                                        : "no diameter fits with this --wall and --clearance") +
                            " (or use a larger --radius)");
        }
    }
    const CutList cl = makeCutList(dome, fo);
    const CutListView view{dome, cl, units};
    const ScadProject project = makeScadProject(view, so);
    const std::string cutJson = cutListJson(view).dump(2) + "\n";
    // Panel sheets and nets need panels that fit the sheet: a --sheet that is too small is an
    // error; the default sheet is only skipped, with a note, for a dome too big to cut from it.
    checkSheetOptions(sheet);
    std::vector<SvgFile> svgs{schematicSvg(view, sheet)};
    std::string svgNote, sheetsSentence;
    try {
        const SheetLayout layout = layOutPanels(dome, cl, sheet);
        for (SvgFile& f : panelSheetsSvg(view, layout, sheet)) {
            svgs.push_back(std::move(f));
        }
        svgNote = fmt::format("; {} panel sheet(s), {:.0f}% of their area used", layout.sheetCount,
                              100 * layout.usedFraction);
        if (b.net != "off") {
            const Net net = unfoldNet(dome, netOptions);
            if (b.net == "on" || net.sheetCount <= kAutoNetSheets) {
                for (SvgFile& f : netSvg(view, net, netOptions)) {
                    svgs.push_back(std::move(f));
                }
                svgNote += fmt::format("; a net on {} sheet(s) in {} piece(s)", net.sheetCount,
                                       net.pieces.size());
                sheetsSentence = fmt::format(
                    "The net: {} pieces on {} sheets{}; glue them in number order, P1 first.",
                    net.pieces.size(), net.sheetCount,
                    netOptions.tabs
                        ? fmt::format(", a tab on each of its {} glued pairs", net.gluedPairs)
                        : "");
                if (netOptions.tabs && net.tabsShort > 0) {
                    svgNote +=
                        fmt::format(" ({} glued pairs' edges are too short for a {} tab: "
                                    "they get the tallest that fits)",
                                    net.tabsShort, formatLength(netOptions.minTabHeight, units));
                }
            } else {
                svgNote += fmt::format("; no net: it would take {} sheets in {} pieces, more "
                                       "than the {} of --net auto (--net on writes it)",
                                       net.sheetCount, net.pieces.size(), kAutoNetSheets);
            }
        }
    } catch (const Error& e) {
        if (!b.sheet.empty()) {
            throw;
        }
        svgNote = "; no panel sheets or net: the panels do not fit the default 600x400 mm sheet "
                  "(set --sheet)";
    }

    // The anchor plan, for a dome with a ground ring, on the sheet as the rest.
    if (!dome.groundHubs.empty()) {
        try {
            svgs.push_back(footingSvg(view, sheet));
        } catch (const Error& e) {
            if (!b.sheet.empty()) {
                throw;
            }
            svgNote += "; no footing.svg: the anchor plan does not fit the default 600x400 mm "
                       "sheet at 1:100 (set --sheet)";
        }
    }
    // With --load, the structural check too (a mechanism stops the build before a file).
    std::vector<ProjectFile> analysisFiles;
    std::string analysisNote;
    std::optional<Analysis> analysis;
    std::optional<AnalysisView> analysisView;
    if (analysisOptions) {
        analysis = analyze(dome, cl, *analysisOptions, loadCases);
        analysisView.emplace(
            AnalysisView{view, analysis->model, analysis->options, analysis->cases});
        analysisFiles.push_back({"analysis.json", analysisJson(*analysisView).dump(2) + "\n"});
        analysisFiles.push_back({"forces.svg", forcesSvg(*analysisView, sheet).text});
        analysisNote = "\n" + summarize(*analysisView).verdict;
    }
    std::vector<ProjectFile> files = project.files;
    files.push_back({"cutlist.json", cutJson});
    // The report page, its scripts and the glTF, over every other file.
    ReportView report{
        view, project.parts, {}, b.stl, analysisView ? &*analysisView : nullptr, sheetsSentence};
    for (const SvgFile& f : svgs) {
        report.drawings.push_back(f.name);
    }
    for (ProjectFile& f : analysisFiles) {
        if (f.name.ends_with(".svg")) {
            report.drawings.push_back(f.name);
        }
        files.push_back(std::move(f));
    }
    files.push_back({"index.html", reportHtml(report)});
    for (auto& [name, text] : reportScripts()) {
        files.push_back({name, std::move(text)});
    }
    files.push_back({"dome.glb", domeGlb(view, so.strutDiameter)});
    if (!dome.groundHubs.empty()) {
        files.push_back({"footing.csv", footingCsv(view)});
    }
    for (SvgFile& f : svgs) {
        files.push_back({std::move(f.name), std::move(f.text)});
    }
    const std::filesystem::path dir = makeFolder(b.out);
    const RebuildPlan plan = planRebuild(dir, files, b.force);
    const InterruptGuard guard; // until the folder and its manifest agree
    Manifest manifest = describe(cmd, b);
    writeBuild(dir, files, plan, manifest);
    std::size_t hubs = 0, panels = 0;
    for (const ProjectPart& part : project.parts) {
        hubs += part.kind == "hub";
        panels += part.kind == "panel";
    }
    fmt::print("wrote {} files to {}: {} hub types, {} panel types, {} strut types, the frame; "
               "struts end {} {} from hub centres{}\n",
               files.size() + 1, dir.string(), hubs, panels, cl.struts.size(),
               humanLength(fo.hubOffset, units), unitName(units), svgNote);
    if (!analysisNote.empty()) {
        fmt::print("analysis.json, forces.svg: {}\n", analysisNote.substr(1));
    }
    std::fflush(stdout);
    if (plan.stale.size() > 0) {
        fmt::print("removed {} file(s) of the previous build that this one does not make\n",
                   plan.stale.size());
    }
    std::fflush(stdout);
    if (b.stl) {
        renderParts(dir, project.parts, ro, std::cout,
                    [&](const std::string& name, const std::string& bytes) {
                        manifest.record(name, bytes);
                        writeManifest(dir, manifest);
                    });
    }
}

// build --from DIR/geodome.json: the manifest's arguments, into its folder unless -o says
// otherwise; only -o, --force, --stl, -j and --openscad may join it.
void rebuildFrom(const BuildArgs& b, const CLI::App& cmd) {
    for (const CLI::Option* o : cmd.get_options()) {
        const std::string n = o->get_name();
        if (o->count() > 0 && !isWhereOrHow(o) && n != "--stl") {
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
    const std::optional<Manifest> m = readManifest(folder);
    if (!m) {
        throw Error(ErrorCode::InvalidInput, b.from + " does not exist");
    }
    std::vector<std::string> args{"geodome", "build"};
    args.insert(args.end(), m->arguments.begin(), m->arguments.end());
    args.insert(args.end(), {"-o", b.out.empty() ? folder.string() : b.out});
    if (b.force) {
        args.push_back("--force");
    }
    if (b.stl) {
        args.push_back("--stl");
    }
    if (b.render.jobs != 0) {
        args.insert(args.end(), {"-j", std::to_string(b.render.jobs)});
    }
    if (!b.render.openscad.empty()) {
        args.insert(args.end(), {"--openscad", b.render.openscad});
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
