// geodome render: render a build folder's parts again, after editing its .scad files.
#include "args.hpp"
#include "build_folder.hpp"
#include "emit/scad_project.hpp"
#include "output_file.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace geodome::cli {
namespace {

struct RenderCommandArgs {
    std::string dir;
    RenderArgs render;
};

void runRender(const RenderCommandArgs& a) {
    const std::filesystem::path dir(a.dir);
    if (entryAt(dir / "parts.csv") == Entry::Link) {
        throw Error(ErrorCode::InvalidInput, (dir / "parts.csv").string() +
                                                 " is a symbolic link; geodome reads only plain "
                                                 "files in a build folder");
    }
    std::ifstream in(dir / "parts.csv");
    if (!in) {
        throw Error(ErrorCode::InvalidInput,
                    dir.string() + " has no parts.csv: make it with geodome build");
    }
    std::ostringstream text;
    text << in.rdbuf();
    // A folder with a manifest keeps it true: each STL is recorded as it lands.
    std::optional<Manifest> manifest = readManifest(dir);
    renderParts(dir, parsePartsCsv(text.str()), a.render.options(), std::cout,
                [&](const std::string& name, const std::string& bytes) {
                    if (manifest) {
                        manifest->record(name, bytes);
                        writeManifest(dir, *manifest);
                    }
                });
}

} // namespace

Command addRenderCommand(CLI::App& app) {
    auto a = std::make_shared<RenderCommandArgs>();
    CLI::App* cmd =
        app.add_subcommand("render", "render a build folder's parts to STL with openscad");
    cmd->add_option("dir", a->dir, "a folder written by geodome build")->required();
    a->render.addTo(cmd);
    return {cmd, [a] { runRender(*a); }};
}

} // namespace geodome::cli
