// geodome's command line: the only place that reads argv and decides where files go.
//
// Exit codes: 0 done; 1 internal error; 2 bad input or usage; 3 too large for memory;
// 4 an output could not be written. Every error is one line on stderr.
#include "core/core.hpp"
#include "emit/cutlist_writer.hpp"
#include "emit/mesh_writer.hpp"
#include "fab/fab.hpp"
#include "output_file.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/core.h>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <string>

namespace geodome::cli {
namespace {

enum Exit { kOk = 0, kInternal = 1, kBadInput = 2, kTooLarge = 3, kOutput = 4 };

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
    } catch (const std::bad_alloc&) {
        return fail(kTooLarge, "out of memory");
    } catch (const std::exception& e) {
        return fail(kInternal, std::string("internal error: ") + e.what());
    }
}
