// geodome export: the polyhedron as an OFF, OBJ or JSON mesh.
#include "args.hpp"
#include "emit/mesh_writer.hpp"
#include "folder.hpp"

#include <memory>

namespace geodome::cli {
namespace {

struct ExportArgs {
    PolyhedronArgs poly;
    DomeArgs dome;
    MeshFormat format = MeshFormat::Off;
    std::string out;
};

// The sphere as it is, or with a dome option the dome as built, with its parts' types.
void write(std::ostream& out, const ExportArgs& a, const Polyhedron& p, MeshFormat format) {
    if (!a.dome.given()) {
        writeMesh(out, p, format);
        return;
    }
    FabricationOptions fo;
    fo.units = a.poly.radiusUnit().value_or(Unit::Metre);
    const Dome dome = makeDome(p, a.dome.options(fo.units));
    writeMesh(out, builtDome(dome, makeCutList(dome, fo)), format);
}

void runExport(const ExportArgs& a) {
    const Polyhedron p = a.poly.build();
    writeOutput(a.out, [&](std::ostream& out) { write(out, a, p, a.format); });
}

} // namespace

Command addExportCommand(CLI::App& app) {
    auto a = std::make_shared<ExportArgs>();
    CLI::App* cmd = app.add_subcommand(
        "export", "write the polyhedron, or with dome options the dome as built, as an OFF, OBJ "
                  "or JSON mesh");
    Declarations d(cmd);
    a->poly.addTo(d);
    a->dome.addTo(d);
    d.value<MeshFormat>(
         "--format,-f", a->format,
         [](const std::string& t) {
             const auto format = parseMeshFormat(t);
             if (!format) {
                 throw Error(ErrorCode::InvalidInput,
                             "--format must be off, obj or json: got '" + t + "'");
             }
             return *format;
         },
         ValueShape::Word, "off, obj or json")
        ->option_text("off|obj|json")
        ->required();
    d.whereOrHow(cmd->add_option("-o,--output", a->out, "output file (default: standard output)"));
    return {cmd, [a] { runExport(*a); }};
}

} // namespace geodome::cli
