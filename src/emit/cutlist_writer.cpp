#include "cutlist_writer.hpp"

#include "fab/bolts.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>

namespace geodome {
namespace {

using Json = nlohmann::ordered_json;

const char* upName(Up u) {
    switch (u) {
    case Up::Vertex:
        return "vertex";
    case Up::Face:
        return "face";
    case Up::Edge:
        return "edge";
    }
    return "vertex";
}

Json optionalNumber(const std::optional<double>& x) {
    return x ? Json(*x) : Json(nullptr);
}

Json points(const std::vector<std::array<double, 2>>& pts) {
    Json out = Json::array();
    for (const auto& p : pts) {
        out.push_back({p[0], p[1]});
    }
    return out;
}

std::string kindText(const Polyhedron& p) {
    return polyhedronName(p);
}

std::string dihedralText(const StrutType& s) {
    if (!s.dihedralMin) {
        return "-";
    }
    if (*s.dihedralMax - *s.dihedralMin < 0.005) {
        return fmt::format("{:.2f}", *s.dihedralMin);
    }
    return fmt::format("{:.2f}-{:.2f}", *s.dihedralMin, *s.dihedralMax);
}

std::string letters(const CutList& cl, const std::vector<std::size_t>& cuts) {
    std::string s;
    for (std::size_t t : cuts) {
        s += (s.empty() ? "" : " ") + cl.struts[t].name;
    }
    return s;
}

std::string humanArea(double value, Unit units) {
    switch (units) {
    case Unit::Millimetre:
        return fmt::format("{:.0f}", value);
    case Unit::Centimetre:
    case Unit::Inch:
        return fmt::format("{:.2f}", value);
    case Unit::Metre:
    case Unit::Foot:
        return fmt::format("{:.4f}", value);
    }
    return fmt::format("{}", value);
}

} // namespace

std::vector<std::pair<const StockPiece*, std::size_t>> patterns(const CuttingPlan& plan) {
    std::vector<std::pair<const StockPiece*, std::size_t>> out;
    std::map<std::vector<std::size_t>, std::size_t> at;
    for (const StockPiece& s : plan.pieces) {
        const auto [it, fresh] = at.try_emplace(s.cuts, out.size());
        if (fresh) {
            out.push_back({&s, 0});
        }
        ++out[it->second].second;
    }
    return out;
}

std::string inchesText(long long n, long long den, Unit units) {
    long long whole = n / den, frac = n % den;
    while (frac != 0 && frac % 2 == 0) {
        frac /= 2;
        den /= 2;
    }
    std::string s;
    if (units == Unit::Foot && whole >= 12) {
        s += fmt::format("{}' ", whole / 12);
        whole %= 12;
    }
    if (frac == 0) {
        return s + fmt::format("{}\"", whole);
    }
    // After feet, a tape's 0 inches is said: 3' 0 1/2", not 3' 1/2".
    return s + (whole || !s.empty() ? fmt::format("{} {}/{}\"", whole, frac, den)
                                    : fmt::format("{}/{}\"", frac, den));
}

std::string humanLength(double value, Unit units) {
    switch (units) {
    case Unit::Millimetre:
        return fmt::format("{:.1f}", value);
    case Unit::Centimetre:
        return fmt::format("{:.2f}", value);
    case Unit::Metre:
        return fmt::format("{:.4f}", value);
    case Unit::Inch:
    case Unit::Foot: {
        const double inches = units == Unit::Foot ? value * 12.0 : value;
        const auto sixteenths = static_cast<long long>(std::llround(std::abs(inches) * 16.0));
        return (inches < 0 ? "-" : "") + inchesText(sixteenths, 16, units);
    }
    }
    return fmt::format("{}", value);
}

std::string benchLength(double value, Unit units) {
    if (units != Unit::Inch && units != Unit::Foot) {
        return fmt::format("{:.1f} mm", value * millimetresPer(units));
    }
    const double inches = units == Unit::Foot ? value * 12.0 : value;
    const auto n = static_cast<long long>(std::llround(std::abs(inches) * 32.0));
    return (inches < 0 ? "-" : "") + inchesText(n, 32, units);
}

std::string socketEndText(const FabricationOptions& o, Unit units) {
    if (!(o.socketDepth > 0) || o.insertBore > 0) {
        return "";
    }
    std::string s = "mark " + benchLength(o.socketDepth, units) + " from each end";
    if (o.boltHole > 0) {
        s += ", drill a " + benchLength(o.boltHole, units) + " hole " +
             benchLength(o.socketDepth / 2, units) + " from each end";
    }
    return s;
}

std::string mergedText(const StrutType& t, Unit units) {
    std::string s;
    for (const MergedChord& m : t.merged) {
        s += fmt::format("{}{} x {} chord (its own cut {}): each end {} further out",
                         s.empty() ? "" : "; ", m.count, humanLengthWithUnit(m.length, units),
                         humanLengthWithUnit(m.ownCut, units), benchLength(m.movedOut, units));
    }
    return s;
}

std::string strutBoltName(const StrutBolt& b) {
    if (b.size == 0) {
        return "bolt";
    }
    return fmt::format("bolt M{}", b.size) +
           (b.wall > 0 ? " x " + boltLengthText({b.need, b.length}) : "");
}

std::string strutBoltStack(const StrutBolt& b) {
    const std::string through =
        b.plates == 5
            ? "through the 5 mm plate and the flattened end"
            : fmt::format("through both {:.4g} mm plates and the flattened end", b.plates / 2);
    if (b.size == 0) {
        return through + ": no metric bolt passes the hole";
    }
    if (!(b.wall > 0)) {
        return through + ": give --strut-wall, the tube's wall, for its length";
    }
    return fmt::format(
        "{}, 2 x {:.2f} mm of wall ({}), two washers, a nut and two threads: {:.1f} mm", through,
        b.wall, b.wallFrom, b.need);
}

std::string humanLengthWithUnit(double value, Unit units) {
    const std::string s = humanLength(value, units);
    return units == Unit::Inch || units == Unit::Foot ? s : s + " " + std::string(unitName(units));
}

std::string doorClearText(const DoorReport& r, Unit units) {
    std::string at;
    for (std::size_t k = 0; k < kDoorCheckHeights.size(); ++k) {
        at += fmt::format(
            "{}{}{} at {}", k ? ", " : "", formatLength(r.widthAt[k], units), k ? "" : " wide",
            formatLength(kDoorCheckHeights[k] * 1000.0 / millimetresPer(units), units));
    }
    return fmt::format("{} wide x {} high, the largest upright rectangle between the strut "
                       "centres; the opening is {}",
                       formatLength(r.clearWidth, units), formatLength(r.clearHeight, units), at);
}

namespace {

// What the polyhedron is: its kind, indices, class, and the method, base and stretch where
// they are not the defaults.
Json polyhedronJson(const Polyhedron& p) {
    Json j;
    j["polyhedron"] = {{"kind", p.kind == PolyhedronKind::Geodesic ? "GD" : "GP"},
                       {"m", p.m},
                       {"n", p.n},
                       {"T", p.triangulationNumber()},
                       {"class", polyhedronClass(p.m, p.n)},
                       {"dual", p.kind == PolyhedronKind::Goldberg
                                    ? Json(p.dual == DualMode::Planar ? "planar" : "centroid")
                                    : Json(nullptr)}};
    if (p.method == Subdivision::EqualArc) { // flat, the default, leaves the key out
        j["polyhedron"]["method"] = "equal-arc";
    }
    if (p.base != Base::Icosahedron) { // so does the icosahedron
        j["polyhedron"]["base"] = baseName(p.base);
    }
    if (p.stretch != 1.0) { // and the sphere
        j["polyhedron"]["stretch"] = p.stretch;
    }
    return j["polyhedron"];
}

// The cut, the riser wall and the door, each null where the dome has none: into j.
void walkInJson(const CutListView& v, Json& j) {
    const CutList& cl = v.cutList;
    if (v.dome.cut) {
        const CutReport& c = *v.dome.cut;
        j["cut"] = {{"requested", c.requested},   {"kept", c.kept},
                    {"baseHeight", c.baseHeight}, {"baseHubs", c.baseHubs},
                    {"baseRadius", c.baseRadius}, {"baseSpread", c.baseSpread},
                    {"flatBase", c.flatBase},     {"minBaseStruts", c.minBaseStruts}};
    } else {
        j["cut"] = nullptr;
    }
    j["riser"] = nullptr;
    if (v.dome.riser) {
        const RiserReport& r = *v.dome.riser;
        j["riser"] = {{"height", r.height},
                      {"groundHeight", r.groundHeight},
                      {"verticalMin", r.verticalMin},
                      {"verticalMax", r.verticalMax},
                      {"bays", r.bays},
                      {"bracing", r.braced ? "diagonal" : "none"}};
    }
    j["door"] = nullptr;
    if (v.dome.door) {
        const DoorReport& r = *v.dome.door;
        const auto hubType = [&](std::uint32_t h) {
            return cl.hubs[static_cast<std::size_t>(cl.hubTypeOfVertex[h])].name;
        };
        j["door"] = {{"height", r.height},
                     {"raisedFrom", r.raisedFrom},
                     {"maxHeight", r.maxHeight},
                     {"azimuth", r.azimuth},
                     {"hub", hubType(r.hub)},
                     {"width", r.width},
                     {"between", {hubType(r.left), hubType(r.right)}},
                     {"clear", {{"width", r.clearWidth}, {"height", r.clearHeight}}},
                     {"widthAt", Json::array()}};
        for (std::size_t k = 0; k < kDoorCheckHeights.size(); ++k) {
            j["door"]["widthAt"].push_back(
                {{"height", kDoorCheckHeights[k] * 1000.0 / millimetresPer(v.units)},
                 {"width", r.widthAt[k]}});
        }
    }
}

Json anchorsJson(const CutListView& v) {
    Json anchors = Json::array();
    if (!v.cutList.options.frame) {
        return anchors; // no hubs to anchor
    }
    for (const Anchor& a : anchorPlan(v.dome, v.cutList)) {
        anchors.push_back({{"number", a.number},
                           {"hub", a.hubType},
                           {"x", a.x},
                           {"y", a.y},
                           {"height", a.height},
                           {"distance", a.distance},
                           {"azimuth", a.azimuth},
                           {"toNext", a.toNext}});
    }
    return anchors;
}

Json strutsJson(const CutList& cl) {
    Json struts = Json::array();
    for (const StrutType& s : frameStruts(cl)) {
        Json plate = nullptr;
        if (s.plateEnd) {
            plate = {{"holeFromEnd", s.plateEnd->holeFromEnd},
                     {"flatLength", s.plateEnd->flatLength},
                     {"holeToHole", s.plateEnd->holeToHole},
                     {"boltHole", cl.options.boltHole}};
            if (cl.options.flatPlates) {
                plate["seat"] = s.plateEnd->seat;
            }
        }
        struts.push_back(
            {{"type", s.name},
             {"role", strutRoleName(s.role)},
             {"door", s.door},
             {"atDoor", s.atDoor},
             {"atRiser", s.atRiser},
             {"count", s.count},
             {"length", s.length},
             {"chordFactor", s.chordFactor},
             {"cutLength", s.cutLength},
             {"hubOffsets", {s.hubOffsets[0], s.hubOffsets[1]}},
             {"bend", {s.bend[0], s.bend[1]}},
             {"axial", {s.axial[0], s.axial[1]}},
             {"dihedral",
              {{"min", optionalNumber(s.dihedralMin)}, {"max", optionalNumber(s.dihedralMax)}}},
             {"plateEnd", std::move(plate)},
             {"saw", s.saw ? Json{{"mitre", {s.saw->mitre[0], s.saw->mitre[1]}},
                                  {"bevel", 0},
                                  {"longPoint", s.saw->longPoint},
                                  {"shortPoint", s.saw->shortPoint}}
                           : Json(nullptr)},
             {"insertionMark", cl.options.socketDepth > 0 && !(cl.options.insertBore > 0)
                                   ? Json(cl.options.socketDepth)
                                   : Json(nullptr)}});
        Json merged = Json::array(); // --merge-within: what each merge changed
        for (const MergedChord& m : s.merged) {
            merged.push_back({{"length", m.length},
                              {"count", m.count},
                              {"ownCutLength", m.ownCut},
                              {"movedOut", m.movedOut},
                              {"hubOffsets", {m.ends[0], m.ends[1]}},
                              {"bend", {m.bend[0], m.bend[1]}}});
        }
        struts.back()["merged"] = std::move(merged);
    }
    return struts;
}

Json hubsJson(const CutList& cl) {
    Json hubs = Json::array();
    for (const HubType& h : frameHubs(cl)) {
        Json hs = Json::array();
        for (const HubStrut& s : h.struts) {
            hs.push_back({{"strut", cl.struts[s.strutType].name},
                          {"azimuth", s.azimuth},
                          {"elevation", s.elevation},
                          {"end", s.end}});
        }
        hubs.push_back({{"type", h.name},
                        {"valence", h.valence},
                        {"count", h.count},
                        {"base", h.base},
                        {"ground", h.ground},
                        {"door", h.door},
                        {"hubOffset", h.hubOffset},
                        {"growth", h.growth},
                        {"mirrorOf", h.mirrorOf ? Json(cl.hubs[*h.mirrorOf].name) : Json(nullptr)},
                        {"struts", std::move(hs)},
                        {"neighbourAngles", h.neighbourAngles}});
    }
    return hubs;
}

// Flat hub plates: the strut and plate sizes, and each hub's plate (into j; none for other
// hubs).
void platesJson(const CutList& cl, Json& j) {
    if (const auto& fp = cl.options.flatPlates) {
        Json plates = Json::array();
        for (const FlatPlate& plate : flatPlates(cl)) {
            const HubType& h = cl.hubs[plate.hub];
            Json outline = Json::array(), holes = Json::array(), seats = Json::array();
            for (const Vec2& c : plate.outline) {
                outline.push_back({c.x, c.y});
            }
            for (const PlateHole& o : plate.holes) {
                holes.push_back({{"x", o.at.x},
                                 {"y", o.at.y},
                                 {"diameter", o.diameter},
                                 {"kind", o.bolt ? "bolt" : "screw"}});
            }
            for (std::size_t i = 0; i < plate.seats.size(); ++i) {
                seats.push_back({{"strut", cl.struts[h.struts[i].strutType].name},
                                 {"outerAtEnd", plate.seats[i].outerAtEnd},
                                 {"innerAtReach", plate.seats[i].innerAtReach}});
            }
            plates.push_back(
                {{"hub", h.name},
                 {"count", 2 * h.count},
                 {"endRadius", plate.endRadius},
                 {"boltRadius", plate.boltRadius},
                 {"reachRadius", plate.reachRadius},
                 {"seatThickness", fp->timber ? Json(plate.seatThickness) : Json(nullptr)},
                 {"outline", std::move(outline)},
                 {"holes", std::move(holes)},
                 {"seats", fp->timber ? std::move(seats) : Json(nullptr)}});
        }
        j["plates"] = {{"strut", fp->timber ? "rect" : "round"},
                       {"width", fp->width},
                       {"depth", fp->timber ? Json(fp->depth) : Json(nullptr)},
                       {"thickness", fp->thickness},
                       {"boltHole", fp->boltHole},
                       {"screw", fp->timber && fp->screw > 0 ? Json(fp->screw) : Json(nullptr)},
                       {"hubs", std::move(plates)}};
    }
}

Json panelsJson(const CutList& cl) {
    Json panels = Json::array();
    for (const PanelType& t : cl.panels) {
        Json edges = Json::array();
        for (const PanelEdge& e : t.edges) {
            Json ej = {{"length", e.length},
                       {"strut", cl.struts[e.strutType].name},
                       {"bevel", e.bevel},
                       {"dihedral", optionalNumber(e.dihedral)}};
            if (!cl.options.frame) {
                ej.erase("strut"); // no struts: the edge meets its neighbour panel alone
            }
            edges.push_back(std::move(ej));
        }
        Json pj = {{"type", t.name},
                   {"wall", t.wall},
                   {"door", t.door},
                   {"sides", t.sides},
                   {"count", t.count},
                   {"area", t.area},
                   {"outline", points(t.outline)},
                   {"edges", std::move(edges)},
                   {"cornerAngles", t.cornerAngles},
                   {"flatness", t.flatness}};
        pj["innerOutline"] = t.innerOutline.empty() ? Json(nullptr) : points(t.innerOutline);
        panels.push_back(std::move(pj));
    }
    return panels;
}

// The cutting plan of the stock by pattern, or null without --stock.
Json planJson(const CutList& cl) {
    Json j;
    if (cl.plan) {
        Json pieces = Json::array();
        for (const auto& [piece, count] : patterns(*cl.plan)) {
            Json cuts = Json::array();
            for (std::size_t t : piece->cuts) {
                cuts.push_back(cl.struts[t].name);
            }
            pieces.push_back({{"count", count},
                              {"cuts", std::move(cuts)},
                              {"used", piece->used},
                              {"offcut", piece->offcut}});
        }
        const double total = cl.plan->stock * static_cast<double>(cl.plan->pieces.size());
        j["plan"] = {{"stock", cl.plan->stock},
                     {"kerf", cl.plan->kerf},
                     {"pieces", cl.plan->pieces.size()},
                     {"waste", cl.plan->waste},
                     {"wasteFraction", total > 0 ? cl.plan->waste / total : 0.0},
                     {"patterns", std::move(pieces)}};
    } else {
        j["plan"] = nullptr;
    }
    return j["plan"];
}

} // namespace

Json cutListJson(const CutListView& v) {
    const Polyhedron& p = v.dome.sphere;
    const CutList& cl = v.cutList;
    Json j;
    j["schema"] = "geodome.cutlist/1";
    j["polyhedron"] = polyhedronJson(p);
    j["radius"] = p.radius;
    j["units"] = std::string(unitName(v.units));
    j["up"] = upName(v.dome.up);
    walkInJson(v, j);
    j["anchors"] = anchorsJson(v);
    j["options"] = {
        // One offset at every hub (plate hubs), or null: socket hubs each have their own.
        {"hubOffset", cl.options.hubOffsets.empty() ? Json(cl.options.hubOffset) : Json(nullptr)},
        {"hubOffsetIsLeast", cl.options.leastHubOffset},
        {"overlap", cl.options.overlap},
        {"panelThickness", cl.options.panelThickness},
        {"stock", optionalNumber(cl.options.stock)},
        {"kerf", cl.options.kerf},
        {"boltCircle", cl.options.boltCircle > 0 ? Json(cl.options.boltCircle) : Json(nullptr)},
        // Insert hubs: the tubes' bore their prongs go inside, and how far; null otherwise.
        {"insertBore", cl.options.insertBore > 0 ? Json(cl.options.insertBore) : Json(nullptr)},
        {"insertDepth", cl.options.insertBore > 0 ? Json(cl.options.socketDepth) : Json(nullptr)}};
    j["counts"] = {{"struts", cl.options.frame ? v.dome.struts.size() : 0},
                   {"hubs", cl.options.frame ? v.dome.hubs.size() : 0},
                   {"panels", v.dome.panels.size()}};
    if (!cl.options.frame) {
        j["noFrame"] = cl.options.noFrame; // why there are no struts or hubs
    }
    j["struts"] = strutsJson(cl);
    j["hubs"] = hubsJson(cl);
    platesJson(cl, j);
    j["panels"] = panelsJson(cl);
    j["panelArea"] = cl.panelArea;
    j["plan"] = planJson(cl);
    j["bolt"] = nullptr; // at each strut end of plate hubs and round flat plates, in mm
    if (cl.bolt && cl.options.frame) {
        const StrutBolt& b = *cl.bolt;
        j["bolt"] = {{"size", b.size > 0 ? Json(fmt::format("M{}", b.size)) : Json(nullptr)},
                     {"length", b.length > 0 ? Json(b.length) : Json(nullptr)},
                     {"need", b.wall > 0 ? Json(b.need) : Json(nullptr)},
                     {"plates", b.plates},
                     {"wall", b.wall > 0 ? Json(b.wall) : Json(nullptr)},
                     {"wallFrom", b.wall > 0 ? Json(b.wallFrom) : Json(nullptr)}};
    }
    return j;
}

namespace {

// The polyhedron, the cut, the walk-in parts and the counts.
std::string headerText(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    // A length with its unit; feet and inches carry their own marks.
    auto lenU = [&](double x) { return humanLengthWithUnit(x, v.units); };
    std::string s;
    const Polyhedron& p = v.dome.sphere;
    s += fmt::format("{}  class {}  T = {}  radius {}  {} on top\n", kindText(p),
                     polyhedronClass(p.m, p.n), p.triangulationNumber(), lenU(p.radius),
                     upName(v.dome.up));
    if (v.dome.cut) {
        const CutReport& c = *v.dome.cut;
        s += fmt::format(
            "cut: asked {:.4f} of the height, kept {:.4f}; base ring {} hubs, radius {}, "
            "{} from level{}{}\n",
            c.requested, c.kept, c.baseHubs, lenU(c.baseRadius), lenU(c.baseSpread),
            c.flatBase ? " (flattened)" : "",
            c.minBaseStruts != 3 ? ""
            : c.baseSpread <= 1e-9 * v.dome.sphere.radius
                ? "; a level ring whose hubs keep 3 struts"
                : "; zigzag base, valley hubs keep 3 struts");
    } else {
        s += "whole sphere\n";
    }
    if (v.dome.riser) {
        const RiserReport& r = *v.dome.riser;
        s += fmt::format("riser: {} under the lowest base hub, {} bays, verticals {} to {}; {}\n",
                         lenU(r.height), r.bays, lenU(r.verticalMin), lenU(r.verticalMax),
                         r.braced ? "a diagonal brace in each bay"
                                  : "no bracing: the bays are quadrilaterals and the wall can "
                                    "rack unless its panels or the ground hold it square");
    }
    if (v.dome.door) {
        const DoorReport& r = *v.dome.door;
        s += fmt::format("door: hub {} at azimuth {:.2f} deg raised from {} to {} above the ground "
                         "(at most {}); opening {} wide between hub centres at the ground\n",
                         cl.hubs[static_cast<std::size_t>(cl.hubTypeOfVertex[r.hub])].name,
                         r.azimuth, lenU(r.raisedFrom), lenU(r.height), lenU(r.maxHeight),
                         lenU(r.width));
        s += "door clear opening: " + doorClearText(r, v.units) + "\n";
    }
    if (!cl.options.frame) {
        s += fmt::format("{} panels; {}\n\n", v.dome.panels.size(), cl.options.noFrame);
        return s;
    }
    s += fmt::format("{} struts, {} hubs, {} panels\n\n", v.dome.struts.size(), v.dome.hubs.size(),
                     v.dome.panels.size());
    return s;
}

std::string strutsText(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    auto len = [&](double x) { return humanLength(x, v.units); };
    std::string s;
    // Riser and door parts are marked in a last column.
    const bool marks = v.dome.riser || v.dome.door;
    if (cl.options.leastHubOffset) {
        s +=
            fmt::format("plate hubs: every strut ends {} from its hub centre, the least that "
                        "keeps the flattened ends apart at every hub (set --hub-offset for more)\n",
                        benchLength(cl.options.hubOffset, v.units));
    }
    s += fmt::format("STRUTS ({}; cut = chord less the hub offsets at its two ends)\n"
                     "{:<5}{:>6}{:>14}{:>10}{:>14}{:>20}{:>16}{:>16}{:>16}{}\n",
                     u, "type", "count", "chord", "factor", "cut", "hub offsets", "bend deg",
                     "axial deg", "dihedral deg", marks ? "  where" : "");
    for (const StrutType& t : frameStruts(cl)) {
        std::string where;
        if (marks) {
            where = t.role == StrutRole::Dome ? "" : std::string("  ") + strutRoleName(t.role);
            where += t.door ? "  door" : "";
            where += t.atDoor ? "  at door" : "";
            where += t.atRiser ? "  riser top" : "";
        }
        s += fmt::format(
            "{:<5}{:>6}{:>14}{:>10.5f}{:>14}{:>20}{:>16}{:>16}{:>16}{}\n", t.name, t.count,
            len(t.length), t.chordFactor, len(t.cutLength),
            benchLength(t.hubOffsets[0], v.units) + " " + benchLength(t.hubOffsets[1], v.units),
            fmt::format("{:.2f} {:.2f}", t.bend[0], t.bend[1]),
            fmt::format("{:.2f} {:.2f}", t.axial[0], t.axial[1]), dihedralText(t), where);
        if (!t.merged.empty()) {
            s += fmt::format("     {} also: {}\n", t.name, mergedText(t, v.units));
        }
    }
    if (cl.options.mergeWithin > 0) {
        s += fmt::format("--merge-within {}: the chords a type also takes are cut to its length, "
                         "their sockets reaching out to meet them (HUBS: grows)\n",
                         benchLength(cl.options.mergeWithin, v.units));
    }
    return s;
}

// Where to drill, flatten or seat each strut end, for plate and flat-plate hubs.
std::string strutEndsText(const CutListView& v) {
    const CutList& cl = v.cutList;
    std::string s;
    // At the bench, in the units a rule reads (benchLength): where to drill, how far apart
    // the holes are (a drilling jig's setting), how far to flatten, and the bend.
    auto rows = [&](const char* flat) {
        std::string r = fmt::format("{:<5}{:>14}{:>16}{:>14}{:>14}\n", "type", "from end",
                                    "hole to hole", flat, "bend deg");
        for (const StrutType& t : frameStruts(cl)) {
            r += fmt::format("{:<5}{:>14}{:>16}{:>14}{:>14}\n", t.name,
                             benchLength(t.plateEnd->holeFromEnd, v.units),
                             benchLength(t.plateEnd->holeToHole, v.units),
                             benchLength(t.plateEnd->flatLength, v.units),
                             fmt::format("{:.1f} {:.1f}", t.bend[0], t.bend[1]));
        }
        return r;
    };
    if (const auto& fp = cl.options.flatPlates; fp && fp->timber) {
        s += fmt::format(
            "\nSAW (mitre saw, the strut on its side: an H face on the table, a W face against "
            "the fence): each end a mitre of its bend, bevel 0; the outer face is the long "
            "point, the inner the short\n{:<5}{:>14}{:>16}{:>16}{:>16}\n",
            "type", "mitre deg", "cut (centre)", "long point", "short point");
        for (const StrutType& t : frameStruts(cl)) {
            s += fmt::format("{:<5}{:>14}{:>16}{:>16}{:>16}\n", t.name,
                             fmt::format("{:.1f} {:.1f}", t.saw->mitre[0], t.saw->mitre[1]),
                             benchLength(t.cutLength, v.units),
                             benchLength(t.saw->longPoint, v.units),
                             benchLength(t.saw->shortPoint, v.units));
        }
    }
    if (const auto& fp = cl.options.flatPlates) {
        s += fmt::format(
            "\nSTRUT ENDS on flat plates: at each end, drill a {} bolt hole this far from the "
            "end; {}\n",
            benchLength(cl.options.boltHole, v.units),
            fp->timber ? "the end is cut parallel to the hub's axis, and its seat between the "
                         "plates runs this far (PLATES)"
                       : "flatten the end this far and bend it by the strut's bend where it "
                         "leaves the plates");
        s += rows(fp->timber ? "seat" : "flatten");
    } else if (!frameStruts(cl).empty() && frameStruts(cl).front().plateEnd) {
        s += fmt::format("\nSTRUT ENDS on plate hubs: at each end, drill a {} hole this far from "
                         "the end; flatten conduit this far and bend it by the strut's bend at "
                         "the flat's end\n",
                         benchLength(cl.options.boltHole, v.units));
        s += rows("flatten");
    } else if (cl.options.insertBore > 0) {
        s += fmt::format("\nSTRUT ENDS on insert hubs, every strut alike: push it onto its "
                         "prong, which reaches {} into its {} bore, until its end meets the "
                         "collar\n",
                         benchLength(cl.options.socketDepth, v.units),
                         benchLength(cl.options.insertBore, v.units));
    } else if (cl.options.socketDepth > 0) {
        s += fmt::format("\nSTRUT ENDS in socket hubs, every strut alike: {}; pushed home, a "
                         "strut's mark meets its socket's mouth (--socket-depth)\n",
                         socketEndText(cl.options, v.units));
    }
    if (cl.bolt && !frameStruts(cl).empty()) {
        s += "at each end, " + strutBoltName(*cl.bolt) + ": " + strutBoltStack(*cl.bolt) + "\n";
    }
    return s;
}

std::string hubsText(const CutListView& v) {
    const CutList& cl = v.cutList;
    std::string s;
    s += "\nHUBS (offset: hub centre to the nearest strut end; grows: the most a socket or arm "
         "reaches past it, to where its strut type ends; struts counter-clockwise from outside: "
         "type azimuth/elevation in degrees)\n";
    s += fmt::format("{:<5}{:>8}{:>6}{:>6}{:>14}{:>10}  {}\n", "type", "valence", "count", "base",
                     "offset", "grows", "struts");
    for (const HubType& h : frameHubs(cl)) {
        std::string st;
        for (const HubStrut& x : h.struts) {
            st += fmt::format("{}{} {:.2f}/{:.2f}", st.empty() ? "" : ", ",
                              cl.struts[x.strutType].name, x.azimuth, x.elevation);
        }
        s += fmt::format("{:<5}{:>8}{:>6}{:>6}{:>14}{:>10}  {}{}{}{}\n", h.name, h.valence, h.count,
                         h.base ? "yes" : "", benchLength(h.hubOffset, v.units),
                         benchLength(h.growth, v.units), st,
                         h.ground ? "  (ground, axis level)" : "", h.door ? "  door" : "",
                         h.mirrorOf ? "  mirror of " + cl.hubs[*h.mirrorOf].name : "");
    }
    return s;
}

std::string panelsText(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    auto len = [&](double x) { return humanLength(x, v.units); };
    std::string s;
    s += fmt::format("\nPANELS ({}; edges: {}length{}, corner angles in degrees)\n", u,
                     cl.options.frame ? "strut " : "",
                     cl.options.panelThickness > 0 ? " bevel" : "");
    s += fmt::format("{:<5}{:>6}{:>6}{:>16}  {}\n", "type", "sides", "count", "area",
                     "edges / corner angles");
    for (const PanelType& t : cl.panels) {
        std::string e, a;
        for (std::size_t i = 0; i < t.edges.size(); ++i) {
            const std::string strut = edgeStrutName(cl, t.edges[i]);
            e += fmt::format("{}{}{}{}", e.empty() ? "" : ", ", strut, strut.empty() ? "" : " ",
                             len(t.edges[i].length));
            if (!t.innerOutline.empty()) {
                e += fmt::format(" bevel {:.2f}", t.edges[i].bevel);
            }
            a += fmt::format("{}{:.2f}", a.empty() ? "" : " ", t.cornerAngles[i]);
        }
        s += fmt::format("{:<5}{:>6}{:>6}{:>16}  {} / {}{}{}\n", t.name, t.sides, t.count,
                         humanArea(t.area, v.units), e, a, t.wall ? "  wall" : "",
                         t.door ? "  door" : "");
    }
    s += fmt::format("total panel area {} {}^2\n", humanArea(cl.panelArea, v.units), u);
    return s;
}

// The cutting plan of the stock by pattern; "" without --stock.
std::string planText(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    // A length with its unit; feet and inches carry their own marks.
    auto lenU = [&](double x) { return humanLengthWithUnit(x, v.units); };
    std::string s;
    if (cl.plan) {
        const CuttingPlan& pl = *cl.plan;
        const double total = pl.stock * static_cast<double>(pl.pieces.size());
        s += fmt::format("\nCUTTING PLAN: stock {}, saw kerf {}: {} pieces, waste {} ({:.1f}%)\n",
                         lenU(pl.stock), lenU(pl.kerf), pl.pieces.size(), lenU(pl.waste),
                         total > 0 ? 100 * pl.waste / total : 0.0);
        for (const auto& [piece, count] : patterns(pl)) {
            s += fmt::format("{:>5} x  {}   offcut {}\n", count, letters(cl, piece->cuts),
                             lenU(piece->offcut));
        }
    }
    return s;
}

} // namespace

std::string cutListTables(const CutListView& v) {
    if (!v.cutList.options.frame) {
        return headerText(v) + panelsText(v).substr(1); // panels alone
    }
    return headerText(v) + strutsText(v) + strutEndsText(v) + hubsText(v) +
           (v.cutList.options.flatPlates ? flatPlatesText(v) : std::string()) + panelsText(v) +
           planText(v);
}

std::string flatPlatesText(const CutListView& v) {
    const CutList& cl = v.cutList;
    const FlatPlateOptions& fp = *cl.options.flatPlates;
    auto len = [&](double x) { return benchLength(x, v.units); };
    std::string s = fmt::format(
        "\nPLATES (two a hub, outer and inner, {} thick, cut as plates-N.svg and .dxf; radii "
        "from the hub centre in the plates' plane: where the nearest struts end, the furthest "
        "bolt hole, where the furthest struts leave the plates)\n",
        benchLength(fp.thickness, v.units));
    if (fp.timber) {
        s += fmt::format(
            "Struts {} x {}: each end cut parallel to the hub's axis; over the plates "
            "both faces cut parallel to them (the seat), taking off, measured "
            "parallel to the hub's axis, 'outer' at the end and 'inner' where the strut leaves the "
            "plates. Each seat is a taper at the strut's bend at that hub: on a sled tilted by "
            "the bend, the outer face's cut runs out toward the plate's edge, the inner face's "
            "toward the end (build draws seat-jig.svg: one end from the side, and every seat's "
            "taper, take and run).{}\n",
            len(fp.width), len(fp.depth),
            fp.screw > 0 ? fmt::format(" Two {} screws a plate at each end.",
                                       humanLengthWithUnit(fp.screw, v.units))
                         : std::string());
    }
    s += fmt::format("{:<5}{:>7}{:>10}{:>10}{:>11}{:>24}{}\n", "hub", "plates", "end", "bolts",
                     "reach", "size", fp.timber ? "      seat  strut outer/inner" : "");
    for (const FlatPlate& p : flatPlates(cl)) {
        const HubType& h = cl.hubs[p.hub];
        const Box2 b = bounds(p.outline);
        std::string seats;
        for (std::size_t i = 0; i < p.seats.size(); ++i) {
            seats += fmt::format("{}{} {}/{}", seats.empty() ? "" : ", ",
                                 cl.struts[h.struts[i].strutType].name, len(p.seats[i].outerAtEnd),
                                 len(p.seats[i].innerAtReach));
        }
        s += fmt::format("{:<5}{:>7}{:>10}{:>10}{:>11}{:>24}{}\n", h.name, 2 * h.count,
                         benchLength(p.endRadius, v.units), benchLength(p.boltRadius, v.units),
                         benchLength(p.reachRadius, v.units),
                         len(b.max.x - b.min.x) + " x " + len(b.max.y - b.min.y),
                         fp.timber ? fmt::format("{:>10}  {}", len(p.seatThickness), seats) : "");
    }
    return s;
}

namespace {

// struts.csv's merged column: each merged chord as count x chord, space-separated.
std::string mergedCsv(const StrutType& t) {
    std::string s;
    for (const MergedChord& m : t.merged) {
        s += fmt::format("{}{}x{:.6f}", s.empty() ? "" : " ", m.count, m.length);
    }
    return s;
}

} // namespace

std::string strutsCsv(const CutListView& v) {
    std::string s =
        "type,count,length,chord_factor,cut_length,bend_a,bend_b,axial_a,axial_b,dihedral_min,"
        "dihedral_max,units,role,door,hole_from_end,flat_length,hub_offset_a,hub_offset_b,at_door,"
        "at_riser,hole_to_hole,insertion_mark,mitre_a,mitre_b,long_point,short_point,bolt,"
        "merged,hole_diameter\n";
    const std::string bolt = v.cutList.bolt ? strutBoltName(*v.cutList.bolt) : "";
    for (const StrutType& t : frameStruts(v.cutList)) {
        s += fmt::format(
            "{},{},{:.6f},{:.6f},{:.6f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{},{},{},{},"
            "{},{:.6f},{:.6f},{},{},{},{},{},{},{},{},{}\n",
            t.name, t.count, t.length, t.chordFactor, t.cutLength, t.bend[0], t.bend[1], t.axial[0],
            t.axial[1], t.dihedralMin ? fmt::format("{:.4f}", *t.dihedralMin) : "",
            t.dihedralMax ? fmt::format("{:.4f}", *t.dihedralMax) : "", unitName(v.units),
            strutRoleName(t.role), t.door ? "yes" : "no",
            t.plateEnd ? fmt::format("{:.6f}", t.plateEnd->holeFromEnd) : "",
            t.plateEnd ? fmt::format("{:.6f}", t.plateEnd->flatLength) : "", t.hubOffsets[0],
            t.hubOffsets[1], t.atDoor ? "yes" : "no", t.atRiser ? "yes" : "no",
            t.plateEnd ? fmt::format("{:.6f}", t.plateEnd->holeToHole) : "",
            v.cutList.options.socketDepth > 0 && !(v.cutList.options.insertBore > 0)
                ? fmt::format("{:.6f}", v.cutList.options.socketDepth)
                : "",
            t.saw ? fmt::format("{:.4f},{:.4f}", t.saw->mitre[0], t.saw->mitre[1]) : ",",
            t.saw ? fmt::format("{:.6f},{:.6f}", t.saw->longPoint, t.saw->shortPoint) : ",", bolt,
            mergedCsv(t), t.plateEnd ? fmt::format("{:.6f}", v.cutList.options.boltHole) : "");
    }
    return s;
}

std::string hubsCsv(const CutListView& v) {
    std::string s = "type,valence,count,base,strut_index,strut,azimuth,elevation,angle_to_next,"
                    "ground,door,hub_offset,strut_end,units,mirror_of\n";
    for (const HubType& h : frameHubs(v.cutList)) {
        for (std::size_t i = 0; i < h.struts.size(); ++i) {
            const HubStrut& x = h.struts[i];
            s += fmt::format(
                "{},{},{},{},{},{},{:.4f},{:.4f},{},{},{},{:.6f},{:.6f},{},{}\n", h.name, h.valence,
                h.count, h.base ? "yes" : "no", i, v.cutList.struts[x.strutType].name, x.azimuth,
                x.elevation,
                i < h.neighbourAngles.size() ? fmt::format("{:.4f}", h.neighbourAngles[i]) : "",
                h.ground ? "yes" : "no", h.door ? "yes" : "no", h.hubOffset, x.end,
                unitName(v.units), h.mirrorOf ? v.cutList.hubs[*h.mirrorOf].name : "");
        }
    }
    return s;
}

std::string panelsCsv(const CutListView& v) {
    std::string s =
        "type,sides,count,area,edge_index,strut,length,corner_angle,bevel,x,y,units,wall,door\n";
    for (const PanelType& t : v.cutList.panels) {
        for (std::size_t i = 0; i < t.edges.size(); ++i) {
            s += fmt::format("{},{},{},{:.6f},{},{},{:.6f},{:.4f},{:.4f},{:.6f},{:.6f},{},{},{}\n",
                             t.name, t.sides, t.count, t.area, i,
                             edgeStrutName(v.cutList, t.edges[i]), t.edges[i].length,
                             t.cornerAngles[i], t.edges[i].bevel, t.outline[i][0], t.outline[i][1],
                             unitName(v.units), t.wall ? "yes" : "no", t.door ? "yes" : "no");
        }
    }
    return s;
}

std::string footingCsv(const CutListView& v) {
    // hub: the hub's number, as the analysis, the schematic and the 3D view name hubs.
    std::string s = "number,hub_type,x,y,height,distance,azimuth,to_next,units,hub\n";
    for (const Anchor& a : anchorPlan(v.dome, v.cutList)) {
        const auto hub = std::lower_bound(v.dome.hubs.begin(), v.dome.hubs.end(), a.vertex) -
                         v.dome.hubs.begin();
        s += fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f},{:.6f},{},{}\n", a.number,
                         a.hubType, a.x, a.y, a.height, a.distance, a.azimuth, a.toNext,
                         unitName(v.units), hub);
    }
    return s;
}

} // namespace geodome
