// The cut list as JSON (schema geodome.cutlist/1, schema/cutlist.schema.json), as tables
// for people, and as CSV for spreadsheets.
#pragma once

#include "fab/fab.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace geodome {

/// Everything that describes one cut list.
struct CutListView {
    const Dome& dome;
    const CutList& cutList;
    Unit units;
};

nlohmann::ordered_json cutListJson(const CutListView& v);

/// The cut list as fmt tables; lengths in inches are shown to 1/16.
std::string cutListTables(const CutListView& v);

/// struts.csv, hubs.csv, panels.csv: one row per strut type, per hub strut, per panel edge.
std::string strutsCsv(const CutListView& v);
/// The PLATES section of cutListTables, for a cut list with flat plates.
std::string flatPlatesText(const CutListView& v);
std::string hubsCsv(const CutListView& v);
std::string panelsCsv(const CutListView& v);
/// footing.csv: per ground hub (anchorPlan), the tape-measure numbers for its anchor.
std::string footingCsv(const CutListView& v);

/// A plan's identical stock pieces, in the order met, with how many of each.
std::vector<std::pair<const StockPiece*, std::size_t>> patterns(const CuttingPlan& plan);

/// A length for people: fixed decimals by unit, or feet and inches to 1/16 for in and ft.
std::string humanLength(double value, Unit units);
/// n / den inches (n >= 0, den a power of two) as humanLength writes them: in feet
/// (units Foot) 7' 10 1/2", else 94 1/2".
std::string inchesText(long long n, long long den, Unit units);
/// The same with its unit where the text has none: "2.0000 m", "96 1/2\"", "8' 0\"".
std::string humanLengthWithUnit(double value, Unit units);
/// A length to mark, drill or set a jig to, as a tape or rule reads: metric domes in mm
/// to 0.1 mm ("13.0 mm"), imperial in inches to 1/32 ("1 17/32\"", "3' 1 1/2\"" in ft).
std::string benchLength(double value, Unit units);
/// Socket hubs: where to mark (and drill) each strut end, "mark 30.0 mm from each end" (and
/// ", drill a 6.0 mm hole 15.0 mm from each end" with a bolt across the socket); empty for
/// other hubs.
std::string socketEndText(const FabricationOptions& options, Unit units);
/// The bolt at each strut end of plate hubs and round flat plates: "bolt M6 x 25" (no length
/// without a wall), and what it passes, "through the 5 mm plate and the flattened end, 2 x
/// 1.24 mm of wall (EMT 3/4), two washers, a nut and two threads: 19.3 mm".
std::string strutBoltName(const StrutBolt& b);
/// --merge-within: "30 x 0.7000 m chord (its own cut 0.6420 m): each end 0.8 mm further
/// out; ...", "" for a type that merged nothing.
std::string mergedText(const StrutType& t, Unit units);
std::string strutBoltStack(const StrutBolt& b);

/// A door's clear opening for people: "0.62 m wide x 1.45 m high between strut centres
/// (the largest upright rectangle); the opening is 0.9 m at 1 m, ...".
std::string doorClearText(const DoorReport& door, Unit units);

} // namespace geodome
