// What several commands parse from argv: the polyhedron, the dome and fabrication options
// (the text parsers they use are in parse.hpp).
#pragma once

#include "analysis/analysis.hpp"
#include "core/core.hpp"
#include "emit/scad_project.hpp"
#include "fab/fab.hpp"
#include "openscad_runner.hpp"
#include "options.hpp"
#include "parse.hpp"

#include <CLI/CLI.hpp>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace geodome::cli {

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

/// A kind run together with its index ("gd3"): main says how to write it apart.
struct KindJoined : Error {
    using Error::Error;
};

/// A registered subcommand and what runs it once argv is parsed.
struct Command {
    CLI::App* app = nullptr;
    std::function<void()> run;
};

/// What every subcommand that makes a polyhedron takes, read as it is parsed.
struct PolyhedronArgs {
    PolyhedronKind kind = PolyhedronKind::Geodesic;
    std::int64_t m = 0, n = 0;
    Length radius; // "1": in the output units
    DualMode dual = DualMode::Planar;
    Subdivision method = Subdivision::Flat;
    Base base = Base::Icosahedron;
    CLI::Option* kindOption = nullptr;
    CLI::Option* mOption = nullptr;
    CLI::Option* nOption = nullptr;

    /// KIND M N (required unless not `required`), and --radius, or in its place what
    /// `ownRadius` declares (fit's, a range).
    void addTo(Declarations& d, bool required = true,
               const std::function<void(Declarations&)>& ownRadius = {});
    /// Whether KIND M N were given (build --from takes none).
    bool given() const {
        return kindOption && kindOption->count() > 0 && mOption->count() > 0 &&
               nOption->count() > 0;
    }
    /// The unit the radius was typed in, if any ("2.5m" -> m).
    std::optional<Unit> radiusUnit() const { return radius.typedUnit(); }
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
    Up up = Up::Vertex;
    std::optional<double> cut, stretch, doorAzimuth; // the azimuth in [0, 360)
    Length riser, door;                              // in the output units
    Sizes doorClear;
    bool riserBracing = true, flatBase = false;
    CLI::Option* upOption = nullptr;
    CLI::Option* bracingOption = nullptr;

    void addTo(Declarations& d);
    /// Lengths in `units` (a bare number is in them).
    DomeOptions options(Unit units) const;
    /// Whether any was given: export writes the dome as built then, else the sphere.
    bool given() const;
};

/// The hubs' kinds (--hub-style).
enum class HubStyle { Socket, Insert, Plate, FlatPlate, None };

/// --strut-section for flat plates: round (a tube) or rect:WxH (timber).
struct StrutSection {
    bool timber = false;
    Length width, depth; // rect: a part's lengths
};

/// Where the strut the hubs are made for comes from beyond --strut-diameter: a tube or rod
/// --section's outer diameter (metres; a different --strut-diameter beside it is refused),
/// and whether hubs that cannot fit it may be left out (an analysis, which checks the struts
/// alone) rather than refused.
struct StrutFrom {
    std::optional<double> sectionOuter;
    /// A rect --section's W and H (metres): on flat plates, the timber strut they hold (a
    /// different --strut-section beside it is refused).
    std::optional<std::array<double, 2>> sectionRect;
    bool hubsOptional = false;
    /// A tube --section's wall (metres): the struts' wall (--strut-wall) unless given, for
    /// the bolts through flattened ends and an insert hub's bore.
    std::optional<double> sectionWall;
};

/// What the cut list takes beyond the polyhedron, the same for info, cutlist, analyze and
/// build, so that every file of a folder and `info` with the same options give the same cut
/// lengths and panel types (issue 22): the hubs (socket hubs, the default, set the hub
/// offset from their own angles and the strut's diameter, clearance and wall; plate hubs
/// take --hub-offset, and a --hub-offset alone means plate hubs), 3 mm panels by default.
/// A bare part length is millimetres (Length::part); the radius, --riser, --door and
/// --stock are in the output units.
struct FabricationArgs {
    DomeArgs shape;
    std::optional<Unit> units;
    Length hubOffset, overlap, panelThickness, stock, kerf, sawKerf, strutDiameter, clearance, wall,
        boltHole, boltCircle, plateThickness, screw, // kerf: the laser's; sawKerf: the saw's
        socketDepth, strutWall, mergeWithin, strutBore;
    HubStyle hubStyle = HubStyle::Socket;
    StrutSection strutSection;
    CLI::Option* hubStyleOption = nullptr;
    CLI::Option* boltCircleOption = nullptr;
    CLI::Option* strutDiameterOption = nullptr;
    CLI::Option* strutSectionOption = nullptr;
    CLI::Option* strutWallOption = nullptr;
    CLI::Option* strutBoreOption = nullptr;
    std::vector<std::pair<CLI::Option*, const char*>> flatPlateOnly; // given: flat plates
    std::vector<std::pair<CLI::Option*, const char*>> frameOnly;     // given: not none

    /// Its options, with --hub-offset, or in its place what `ownHubOffset` declares (fit's,
    /// a range).
    void addTo(Declarations& d, const std::function<void(Declarations&)>& ownHubOffset = {});
    Unit outputUnits(const PolyhedronArgs& poly) const;
    DomeOptions dome(Unit u) const { return shape.options(u); }
    bool plateHubs() const;
    bool flatPlates() const { return hubStyle == HubStyle::FlatPlate; }
    /// The cut list's options for this dome, with the hub offset its hubs set; the socket
    /// sizes (diameter, clearance, wall, plate or socket) go into scad if given. Throws
    /// Error(InvalidInput) for a strut too thick for its hubs, or a part length larger than
    /// the dome (both readings of it named). With --hub-style none, or when neither the hub
    /// style nor the strut was given and the default strut cannot reach its socket hubs, the
    /// options make no frame (FabricationOptions::frame), saying why: a panel job goes on
    /// without struts, and a job that needs them calls `requireFrame`.
    /// A socket's wall and depth left out follow the strut and `printer`'s perimeters
    /// (socketWallFor, socketDepthFor): build --printer's profile, else the generic one.
    FabricationOptions fabrication(Unit u, const Dome& dome, ScadOptions* scad = nullptr,
                                   const StrutFrom& from = {},
                                   const PrintProfile& printer = {}) const;

  private:
    /// --hub-style none: the options' frame-only parts refused, no frame made.
    void panelsAlone(FabricationOptions& o, const Dome& dome, Unit u) const;
    /// Socket hubs: each hub's offset; a strut too thick for them is refused, or makes no
    /// frame: with the default strut and style, or where the hubs are optional (`from`).
    void socketHubs(FabricationOptions& o, const Dome& dome, const ScadOptions& so, Unit u,
                    const StrutFrom& from) const;
    /// Plate hubs: no --hub-offset is the least that keeps the flattened ends apart; one
    /// under it is refused, naming it.
    void plateHubOffset(FabricationOptions& o, const Dome& dome, const ScadOptions& so,
                        Unit u) const;
    /// Insert hubs: --strut-bore, else the tube's; refused when none is known, or one that
    /// leaves no prong, or a --bolt-hole.
    double insertBore(const ScadOptions& so, const FabricationOptions& o, Unit u) const;
    void flatPlateOptions(FabricationOptions& o, ScadOptions& so, const Dome& dome, Unit u,
                          const StrutFrom& from) const;
};

/// The sheets panels, nets and hub plates are laid out on: --sheet (panels and nets),
/// --plate-sheet (flat hub plates; default: the panel sheet), --margin and --gap.
struct SheetArgs {
    Sizes sheet, plateSheet; // none: the job's default (600x400, A4 for paper)
    Length margin, gap;
    CLI::Option* plateSheetOption = nullptr;

    void addTo(Declarations& d);
    /// The panel sheet in `units`: --sheet, else `fallback`.
    SheetOptions panels(Unit units, const std::string& fallback, double kerf) const;
    /// The plate sheet: --plate-sheet, else the panel sheet.
    SheetOptions plates(Unit units, const std::string& fallback, double kerf) const;
    /// No sheet given for the job: a part too big for the default is skipped with a note.
    bool panelsByDefault() const { return !sheet.given(); }
    bool platesByDefault() const { return !sheet.given() && !plateSheet.given(); }
    /// A --plate-sheet without flat plates is refused, not ignored.
    void checkPlates(bool flatPlates) const;
};

/// -j and --openscad, for the commands that render.
struct RenderArgs {
    int jobs = 0; // 0: -j left out, every core
    CLI::Option* jobsOption = nullptr;
    std::string openscad;
    std::string filament = "pla";
    bool slice = false;
    double layerHeight = 0.2;
    Sizes bed;              // --bed WxDxH, mm unless a unit follows
    std::string only;       // --only hubs|panels|frame|NAME: a part of the folder, found there
    bool wait = false;      // --wait: for another geodome writing the folder
    bool noSandbox = false; // --no-sandbox: run openscad and prusa-slicer unconfined
    std::string printer;    // --printer NAME: a printer of PrusaSlicer's vendor bundles
    int printers = 1;       // --printers N: printers sharing the plates
    CLI::Option* printersOption = nullptr;
    CLI::Option* bedOption = nullptr;

    void addTo(Declarations& d);
    RenderOptions options() const;
};

/// --section as read: a section, or a catalogue to size from (auto, auto:emt, ...).
struct SectionArg {
    std::optional<Section> fixed;
    std::string catalogue;   // auto...: the catalogue's name
    bool byMaterial = false; // plain auto: the material's own kind of stock (boards for wood)
};

/// --section, --material, --load (repeatable), --joints, --safety: a structural analysis.
struct AnalysisArgs {
    std::optional<SectionArg> section;
    std::optional<Material> material;
    Joints jointKind = Joints::Pinned;
    std::optional<double> safety; // none: EN 1990's factors (designCombinations)
    double snowExposure = 1, snowThermal = 1, panelWeight = 0, bucklingFactor = 5, windCpi = 0;
    std::optional<double> deflectionLimit; // m
    std::optional<std::array<double, 3>> windCp;
    int terrain = 2;
    JointOptions joints;
    std::vector<LoadCase> loads, combinations; // --combine: more cases, with factors

    void addTo(Declarations& d, bool required);
    bool given() const { return !loads.empty() || !combinations.empty(); }
    /// --section or --material without a --load: refused, naming both.
    void checkUnused() const;
    AnalysisOptions options() const;
    /// Every case to solve: each --load as given (characteristic, for deflection) and its
    /// EN 1990 design combinations, unless --safety or --combine is given or the --load has
    /// factors of its own; then the --combine cases.
    std::vector<LoadCase> cases() const;
    bool byEurocode() const;
    std::string loadBasis() const; // in words, for the report
    /// The wall of a tube --section (emt-1, tube:OD,WALL), in m, for a bolt's stack; none for
    /// another section, auto or none.
    std::optional<double> tubeWall() const;
    /// A tube's or rod's outer diameter (m), the strut the hubs are made for.
    std::optional<double> strutOuter() const;
    /// A rect section's W and H (m), the timber strut flat plates are made for.
    std::optional<std::array<double, 2>> strutRect() const;
};

/// A part length that no dome of this radius can hold (a 30 m socket on a 2 m dome):
/// refused with exit 2, naming the reading a bare number would have had (millimetres).
void checkPartScale(const char* what, const std::string& typed, double value, double radius,
                    Unit units);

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
