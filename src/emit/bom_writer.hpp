// The bill of materials (issue 25): what to buy and make for the dome as built, from the
// same cut list as every other file: stock sticks (the cutting plan) or the length of
// strut stock, struts and hubs by type, bolts with their length from the stack they clamp,
// nuts and washers with a stated share of spares, anchors, panels and their sheets (or the
// cover area with a seam allowance), and where the filament is counted. With prices, each
// line has a cost and there is a total.
#pragma once

#include "cutlist_writer.hpp"
#include "scad_project.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace geodome {

/// The share of bolts, nuts and washers bought over the count, for the ones dropped.
inline constexpr double kSpareShare = 0.10;
/// Cover without sheets: the panels' area and this much more for seams and overlaps.
inline constexpr double kSeamAllowance = 0.05;

struct BomLine {
    std::string item; // "strut A", "bolt M6 x 40", "stock 10' 0\""
    std::string kind; // stock, strut, hub, bolt, nut, washer, anchor, panel, sheet, cover...
    double quantity = 0;
    std::string unit; // pcs, or a length or area unit
    std::string note;
    std::optional<double> price; // per unit of quantity, from --prices
};

struct BomInputs {
    ScadOptions scad;            // the hubs: sockets or plates, the strut's and bolt's sizes
    std::size_t sheets = 0;      // panel sheets laid out (0: none, the cover area instead)
    std::size_t plateSheets = 0; // flat hub plates' sheets laid out (0: none, their area)
    double sheetWidth = 0, sheetHeight = 0;           // in the dome's units
    double plateSheetWidth = 0, plateSheetHeight = 0; // the hub plates' (--plate-sheet)
    std::map<std::string, double> prices;             // item or kind -> price per unit
};

std::vector<BomLine> billOfMaterials(const CutListView& v, const BomInputs& in);

/// The largest price a unit geodome takes: a bill's costs and total stay finite numbers.
inline constexpr double kMostPrice = 1e6;

/// --prices FILE's text: lines "item,price" (a header line "item,price" allowed), each price
/// from 0 to kMostPrice; the
/// item is a BOM line's item ("strut A") or kind ("bolt"). Throws Error(InvalidInput) naming
/// the line for anything else.
std::map<std::string, double> parsePrices(const std::string& csv);

/// bomCsv's text read back, its total line left out; nullopt for anything else.
std::optional<std::vector<BomLine>> parseBomCsv(const std::string& csv);

/// bomCsv's text with its filament line (kind "filament") set to what a render's print
/// list totals: cm^3 of it, and its mass in grams of `material`, sliced or estimated,
/// `tooBig` parts left out; its cost and the total follow a price. Every other line is kept
/// byte for byte. nullopt when csv is not bomCsv's.
std::optional<std::string> bomCsvWithFilament(const std::string& csv, double cm3, double grams,
                                              const std::string& material, bool sliced,
                                              std::size_t tooBig);

/// A line's quantity as shown: whole pieces, a length or area to 4 digits, nothing
/// without a unit.
std::string bomQuantityText(const BomLine& line);
/// The priced lines' total; none when no line has a price.
std::optional<double> bomTotal(const std::vector<BomLine>& bom);

/// bom.csv: item, kind, quantity, unit, note, price, cost, and a total line with prices.
std::string bomCsv(const std::vector<BomLine>& bom);
/// A CSV cell as written: quoted (RFC 4180) when it holds a comma, a quote or a newline.
std::string csvField(const std::string& s);
/// The same as a table for info.
std::string bomTable(const std::vector<BomLine>& bom);

} // namespace geodome
