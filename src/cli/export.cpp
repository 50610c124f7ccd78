// geodome export: the polyhedron as an OFF, OBJ or JSON mesh.
#include "args.hpp"
#include "emit/mesh_writer.hpp"
#include "output_file.hpp"

#include <iostream>
#include <memory>

namespace geodome::cli {
namespace {

struct ExportArgs {
    PolyhedronArgs poly;
    std::string format, out;
};

void runExport(const ExportArgs& a) {
    const auto format = parseMeshFormat(a.format);
    if (!format) {
        throw Error(ErrorCode::InvalidInput,
                    "--format must be off, obj or json: got '" + a.format + "'");
    }
    const Polyhedron p = a.poly.build();
    if (a.out.empty() || a.out == "-") {
        std::ios::sync_with_stdio(false);
        writeMesh(std::cout, p, *format);
        std::cout.flush();
        if (!std::cout) {
            throw OutputError("cannot write to standard output");
        }
        return;
    }
    writeFileAtomically(a.out, [&](std::ostream& out) { writeMesh(out, p, *format); });
}

} // namespace

Command addExportCommand(CLI::App& app) {
    auto a = std::make_shared<ExportArgs>();
    CLI::App* cmd = app.add_subcommand("export", "write the polyhedron as OFF, OBJ or JSON mesh");
    a->poly.addTo(cmd);
    cmd->add_option("--format,-f", a->format, "off, obj or json")->required();
    cmd->add_option("-o,--output", a->out, "output file (default: standard output)");
    return {cmd, [a] { runExport(*a); }};
}

} // namespace geodome::cli
