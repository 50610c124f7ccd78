// What several commands parse from argv: the polyhedron, the dome and fabrication options
// (the text parsers they use are in parse.hpp).
#pragma once

#include "analysis/analysis.hpp"
#include "core/core.hpp"
#include "emit/scad_project.hpp"
#include "fab/fab.hpp"
#include "openscad_runner.hpp"
#include "parse.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace geodome::cli {

/// The range of every length option, in millimetres (LengthRange), declared once.
namespace ranges {
inline constexpr LengthRange kRadius{1, 1e6};              // 1 mm to 1 km
inline constexpr LengthRange kWalkIn{1, 1e5};              // --riser, --door: to 100 m
inline constexpr LengthRange kStrutEnd{1e-3, 1e5, true};   // --hub-offset, --overlap
inline constexpr LengthRange kPanel{1e-3, 1e3, true};      // --panel-thickness
inline constexpr LengthRange kStock{1, 1e6};               // --stock
inline constexpr LengthRange kKerf{1e-3, 1e3, true};       // --kerf
inline constexpr LengthRange kStrut{0.1, 1e4};             // --strut-diameter, --socket-depth
inline constexpr LengthRange kFit{1e-3, 1e3, true};        // --clearance, --bolt-hole
inline constexpr LengthRange kWall{0.1, 1e3};              // --wall
inline constexpr LengthRange kSheetSide{1, 1e5};           // --sheet W and H
inline constexpr LengthRange kSheetSpace{1e-3, 1e4, true}; // --margin, --gap
inline constexpr LengthRange kTab{0.1, 1e3};               // --tab-height, --min-tab
} // namespace ranges

/// The largest T whose dome's parts cutlist, info, analyze and fit make: GD(500,0), 5
/// million faces. Its whole sphere takes cutlist 13 s and 2.2 GB here, info 21 s and 2.7 GB;
/// the core's limit (export) is 16 times that.
inline constexpr std::int64_t kMaxPartsTriangulationNumber = 250'000;
/// The largest T analyze (and info or build with a --load) checks: GD(200,0). Its half dome
/// takes 60 s and 3.3 GB here, buckling the most of it.
inline constexpr std::int64_t kMaxAnalysisTriangulationNumber = 40'000;
/// The largest T build writes a folder for: GD(100,0). A file per part type and a report of
/// every part make it the heaviest command: the whole sphere of GD(100,0) takes 78 s and
/// 8.5 GB here (a folder of 1.5 GB), and it grows faster than T.
inline constexpr std::int64_t kMaxBuildTriangulationNumber = 10'000;

/// A command line that does not parse (unknown option, missing argument).
struct Usage : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A registered subcommand and what runs it once argv is parsed.
struct Command {
    CLI::App* app = nullptr;
    std::function<void()> run;
};

/// What every subcommand that makes a polyhedron takes.
struct PolyhedronArgs {
    std::string kind, m, n;
    std::string radius = "1";
    std::string dual = "planar";
    std::string method = "flat";
    std::string base = "icosahedron";

    void addTo(CLI::App* cmd, bool required = true);
    /// The unit the radius was typed in, if any ("2.5m" -> m).
    std::optional<Unit> radiusUnit() const;
    /// The polyhedron with its radius in `units` (a bare radius is already in them), T at
    /// most mostT (the command's limit, below): a larger one is refused before any geometry
    /// is made (Error(TooLarge), exit 3).
    Polyhedron build(Unit units, std::int64_t mostT = kMaxPartsTriangulationNumber) const;
    /// For mesh files: the radius in the unit it was typed in, T up to the core's limit.
    Polyhedron build() const {
        return build(radiusUnit().value_or(Unit::Metre), kMaxTriangulationNumber);
    }
};

/// How the polyhedron stands and is cut: --up, --cut, --flat-base; the walk-in parts:
/// --riser, --riser-bracing, --door, --door-azimuth.
struct DomeArgs {
    std::string up = "vertex", cut, riser, riserBracing = "diagonal", door, doorAzimuth, doorClear,
                stretch;
    bool flatBase = false;
    CLI::Option* upOption = nullptr;
    CLI::Option* bracingOption = nullptr;

    void addTo(CLI::App* cmd);
    /// Lengths in `units` (a bare number is in them).
    DomeOptions options(Unit units) const;
    /// Whether any was given: export writes the dome as built then, else the sphere.
    bool given() const;
};

/// What the cut list takes beyond the polyhedron, the same for info, cutlist, analyze and
/// build, so that every file of a folder and `info` with the same options give the same cut
/// lengths and panel types (issue 22): the hubs (socket hubs, the default, set the hub
/// offset from their own angles and the strut's diameter, clearance and wall; plate hubs
/// take --hub-offset, and a --hub-offset alone means plate hubs), 3 mm panels by default.
/// A bare part length is millimetres (parsePartLength); the radius, --riser, --door and
/// --stock are in the output units.
struct FabricationArgs {
    DomeArgs shape;
    std::string units, hubOffset = "0", overlap = "0", panelThickness = "3mm", stock, kerf = "0",
                       strutDiameter = "21.3mm", clearance = "0.3mm", wall = "3mm",
                       hubStyle = "socket", boltHole = "0", boltCircle = "45mm", strutSection,
                       plateThickness = "12mm", screw = "5mm";
    CLI::Option* hubStyleOption = nullptr;
    CLI::Option* boltCircleOption = nullptr;

    void addTo(CLI::App* cmd);
    Unit outputUnits(const PolyhedronArgs& poly) const;
    DomeOptions dome(Unit u) const { return shape.options(u); }
    bool plateHubs() const;
    bool flatPlates() const { return hubStyle == "flat-plate"; }
    /// The cut list's options for this dome, with the hub offset its hubs set; the socket
    /// sizes (diameter, clearance, wall, plate or socket) go into scad if given. Throws
    /// Error(InvalidInput) for a strut too thick for its hubs, or a part length larger than
    /// the dome (both readings of it named).
    FabricationOptions fabrication(Unit u, const Dome& dome, ScadOptions* scad = nullptr) const;

  private:
    void flatPlateOptions(FabricationOptions& o, ScadOptions& so, const Dome& dome, Unit u) const;
};

/// -j and --openscad, for the commands that render.
struct RenderArgs {
    int jobs = 0; // 0: -j left out, every core
    CLI::Option* jobsOption = nullptr;
    std::string openscad;
    std::string filament = "pla";
    bool slice = false;
    double layerHeight = 0.2;
    std::string bed = "250x210x210"; // --bed WxDxH, mm unless a unit follows
    std::string only;                // --only hubs|panels|frame|NAME
    bool wait = false;               // --wait: for another geodome writing the folder
    bool noSandbox = false;          // --no-sandbox: run openscad and prusa-slicer unconfined

    void addTo(CLI::App* cmd);
    RenderOptions options() const;
};

/// --section, --material, --load (repeatable), --joints, --safety: a structural analysis.
struct AnalysisArgs {
    std::string section, material, joints = "pinned", safety = "1";
    std::string deflectionLimit, snowExposure = "1", snowThermal = "1", panelWeight = "0",
                                 bucklingFactor = "5", windCp, windCpi = "0", terrain = "II";
    std::vector<std::string> loads, combinations; // --combine: more cases, with factors

    void addTo(CLI::App* cmd, bool required);
    bool given() const { return !loads.empty() || !combinations.empty(); }
    AnalysisOptions options() const;
    std::vector<LoadCase> cases() const;
};

/// The analysis of a dome as built: one result per load case. Throws Mechanism.
struct Analysis {
    StructuralModel model;
    AnalysisOptions options;
    std::vector<CaseResult> cases;
    std::vector<HubStiffness> hubs; // the frame's stiffness at its weakest hubs
};
Analysis analyze(const Dome& dome, const CutList& cutList, const AnalysisOptions& options,
                 const std::vector<LoadCase>& cases);

/// A part length that no dome of this radius can hold (a 30 m socket on a 2 m dome):
/// refused with exit 2, naming the reading a bare number would have had (millimetres).
void checkPartScale(const char* what, const std::string& typed, double value, double radius,
                    Unit units);

/// The wall of a tube --section (emt-1, tube:OD,WALL), in m, for a bolt's stack; none for
/// another section, auto or none.
std::optional<double> tubeWall(const std::string& section);
/// The largest --prices file geodome reads.
inline constexpr std::size_t kMaxPricesFile = std::size_t{1} << 20;
/// --prices FILE's text, read as readInputFile reads (a plain file, at most kMaxPricesFile);
/// Error(InvalidInput) naming it when it cannot be read.
std::string readPrices(const std::string& file);

Command addExportCommand(CLI::App& app);
Command addInfoCommand(CLI::App& app);
Command addCutlistCommand(CLI::App& app);
Command addBuildCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addAnalyzeCommand(CLI::App& app);
Command addFitCommand(CLI::App& app);
/// After fit --apply: the best radius, for the build that follows (empty otherwise).
std::string fitAppliedRadius();
/// After fit --apply with a --hub-offset range: the offset to build with; else empty.
std::string fitAppliedOffset();

} // namespace geodome::cli
