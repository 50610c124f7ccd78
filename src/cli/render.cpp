// geodome render: render a build folder's parts again, after editing its .scad files.
#include "args.hpp"
#include "build_folder.hpp"
#include "emit/scad_project.hpp"
#include "folder.hpp"

#include <iostream>
#include <memory>

namespace geodome::cli {
namespace {

constexpr std::size_t kMaxPartsCsv = std::size_t{16} << 20;

struct RenderCommandArgs {
    std::string dir;
    RenderArgs render;
    bool force = false; // --force: move the maker's files in the way aside
};

void runRender(const RenderCommandArgs& a) {
    const RenderOptions options = a.render.options();
    const Folder dir = Folder::open(a.dir, false);
    dir.lock(a.render.wait); // one writer at a time
    const std::optional<std::string> text = dir.read("parts.csv", kMaxPartsCsv);
    if (!text) {
        throw Error(ErrorCode::InvalidInput,
                    a.dir + " has no parts.csv: make it with geodome build");
    }
    // A folder with a manifest keeps it true: each STL is recorded as it lands.
    std::optional<Manifest> manifest = readManifest(dir);
    const std::vector<ProjectPart> parts = selectParts(parsePartsCsv(*text), a.render.only);
    // Build's rule (issue 35): render replaces only the files the manifest owns unchanged.
    checkPartFiles(dir, parts); // a link or a folder in the way: refused before anything moves
    const std::string aside =
        claimOutputs(dir, manifest, renderedFiles(dir, parts), a.force, "render again");
    if (!aside.empty()) {
        std::cout << "moved the files in the way into " << dir.shown(aside) << "\n";
    }
    const PrintTotals t = renderParts(dir, parts, options, std::cout,
                                      [&](const std::string& name, const std::string& bytes) {
                                          if (manifest) {
                                              writeOwned(dir, *manifest, name, bytes);
                                          } else {
                                              dir.write(name, bytes);
                                          }
                                      });
    removeUnwritten(dir, manifest ? &*manifest : nullptr, plateFilesIn(dir), t.plateFiles);
    if (manifest && a.render.only.empty()) { // every part: the bill gets its filament
        updateBomFilament(dir, *manifest, t.filament, t.mass, t.material, t.sliced, t.tooBig,
                          std::cout);
    }
}

} // namespace

Command addRenderCommand(CLI::App& app) {
    auto a = std::make_shared<RenderCommandArgs>();
    CLI::App* cmd =
        app.add_subcommand("render", "render a build folder's parts to STL with openscad");
    Declarations d(cmd);
    d.whereOrHow(cmd->add_option("dir", a->dir, "a folder written by geodome build")->required());
    a->render.addTo(d);
    d.whereOrHow(
        cmd->add_flag("--force", a->force,
                      "replace files in the way that geodome did not write, or that were changed "
                      "since (each is moved into .geodome-replaced/<UTC time>/, never deleted)"));
    return {cmd, [a] { runRender(*a); }};
}

} // namespace geodome::cli
