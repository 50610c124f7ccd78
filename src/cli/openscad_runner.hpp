// Rendering a project's parts to STL with the openscad binary, several at a time, each
// confined (child.hpp). Each part renders into a private temporary folder inside the build
// folder, held by its descriptor so that nothing a shared folder does can redirect it, is
// checked (openscad exit code, warnings on its stderr, and the STL itself: closed
// 2-manifold, one shell, positive volume) and only then written into place, so a failure or
// an interrupt never leaves a partial or stale STL.
#pragma once

#include "child.hpp"
#include "cli/slicer_profiles.hpp"
#include "emit/scad_project.hpp"
#include "folder.hpp"
#include "interrupt.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace geodome::cli {

struct RenderOptions {
    std::string openscad;         // a path; empty: find "openscad" on PATH
    int jobs = 0;                 // renders at once, at most kMaxChildren; 0: the number of cores
    std::string filament = "pla"; // for the masses in print-list.csv: pla, petg, abs, asa
    bool slice = false;           // slice each hub with prusa-slicer (found on PATH)
    double layerHeight = 0.2;     // mm, for slicing
    bool sandbox = true;          // run openscad and prusa-slicer confined (child.hpp)
    /// The print bed, mm: a part fits in its print orientation (turned about z if need be).
    /// The print list holds what fits; what does not is named once, with its size.
    double bedWidth = 250, bedDepth = 210, bedHeight = 210;
    /// --printer: PrusaSlicer's presets to slice and estimate with, and the bed; none: the
    /// generic profile docs/reference.md states.
    std::optional<SlicerProfile> profile;
    /// --printers: how many printers share the plates, for the time they take together.
    int printers = 1;
    /// The profile's name for print-list.csv and the report.
    std::string profileName() const;
    /// The profile geodome slices with and estimates with, and fits the sockets' walls to:
    /// --printer's presets, or the generic one.
    PrintProfile printProfile() const;
};

/// The parts --only names: hubs, panels, frame, or one part by name (H3, P2) or STL.
/// Throws Error(InvalidInput) naming what there is.
std::vector<ProjectPart> selectParts(const std::vector<ProjectPart>& parts,
                                     const std::string& only);

/// g/cm^3 of a filament named as --filament takes it; 0 for an unknown name.
double filamentDensity(const std::string& filament);

/// The prusa-slicer on PATH. Throws ToolError saying how to get one.
std::string findSlicer();

/// The openscad to run: options.openscad if it is an executable file, else the first on
/// PATH. Throws ToolError saying how to get one.
std::string findOpenscad(const std::string& given);

/// Puts each file renderParts makes (each STL, each plate's G-code when sliced, then
/// print-list.csv and print-list.js) into
/// the folder; by default Folder::write. A build folder's writes it through its manifest
/// (writeOwned).
using PlaceFile = std::function<void(const std::string& name, const std::string& bytes)>;

/// Refuses, with Error(InvalidInput) naming it, anything in dir or a folder in it that a
/// render could hang on or read without end (issue 35): a FIFO, a socket, a device, or a
/// link to one (or into /dev, /proc or /sys); and a folder of over 100,000 entries or 32
/// deep. openscad may include any file there.
void checkNothingToHang(const Folder& dir);

/// The files a render of parts writes in dir, or removes: print-list.csv, print-list.js,
/// each STL, and the plates' G-code there now (plateFilesIn), which it writes again or
/// removes. Claimed (claimOutputs) before it starts.
std::vector<std::string> renderedFiles(const Folder& dir, const std::vector<ProjectPart>& parts);

/// The k-th plate's G-code (from 0), which a sliced render writes: plate-1.gcode and on.
std::string plateFile(std::size_t k);

/// The plates' G-code files in dir now (plate-N.gcode), which a render writes again or
/// removes, so that they are always the plates print-list.csv lists.
std::vector<std::string> plateFilesIn(const Folder& dir);

/// Refuses, with Error(InvalidInput) naming the parts.csv row, a part whose .scad is not a
/// plain file in dir or whose .stl (or print-list.csv) is there as anything but a plain file:
/// a symbolic link, a folder. Checked before any render starts.
void checkPartFiles(const Folder& dir, const std::vector<ProjectPart>& parts);

/// What print-list.csv totals: the hubs that fit the bed, as many as the dome needs.
struct PrintTotals {
    double filament = 0; // cm^3
    double mass = 0;     // g
    bool sliced = false; // else estimated
    std::string material;
    std::size_t tooBig = 0;              // parts left out, too big for the bed
    std::vector<std::string> plateFiles; // the plates' G-code written, when sliced
};

/// Renders parts (their .scad files in dir) to their .stl, printing a progress line per
/// part to progress; writes print-list.csv and returns its total. Throws ToolError on the
/// first failure, after stopping the other renders and removing their temporaries; on
/// SIGINT, SIGTERM or SIGHUP does the same and throws Interrupted.
PrintTotals renderParts(const Folder& dir, const std::vector<ProjectPart>& parts,
                        const RenderOptions& options, std::ostream& progress,
                        const PlaceFile& place = {});

} // namespace geodome::cli
