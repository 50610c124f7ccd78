// An OpenSCAD project for a dome: the library (templates/geodome.scad), the dome's numbers
// (dome_data.scad), and one small .scad per hub type, panel type and strut type, plus the
// frame and the panel shell. All text comes from templates/; this fills in data.
#pragma once

#include "cutlist_writer.hpp"
#include "fab/fab.hpp"

#include <string>
#include <vector>

namespace geodome {

struct ScadOptions {
    // Lengths in the dome's units; the project is written in mm.
    double strutDiameter = 0;  // outer diameter of the struts, > 0
    double clearance = 0;      // added to each socket's radius
    double socketDepth = 0;    // how far a strut goes into its socket, > 0
    double wall = 0;           // socket wall, > 0
    double boltHole = 0;       // bolt across each socket (0: none), or the plates' (0: 6.5 mm)
    double boltCircle = 0;     // plate hubs: the bolt holes' distance from the hub centre
    double panelThickness = 0; // > 0
    bool labels = false;       // engrave hub and strut names
    bool cylinderCore = false; // a puck instead of a ball at the hub's centre
    bool plateHubs = false;    // bolted plates instead of socket hubs
    double strutBore = 0;      // insert hubs: the tube struts' bore (0: socket hubs)
    bool supportFree = true;   // socket hubs that print without support, in print orientation
    int frameSides = 16;       // sides of each strut prism in the fused frame
    double nodeFactor = 1.25;  // see FrameMeshOptions

    /// What sets the sockets' size (fab/hubs/socket.hpp); insert hubs' struts are the tubes
    /// themselves, no wall round them.
    SocketSizes socket() const { return {strutDiameter, clearance, strutBore > 0 ? 0 : wall}; }
};

struct ProjectFile {
    std::string name; // file name inside the project folder
    std::string text;
};

/// A part to render and print: its .scad, the .stl it renders to, what it is, how many.
struct ProjectPart {
    std::string scad, stl, kind, name;
    std::size_t count = 0;
};

struct ScadProject {
    std::vector<ProjectFile> files; // geodome.scad, dome_data.scad, the parts, parts.csv
    std::vector<ProjectPart> parts; // hubs, panels and the frame: what --stl renders
};

/// Throws Error(InvalidInput) for out-of-range options, or struts too thick for the dome.
ScadProject makeScadProject(const CutListView& view, const ScadOptions& options);

/// parts.csv: "scad,stl,kind,name,count", one row per part to render.
std::string partsCsv(const std::vector<ProjectPart>& parts);
/// Strict: the header, five fields a row, plain file names (fileNameProblem) each named
/// once, a known kind and a count >= 1. Throws Error(InvalidInput) naming the row.
std::vector<ProjectPart> parsePartsCsv(const std::string& text);

} // namespace geodome
