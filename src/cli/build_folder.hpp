// Writing a build into a folder without losing a maker's edits and without leaving the
// previous build's parts behind (a laser cutter cuts whatever SVG it is sent).
//
// With a manifest (geodome.json) in the folder: the files it lists that this build does not
// write are removed; a listed file whose bytes no longer match its hash was edited, and the
// build stops before writing anything unless forced. Files the manifest does not list are
// never touched, and a build that would overwrite one stops (unless forced). Without a
// manifest, every existing file is the maker's.
#pragma once

#include "emit/scad_project.hpp"
#include "manifest.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace geodome::cli {

/// dir/geodome.json, if there is one. Throws Error(InvalidInput) if it is a link, or not a
/// manifest.
std::optional<Manifest> readManifest(const std::filesystem::path& dir);

/// What a build will do to a folder, found before anything is written.
struct RebuildPlan {
    std::optional<Manifest> previous;
    std::vector<std::string> stale;            // the previous build's files this one does not write
    std::map<std::string, std::string> sha256; // of each file this build writes
};

/// Checks that writing files into dir loses nothing (see the top of this file). Throws
/// Error(InvalidInput) naming the first edited or clashing file, unless force; throws
/// OutputError for a name that is there as a folder.
RebuildPlan planRebuild(const std::filesystem::path& dir, const std::vector<ProjectFile>& files,
                        bool force);

/// Writes files (each atomically), removes the stale ones, records every file's hash in
/// manifest and writes it, last, as geodome.json. Signals wait until it is done.
void writeBuild(const std::filesystem::path& dir, const std::vector<ProjectFile>& files,
                const RebuildPlan& plan, Manifest& manifest);

/// Writes manifest as dir/geodome.json, atomically.
void writeManifest(const std::filesystem::path& dir, const Manifest& manifest);

} // namespace geodome::cli
