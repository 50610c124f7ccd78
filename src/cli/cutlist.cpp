// geodome cutlist: the cut list as JSON (schema geodome.cutlist/1).
#include "args.hpp"
#include "emit/cutlist_writer.hpp"

#include <memory>

namespace geodome::cli {
namespace {

struct CutlistArgs {
    PolyhedronArgs poly;
    FabricationArgs fab;
    std::string out;
};

void runCutlist(const CutlistArgs& a) {
    const Unit units = a.fab.outputUnits(a.poly);
    const Polyhedron p = a.poly.build(units);
    const Dome dome = makeDome(p, a.fab.dome(units));
    const CutList cl = makeCutList(dome, a.fab.fabrication(units, dome));
    writeOutput(a.out, cutListJson({dome, cl, units}).dump(2) + "\n");
}

} // namespace

Command addCutlistCommand(CLI::App& app) {
    auto a = std::make_shared<CutlistArgs>();
    CLI::App* cmd = app.add_subcommand(
        "cutlist", "print the cut list as JSON (schema geodome.cutlist/1): struts, hubs, "
                   "panels, cutting plan");
    Declarations d(cmd);
    a->poly.addTo(d);
    a->fab.addTo(d);
    d.whereOrHow(cmd->add_option("-o,--output", a->out, "output file (default: standard output)"));
    return {cmd, [a] { runCutlist(*a); }};
}

} // namespace geodome::cli
