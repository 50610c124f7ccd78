// The cut list of a dome: strut types, hub types, panel types and a cutting plan. All
// lengths are in the dome's units (those of its radius); angles are in degrees.
#pragma once

#include "dome.hpp"
#include "units.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace geodome {

/// Where to drill and flatten a strut end bolted to a plate hub (flattened conduit): the
/// bolt hole's centre this far from the strut's end, and the end flattened this far, to one
/// and a half hole widths past the hole (the flat carries the bolt's load past it).
struct PlateEnd {
    double holeFromEnd = 0; // boltCircle - (the hub's offset - overlap)
    double flatLength = 0;  // holeFromEnd + 1.5 boltHole
    bool seat = false;      // flat plates, timber: flatLength is the seat's length
    double holeToHole = 0;  // the drilling jig's setting: cutLength - 2 holeFromEnd
};

/// A timber strut's end cuts on a mitre saw (flat plates, rect:WxH). Each end is cut
/// parallel to its hub's axis: square across the W faces (those against the plates), and
/// leaning by the end's bend through the depth H. With the strut on its side (an H face on
/// the table, a W face against the fence) that is a mitre of the bend and no bevel. The
/// outer face, on the dome's outside, is the longer: each end adds (H / 2) tan(bend) to it
/// and takes as much off the inner face, from the centre-line cut length.
struct SawCuts {
    std::array<double, 2> mitre{}; // degrees, at each end (the type's bends)
    double longPoint = 0;          // the outer face: cutLength + (H/2)(tan b0 + tan b1)
    double shortPoint = 0;         // the inner face: cutLength - (H/2)(tan b0 + tan b1)
};

/// The bolt through each strut end of plate hubs and of round struts on flat plates: one
/// size and one stack at every hub, the plates and the flattened end's two walls.
struct StrutBolt {
    int size = 0;         // M size; 0: no metric bolt passes the hole
    double plates = 0;    // mm of plate it passes: the printed plate, or both flat plates
    double wall = 0;      // mm, the tube's; 0: not known, and so no length
    std::string wallFrom; // "--strut-wall", "EMT 3/4", "the --section tube"
    double need = 0;      // mm: the stack, two washers, a nut and two threads
    int length = 0;       // ISO 4017 preferred length, mm; 0: no wall, or longer than any
};

/// Flat-plate hubs (hubs/flat_plate.hpp): the struts and the plates' fixings.
struct FlatPlateOptions {
    bool timber = false;  // rect:WxH; else a flattened tube
    double width = 0;     // across the plates: W, or a flattened tube's pi d / 2
    double depth = 0;     // timber: H, square to the plates before the seat is cut
    double boltHole = 0;  // one bolt a strut end, through both plates
    double screw = 0;     // timber: the screws' diameter (0: none)
    double thickness = 0; // each plate
    double gap = 0;       // between neighbouring strut ends at the hub
    Unit units = Unit::Metre;
};

struct FabricationOptions {
    /// Struts and hubs to make (false: --hub-style none, or a panel job whose default strut
    /// cannot reach its hubs). Without them the cut list still types each edge, which its
    /// panels name, but no output shows a strut or a hub; `noFrame` says why.
    bool frame = true;
    std::string noFrame, noFrameRefusal; // the note a panel job gives; what a frame job says
    double hubOffset = 0;        // subtracted from each strut end (hub centre to strut end), >= 0
    bool leastHubOffset = false; // plate hubs: hubOffset is the least that keeps ends apart
    /// Per sphere vertex, each hub's own offset (socket hubs: what its own struts' angles
    /// need); empty: hubOffset at every hub. A strut's cut length subtracts its two hubs'.
    std::vector<double> hubOffsets;
    double overlap = 0;          // added at each strut end (flattened conduit), >= 0
    double panelThickness = 0;   // > 0: bevels and inner outlines, outer faces on the sphere
    std::optional<double> stock; // stock length to cut struts from; none: no plan
    double kerf = 0;             // saw kerf per cut (--saw-kerf), >= 0
    Unit units = Unit::Metre;    // the unit of these lengths and the radius, for messages
    /// Plate hubs: each strut end is bolted to its hub's plate through a hole on this
    /// circle round the hub centre (0: not plate hubs, nothing to drill), the hole this wide.
    double boltCircle = 0;
    double boltHole = 0;
    double strutDiameter = 0; // for the flattened length of a conduit end
    /// Socket hubs: how far each strut end goes into its socket; the insertion mark is this
    /// far from each end (0: not socket hubs). A --bolt-hole across the socket (boltHole)
    /// goes through the strut at half of it.
    double socketDepth = 0;
    /// Insert hubs: the tube struts' bore, which each hub's prongs go inside, socketDepth
    /// then how far (0: not insert hubs). Their ends need no mark: each stops at a collar.
    double insertBore = 0;
    /// Flat-plate hubs (hubs/flat_plate.hpp): per sphere vertex, where its struts leave the
    /// plates, in the plates' plane; hubOffsets then holds where they end, in the same
    /// plane. A strut end's offset along the strut follows from its bend b there:
    /// end / cos(b) for a timber strut cut parallel to the hub's axis, else
    /// end - reach (1 - cos b) for a tube flat between the plates and bent at their edge.
    std::optional<FlatPlateOptions> flatPlates;
    std::vector<double> plateReach;
    std::optional<PlateEnd> flatPlateEnd; // flat plates: where every strut end is drilled
    /// The struts' tube wall, for the bolts through their flattened ends (0: not known), and
    /// where it comes from.
    double strutWall = 0;
    std::string strutWallFrom;
    /// Socket hubs: strut types of one role whose cut lengths differ by less than this are
    /// cut to the shortest of them, their sockets reaching out to meet it (0: none merged).
    double mergeWithin = 0;
};

/// Where a strut is: in the dome's shell, or in the riser wall.
enum class StrutRole : std::uint8_t {
    Dome,
    Vertical, // from a base hub down to the ground ring
    Ground,   // along the ground ring
    Brace,    // a bay's diagonal
};
const char* strutRoleName(StrutRole r); // "dome", "vertical", "ground", "brace"

/// A chord merged into a strut type by --merge-within: cut to the type's length instead of
/// its own, each of its ends `movedOut` further from its hubs, whose sockets reach it.
struct MergedChord {
    double length = 0; // chord, hub centre to hub centre
    std::size_t count = 0;
    double ownCut = 0;            // the cut length it had as a type of its own
    double movedOut = 0;          // at each end: (ownCut - the type's cut) / 2
    std::array<double, 2> ends{}; // its nearer and further ends, as StrutType::hubOffsets, moved
    std::array<double, 2> bend{};
};

/// A strut type is a chord class: one role, the door's or not, at the riser or not, one chord
/// and the same bends
/// (to 1e-9 of the radius, 1e-7 degrees). It has one cut length: each of its ends is where
/// the furthest-out hub it meets needs it, and a hub whose own angles would let a strut end
/// nearer grows its socket or arm by the difference (HubStrut::end).
struct StrutType {
    std::string name; // A, B, ... by role, then by ascending cut length
    StrutRole role = StrutRole::Dome;
    bool door = false;    // changed by the raised door
    bool atDoor = false;  // not changed by it, but meeting a hub it changed
    bool atRiser = false; // a dome strut meeting the riser's top, where its braces crowd the hubs
    std::size_t count = 0;
    double length = 0;      // chord, hub centre to hub centre
    double chordFactor = 0; // length / radius
    double cutLength = 0;   // length - hubOffsets[0] - hubOffsets[1] + 2 overlap
    /// Where it ends along itself, from the hub centre: the nearer and the further end. Its
    /// struts' ends at the hubs that need more are at the further, the others at the
    /// nearer; a strut whose two hubs need alike ends at their mean at both (strutEnds).
    std::array<double, 2> hubOffsets{};
    std::optional<PlateEnd> plateEnd; // with plate hubs: the same at both ends
    std::optional<SawCuts> saw;       // timber on flat plates: the end cuts
    std::vector<MergedChord> merged;  // --merge-within: the other chords cut to this length
    /// At each end, smaller first: the angle between the strut and the hub's tangent plane
    /// (the bend for flattened conduit; asin(chord / 2R) on a sphere), and the angle
    /// between the strut and the hub's radius line (90 degrees minus the bend).
    std::array<double, 2> bend{};
    std::array<double, 2> axial{};
    /// The dihedral angle between the two panels on the strut, over the members that have
    /// two; none when no member does (a base strut).
    std::optional<double> dihedralMin, dihedralMax;
    std::vector<std::uint32_t> edges; // the sphere's edge ids, ascending
};

struct HubStrut {
    std::size_t strutType = 0; // index into CutList::struts
    double azimuth = 0;        // around the hub axis, counter-clockwise from outside, from strut 0
    double elevation = 0;      // below the hub's tangent plane
    /// Where the strut ends, as HubType::hubOffset measures: its type's end (along the
    /// strut; flat plates: in their plane), at least the hub's own offset.
    double end = 0;
};

struct HubType {
    std::string name; // H1, H2, ...
    std::size_t valence = 0;
    std::size_t count = 0;
    bool base = false;    // a base hub: its struts are a fan, not a full ring
    bool door = false;    // changed by the door
    bool ground = false;  // at the foot of the riser wall (its axis is level)
    double hubOffset = 0; // from the hub's centre to where its struts may end, by its angles
    double growth = 0;    // the most a strut ends past hubOffset (its type's other hubs)
    /// A chiral hub's twin: this type is the mirror image of that earlier one (index into
    /// CutList::hubs), its struts in the opposite turn; none for a hub that is its own.
    std::optional<std::size_t> mirrorOf;
    /// Counter-clockwise seen from outside, from the marked first strut (for a base hub,
    /// from one base strut round to the other).
    std::vector<HubStrut> struts;
    /// Angle between strut i and strut i + 1 (cyclic unless base).
    std::vector<double> neighbourAngles;
    std::vector<std::uint32_t> vertices; // the sphere's vertex ids, ascending
};

struct PanelEdge {
    double length = 0;
    std::size_t strutType = 0; // index into CutList::struts
    double bevel = 0;          // tilt of the edge cut from the panel normal: half the outside angle
    std::optional<double> dihedral; // with the neighbouring panel; none on the base
};

struct PanelType {
    std::string name;  // P1, P2, ...
    bool wall = false; // a riser bay
    bool door = false; // at the raised door hub
    std::size_t sides = 0;
    std::size_t count = 0;
    double area = 0;
    /// Corners in the panel's plane, counter-clockwise seen from outside; corner 0 at the
    /// origin, edge 0 along +x. Edge i runs from corner i to corner i + 1.
    std::vector<std::array<double, 2>> outline;
    std::vector<PanelEdge> edges;
    std::vector<double> cornerAngles;
    /// With a panel thickness: the inside face's outline in the same frame.
    std::vector<std::array<double, 2>> innerOutline;
    double flatness = 0; // largest corner distance from the panel's plane (0 when flat)
    std::vector<std::uint32_t> faces; // the sphere's face ids, ascending
};

struct StockPiece {
    std::vector<std::size_t> cuts; // strut type indices, longest first
    double used = 0;               // cut lengths plus one kerf per cut
    double offcut = 0;             // stock - used
};

struct CuttingPlan {
    double stock = 0;
    double kerf = 0;
    std::vector<StockPiece> pieces;
    double waste = 0; // sum of the offcuts
};

/// First fit decreasing: counts[t] pieces of lengths[t] into stock pieces of `stock`, each
/// cut taking one kerf more; every length plus kerf must fit the stock.
CuttingPlan packStock(const std::vector<double>& lengths, const std::vector<std::size_t>& counts,
                      double stock, double kerf);

struct CutList {
    FabricationOptions options;
    std::vector<StrutType> struts;
    std::vector<HubType> hubs;
    std::vector<PanelType> panels;
    double panelArea = 0; // all kept panels
    std::optional<CuttingPlan> plan;
    std::optional<StrutBolt> bolt; // plate hubs and round struts on flat plates

    // Per element of the sphere, -1 where the dome does not keep it.
    std::vector<std::int32_t> strutTypeOfEdge, hubTypeOfVertex, panelTypeOfFace;
    /// Per edge: where the strut ends along itself at edgeVertices[0] and [1] (0 off the
    /// dome); the two add up to its type's hubOffsets.
    std::vector<std::array<double, 2>> strutEnds;
    /// Per vertex: the ring index (into Adjacency::ring) of the hub's marked first strut.
    std::vector<std::uint32_t> hubFirstStrut;
    /// Per face: the face corner that is the panel type's corner 0.
    std::vector<std::uint32_t> panelFirstCorner;
};

/// Per kept strut (Dome::struts order), its chord class: the strut types before they are
/// ordered and named.
std::vector<std::uint32_t> strutClasses(const Dome& dome);

/// The strut and hub types the outputs show: none without a frame (the cut list still types
/// its edges and vertices then, for the panels).
const std::vector<StrutType>& frameStruts(const CutList& cl);
const std::vector<HubType>& frameHubs(const CutList& cl);
/// The strut type a panel edge meets, as the outputs name it: "" without a frame.
std::string edgeStrutName(const CutList& cl, const PanelEdge& e);

/// A job that needs struts (an analysis, a cutting plan, fit) refuses options without them.
void requireFrame(const FabricationOptions& o);

/// Throws Error(InvalidInput) for a negative offset, overlap, thickness or kerf, an offset
/// that leaves a strut no length, or stock shorter than the longest strut plus a kerf.
CutList makeCutList(const Dome& dome, const FabricationOptions& options);

/// Where face f's panel sits: its type's outline corner 0 at origin, edge 0 along x, the
/// outline's plane spanned by x and y, normal outward.
struct PanelPlacement {
    Vec3 origin, x, y, normal;
};
PanelPlacement panelPlacement(const Dome& dome, const CutList& cutList, std::uint32_t face);

/// "A".."Z", "AA", "AB", ...
std::string strutLetter(std::size_t index);

/// The dome as built, for other tools (a solver, Blender, a CNC script): its kept hubs as
/// vertices, numbered in ascending sphere id; its panels as faces, corners renumbered,
/// counter-clockwise from outside; its struts as edges; each with its type's name.
struct BuiltDome {
    Polyhedron mesh; // positions and faces; kind, m, n, radius and dual as the sphere's
    std::vector<std::array<std::uint32_t, 2>> edges; // per strut, lower index first
    std::vector<std::string> strutTypes;             // per edge: "A", ...
    std::vector<std::string> hubTypes;               // per vertex: "H1", ...
    std::vector<std::string> panelTypes;             // per face: "P1", ...
};
BuiltDome builtDome(const Dome& dome, const CutList& cutList);

/// A hub on the ground, for laying out the anchors: Dome::groundHubs in order.
struct Anchor {
    std::size_t number = 0; // 1, 2, ... counter-clockwise seen from above, from azimuth 0
    std::uint32_t vertex = 0;
    std::string hubType;
    double x = 0, y = 0;
    double height = 0;   // above the lowest ground hub
    double distance = 0; // from the vertical axis
    double azimuth = 0;  // degrees in [0, 360), counter-clockwise from +x seen from above
    double toNext = 0;   // straight to the next anchor
};
std::vector<Anchor> anchorPlan(const Dome& dome, const CutList& cutList);

} // namespace geodome
