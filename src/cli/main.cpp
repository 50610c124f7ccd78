// geodome's command line: the only place that reads argv and decides where files go.
//
// Exit codes: 0 done; 1 internal error; 2 bad input or usage; 3 too large for memory;
// 4 an output could not be written; 5 openscad is missing or a render failed. Every error is
// one line on stderr.
#include "core/core.hpp"
#include "emit/cutlist_writer.hpp"
#include "emit/mesh_writer.hpp"
#include "emit/scad_project.hpp"
#include "emit/svg_writer.hpp"
#include "fab/fab.hpp"
#include "output_file.hpp"
#include "render.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <sstream>
#include <string>

namespace geodome::cli {
namespace {

enum Exit { kOk = 0, kInternal = 1, kBadInput = 2, kTooLarge = 3, kOutput = 4, kTool = 5 };

struct Usage : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A whole number >= 0 as the user typed it; the range check is checkIndices'.
std::int64_t parseIndex(const std::string& name, const std::string& text) {
    std::int64_t v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec == std::errc::result_out_of_range) {
        throw Error(ErrorCode::TooLarge, name + " is far too large: got " + text);
    }
    if (ec != std::errc() || ptr != end) {
        throw Error(ErrorCode::InvalidInput,
                    "m and n must be whole numbers >= 0, not both 0: got " + name + "=" + text);
    }
    return v;
}

PolyhedronKind parseKind(const std::string& text) {
    if (text == "gd" || text == "GD") {
        return PolyhedronKind::Geodesic;
    }
    if (text == "gp" || text == "GP") {
        return PolyhedronKind::Goldberg;
    }
    throw Error(ErrorCode::InvalidInput,
                "the kind must be gd (geodesic) or gp (Goldberg): got '" + text + "'");
}

DualMode parseDual(const std::string& text) {
    if (text == "planar") {
        return DualMode::Planar;
    }
    if (text == "centroid") {
        return DualMode::Centroid;
    }
    throw Error(ErrorCode::InvalidInput, "--dual must be planar or centroid: got '" + text + "'");
}

// What every subcommand that makes a polyhedron takes.
struct PolyhedronArgs {
    std::string kind, m, n;
    std::string radius = "1";
    std::string dual = "planar";

    void addTo(CLI::App* cmd) {
        cmd->add_option("kind", kind, "gd (geodesic polyhedron) or gp (Goldberg polyhedron)")
            ->required();
        cmd->add_option("m", m, "first index, a whole number >= 0")->required();
        cmd->add_option("n", n, "second index, a whole number >= 0 (n > m mirrors GD(n,m))")
            ->required();
        cmd->add_option("--radius,-r", radius,
                        "GD: sphere through every vertex; GP: sphere every face touches. A "
                        "length, with an optional unit: 2.5m, 1200mm, 96in")
            ->capture_default_str();
        cmd->add_option("--dual", dual,
                        "GP only: planar (flat faces, polar reciprocal) or centroid "
                        "(vertices on the sphere)")
            ->capture_default_str();
    }

    /// The unit the radius was typed in, if any ("2.5m" -> m).
    std::optional<Unit> radiusUnit() const {
        const auto at = radius.find_first_not_of("0123456789.+-eE");
        return at == std::string::npos ? std::nullopt : parseUnit(radius.substr(at));
    }

    /// The polyhedron with its radius in `units` (a bare radius is already in them).
    Polyhedron build(Unit units) const {
        const PolyhedronKind k = parseKind(kind);
        const std::int64_t mi = parseIndex("m", m), ni = parseIndex("n", n);
        checkIndices(mi, ni);
        const DualMode d = parseDual(dual);
        const double r = parseLength(radius, units, "--radius");
        if (k == PolyhedronKind::Geodesic) {
            return buildGeodesic(static_cast<int>(mi), static_cast<int>(ni), {r});
        }
        return buildGoldberg(static_cast<int>(mi), static_cast<int>(ni), {r, d});
    }
    /// For mesh files: the radius in the unit it was typed in.
    Polyhedron build() const { return build(radiusUnit().value_or(Unit::Metre)); }
};

// A fraction as makers write it: 5/8, 0.6, 1/2.
double parseFraction(const std::string& text) {
    auto number = [&](std::string_view t) {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
            throw Error(ErrorCode::InvalidInput,
                        "--cut must be a fraction of the height in (0, 1], like 5/8 or 0.6: got '" +
                            text + "'");
        }
        return v;
    };
    const auto slash = text.find('/');
    if (slash == std::string::npos) {
        return number(text);
    }
    const double den = number(std::string_view(text).substr(slash + 1));
    if (den == 0) {
        throw Error(ErrorCode::InvalidInput, "--cut has a zero denominator: got '" + text + "'");
    }
    return number(std::string_view(text).substr(0, slash)) / den;
}

Up parseUp(const std::string& text) {
    if (text == "vertex") {
        return Up::Vertex;
    }
    if (text == "face") {
        return Up::Face;
    }
    if (text == "edge") {
        return Up::Edge;
    }
    throw Error(ErrorCode::InvalidInput, "--up must be vertex, face or edge: got '" + text + "'");
}

// What the cut list takes beyond the polyhedron.
struct FabricationArgs {
    std::string units, up = "vertex", cut, hubOffset = "0", overlap = "0", panelThickness = "0",
                       stock, kerf = "0";
    bool flatBase = false;

    void addTo(CLI::App* cmd) {
        cmd->add_option("--units", units,
                        "output units: mm, cm, m, in, ft (default: the radius's unit, else m)");
        cmd->add_option("--up", up, "on top: vertex (GD: 5-valent hub; GP: pentagon), face or edge")
            ->capture_default_str();
        cmd->add_option("--cut", cut,
                        "keep this fraction of the sphere's height (5/8, 0.6), cut at the nearest "
                        "ring of hubs with a clean base");
        cmd->add_flag("--flat-base", flatBase, "GD: move the base hubs onto one level plane");
        cmd->add_option("--hub-offset", hubOffset, "length taken off each strut end")
            ->capture_default_str();
        cmd->add_option("--overlap", overlap, "length added at each strut end (flattened conduit)")
            ->capture_default_str();
        cmd->add_option("--panel-thickness", panelThickness,
                        "panel thickness, for edge bevels and inner outlines")
            ->capture_default_str();
        cmd->add_option("--stock", stock, "stock length to plan strut cuts from");
        cmd->add_option("--kerf", kerf, "saw kerf per cut")->capture_default_str();
    }

    Unit outputUnits(const PolyhedronArgs& poly) const {
        if (units.empty()) {
            return poly.radiusUnit().value_or(Unit::Metre);
        }
        const auto u = parseUnit(units);
        if (!u) {
            throw Error(ErrorCode::InvalidInput,
                        "--units must be mm, cm, m, in or ft: got '" + units + "'");
        }
        return *u;
    }

    DomeOptions dome() const {
        DomeOptions o;
        o.up = parseUp(up);
        if (!cut.empty()) {
            o.cut = parseFraction(cut);
        }
        o.flatBase = flatBase;
        return o;
    }

    FabricationOptions fabrication(Unit u) const {
        FabricationOptions o;
        o.hubOffset = parseLength(hubOffset, u, "--hub-offset");
        o.overlap = parseLength(overlap, u, "--overlap");
        o.panelThickness = parseLength(panelThickness, u, "--panel-thickness");
        if (!stock.empty()) {
            o.stock = parseLength(stock, u, "--stock");
        }
        o.kerf = parseLength(kerf, u, "--kerf");
        return o;
    }
};

void printInfo(const Polyhedron& p) {
    const Adjacency adj = computeAdjacency(p);
    const char* kind = p.kind == PolyhedronKind::Geodesic ? "GD" : "GP";
    fmt::print("{}({},{})  class {}  T = {}\n", kind, p.m, p.n, polyhedronClass(p.m, p.n),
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
        {3, "triangles"}, {5, "pentagons"}, {6, "hexagons"}};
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
    if (p.kind == PolyhedronKind::Goldberg) {
        fmt::print("faces {} ({} dual): largest corner distance from a face's plane {:.3g}\n",
                   p.dual == DualMode::Planar ? "planar" : "not planar",
                   p.dual == DualMode::Planar ? "planar" : "centroid", maxFaceDeviation(p));
    }
}

// The OpenSCAD project's options.
struct BuildArgs {
    std::string strutDiameter = "21.3mm", clearance = "0.3mm", socketDepth = "30mm", wall = "3mm",
                boltHole = "0", core = "sphere", hubStyle = "socket", out, openscad, sheet,
                margin = "10mm", gap = "3mm", tabHeight = "6mm";
    bool labels = false, stl = false, tabs = false;
    int frameSides = 16, jobs = 0;
    double nodeSize = 1.25;

    void addTo(CLI::App* cmd) {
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
        addRenderOptions(cmd);
    }
    void addRenderOptions(CLI::App* cmd) {
        cmd->add_option("-j,--jobs", jobs, "renders at once (default: the number of cores)");
        cmd->add_option("--openscad", openscad, "the openscad binary (default: the one on PATH)");
    }
    RenderOptions render() const {
        if (jobs < 0) {
            throw Error(ErrorCode::InvalidInput, "-j must be a whole number >= 1");
        }
        return {openscad, jobs};
    }
};

std::filesystem::path makeFolder(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        throw OutputError("cannot write to folder " + dir + ": " +
                          (ec ? ec.message() : std::string("not a folder")));
    }
    return dir;
}

// "600x400", "24x12in": a sheet in mm unless a unit follows, converted to `units`.
std::pair<double, double> parseSheet(const std::string& text, Unit units) {
    const auto x = text.find('x');
    if (x == std::string::npos) {
        throw Error(ErrorCode::InvalidInput,
                    "--sheet must be WxH, like 600x400 or 24x12in: got '" + text + "'");
    }
    std::string w = text.substr(0, x), h = text.substr(x + 1);
    const auto at = h.find_first_not_of("0123456789.");
    const std::string unit = at == std::string::npos ? "mm" : h.substr(at);
    if (w.empty() || w.find_first_not_of("0123456789.") != std::string::npos) {
        throw Error(ErrorCode::InvalidInput,
                    "--sheet must be WxH, like 600x400 or 24x12in: got '" + text + "'");
    }
    h = h.substr(0, at);
    return {parseLength(w + unit, units, "--sheet width"),
            parseLength(h + unit, units, "--sheet height")};
}

void runBuild(const PolyhedronArgs& poly, const FabricationArgs& fab, const BuildArgs& b) {
    const Unit units = fab.outputUnits(poly);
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
    FabricationOptions fo = fab.fabrication(units);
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
    const RenderOptions ro = b.render();
    if (b.stl) {
        findOpenscad(ro.openscad); // fail before writing anything
    }

    const Polyhedron p = poly.build(units);
    const Dome dome = makeDome(p, fab.dome());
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

void runRender(const std::string& dirText, const BuildArgs& b) {
    const std::filesystem::path dir(dirText);
    std::ifstream in(dir / "parts.csv");
    if (!in) {
        throw Error(ErrorCode::InvalidInput,
                    dir.string() + " has no parts.csv: make it with geodome build");
    }
    std::ostringstream text;
    text << in.rdbuf();
    renderParts(dir, parsePartsCsv(text.str()), b.render(), std::cout);
}

// To a file (atomically) or, for "" and "-", to standard output.
void writeText(const std::string& path, const std::string& text) {
    if (path.empty() || path == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        if (std::fflush(stdout) != 0) {
            throw OutputError("cannot write to standard output");
        }
        return;
    }
    writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

void writeCsvFiles(const std::string& dir, const CutListView& view) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        throw OutputError("cannot write to folder " + dir + ": " +
                          (ec ? ec.message() : std::string("not a folder")));
    }
    // Make all three before writing any, so a failure leaves none half-done.
    const std::string struts = strutsCsv(view), hubs = hubsCsv(view), panels = panelsCsv(view);
    const std::filesystem::path d(dir);
    writeText((d / "struts.csv").string(), struts);
    writeText((d / "hubs.csv").string(), hubs);
    writeText((d / "panels.csv").string(), panels);
}

int run(int argc, char** argv) {
    CLI::App app{"geodome: geodesic domes and Goldberg polyhedra, GD(m,n) and GP(m,n), for "
                 "makers"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "geodome 0.1.0");

    PolyhedronArgs exportArgs;
    std::string format, outPath;
    CLI::App* exportCmd =
        app.add_subcommand("export", "write the polyhedron as OFF, OBJ or JSON mesh");
    exportArgs.addTo(exportCmd);
    exportCmd->add_option("--format,-f", format, "off, obj or json")->required();
    exportCmd->add_option("-o,--output", outPath, "output file (default: standard output)");

    PolyhedronArgs infoArgs;
    FabricationArgs infoFab;
    std::string csvDir;
    CLI::App* infoCmd = app.add_subcommand(
        "info", "print a summary (T, class, counts, edge lengths, planarity) and the cut list "
                "as tables");
    infoArgs.addTo(infoCmd);
    infoFab.addTo(infoCmd);
    infoCmd->add_option("--csv", csvDir, "also write struts.csv, hubs.csv, panels.csv here");

    PolyhedronArgs cutArgs;
    FabricationArgs cutFab;
    std::string cutOut;
    CLI::App* cutCmd = app.add_subcommand(
        "cutlist", "print the cut list as JSON (schema geodome.cutlist/1): struts, hubs, "
                   "panels, cutting plan");
    cutArgs.addTo(cutCmd);
    cutFab.addTo(cutCmd);
    cutCmd->add_option("-o,--output", cutOut, "output file (default: standard output)");

    PolyhedronArgs buildPoly;
    FabricationArgs buildFab;
    BuildArgs build;
    CLI::App* buildCmd = app.add_subcommand(
        "build", "write an OpenSCAD project for the dome (hubs, struts, frame, panels, cut list) "
                 "and with --stl render it");
    buildPoly.addTo(buildCmd);
    buildFab.addTo(buildCmd);
    build.addTo(buildCmd);

    BuildArgs renderArgs;
    std::string renderDir;
    CLI::App* renderCmd =
        app.add_subcommand("render", "render a build folder's parts to STL with openscad");
    renderCmd->add_option("dir", renderDir, "a folder written by geodome build")->required();
    renderArgs.addRenderOptions(renderCmd);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        throw Usage(e.what());
    }

    if (*exportCmd) {
        const auto fmtKind = parseMeshFormat(format);
        if (!fmtKind) {
            throw Error(ErrorCode::InvalidInput,
                        "--format must be off, obj or json: got '" + format + "'");
        }
        const Polyhedron p = exportArgs.build();
        if (outPath.empty() || outPath == "-") {
            std::ios::sync_with_stdio(false);
            writeMesh(std::cout, p, *fmtKind);
            std::cout.flush();
            if (!std::cout) {
                throw OutputError("cannot write to standard output");
            }
        } else {
            writeFileAtomically(outPath, [&](std::ostream& out) { writeMesh(out, p, *fmtKind); });
        }
    } else if (*infoCmd) {
        const Unit units = infoFab.outputUnits(infoArgs);
        const Polyhedron p = infoArgs.build(units);
        const Dome dome = makeDome(p, infoFab.dome());
        const CutList cl = makeCutList(dome, infoFab.fabrication(units));
        const CutListView view{dome, cl, units};
        if (!csvDir.empty()) {
            writeCsvFiles(csvDir, view);
        }
        printInfo(p);
        fmt::print("\n{}", cutListTables(view));
    } else if (*buildCmd) {
        runBuild(buildPoly, buildFab, build);
    } else if (*renderCmd) {
        runRender(renderDir, renderArgs);
    } else if (*cutCmd) {
        const Unit units = cutFab.outputUnits(cutArgs);
        const Polyhedron p = cutArgs.build(units);
        const Dome dome = makeDome(p, cutFab.dome());
        const CutList cl = makeCutList(dome, cutFab.fabrication(units));
        const std::string text = cutListJson({dome, cl, units}).dump(2) + "\n";
        writeText(cutOut, text);
    }
    return kOk;
}

} // namespace
} // namespace geodome::cli

int main(int argc, char** argv) {
    using namespace geodome::cli;
    auto fail = [](int code, const std::string& what) {
        std::fflush(stdout);
        std::fprintf(stderr, "geodome: error: %s\n", what.c_str());
        return code;
    };
    try {
        return run(argc, argv);
    } catch (const Usage& e) {
        return fail(kBadInput, std::string(e.what()) + " (see geodome --help)");
    } catch (const geodome::Error& e) {
        return fail(e.code() == geodome::ErrorCode::TooLarge ? kTooLarge : kBadInput, e.what());
    } catch (const OutputError& e) {
        return fail(kOutput, e.what());
    } catch (const ToolError& e) {
        return fail(kTool, e.what());
    } catch (const std::bad_alloc&) {
        return fail(kTooLarge, "out of memory");
    } catch (const std::exception& e) {
        return fail(kInternal, std::string("internal error: ") + e.what());
    }
}
