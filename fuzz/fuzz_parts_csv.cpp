// The render command's parts.csv: any text parses or throws geodome::Error. Every name
// accepted is a plain file name that stays in the folder (issue 15), and what is parsed,
// written out again, parses to the same parts.
#include "core/error.hpp"
#include "emit/file_names.hpp"
#include "emit/scad_project.hpp"
#include "fuzz.hpp"

#include <filesystem>

using namespace geodome;

namespace {

// The name, resolved lexically inside a folder, is a child of that folder.
bool staysInside(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path dir = "/build/folder";
    const fs::path p = (dir / name).lexically_normal();
    return p.parent_path() == dir && p.filename() == name && !fs::path(name).is_absolute();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(fuzz::text(data, size));
    std::vector<ProjectPart> parts;
    try {
        parts = parsePartsCsv(input);
    } catch (const Error&) {
        return 0;
    }
    for (const ProjectPart& p : parts) {
        fuzz::require(fileNameProblem(p.scad, ".scad").empty(), "an accepted .scad is plain");
        fuzz::require(fileNameProblem(p.stl, ".stl").empty(), "an accepted .stl is plain");
        fuzz::require(staysInside(p.scad) && staysInside(p.stl), "no name leaves the folder");
        fuzz::require(p.count > 0, "a count is at least one");
    }
    const std::vector<ProjectPart> again = parsePartsCsv(partsCsv(parts));
    fuzz::require(again.size() == parts.size(), "parts.csv round-trips");
    for (std::size_t i = 0; i < parts.size(); ++i) {
        fuzz::require(again[i].scad == parts[i].scad && again[i].stl == parts[i].stl &&
                          again[i].kind == parts[i].kind && again[i].name == parts[i].name &&
                          again[i].count == parts[i].count,
                      "parts.csv round-trips");
    }
    return 0;
}
