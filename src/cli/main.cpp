// geodome's command line: the only place that reads argv and decides where files go.
//
// Exit codes: 0 done; 1 internal error; 2 bad input or usage; 3 too large for memory;
// 4 an output could not be written. Every error is one line on stderr.
#include "core/core.hpp"
#include "emit/mesh_writer.hpp"
#include "output_file.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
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
    double radius = 1.0;
    std::string dual = "planar";

    void addTo(CLI::App* cmd) {
        cmd->add_option("kind", kind, "gd (geodesic polyhedron) or gp (Goldberg polyhedron)")
            ->required();
        cmd->add_option("m", m, "first index, a whole number >= 0")->required();
        cmd->add_option("n", n, "second index, a whole number >= 0 (n > m mirrors GD(n,m))")
            ->required();
        cmd->add_option("--radius,-r", radius,
                        "GD: sphere through every vertex; GP: sphere every face touches")
            ->capture_default_str();
        cmd->add_option("--dual", dual,
                        "GP only: planar (flat faces, polar reciprocal) or centroid "
                        "(vertices on the sphere)")
            ->capture_default_str();
    }

    Polyhedron build() const {
        const PolyhedronKind k = parseKind(kind);
        const std::int64_t mi = parseIndex("m", m), ni = parseIndex("n", n);
        checkIndices(mi, ni);
        const DualMode d = parseDual(dual);
        if (k == PolyhedronKind::Geodesic) {
            return buildGeodesic(static_cast<int>(mi), static_cast<int>(ni), {radius});
        }
        return buildGoldberg(static_cast<int>(mi), static_cast<int>(ni), {radius, d});
    }
};

std::string className(int m, int n) {
    if (m == 0 || n == 0) {
        return "I";
    }
    return m == n ? "II" : "III";
}

void printInfo(const Polyhedron& p) {
    const Adjacency adj = computeAdjacency(p);
    const char* kind = p.kind == PolyhedronKind::Geodesic ? "GD" : "GP";
    fmt::print("{}({},{})  class {}  T = {}\n", kind, p.m, p.n, className(p.m, p.n),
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
    CLI::App* infoCmd = app.add_subcommand("info", "print a summary: T, class, counts, edge "
                                                   "lengths, planarity");
    infoArgs.addTo(infoCmd);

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
        printInfo(infoArgs.build());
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
