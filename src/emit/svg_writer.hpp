// SVG for the laser cutter and the build site: panel sheets, foldable nets and the
// assembly schematic, true to size (1 unit = 1 mm, width and height in mm). Layers follow
// laser conventions: cut red (#ff0000) hairline, score and fold blue (#0000ff), engrave
// black. All SVG text comes from templates/svg_*; this fills in data.
#pragma once

#include "analysis_writer.hpp"
#include "cutlist_writer.hpp"
#include "fab/fab.hpp"

#include <string>
#include <vector>

namespace geodome {

struct SvgFile {
    std::string name;
    std::string text;
};

/// panels-1.svg, panels-2.svg, ...: every panel cut (kerf-offset), its type and serial
/// engraved, and on each edge the serial of the panel it joins. The layout and the options
/// are in the dome's units.
std::vector<SvgFile> panelSheetsSvg(const CutListView& view, const SheetLayout& layout,
                                    const SheetOptions& sheet);

/// plates-1.svg, plates-2.svg, ...: both flat plates of every hub, cut (kerf-offset outward,
/// holes inward), the hub type and outer or inner engraved in the middle and on each arm the
/// strut type it takes. The inner plates are mirrored, so that their engraving faces into the
/// dome.
std::vector<SvgFile> plateSheetsSvg(const CutListView& view, const std::vector<FlatPlate>& plates,
                                    const PlateLayout& layout, const SheetOptions& sheet);

/// net-1.svg, ...: the unfolded pieces; folds dashed blue, cuts red, each cut edge's number
/// on both sides, tabs if any.
std::vector<SvgFile> netSvg(const CutListView& view, const Net& net, const NetOptions& options);

/// schematic.svg: the dome seen from above, each strut coloured and lettered by type, each
/// hub labelled, with a legend of counts. Sized to the sheet.
SvgFile schematicSvg(const CutListView& view, const SheetOptions& sheet);

/// footing.svg: the anchor plan, the ground hubs seen from above at the largest of 1:10,
/// 1:20, 1:25, 1:50 and 1:100 that fits the sheet, numbered as footing.csv, with the ring,
/// the centre, the door and a scale bar. Throws Error(InvalidInput) for a whole sphere or a
/// sheet too small at 1:100.
SvgFile footingSvg(const CutListView& view, const SheetOptions& sheet);

/// seat-jig.svg, timber on flat plates: one strut end seen from the side, at 1:1 (else 1:2
/// or 1:5, the largest that fits the sheet): the plates, the strut at its bend, the end cut
/// parallel to the hub's axis and the seat's two tapers, with each seat's taper angle, take
/// and run (along the strut) for the jig. The end drawn is the one with most to take off.
/// Throws Error(InvalidInput) when it does not fit at 1:5.
SvgFile seatJigSvg(const CutListView& view, const std::vector<FlatPlate>& plates,
                   const SheetOptions& sheet);

/// forces.svg: the dome seen from above as the schematic, each strut coloured by its axial
/// force in the case with the worst strut (blue compression, red tension, width by
/// magnitude), the worst strut marked, with a legend and the verdict.
SvgFile forcesSvg(const AnalysisView& view, const SheetOptions& sheet);

} // namespace geodome
