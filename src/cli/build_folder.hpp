// Writing a build into a folder without losing a maker's edits and without leaving the
// previous build's parts behind (a laser cutter cuts whatever SVG it is sent).
//
// With a manifest (geodome.json) in the folder: the files it lists that this build does not
// write are removed; a listed file whose bytes no longer match its hash was edited. A file
// the manifest does not list is never touched unless this build writes that name. An edited
// file, or one of the maker's in the way, stops the build before it writes anything, and the
// refusal names every such file; with --force each is moved into
// .geodome-replaced/<UTC time>/ and named, never deleted (issue 21). Without a manifest,
// every existing file is the maker's. All of it goes through the folder's handle (folder.hpp).
#pragma once

#include "emit/scad_project.hpp"
#include "folder.hpp"
#include "manifest.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace geodome::cli {

/// The largest manifest geodome reads.
inline constexpr std::size_t kMaxManifest = std::size_t{64} << 20;

/// dir/geodome.json, if there is one. Throws Error(InvalidInput) if it is a link, or not a
/// manifest.
std::optional<Manifest> readManifest(const Folder& dir);

/// What a build will do to a folder, found before anything is written.
struct RebuildPlan {
    std::optional<Manifest> previous;
    std::vector<std::string> stale;            // the previous build's files this one does not write
    std::vector<std::string> replaced;         // edited or the maker's: moved aside (--force)
    std::map<std::string, std::string> sha256; // of each file this build writes
};

/// Checks that writing files into dir loses nothing (see the top of this file). Throws
/// Error(InvalidInput) naming every edited or clashing file, unless force; throws
/// OutputError for a name that is there as a folder.
RebuildPlan planRebuild(const Folder& dir, const std::vector<ProjectFile>& files, bool force);

/// Moves the plan's replaced files aside (naming where), writes files (each atomically),
/// removes the stale ones, records every file's hash in manifest and writes it, last, as
/// geodome.json. Signals wait until it is done. Returns the folder the replaced files went
/// to, relative to dir ("" if none).
std::string writeBuild(const Folder& dir, const std::vector<ProjectFile>& files,
                       const RebuildPlan& plan, Manifest& manifest);

/// Writes manifest as dir/geodome.json, atomically.
void writeManifest(const Folder& dir, const Manifest& manifest);

/// Writes bytes as dir/name and records it in manifest, so that the manifest owns the file
/// at every moment: first as pending (written), then the file, then recorded (written).
void writeOwned(const Folder& dir, Manifest& manifest, const std::string& name,
                const std::string& bytes);

/// Before a command that is not a build (render, info --csv) writes names into dir: each
/// may replace only a file that manifest owns unchanged, or nothing. Anything else (the
/// maker's own file, an edited one) is refused, naming every such file, with `retry` ("run
/// render again") in the message; with force they are moved into .geodome-replaced/<UTC
/// time>/, whose path (relative to dir) is returned ("" if none). Throws OutputError for a
/// name that is there as anything but a plain file.
std::string claimOutputs(const Folder& dir, const std::optional<Manifest>& manifest,
                         const std::vector<std::string>& names, bool force,
                         const std::string& retry);

/// After a render: each name of before (the plates' G-code there before it, claimed with
/// claimOutputs) that it did not write again removed from dir and from the manifest if
/// there is one, so that the folder's plates are the ones print-list.csv lists.
void removeUnwritten(const Folder& dir, Manifest* manifest, const std::vector<std::string>& before,
                     const std::vector<std::string>& written);

/// After a render of every part: bom.csv's filament line set to the print list's total, the
/// manifest kept true. Left alone (and says so on `progress`) when bom.csv is not as the
/// manifest records it: an edit is never lost.
void updateBomFilament(const Folder& dir, Manifest& manifest, double cm3, double grams,
                       const std::string& material, bool sliced, std::size_t tooBig,
                       std::ostream& progress);

} // namespace geodome::cli
