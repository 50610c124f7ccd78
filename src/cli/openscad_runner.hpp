// Rendering a project's parts to STL with the openscad binary, several at a time. Each part
// renders to a fresh temporary name, is checked (openscad exit code, warnings on its stderr,
// and the STL itself: closed 2-manifold, one shell, positive volume) and only then renamed
// into place, so a failure never leaves a partial or stale STL behind.
#pragma once

#include "emit/scad_project.hpp"

#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace geodome::cli {

/// openscad missing, or a render that failed, warned or made a bad mesh.
class ToolError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct RenderOptions {
    std::string openscad; // a path; empty: find "openscad" on PATH
    int jobs = 0;         // renders at once; 0: the number of cores
};

/// The openscad to run: options.openscad if it is an executable file, else the first on
/// PATH. Throws ToolError saying how to get one.
std::string findOpenscad(const std::string& given);

/// Renders parts (their .scad files in dir) to their .stl, printing a progress line per
/// part to progress; writes print-list.csv. Throws ToolError on the first failure, after
/// stopping the other renders and removing their temporaries.
void renderParts(const std::filesystem::path& dir, const std::vector<ProjectPart>& parts,
                 const RenderOptions& options, std::ostream& progress);

} // namespace geodome::cli
