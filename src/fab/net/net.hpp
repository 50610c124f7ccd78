// The dome unfolded into a foldable net: pieces of faces that do not overlap, each fitting
// a sheet, glued in number order, with a tab on one side of each glued pair. Lengths are in
// the dome's units, on the sheets of layout/layout.hpp.
#pragma once

#include "fab/layout/layout.hpp"

#include <cstdint>
#include <vector>

namespace geodome {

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
