// geodome build: the dome's OpenSCAD project, cut list and SVGs in one folder, and with
// --stl its rendered parts.
#include "args.hpp"
#include "emit/cutlist_writer.hpp"
#include "emit/scad_project.hpp"
#include "emit/svg_writer.hpp"
#include "openscad_runner.hpp"
#include "output_file.hpp"

#include <cstdio>
#include <fmt/core.h>
#include <iostream>
#include <memory>

namespace geodome::cli {
namespace {

// The OpenSCAD project's options.
struct BuildArgs {
    PolyhedronArgs poly;
    FabricationArgs fab;
    std::string strutDiameter = "21.3mm", clearance = "0.3mm", socketDepth = "30mm", wall = "3mm",
                boltHole = "0", core = "sphere", hubStyle = "socket", out, sheet, margin = "10mm",
                gap = "3mm", tabHeight = "6mm";
    bool labels = false, stl = false, tabs = false;
    int frameSides = 16;
    double nodeSize = 1.25;
    RenderArgs render;

    void addTo(CLI::App* cmd) {
        poly.addTo(cmd);
        fab.addTo(cmd);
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
        cmd->add_option("--core", core, "hub core: sphere or cylinder")->capture_default_str();
        cmd->add_flag("--labels", labels,
                      "engrave hub and strut names on the hubs (slower to render)");
        cmd->add_option("--hub-style", hubStyle,
                        "socket (printed sockets) or plate (bolted plates, "
                        "flattened conduit)")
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
        cmd->add_option("-o,--output", out, "the project folder to write")->required();
        cmd->add_flag("--stl", stl,
                      "also render every hub, panel and the frame to STL with openscad");
        render.addTo(cmd);
    }
};

void runBuild(const BuildArgs& b) {
    const Unit units = b.fab.outputUnits(b.poly);
    ScadOptions so;
    so.strutDiameter = parseLength(b.strutDiameter, units, "--strut-diameter");
    so.clearance = parseLength(b.clearance, units, "--clearance");
    so.socketDepth = parseLength(b.socketDepth, units, "--socket-depth");
    so.wall = parseLength(b.wall, units, "--wall");
    so.boltHole = parseLength(b.boltHole, units, "--bolt-hole");
    so.labels = b.labels;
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
    NetOptions netOptions;
    netOptions.sheet = sheet;
    netOptions.tabs = b.tabs;
    netOptions.tabHeight = parseLength(b.tabHeight, units, "--tab-height");
    netOptions.minTabHeight =
        std::min(netOptions.tabHeight, parseLength("1mm", units, "--tab-height"));
    if (!(netOptions.tabHeight > 0)) {
        throw Error(ErrorCode::InvalidInput, "--tab-height must be a length > 0");
    }
    const RenderOptions ro = b.render.options();
    if (b.stl) {
        findOpenscad(ro.openscad); // fail before writing anything
    }

    const Polyhedron p = b.poly.build(units);
    const Dome dome = makeDome(p, b.fab.dome());
    if (!so.plateHubs) {
        if (fo.hubOffset > 0) {
            throw Error(ErrorCode::InvalidInput, "--hub-offset does not apply to socket hubs, "
                                                 "whose sockets set it; use --hub-style plate");
        }
        fo.hubOffset = socketHubOffset(dome, so);
    }
    const CutList cl = makeCutList(dome, fo);
    const CutListView view{dome, cl, units};
    const ScadProject project = makeScadProject(view, so);
    const std::string cutJson = cutListJson(view).dump(2) + "\n";
    // Panel sheets and nets need panels that fit the sheet: a --sheet that is too small is an
    // error; the default sheet is only skipped, with a note, for a dome too big to cut from it.
    checkSheetOptions(sheet);
    std::vector<SvgFile> svgs{schematicSvg(view, sheet)};
    std::string svgNote;
    try {
        const SheetLayout layout = layOutPanels(dome, cl, sheet);
        for (SvgFile& f : panelSheetsSvg(view, layout, sheet)) {
            svgs.push_back(std::move(f));
        }
        const Net net = unfoldNet(dome, netOptions);
        for (SvgFile& f : netSvg(view, net, netOptions)) {
            svgs.push_back(std::move(f));
        }
        svgNote = fmt::format(
            "; {} panel sheet(s), {:.0f}% of their area used; a net on {} sheet(s) in {} piece(s)",
            layout.sheetCount, 100 * layout.usedFraction, net.sheetCount, net.pieces.size());
        if (net.tabsLeftOut > 0) {
            svgNote += fmt::format(" ({} glued pairs had no room for a tab)", net.tabsLeftOut);
        }
    } catch (const Error& e) {
        if (!b.sheet.empty()) {
            throw;
        }
        svgNote = "; no panel sheets or net: the panels do not fit the default 600x400 mm sheet "
                  "(set --sheet)";
    }

    const std::filesystem::path dir = makeFolder(b.out);
    for (const ProjectFile& f : project.files) {
        writeFileAtomically(dir / f.name, [&](std::ostream& out) { out << f.text; });
    }
    writeFileAtomically(dir / "cutlist.json", [&](std::ostream& out) { out << cutJson; });
    for (const SvgFile& f : svgs) {
        writeFileAtomically(dir / f.name, [&](std::ostream& out) { out << f.text; });
    }
    std::size_t hubs = 0, panels = 0;
    for (const ProjectPart& part : project.parts) {
        hubs += part.kind == "hub";
        panels += part.kind == "panel";
    }
    fmt::print("wrote {} files to {}: {} hub types, {} panel types, {} strut types, the frame; "
               "struts end {} {} from hub centres{}\n",
               project.files.size() + 1 + svgs.size(), dir.string(), hubs, panels, cl.struts.size(),
               humanLength(fo.hubOffset, units), unitName(units), svgNote);
    std::fflush(stdout);
    if (b.stl) {
        renderParts(dir, project.parts, ro, std::cout);
    }
}

} // namespace

Command addBuildCommand(CLI::App& app) {
    auto b = std::make_shared<BuildArgs>();
    CLI::App* cmd = app.add_subcommand(
        "build", "write an OpenSCAD project for the dome (hubs, struts, frame, panels, cut list) "
                 "and with --stl render it");
    b->addTo(cmd);
    return {cmd, [b] { runBuild(*b); }};
}

} // namespace geodome::cli
