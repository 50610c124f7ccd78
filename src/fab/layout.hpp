// Laying a dome's panels out flat: panel sheets for a laser cutter (every panel, nested),
// and a foldable net (the dome unfolded into pieces that do not overlap). Lengths are in
// the dome's units; the plane's y axis points up, (0, 0) is a sheet's lower left corner.
#pragma once

#include "cutlist.hpp"
#include "polygon2d.hpp"
#include "units.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace geodome {

struct SheetOptions {
    double width = 600, height = 400; // the sheet
    double margin = 10;               // nothing cut closer to the sheet's edge than this
    double gap = 3;                   // at least this between two cut paths
    double kerf = 0;                  // cut paths are moved out by kerf / 2
    Unit units = Unit::Millimetre;    // the unit of these lengths, for messages
};

struct PlacedPanel {
    std::uint32_t face = 0; // the sphere's face id
    std::size_t type = 0;   // index into CutList::panels
    std::size_t serial = 0; // 1-based, in the order of Dome::panels
    std::size_t sheet = 0;  // 0-based
    Polygon2 outline;       // the panel's true outline on its sheet, edge i = type edge i
    Polygon2 cut;           // the cut path: outline moved out by kerf / 2
};

struct SheetLayout {
    std::vector<PlacedPanel> panels; // in serial order
    std::size_t sheetCount = 0;
    double usedFraction = 0; // panel area / sheet area
};

/// Throws Error(InvalidInput) for a sheet of no size, a negative margin, gap or kerf, or a
/// margin that leaves no room.
void checkSheetOptions(const SheetOptions& options);

/// Nests every panel (bottom-left fill, each tried at every edge-horizontal turn, both ways
/// up). Throws Error(InvalidInput) for a negative kerf or gap, or a sheet too small for a
/// panel.
SheetLayout layOutPanels(const Dome& dome, const CutList& cutList, const SheetOptions& options);

/// A flat hub plate on a sheet: its outline in the plate's own frame, mirrored first for the
/// inner plate (y to -y), then turned by `angle` and moved by `shift`.
struct PlacedPlate {
    std::size_t plate = 0;  // index into the outlines given
    std::size_t serial = 0; // 1-based among that plate's copies: outer ones first
    bool inner = false;
    std::size_t sheet = 0; // 0-based
    double angle = 0;
    Vec2 shift;
    Polygon2 outline, cut;    // placed; the cut path moved out by kerf / 2
    Vec2 place(Vec2 p) const; // a point of the plate's frame, placed
};

struct PlateLayout {
    std::vector<PlacedPlate> plates; // largest first, then by plate and serial
    std::size_t sheetCount = 0;
    double usedFraction = 0;
};

/// Nests counts[i] outer and counts[i] inner copies of each convex outline, as
/// layOutPanels does. Throws Error(InvalidInput) as it does, naming the plate.
PlateLayout layOutPlates(const std::vector<Polygon2>& outlines,
                         const std::vector<std::size_t>& counts,
                         const std::vector<std::string>& names, const SheetOptions& options);

/// Serial number of each kept face (1-based), 0 for the others.
std::vector<std::size_t> panelSerials(const Dome& dome);

struct NetOptions {
    SheetOptions sheet;      // kerf and gap unused
    bool tabs = false;       // a glue tab on one side of each glued pair
    double tabHeight = 6;    // a tab's height where there is room (the wish)
    double minTabHeight = 4; // no tab is lower: where there is no room, the net changes
};

struct NetFace {
    std::uint32_t face = 0; // the sphere's face id
    Polygon2 outline;       // true shape, counter-clockwise seen from outside
    int parent = -1;        // index in NetPiece::faces of the face it folds from; -1 root
};

struct NetEdge {
    std::size_t face = 0;   // index in NetPiece::faces
    std::size_t side = 0;   // the edge from outline[side] to outline[side + 1]
    std::uint32_t edge = 0; // the sphere's edge id
    int number = 0;         // cut edges: the number both sides carry; 0 on the dome's base
};

struct NetFold {
    std::size_t a = 0, b = 0; // faces (indices in NetPiece::faces), b folds from a
    std::uint32_t edge = 0;
    Vec2 p, q; // the fold line
};

struct NetTab {
    std::size_t face = 0; // the face it hangs from
    std::uint32_t edge = 0;
    /// A trapezoid: outline[0] -> outline[3] runs along the face's edge it folds on, a
    /// micron outside it so that it never shares a point with any face; its two slanted
    /// sides are cut at no more than 45 degrees, and at no more than half the corner of the
    /// face it is glued under, so that folded it stays on that face and clear of the tabs
    /// beside it.
    Polygon2 outline;
    double height = 0; // from the edge to the tab's outer side
};

struct NetPiece {
    std::size_t number = 0;         // 1-based; the order to glue the pieces in
    std::vector<std::size_t> joins; // numbers of the earlier pieces it is glued to
    std::vector<NetFace> faces;
    std::vector<NetFold> folds; // a spanning tree of faces
    std::vector<NetEdge> cuts;  // every face edge that is not a fold
    std::vector<NetTab> tabs;
    std::size_t sheet = 0;
};

struct Net {
    std::vector<NetPiece> pieces; // in glue order; coordinates on their sheets
    std::size_t sheetCount = 0;
    std::size_t gluedPairs = 0; // cut edges with a face on both sides
    /// Glued pairs whose edge is too short for a tab of minTabHeight on either side (the
    /// tab's slants meet first): they get the tallest tab their edge allows.
    std::size_t tabsShort = 0;
};

/// Unfolds the dome's panels into pieces, each a face joining only where it overlaps
/// nothing, the piece still fits a sheet and, with tabs, each edge it shares with a face
/// already unfolded (in this piece or another) has room for a tab of at least minTabHeight
/// on one side. Pieces grow as bands (strips with teeth, or combs of hexagons) so that no
/// vertex closes inside one; of a few tries, the net with the fewest one-face pieces, then
/// pieces (then, for up to 2,000 faces, sheets among the three best), is kept. Pieces are numbered
/// in glue order: the largest first, then of those glued to the pieces before it the one with most
/// seams to them that fits the open sheet, nested there as its own faces and tabs.
Net unfoldNet(const Dome& dome, const NetOptions& options);

/// A face's true shape in its own plane: corner 0 at the origin, edge 0 along +x.
Polygon2 faceShape(const Polyhedron& p, std::uint32_t face);

} // namespace geodome
