#include "bom_writer.hpp"

#include "core/error.hpp"
#include "fab/bolts.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace geodome {

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) {
        return s;
    }
    std::string out = "\"";
    for (char c : s) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

namespace {

std::size_t withSpares(std::size_t n) {
    return n + static_cast<std::size_t>(std::ceil(static_cast<double>(n) * kSpareShare - 1e-9));
}

// The ISO 4017 length for a bolt through `stack` mm, with two washers, a nut and two
// threads past it; the rounded-up need when it is longer than any.
std::string boltLength(const Metric& bolt, double stack, double* need) {
    const BoltLength b = geodome::boltLength(bolt, stack);
    *need = b.need;
    return boltLengthText(b);
}

// A nut and two washers for the bolt at each of `ends` strut ends, with the spares.
void nutsAndWashers(const Metric& bolt, std::size_t ends, std::vector<BomLine>& out) {
    out.push_back({fmt::format("nut M{}", bolt.size),
                   "nut",
                   static_cast<double>(withSpares(ends)),
                   "pcs",
                   fmt::format("one a bolt, {:.0f}% spare", 100 * kSpareShare),
                   {}});
    out.push_back({fmt::format("washer M{}", bolt.size),
                   "washer",
                   static_cast<double>(withSpares(2 * ends)),
                   "pcs",
                   fmt::format("two a bolt, {:.0f}% spare", 100 * kSpareShare),
                   {}});
}

// Flat plates: the plates, their sheets or area, and the bolts and screws through them,
// each bolt as long as its own hub's stack.
void flatPlateLines(const CutListView& v, const BomInputs& in, std::vector<BomLine>& out) {
    const CutList& cl = v.cutList;
    const FlatPlateOptions& fp = *cl.options.flatPlates;
    const double mm = millimetresPer(v.units);
    const std::vector<FlatPlate> plates = flatPlates(cl);
    double plateArea = 0;
    for (const FlatPlate& p : plates) {
        const HubType& h = cl.hubs[p.hub];
        plateArea += 2 * static_cast<double>(h.count) * area(p.outline);
        out.push_back({"plate " + h.name,
                       "plate",
                       2 * static_cast<double>(h.count),
                       "pcs",
                       fmt::format("{} outer and {} inner, {} thick", h.count, h.count,
                                   humanLengthWithUnit(fp.thickness, v.units)),
                       {}});
    }
    if (in.plateSheets > 0) {
        out.push_back({"plate sheet " + humanLength(in.plateSheetWidth, v.units) + " x " +
                           humanLengthWithUnit(in.plateSheetHeight, v.units) + " x " +
                           humanLengthWithUnit(fp.thickness, v.units),
                       "plate sheet",
                       static_cast<double>(in.plateSheets),
                       "pcs",
                       "the hub plates, plates-N.svg and .dxf",
                       {}});
    } else {
        out.push_back({"plate stock",
                       "plate stock",
                       plateArea,
                       std::string(unitName(v.units)) + "^2",
                       "the hub plates' area; give --plate-sheet (or --sheet) to lay them out",
                       {}});
    }
    const std::optional<Metric> bolt = boltFor(fp.boltHole * mm);
    if (!bolt) {
        return;
    }
    std::size_t ends = 0;
    if (!fp.timber && cl.bolt) { // one stack at every hub: both plates and two walls
        for (const FlatPlate& p : plates) {
            ends += cl.hubs[p.hub].count * cl.hubs[p.hub].valence;
        }
        out.push_back({strutBoltName(*cl.bolt),
                       "bolt",
                       static_cast<double>(withSpares(ends)),
                       "pcs",
                       strutBoltStack(*cl.bolt) + fmt::format("; {} strut ends and {:.0f}% spare",
                                                              ends, 100 * kSpareShare),
                       {}});
        nutsAndWashers(*bolt, ends, out);
        return;
    }
    std::map<std::string, std::pair<std::size_t, std::string>> bolts; // length -> count, note
    for (const FlatPlate& p : plates) {
        const HubType& h = cl.hubs[p.hub];
        const std::size_t n = h.count * h.valence;
        ends += n;
        const double between = p.seatThickness * mm; // the timber's seat between the plates
        double need = 0;
        const std::string len = boltLength(*bolt, 2 * fp.thickness * mm + between, &need);
        auto& [count, note] = bolts[len];
        count += n;
        note += fmt::format("{}{} ({:.1f} mm)", note.empty() ? "" : ", ", h.name, need);
    }
    for (const auto& [len, entry] : bolts) {
        const auto& [count, hubs] = entry;
        out.push_back({fmt::format("bolt M{} x {}", bolt->size, len),
                       "bolt",
                       static_cast<double>(withSpares(count)),
                       "pcs",
                       fmt::format("through two plates and the strut end, two washers, a nut and "
                                   "two threads: {}; {} strut ends and {:.0f}% spare",
                                   hubs, count, 100 * kSpareShare),
                       {}});
    }
    nutsAndWashers(*bolt, ends, out);
    if (fp.timber && fp.screw > 0) {
        // As long as fits without meeting the screw from the other plate, half the thinnest
        // seat less a millimetre, in a stocked length.
        constexpr int kScrewLengths[] = {16, 20, 25, 30, 35, 40, 45, 50, 60, 70, 80, 90, 100};
        double seat = INFINITY;
        for (const FlatPlate& p : plates) {
            seat = std::min(seat, p.seatThickness * mm);
        }
        const double most = fp.thickness * mm + seat / 2 - 1;
        int len = 0;
        for (int l : kScrewLengths) {
            if (l <= most + 1e-9) {
                len = l;
            }
        }
        const double d = fp.screw * mm;
        out.push_back(
            {fmt::format("screw {:.4g} x {}", d, len > 0 ? std::to_string(len) : "?"),
             "screw",
             static_cast<double>(withSpares(4 * ends)),
             "pcs",
             fmt::format("two a plate at each strut end; at most {:.1f} mm (the plate and "
                         "half the thinnest seat less 1 mm), {:.1f} mm into the strut"
                         "{}; {:.0f}% spare",
                         most, len - fp.thickness * mm,
                         len - fp.thickness * mm < 4 * d
                             ? fmt::format(", less than the 4 d = {:.0f} mm it needs: "
                                           "use thinner plates or deeper struts",
                                           4 * d)
                             : "",
                         100 * kSpareShare),
             {}});
    }
}

} // namespace

namespace {

// Stock (the cutting plan's sticks, or the length to buy) and each strut type.
void strutLines(const CutListView& v, std::vector<BomLine>& out) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    std::size_t strutCount = 0;
    double total = 0;
    for (const StrutType& t : frameStruts(cl)) {
        strutCount += t.count;
        total += static_cast<double>(t.count) * (t.cutLength + cl.options.kerf);
    }
    if (cl.plan) {
        out.push_back({"stock " + humanLengthWithUnit(cl.plan->stock, v.units),
                       "stock",
                       static_cast<double>(cl.plan->pieces.size()),
                       "pcs",
                       fmt::format("the cutting plan: {} cuts, {} left over", strutCount,
                                   humanLengthWithUnit(cl.plan->waste, v.units)),
                       {}});
    } else {
        out.push_back({"strut stock",
                       "length",
                       total,
                       u,
                       "the struts' cut lengths and a kerf each; give --stock for sticks",
                       {}});
    }
    for (const StrutType& t : frameStruts(cl)) {
        out.push_back({"strut " + t.name,
                       "strut",
                       static_cast<double>(t.count),
                       "pcs",
                       "cut to " + humanLengthWithUnit(t.cutLength, v.units) + " (" +
                           humanLengthWithUnit(t.length, v.units) + " hub to hub" +
                           (t.merged.empty() ? "" : "; also " + mergedText(t, v.units)) + ")" +
                           (!socketEndText(cl.options, v.units).empty()
                                ? "; " + socketEndText(cl.options, v.units)
                                : std::string()),
                       {}});
    }
}

// Each hub type; returns the strut ends they hold.
std::size_t hubLines(const CutListView& v, const BomInputs& in, std::vector<BomLine>& out) {
    const CutList& cl = v.cutList;
    std::size_t ends = 0;
    for (const HubType& h : frameHubs(cl)) {
        ends += h.count * h.valence;
        out.push_back({"hub " + h.name,
                       "hub",
                       static_cast<double>(h.count),
                       "pcs",
                       fmt::format("{} struts, {}{}", h.valence,
                                   cl.options.flatPlates   ? "two flat plates"
                                   : in.scad.plateHubs     ? "plate hub"
                                   : in.scad.strutBore > 0 ? "printed insert hub"
                                                           : "printed socket hub",
                                   h.mirrorOf ? ", the mirror of " + cl.hubs[*h.mirrorOf].name
                                              : std::string()),
                       {}});
    }
    return ends;
}

// Bolts: one per strut end, across a socket or through a plate and the flattened end, with
// their nuts and washers. None for flat plates, whose fixings flatPlateLines counts.
void boltLines(const CutListView& v, const BomInputs& in, std::size_t ends,
               std::vector<BomLine>& out) {
    const double mm = millimetresPer(v.units);
    const double hole = (in.scad.plateHubs ? (in.scad.boltHole > 0 ? in.scad.boltHole : 6.5 / mm)
                                           : in.scad.boltHole) *
                        mm;
    if (hole > 0 && !v.cutList.options.flatPlates) {
        const std::optional<Metric> bolt = boltFor(hole);
        std::optional<double> stack; // what the bolt clamps, mm
        std::string stackNote;
        std::string item = bolt ? fmt::format("bolt M{}", bolt->size) : "bolt";
        if (!in.scad.plateHubs) {
            stack = (in.scad.strutDiameter + 2 * in.scad.clearance + 2 * in.scad.wall) * mm;
            stackNote = fmt::format("across the socket, {:.1f} mm", *stack);
        } else if (v.cutList.bolt) {
            item = strutBoltName(*v.cutList.bolt); // the cut list's, as every file gives it
            stackNote = strutBoltStack(*v.cutList.bolt);
        }
        if (bolt) {
            const std::size_t n = withSpares(ends);
            std::string note = stackNote;
            if (stack) {
                double need = 0;
                item += " x " + boltLength(*bolt, *stack, &need);
                note += fmt::format(", two washers, a nut and two threads: {:.1f} mm", need);
            }
            note += fmt::format("; {} strut ends and {:.0f}% spare", ends, 100 * kSpareShare);
            out.push_back({item, "bolt", static_cast<double>(n), "pcs", note, {}});
            nutsAndWashers(*bolt, ends, out);
        } else {
            out.push_back({"bolt",
                           "bolt",
                           static_cast<double>(withSpares(ends)),
                           "pcs",
                           fmt::format("no metric bolt passes a {:.1f} mm hole", hole),
                           {}});
        }
    }
}

// The anchors, the panels, what they are cut from (the sheets, or the cover's area) and
// the filament of printed hubs.
void panelAndSiteLines(const CutListView& v, const BomInputs& in, std::vector<BomLine>& out) {
    const CutList& cl = v.cutList;
    const Dome& d = v.dome;
    const std::string u(unitName(v.units));
    if (!d.groundHubs.empty() && cl.options.frame) {
        out.push_back({"anchor",
                       "anchor",
                       static_cast<double>(d.groundHubs.size()),
                       "pcs",
                       "one at each ground hub, as footing.csv places them",
                       {}});
    }
    for (const PanelType& p : cl.panels) {
        out.push_back({"panel " + p.name,
                       "panel",
                       static_cast<double>(p.count),
                       "pcs",
                       fmt::format("{} sides", p.sides),
                       {}});
    }
    if (in.sheets > 0) {
        out.push_back({"sheet " + humanLength(in.sheetWidth, v.units) + " x " +
                           humanLengthWithUnit(in.sheetHeight, v.units),
                       "sheet",
                       static_cast<double>(in.sheets),
                       "pcs",
                       "the panel sheets, panels-N.svg and .dxf",
                       {}});
    } else {
        out.push_back({"cover",
                       "cover",
                       cl.panelArea * (1 + kSeamAllowance),
                       u + "^2",
                       fmt::format("the panels' area and {:.0f}% for seams", 100 * kSeamAllowance),
                       {}});
    }
    if (!in.scad.plateHubs && !cl.options.flatPlates) {
        out.push_back({"filament",
                       "filament",
                       0,
                       "",
                       "filled in from print-list.csv when every part is rendered (build "
                       "--stl, or geodome render DIR)",
                       {}});
    }
}

} // namespace

std::vector<BomLine> billOfMaterials(const CutListView& v, const BomInputs& in) {
    std::vector<BomLine> out;
    if (v.cutList.options.frame) {
        strutLines(v, out);
        const std::size_t ends = hubLines(v, in, out);
        if (v.cutList.options.flatPlates) {
            flatPlateLines(v, in, out);
        }
        boltLines(v, in, ends, out);
    }
    panelAndSiteLines(v, in, out);
    for (BomLine& l : out) {
        if (const auto it = in.prices.find(l.item); it != in.prices.end()) {
            l.price = it->second;
        } else if (const auto k = in.prices.find(l.kind); k != in.prices.end()) {
            l.price = k->second;
        }
    }
    return out;
}

std::string bomQuantityText(const BomLine& l) {
    if (l.unit.empty()) {
        return "";
    }
    return l.unit == "pcs" ? fmt::format("{:.0f}", l.quantity) : fmt::format("{:.4g}", l.quantity);
}

std::optional<double> bomTotal(const std::vector<BomLine>& bom) {
    std::optional<double> total;
    for (const BomLine& l : bom) {
        if (l.price) {
            total = total.value_or(0) + *l.price * l.quantity;
        }
    }
    return total;
}

std::map<std::string, double> parsePrices(const std::string& csv) {
    std::map<std::string, double> out;
    std::size_t line = 0;
    for (std::size_t at = 0; at < csv.size();) {
        std::size_t end = csv.find('\n', at);
        if (end == std::string::npos) {
            end = csv.size();
        }
        std::string row = csv.substr(at, end - at);
        at = end + 1;
        ++line;
        if (!row.empty() && row.back() == '\r') {
            row.pop_back();
        }
        if (row.empty() || (line == 1 && row == "item,price")) {
            continue;
        }
        const std::size_t comma = row.rfind(',');
        double price = 0;
        const char* first = comma == std::string::npos ? nullptr : row.data() + comma + 1;
        const auto [ptr, ec] = first ? std::from_chars(first, row.data() + row.size(), price)
                                     : std::from_chars_result{nullptr, std::errc::invalid_argument};
        if (comma == 0 || comma == std::string::npos || ec != std::errc() ||
            ptr != row.data() + row.size() || !(price >= 0) || !(price <= kMostPrice)) {
            throw Error(ErrorCode::InvalidInput,
                        fmt::format("--prices line {} is not 'item,price' with a price from 0 to "
                                    "1000000 a unit: '{}'",
                                    line, row.substr(0, 60)));
        }
        out[row.substr(0, comma)] = price;
    }
    return out;
}

std::string bomCsv(const std::vector<BomLine>& bom) {
    std::string s = "item,kind,quantity,unit,note,price,cost\n";
    for (const BomLine& l : bom) {
        s += fmt::format("{},{},{},{},{},{},{}\n", csvField(l.item), l.kind, bomQuantityText(l),
                         l.unit, csvField(l.note), l.price ? fmt::format("{:.2f}", *l.price) : "",
                         l.price ? fmt::format("{:.2f}", *l.price * l.quantity) : "");
    }
    if (const auto total = bomTotal(bom)) {
        s += fmt::format("total,,,,,,{:.2f}\n", *total);
    }
    return s;
}

std::optional<std::vector<BomLine>> parseBomCsv(const std::string& csv) {
    std::vector<BomLine> out;
    std::size_t at = 0;
    bool header = true;
    while (at < csv.size()) {
        std::vector<std::string> fields{""};
        bool quoted = false;
        for (; at < csv.size(); ++at) {
            const char c = csv[at];
            if (quoted) {
                if (c == '"' && at + 1 < csv.size() && csv[at + 1] == '"') {
                    fields.back() += '"';
                    ++at;
                } else if (c == '"') {
                    quoted = false;
                } else {
                    fields.back() += c;
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == ',') {
                fields.emplace_back();
            } else if (c == '\n') {
                ++at;
                break;
            } else {
                fields.back() += c;
            }
        }
        if (quoted || fields.size() != 7) {
            return std::nullopt;
        }
        if (header) {
            if (fields[0] != "item" || fields[6] != "cost") {
                return std::nullopt;
            }
            header = false;
            continue;
        }
        if (fields[0] == "total" && fields[1].empty()) {
            continue;
        }
        BomLine l{fields[0], fields[1], 0, fields[3], fields[4], {}};
        auto number = [](const std::string& t, double& v) {
            const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
            return ec == std::errc() && p == t.data() + t.size();
        };
        if (!fields[2].empty() && !number(fields[2], l.quantity)) {
            return std::nullopt;
        }
        if (!fields[5].empty()) {
            double price = 0;
            if (!number(fields[5], price)) {
                return std::nullopt;
            }
            l.price = price;
        }
        out.push_back(std::move(l));
    }
    if (header) {
        return std::nullopt;
    }
    return out;
}

std::optional<std::string> bomCsvWithFilament(const std::string& csv, double cm3, double grams,
                                              const std::string& material, bool sliced,
                                              std::size_t tooBig) {
    std::optional<std::vector<BomLine>> bom = parseBomCsv(csv);
    if (!bom) {
        return std::nullopt;
    }
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < csv.size();) {
        const std::size_t end = csv.find('\n', at);
        lines.push_back(csv.substr(at, end == std::string::npos ? end : end + 1 - at));
        at = end == std::string::npos ? csv.size() : end + 1;
    }
    if (lines.size() != bom->size() + 1 + (bomTotal(*bom) ? 1 : 0)) {
        return std::nullopt;
    }
    // The total is the sum of the costs as the lines show them.
    std::string out = lines.front();
    double total = 0;
    for (std::size_t i = 0; i < bom->size(); ++i) {
        BomLine& l = (*bom)[i];
        std::string line = lines[i + 1];
        if (l.kind == "filament") {
            l.quantity = cm3;
            l.unit = "cm3";
            l.note = fmt::format("{:.0f} g of {}, {} for the hubs as print-list.csv counts them{}",
                                 grams, material, sliced ? "sliced by prusa-slicer" : "estimated",
                                 tooBig > 0 ? fmt::format("; {} part(s) too big for --bed not "
                                                          "counted",
                                                          tooBig)
                                            : std::string());
            const std::string one = bomCsv({l});
            const std::size_t first = one.find('\n') + 1;
            line = one.substr(first, one.find('\n', first) + 1 - first);
        }
        out += line;
        if (l.price) {
            const std::size_t comma = line.rfind(',');
            const std::string cost = line.substr(comma + 1, line.size() - comma - 2);
            double c = 0;
            const auto [p, ec] = std::from_chars(cost.data(), cost.data() + cost.size(), c);
            if (ec != std::errc() || p != cost.data() + cost.size()) {
                return std::nullopt;
            }
            total += c;
        }
    }
    if (bomTotal(*bom)) {
        out += fmt::format("total,,,,,,{:.2f}\n", total);
    }
    return out;
}

std::string bomTable(const std::vector<BomLine>& bom) {
    std::string s = "BILL OF MATERIALS\n";
    s += fmt::format("{:<26} {:>9} {:<5} {:>10}  {}\n", "item", "quantity", "unit", "cost", "note");
    for (const BomLine& l : bom) {
        s += fmt::format("{:<26} {:>9} {:<5} {:>10}  {}\n", l.item, bomQuantityText(l), l.unit,
                         l.price ? fmt::format("{:.2f}", *l.price * l.quantity) : "", l.note);
    }
    if (const auto total = bomTotal(bom)) {
        s += fmt::format("{:<26} {:>9} {:<5} {:>10.2f}\n", "total", "", "", *total);
    }
    return s;
}

} // namespace geodome
