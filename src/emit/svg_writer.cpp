#include "svg_writer.hpp"

#include "core/error.hpp"
#include "report_palette.hpp"
#include "templates.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace geodome {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLeastText = 2; // mm: the smallest text a net prints (issue 24)

// Sheet coordinates (y up, dome units) to SVG (y down, mm).
struct Page {
    double mm, height; // mm per dome unit; page height in mm
    std::string x(double v) const { return fmt::format("{:.9f}", v * mm); }
    std::string y(double v) const { return fmt::format("{:.9f}", height - v * mm); }
    std::string path(const std::vector<Vec2>& pts, bool closed) const {
        std::string d;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            d += fmt::format("{}{},{} ", i ? "L" : "M", x(pts[i].x), y(pts[i].y));
        }
        if (closed) {
            d += "Z";
        } else if (!d.empty()) {
            d.pop_back();
        }
        return d;
    }
    std::string points(const Polygon2& pts) const {
        std::string s;
        for (const Vec2& p : pts) {
            s += fmt::format("{}{},{}", s.empty() ? "" : " ", x(p.x), y(p.y));
        }
        return s;
    }
};

std::string num(double v) {
    return fmt::format("{:.3f}", v);
}

// Text along a direction (in the sheet's y-up frame), kept upright on the page.
std::string text(const Page& pg, Vec2 at, Vec2 along, double size, const std::string& words) {
    double angle = -std::atan2(along.y, along.x) * 180 / kPi; // SVG turns clockwise
    if (angle > 90) {
        angle -= 180;
    } else if (angle < -90) {
        angle += 180;
    }
    return fillTemplate(templateText("svg_text.in"), {{"X", pg.x(at.x)},
                                                      {"Y", pg.y(at.y)},
                                                      {"SIZE", num(size * pg.mm)},
                                                      {"ANGLE", num(angle)},
                                                      {"TEXT", words}});
}

Vec2 centroid(const Polygon2& p) {
    Vec2 c;
    for (const Vec2& v : p) {
        c = c + v;
    }
    return (1.0 / static_cast<double>(p.size())) * c;
}

// Radius of the largest circle about the centroid inside the polygon.
double inradius(const Polygon2& p) {
    const Vec2 c = centroid(p);
    double r = INFINITY;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        r = std::min(r, cross(b - a, c - a) / norm(b - a));
    }
    return r;
}

// A label on side i of a polygon: near the edge's middle, inside.
Vec2 edgeLabelAt(const Polygon2& p, std::size_t i, double inset) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    const Vec2 t = (1 / norm(b - a)) * (b - a);
    return 0.5 * (a + b) + inset * Vec2{-t.y, t.x};
}

std::string document(const std::string& tpl, double w, double h, const std::string& title,
                     const std::string& desc, std::map<std::string, std::string> parts) {
    parts["WIDTH"] = num(w);
    parts["HEIGHT"] = num(h);
    parts["TITLE"] = title;
    parts["DESC"] = desc;
    return fillTemplate(templateText(tpl), parts);
}

// The legend beside a map: a swatch and its words a line, down from the top.
struct Legend {
    double x, y, line;
    std::string& text;
    void entry(const std::string& colour, const std::string& words) {
        text += fillTemplate(templateText("svg_schematic_swatch.in"), {{"X", num(x)},
                                                                       {"Y", num(y)},
                                                                       {"W", num(line)},
                                                                       {"H", num(0.7 * line)},
                                                                       {"COLOR", colour},
                                                                       {"TX", num(x + 1.4 * line)},
                                                                       {"TY", num(y + 0.35 * line)},
                                                                       {"TEXT", words}});
        y += line;
    }
};

std::string domeTitle(const CutListView& v) {
    const Polyhedron& p = v.dome.sphere;
    return fmt::format("{} radius {}", polyhedronName(p), humanLengthWithUnit(p.radius, v.units));
}

} // namespace

std::vector<SvgFile> panelSheetsSvg(const CutListView& v, const SheetLayout& layout,
                                    const SheetOptions& o) {
    const double mm = millimetresPer(v.units);
    const Page pg{mm, o.height * mm};
    const Dome& d = v.dome;
    const std::vector<std::size_t> serial = panelSerials(d);
    std::vector<std::string> cut(layout.sheetCount), engrave(layout.sheetCount);
    std::vector<std::size_t> count(layout.sheetCount, 0);
    for (const PlacedPanel& p : layout.panels) {
        const PanelType& t = v.cutList.panels[p.type];
        cut[p.sheet] +=
            fillTemplate(templateText("svg_panel_cut.in"), {{"SERIAL", std::to_string(p.serial)},
                                                            {"TYPE", t.name},
                                                            {"FACE", std::to_string(p.face)},
                                                            {"OUTLINE", pg.points(p.outline)},
                                                            {"D", pg.path(p.cut, true)}});
        ++count[p.sheet];
        const double r = inradius(p.outline);
        const std::string name = fmt::format("{}-{}", t.name, p.serial);
        // Sized so the name fits across the middle and the edge numbers clear it.
        const double big =
            std::clamp(1.3 * r / static_cast<double>(name.size()), 0.8 / mm, 12 / mm);
        const double small = std::clamp(0.16 * r, 0.6 / mm, 5 / mm);
        engrave[p.sheet] += text(pg, centroid(p.outline), {1, 0}, big, name);
        // Each edge names the panel it joins (the other panel names this one back).
        const auto c = d.sphere.face(p.face);
        const std::size_t k = c.size(), first = v.cutList.panelFirstCorner[p.face];
        for (std::size_t i = 0; i < k; ++i) {
            const std::uint32_t a = c[(first + i) % k], b = c[(first + i + 1) % k];
            const auto faces = d.adjacency.edgeFaces[d.adjacency.edgeBetween(a, b)];
            const std::uint32_t mate = faces[0] == p.face ? faces[1] : faces[0];
            if (d.panelKept[mate]) {
                const Vec2 along = p.outline[(i + 1) % k] - p.outline[i];
                engrave[p.sheet] += text(pg, edgeLabelAt(p.outline, i, 0.9 * small), along, small,
                                         std::to_string(serial[mate]));
            }
        }
    }
    std::vector<SvgFile> out;
    for (std::size_t s = 0; s < layout.sheetCount; ++s) {
        out.push_back(
            {fmt::format("panels-{}.svg", s + 1),
             document(
                 "svg_sheet.svg.in", o.width * mm, o.height * mm,
                 fmt::format("{}: panel sheet {} of {}", domeTitle(v), s + 1, layout.sheetCount),
                 fmt::format("{} panels; each edge names the panel it joins; kerf {} mm", count[s],
                             num(o.kerf * mm)),
                 {{"DEFS", ""},
                  {"CUT", cut[s]},
                  {"SCORE", ""},
                  {"DASH", "2,1"},
                  {"ENGRAVE", engrave[s]}})});
    }
    return out;
}

std::vector<SvgFile> plateSheetsSvg(const CutListView& v, const std::vector<FlatPlate>& plates,
                                    const PlateLayout& layout, const SheetOptions& o) {
    const double mm = millimetresPer(v.units);
    const Page pg{mm, o.height * mm};
    const CutList& cl = v.cutList;
    std::vector<std::string> cut(layout.sheetCount), engrave(layout.sheetCount);
    std::vector<std::size_t> count(layout.sheetCount, 0);
    for (const PlacedPlate& p : layout.plates) {
        const FlatPlate& plate = plates[p.plate];
        const HubType& h = cl.hubs[plate.hub];
        const std::string side = p.inner ? "inner" : "outer";
        const std::map<std::string, std::string> id{
            {"HUB", h.name}, {"SIDE", side}, {"SERIAL", std::to_string(p.serial)}};
        auto with = [&](std::map<std::string, std::string> m) {
            m.insert(id.begin(), id.end());
            return m;
        };
        cut[p.sheet] +=
            fillTemplate(templateText("svg_plate_cut.in"), with({{"D", pg.path(p.cut, true)}}));
        for (const PlateHole& hole : plate.holes) {
            const Vec2 c = p.place(hole.at);
            cut[p.sheet] += fillTemplate(templateText("svg_plate_hole.in"),
                                         with({{"KIND", hole.bolt ? "bolt" : "screw"},
                                               {"X", pg.x(c.x)},
                                               {"Y", pg.y(c.y)},
                                               {"R", num((hole.diameter - o.kerf) / 2 * mm)}}));
        }
        ++count[p.sheet];
        // The name in the middle, inside where the struts end; each arm's strut type between
        // the strut's end and its first fixing, or inside the end where that is too tight.
        const double big = std::clamp(0.45 * plate.endRadius, 3 / mm, 12 / mm);
        const Vec2 middle = p.place({0, 0});
        engrave[p.sheet] += text(pg, middle + Vec2{0, 0.3 * big}, {1, 0}, 0.8 * big, h.name);
        engrave[p.sheet] += text(pg, middle - Vec2{0, 0.5 * big}, {1, 0}, 0.5 * big, side);
        double first = plate.boltRadius;
        for (const PlateHole& hole : plate.holes) {
            first = std::min(first, norm(hole.at) - hole.diameter / 2);
        }
        const double room = first - plate.endRadius;
        const double small = std::clamp(0.5 * room, 3 / mm, 8 / mm);
        for (std::size_t i = 0; i < h.struts.size(); ++i) {
            const Vec2 dir = (1 / norm(plate.armEnds[i])) * plate.armEnds[i];
            const double end = plate.ends[i];
            const double r =
                room >= 1.6 * small ? end + room / 2 : std::max(end - small, 1.2 * big);
            const Vec2 along = p.place(dir) - p.place({0, 0});
            engrave[p.sheet] += text(pg, p.place(r * dir), {-along.y, along.x}, small,
                                     cl.struts[h.struts[i].strutType].name);
        }
    }
    std::vector<SvgFile> out;
    for (std::size_t s = 0; s < layout.sheetCount; ++s) {
        out.push_back(
            {fmt::format("plates-{}.svg", s + 1),
             document("svg_sheet.svg.in", o.width * mm, o.height * mm,
                      fmt::format("{}: hub plate sheet {} of {}", domeTitle(v), s + 1,
                                  layout.sheetCount),
                      fmt::format("{} hub plates, {} thick; each arm names the strut it takes; "
                                  "kerf {} mm",
                                  count[s],
                                  humanLengthWithUnit(cl.options.flatPlates->thickness, v.units),
                                  num(o.kerf * mm)),
                      {{"DEFS", ""},
                       {"CUT", cut[s]},
                       {"SCORE", ""},
                       {"DASH", "2,1"},
                       {"ENGRAVE", engrave[s]}})});
    }
    return out;
}

std::vector<SvgFile> netSvg(const CutListView& v, const Net& net, const NetOptions& o) {
    const double mm = millimetresPer(v.units);
    const Page pg{mm, o.sheet.height * mm};
    std::vector<std::string> defs(net.sheetCount), cut(net.sheetCount), score(net.sheetCount),
        engrave(net.sheetCount);
    // Each seam names the piece across it when that is another (issue 24): "12 N3".
    std::map<std::uint32_t, std::size_t> pieceOfFace;
    for (const NetPiece& piece : net.pieces) {
        for (const NetFace& f : piece.faces) {
            pieceOfFace[f.face] = piece.number;
        }
    }
    const Adjacency& adj = v.dome.adjacency;
    for (std::size_t pi = 0; pi < net.pieces.size(); ++pi) {
        const NetPiece& piece = net.pieces[pi];
        const std::size_t s = piece.sheet;
        for (const NetFace& f : piece.faces) {
            defs[s] += fillTemplate(
                templateText("svg_net_face.in"),
                {{"FACE", std::to_string(f.face)},
                 {"PIECE", std::to_string(piece.number)},
                 {"PARENT",
                  f.parent < 0
                      ? ""
                      : std::to_string(piece.faces[static_cast<std::size_t>(f.parent)].face)},
                 {"D", pg.path(f.outline, true)}});
        }
        for (const NetFold& f : piece.folds) {
            score[s] += fillTemplate(templateText("svg_fold.in"),
                                     {{"A", std::to_string(piece.faces[f.a].face)},
                                      {"B", std::to_string(piece.faces[f.b].face)},
                                      {"PIECE", std::to_string(piece.number)},
                                      {"D", pg.path({f.p, f.q}, false)}});
        }
        // The piece's number in its first face, and the pieces it is glued onto.
        {
            const Polygon2& root = piece.faces.front().outline;
            // Never under kLeastText (issue 24: legible at 100%), the "on" line included.
            const double size = std::clamp(0.3 * inradius(root), 2 * kLeastText / mm, 8 / mm);
            const Vec2 c = centroid(root), e = root[1] - root[0];
            const Vec2 up = (1 / norm(e)) * Vec2{-e.y, e.x};
            const bool below = !piece.joins.empty();
            engrave[s] += text(pg, below ? c + (0.35 * size) * up : c, e, size,
                               "N" + std::to_string(piece.number));
            if (below) {
                std::string onto = "on N" + std::to_string(piece.joins[0]);
                for (std::size_t j = 1; j < std::min<std::size_t>(piece.joins.size(), 3); ++j) {
                    onto += " N" + std::to_string(piece.joins[j]);
                }
                onto += piece.joins.size() > 3 ? " ..." : "";
                engrave[s] += text(pg, c - (0.55 * size) * up, e, 0.5 * size, onto);
            }
        }
        std::map<std::uint32_t, const NetTab*> tabOn;
        for (const NetTab& t : piece.tabs) {
            tabOn[t.edge] = &t;
        }
        for (const NetEdge& c : piece.cuts) {
            const Polygon2& outline = piece.faces[c.face].outline;
            const Vec2 a = outline[c.side], b = outline[(c.side + 1) % outline.size()];
            const auto tab = tabOn.find(c.edge);
            const bool tabHere = tab != tabOn.end() && tab->second->face == c.face;
            if (tabHere) { // the tab folds along its base; its three outer sides are cut
                const Polygon2& t = tab->second->outline;
                score[s] += fillTemplate(templateText("svg_fold.in"),
                                         {{"A", std::to_string(piece.faces[c.face].face)},
                                          {"B", "tab"},
                                          {"PIECE", std::to_string(piece.number)},
                                          {"D", pg.path({t[0], t[3]}, false)}});
                cut[s] += fillTemplate(templateText("svg_net_tab.in"),
                                       {{"FACE", std::to_string(piece.faces[c.face].face)},
                                        {"NUMBER", std::to_string(c.number)},
                                        {"HEIGHT", fmt::format("{:.3f}", tab->second->height * mm)},
                                        {"OUTLINE", pg.points(t)},
                                        {"D", pg.path(t, false)}});
            } else {
                cut[s] += fillTemplate(templateText("svg_net_cut.in"),
                                       {{"FACE", std::to_string(piece.faces[c.face].face)},
                                        {"NUMBER", std::to_string(c.number)},
                                        {"D", pg.path({a, b}, false)}});
            }
            if (c.number > 0) {
                const double size = std::clamp(0.25 * inradius(outline), kLeastText / mm, 5 / mm);
                const auto faces = adj.edgeFaces[c.edge];
                const std::uint32_t mate =
                    faces[0] == piece.faces[c.face].face ? faces[1] : faces[0];
                const auto across = pieceOfFace.find(mate);
                const bool other = across != pieceOfFace.end() && across->second != piece.number;
                engrave[s] +=
                    text(pg, edgeLabelAt(outline, c.side, 0.9 * size), b - a, size,
                         std::to_string(c.number) +
                             (other ? " N" + std::to_string(across->second) : std::string()));
            }
        }
    }
    std::vector<SvgFile> out;
    for (std::size_t s = 0; s < net.sheetCount; ++s) {
        out.push_back(
            {fmt::format("net-{}.svg", s + 1),
             document("svg_sheet.svg.in", o.sheet.width * mm, o.sheet.height * mm,
                      fmt::format("{}: net sheet {} of {}", domeTitle(v), s + 1, net.sheetCount),
                      "fold along the dashed blue lines, glue edges with equal numbers; glue "
                      "the pieces in number order, N1 first, each onto the pieces it names",
                      {{"DEFS", defs[s]},
                       {"CUT", cut[s]},
                       {"SCORE", score[s]},
                       {"DASH", "2,1"},
                       {"ENGRAVE", engrave[s]}})});
    }
    return out;
}

namespace {

// The schematic's map: seen from above, unrolled, each shown hub's place, in mm on the
// sheet through X and Y.
struct SchematicMap {
    std::vector<std::uint8_t> shown; // per vertex
    std::vector<Vec2> at;            // per vertex, in the dome's units
    double scale = 1, cx = 0, cy = 0, stroke = 1;
    std::string X(double x) const { return num(cx + x * scale); }
    std::string Y(double y) const { return num(cy - y * scale); }
};

SchematicMap schematicMap(const Dome& d, double W, double H, double legendW, double pad) {
    const Polyhedron& p = d.sphere;
    SchematicMap map;
    std::vector<std::uint8_t>& shown = map.shown;
    std::vector<Vec2>& at = map.at;
    // Seen from above, unrolled: an azimuthal equidistant map, a hub's distance from the
    // centre proportional to its angle from the top, so the rings below the equator of a
    // 5/8 dome spread outward instead of folding back under the rim. A whole sphere shows
    // its upper half.
    shown.assign(p.vertexCount(), 0);
    at.assign(p.vertexCount(), Vec2{});
    double reach = 0;
    for (std::uint32_t h : d.hubs) {
        const Vec3 q = p.positions[h];
        const double polar = std::acos(std::clamp(q.z / norm(q), -1.0, 1.0)),
                     r = std::hypot(q.x, q.y);
        at[h] = r > 0 ? Vec2{p.radius * polar * q.x / r, p.radius * polar * q.y / r} : Vec2{};
        shown[h] = q.z >= -1e-9 * p.radius || d.cut.has_value();
        if (shown[h]) {
            reach = std::max(reach, norm(at[h]));
        }
    }
    map.scale = std::min((W - legendW - 2 * pad) / 2, (H - 2 * pad) / 2) / reach; // mm per unit
    map.cx = pad + (W - legendW - 2 * pad) / 2;
    map.cy = H / 2;
    map.stroke = std::clamp(0.004 * std::min(W, H), 0.3, 2.0);
    return map;
}

// Each shown strut, coloured by type, with its letter at its middle.
void schematicStruts(const CutListView& v, const SchematicMap& m, std::string& struts,
                     std::string& labels) {
    const auto& kColours = reportPalette();
    const Dome& d = v.dome;
    const CutList& cl = v.cutList;
    const auto& shown = m.shown;
    const auto& at = m.at;
    const double scale = m.scale, stroke = m.stroke;
    auto X = [&](double x) { return m.X(x); };
    auto Y = [&](double y) { return m.Y(y); };
    for (std::uint32_t e : d.struts) {
        const auto [a, b] = d.adjacency.edgeVertices[e];
        if (!shown[a] || !shown[b]) {
            continue;
        }
        const auto t = static_cast<std::size_t>(cl.strutTypeOfEdge[e]);
        const Vec2 pa = at[a], pb = at[b];
        const bool frame = cl.options.frame; // else the panels' edges, unnamed and grey
        struts += fillTemplate(templateText("svg_schematic_strut.in"),
                               {{"TYPE", frame ? cl.struts[t].name : "edge"},
                                {"X1", X(pa.x)},
                                {"Y1", Y(pa.y)},
                                {"X2", X(pb.x)},
                                {"Y2", Y(pb.y)},
                                {"COLOR", frame ? kColours[t % 12] : "#777777"},
                                {"WIDTH", num(stroke)}});
        if (!frame) {
            continue;
        }
        const double len = std::hypot(pb.x - pa.x, pb.y - pa.y) * scale;
        labels += fillTemplate(templateText("svg_schematic_label.in"),
                               {{"X", X((pa.x + pb.x) / 2)},
                                {"Y", Y((pa.y + pb.y) / 2)},
                                {"SIZE", num(std::clamp(0.25 * len, 1.0, 6.0))},
                                {"COLOR", kColours[t % 12]},
                                {"TEXT", cl.struts[t].name}});
    }
}

// Each shown hub, with its type above it and its number below.
void schematicHubs(const CutListView& v, const SchematicMap& m, std::string& hubs,
                   std::string& labels) {
    const Dome& d = v.dome;
    const CutList& cl = v.cutList;
    const auto& shown = m.shown;
    const auto& at = m.at;
    const double scale = m.scale, stroke = m.stroke, cy = m.cy;
    auto X = [&](double x) { return m.X(x); };
    auto Y = [&](double y) { return m.Y(y); };
    for (std::size_t number = 0; number < d.hubs.size(); ++number) {
        const std::uint32_t h = d.hubs[number];
        if (!shown[h] || !cl.options.frame) {
            continue;
        }
        const auto t = static_cast<std::size_t>(cl.hubTypeOfVertex[h]);
        // The hub's number, as the analysis and the 3D view name hubs ("hub 29"), under it.
        labels += fillTemplate(templateText("svg_schematic_label.in"),
                               {{"X", X(at[h].x)},
                                {"Y", num(cy - at[h].y * scale + 9 * stroke)},
                                {"SIZE", num(std::clamp(3 * stroke, 0.8, 4.0))},
                                {"COLOR", "#777777"},
                                {"TEXT", std::to_string(number)}});
        hubs += fillTemplate(templateText("svg_schematic_hub.in"), {{"TYPE", cl.hubs[t].name},
                                                                    {"X", X(at[h].x)},
                                                                    {"Y", Y(at[h].y)},
                                                                    {"R", num(3 * stroke)}});
        labels += fillTemplate(templateText("svg_schematic_label.in"),
                               {{"X", X(at[h].x)},
                                {"Y", num(cy - at[h].y * scale - 5 * stroke)},
                                {"SIZE", num(std::clamp(4 * stroke, 1.0, 5.0))},
                                {"COLOR", "#000000"},
                                {"TEXT", cl.hubs[t].name}});
    }
}

// The door, dashed between its hubs and labelled; "" without one.
std::string schematicDoor(const Dome& d, const SchematicMap& map, std::string& labels) {
    const auto& shown = map.shown;
    const auto& at = map.at;
    const double stroke = map.stroke;
    auto X = [&](double x) { return map.X(x); };
    auto Y = [&](double y) { return map.Y(y); };
    std::string door;
    if (d.door && shown[d.door->left] && shown[d.door->right]) {
        const Vec2 a = at[d.door->left], b = at[d.door->right];
        door = fillTemplate(templateText("svg_schematic_door.in"), {{"X1", X(a.x)},
                                                                    {"Y1", Y(a.y)},
                                                                    {"X2", X(b.x)},
                                                                    {"Y2", Y(b.y)},
                                                                    {"WIDTH", num(2 * stroke)},
                                                                    {"DASH", "3,2"}});
        const Vec2 m = 0.5 * (a + b);
        labels += fillTemplate(templateText("svg_schematic_label.in"),
                               {{"X", X(m.x * 1.06)},
                                {"Y", Y(m.y * 1.06)},
                                {"SIZE", num(std::clamp(5 * stroke, 1.5, 6.0))},
                                {"COLOR", "#d00000"},
                                {"TEXT", "DOOR"}});
    }
    return door;
}

// The legend: the dome, the walk-in parts, and each strut and hub type.
void schematicLegend(const CutListView& v, double x, double pad, double line, std::string& legend) {
    const auto& kColours = reportPalette();
    const Dome& d = v.dome;
    const CutList& cl = v.cutList;
    Legend key{x, pad, line, legend};
    auto entry = [&](const std::string& colour, const std::string& words) {
        key.entry(colour, words);
    };
    entry("#ffffff", domeTitle(v));
    entry("#ffffff", cl.options.frame
                         ? fmt::format("{} struts, {} hubs", d.struts.size(), d.hubs.size())
                         : fmt::format("{} panels; no struts or hubs", d.panels.size()));
    if (d.riser) {
        entry("#ffffff", fmt::format("riser wall {}: the outer ring",
                                     humanLengthWithUnit(d.riser->height, v.units)));
    }
    if (d.door) {
        entry("#d00000",
              fmt::format("door: dashed, {} wide", humanLengthWithUnit(d.door->width, v.units)));
    }
    for (std::size_t t = 0; t < frameStruts(cl).size(); ++t) {
        const StrutType& s = cl.struts[t];
        entry(kColours[t % 12],
              fmt::format("{} x {}: {}{}", s.name, s.count, humanLengthWithUnit(s.length, v.units),
                          s.merged.empty() ? "" : fmt::format(" and {} more", s.merged.size())));
    }
    for (const HubType& h : frameHubs(cl)) {
        entry("#ffffff",
              fmt::format("{} x {}: {}-way{}{}{}", h.name, h.count, h.valence,
                          h.ground ? ", ground"
                          : h.base ? ", base"
                                   : "",
                          h.door ? ", door" : "",
                          h.mirrorOf ? ", mirror of " + cl.hubs[*h.mirrorOf].name : std::string()));
    }
}

} // namespace

SvgFile schematicSvg(const CutListView& v, const SheetOptions& o) {
    const double W = o.width * millimetresPer(v.units), H = o.height * millimetresPer(v.units);
    const double legendW = std::min(0.3 * W, 90.0), pad = 0.04 * std::min(W, H);
    const SchematicMap map = schematicMap(v.dome, W, H, legendW, pad);
    const double stroke = map.stroke;
    std::string struts, hubs, labels, legend;
    schematicStruts(v, map, struts, labels);
    schematicHubs(v, map, hubs, labels);
    const std::string door = schematicDoor(v.dome, map, labels);
    const double line = std::clamp(H / 40, 3.0, 8.0);
    schematicLegend(v, W - legendW, pad, line, legend);
    return {"schematic.svg",
            document("svg_schematic.svg.in", W, H, domeTitle(v) + " seen from above",
                     "struts coloured and lettered by type, hubs labelled by type; an azimuthal "
                     "equidistant map: distance from the centre is the angle from the top",
                     {{"STRUTS", struts + door},
                      {"HUBS", hubs},
                      {"LABELS", labels},
                      {"LEGEND", legend},
                      {"HUB_STROKE", num(stroke / 2)},
                      {"LEGEND_SIZE", num(0.55 * line)}})};
}

namespace {

// One timber strut end's seat, in mm: x out along the plates' plane from the hub centre, y
// along the hub's axis (outward); the strut's axis falls by tan(bend) a unit out.
struct SeatEnd {
    std::size_t hub = 0, strut = 0; // cut list indices: hub type, its strut
    double bend = 0;                // radians
    double end = 0, reach = 0;      // where it ends, and the seat's length in the plane
    double outerTake = 0, innerTake = 0, outerRun = 0, innerRun = 0; // runs along the strut
    double outer = 0, inner = 0;                                     // the plates' faces
};

std::vector<SeatEnd> seatEnds(const CutList& cl, const std::vector<FlatPlate>& plates, double mm) {
    const FlatPlateOptions& fp = *cl.options.flatPlates;
    const double reach = plateFixings(fp).reach * mm, depth = fp.depth * mm;
    std::vector<SeatEnd> out;
    for (const FlatPlate& p : plates) {
        const HubType& h = cl.hubs[p.hub];
        for (std::size_t i = 0; i < h.struts.size(); ++i) {
            SeatEnd e;
            e.hub = p.hub;
            e.strut = i;
            e.bend = h.struts[i].elevation * kPi / 180;
            e.end = p.ends[i] * mm;
            e.reach = reach;
            e.outerTake = p.seats[i].outerAtEnd * mm;
            e.innerTake = p.seats[i].innerAtReach * mm;
            const double t = std::tan(e.bend), c = std::cos(e.bend);
            // Each taper runs out where the face meets the plate: take / tan(bend) in the
            // plane, at most the seat's length; along the strut, / cos(bend).
            const auto run = [&](double take) {
                return (std::abs(t) > 1e-9 ? std::min(reach, take / std::abs(t)) : reach) / c;
            };
            e.outerRun = run(e.outerTake);
            e.innerRun = run(e.innerTake);
            e.outer = -e.end * t + depth / 2 / c - e.outerTake;
            e.inner = -(e.end + reach) * t - depth / 2 / c + e.innerTake;
            out.push_back(e);
        }
    }
    return out;
}

// The jig's table: per strut type and settings (taper, takes and runs, as a rule reads
// them), the hubs that have such an end, alike ends once.
std::vector<std::pair<std::vector<std::string>, std::string>>
seatRows(const CutList& cl, const std::vector<SeatEnd>& ends, Unit units) {
    const double mm = millimetresPer(units);
    const auto b = [&](double x) { return benchLength(x / mm, units); };
    std::vector<std::pair<std::vector<std::string>, std::string>> table; // cells, hubs
    for (const SeatEnd& s : ends) {
        const HubType& h = cl.hubs[s.hub];
        std::vector<std::string> cells = {cl.struts[h.struts[s.strut].strutType].name,
                                          fmt::format("{:.1f}", s.bend * 180 / kPi),
                                          b(s.outerTake),
                                          b(s.outerRun),
                                          b(s.innerTake),
                                          b(s.innerRun)};
        auto row = std::find_if(table.begin(), table.end(),
                                [&](const auto& r) { return r.first == cells; });
        if (row == table.end()) {
            table.emplace_back(std::move(cells), h.name);
        } else if (row->second.size() < h.name.size() ||
                   row->second.compare(row->second.size() - h.name.size(), h.name.size(), h.name) !=
                       0) {
            row->second += " " + h.name;
        }
    }
    return table;
}

} // namespace

SvgFile seatJigSvg(const CutListView& v, const std::vector<FlatPlate>& plates,
                   const SheetOptions& o) {
    const CutList& cl = v.cutList;
    const FlatPlateOptions& fp = *cl.options.flatPlates;
    const double mm = millimetresPer(v.units);
    const double W = o.width * mm, H = o.height * mm, margin = o.margin * mm;
    const double depth = fp.depth * mm, plate = fp.thickness * mm;
    const std::vector<SeatEnd> ends = seatEnds(cl, plates, mm);
    // The end with most to take off, drawn; every end's settings listed below it.
    const SeatEnd& e =
        *std::max_element(ends.begin(), ends.end(), [](const auto& a, const auto& b) {
            return a.outerTake + a.innerTake < b.outerTake + b.innerTake;
        });
    const double t = std::tan(e.bend), c = std::cos(e.bend);
    const double x0 = e.end, x1 = e.end + e.reach, xs = x1 + 0.6 * e.reach; // the strut runs on
    auto top = [&](double x) { return -x * t + depth / 2 / c; };
    auto bottom = [&](double x) { return -x * t - depth / 2 / c; };
    const double yHi = std::max(top(x0), e.outer + plate),
                 yLo = std::min(bottom(xs), e.inner - plate);
    const double rowH = 5, titleH = 22;
    const std::size_t rows = ends.size() + 2; // at most: the table's alike rows are merged
    double k = 0;
    for (double s : {1.0, 0.5, 0.2}) {
        if ((xs + 10) * s <= W - 2 * margin &&
            (yHi - yLo) * s + titleH + rowH * static_cast<double>(rows) <= H - 2 * margin) {
            k = s;
            break;
        }
    }
    if (k == 0) {
        throw Error(ErrorCode::InvalidInput, "the seat jig's side view does not fit the sheet at "
                                             "1:5; use a larger --plate-sheet");
    }
    const double ox = margin + 5, oy = margin + titleH + yHi * k;
    auto X = [&](double x) { return num(ox + x * k); };
    auto Y = [&](double y) { return num(oy - y * k); };
    auto rect = [&](double xa, double ya, double xb, double yb) {
        return fmt::format("M{},{} L{},{} L{},{} L{},{} Z", X(xa), Y(ya), X(xb), Y(ya), X(xb),
                           Y(yb), X(xa), Y(yb));
    };
    const std::string platesPath =
        rect(0, e.outer, x1, e.outer + plate) + " " + rect(0, e.inner - plate, x1, e.inner);
    // The strut as bought: its end cut parallel to the hub's axis, its faces at its bend.
    const std::string strut = fmt::format(
        "M{},{} L{},{} M{},{} L{},{} M{},{} L{},{}", X(xs), Y(top(xs)), X(x0), Y(top(x0)), X(x0),
        Y(top(x0)), X(x0), Y(bottom(x0)), X(x0), Y(bottom(x0)), X(xs), Y(bottom(xs)));
    // The seat's cuts, parallel to the plates: the outer from the end until the face meets
    // the outer plate, the inner from where the face meets the inner plate to its edge.
    const double runOut = e.outerRun * c, runIn = e.innerRun * c; // in the plane
    const std::string cuts =
        fmt::format("M{},{} L{},{} M{},{} L{},{}", X(x0), Y(e.outer), X(x0 + runOut), Y(e.outer),
                    X(x1 - runIn), Y(e.inner), X(x1), Y(e.inner));
    const std::string scale = k == 1 ? "1:1" : k == 0.5 ? "1:2" : "1:5";
    const HubType& hub = cl.hubs[e.hub];
    const std::string strutName = cl.struts[hub.struts[e.strut].strutType].name;
    auto words = [&](double x, double y, double size, const std::string& text) {
        return fillTemplate(templateText("svg_schematic_label.in"), {{"X", num(x)},
                                                                     {"Y", num(y)},
                                                                     {"SIZE", num(size)},
                                                                     {"COLOR", "#000000"},
                                                                     {"TEXT", text}});
    };
    const auto b = [&](double x) { return benchLength(x / mm, v.units); };
    const std::string title = fmt::format(
        "Seat jig: strut {} at hub {}, seen from the side at {} ({} x {} timber between {} plates)",
        strutName, hub.name, scale, b(fp.width * mm), b(depth), b(plate));
    std::string labels = words(margin, margin + 5, 4.5, title);
    labels += words(margin, margin + 10, 3.2,
                    "Cut each end parallel to the hub's axis (a mitre of the bend), then on a sled "
                    "tilted by the taper angle take the outer face down to the outer plate from "
                    "the end, and the inner face to the inner plate up to the plates' edge.");
    labels += words(ox + x0 * k + 2, oy - top(x0) * k - 2, 3,
                    fmt::format("end: {:.1f} deg, outer take {} running {}", e.bend * 180 / kPi,
                                b(e.outerTake), b(e.outerRun)));
    labels += words(
        ox + (x1 - runIn) * k, oy - e.inner * k + 6, 3,
        fmt::format("inner take {} running {} to the plates' edge", b(e.innerTake), b(e.innerRun)));
    // Every end's settings, alike ends once with their hubs, in columns.
    const auto table = seatRows(cl, ends, v.units);
    double y = oy - yLo * k + 10;
    const double columns[] = {0, 16, 38, 64, 90, 116, 142};
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            labels += words(margin + columns[i], y, 3.2, cells[i]);
        }
    };
    line({"strut", "taper deg", "outer take", "outer run", "inner take", "inner run", "at hubs"});
    for (const auto& [cells, hubs] : table) {
        y += rowH;
        std::vector<std::string> all = cells;
        all.push_back(hubs);
        line(all);
    }
    y += rowH;
    labels += words(margin, y, 3,
                    "Runs along the strut: the outer from the end, the inner to the "
                    "plates' edge. Print at 100% to set the jig from the drawing.");
    const std::string name = polyhedronName(v.dome.sphere);
    return {"seat-jig.svg",
            fillTemplate(templateText("svg_seat_jig.svg.in"), {{"TITLE", name + " seat jig"},
                                                               {"DESC", title},
                                                               {"SCALE", scale},
                                                               {"WIDTH", num(W)},
                                                               {"HEIGHT", num(H)},
                                                               {"STROKE", "0.35"},
                                                               {"CUT_STROKE", "0.5"},
                                                               {"PLATES", platesPath},
                                                               {"STRUT", strut},
                                                               {"CUTS", cuts},
                                                               {"LABELS", labels}})};
}

SvgFile footingSvg(const CutListView& v, const SheetOptions& o) {
    const Dome& d = v.dome;
    const std::vector<Anchor> anchors = anchorPlan(d, v.cutList);
    if (anchors.empty()) {
        throw Error(ErrorCode::InvalidInput,
                    "an anchor plan needs a dome with a --cut: a whole sphere has no ground ring");
    }
    const double unitMm = millimetresPer(v.units);
    const double W = o.width * unitMm, H = o.height * unitMm, margin = o.margin * unitMm;
    const double foot = 24, label = 12; // mm: the title and scale bar; the numbers outside
    const double roomW = W - 2 * margin - 2 * label, roomH = H - 2 * margin - foot - 2 * label;
    double reach = 0;
    for (const Anchor& a : anchors) {
        reach = std::max(reach, a.distance);
    }
    int scale = 0; // the largest of the site-plan scales that fits
    for (int s : {10, 20, 25, 50, 100}) {
        if (2 * reach * unitMm / s <= std::min(roomW, roomH)) {
            scale = s;
            break;
        }
    }
    if (scale == 0) {
        throw Error(ErrorCode::InvalidInput,
                    "the anchor plan does not fit the sheet at 1:100 (its ground ring is " +
                        formatLength(2 * reach, v.units) + " across); use a larger --sheet");
    }
    const double k = unitMm / scale; // sheet mm per dome unit
    const double cx = W / 2, cy = margin + label + roomH / 2;
    auto X = [&](double x) { return num(cx + x * k); };
    auto Y = [&](double y) { return num(cy - y * k); };
    const double stroke = 0.35;
    auto line = [&](double x1, double y1, double x2, double y2) { // sheet mm
        return fillTemplate(templateText("svg_line.in"),
                            {{"X1", num(x1)}, {"Y1", num(y1)}, {"X2", num(x2)}, {"Y2", num(y2)}});
    };
    auto words = [&](double x, double y, double size, const char* colour, const std::string& t) {
        return fillTemplate(
            templateText("svg_schematic_label.in"),
            {{"X", num(x)}, {"Y", num(y)}, {"SIZE", num(size)}, {"COLOR", colour}, {"TEXT", t}});
    };

    std::string ring, centre, door, marks, labels, bar;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        const Anchor& a = anchors[i];
        const Anchor& b = anchors[(i + 1) % anchors.size()];
        // The ring between consecutive anchors, but not across the door.
        if (!(d.door && a.vertex == d.door->left && b.vertex == d.door->right)) {
            ring += fmt::format("{}M{},{} L{},{}", ring.empty() ? "" : " ", X(a.x), Y(a.y), X(b.x),
                                Y(b.y));
        }
        marks += fillTemplate(templateText("svg_footing_anchor.in"),
                              {{"NUMBER", std::to_string(a.number)},
                               {"TYPE", a.hubType},
                               {"RX", fmt::format("{:.9g}", a.x)},
                               {"RY", fmt::format("{:.9g}", a.y)},
                               {"X", X(a.x)},
                               {"Y", Y(a.y)},
                               {"R", num(1.5)}});
        const double ux = a.distance > 0 ? a.x / a.distance : 0,
                     uy = a.distance > 0 ? a.y / a.distance : 0;
        labels += words(cx + a.x * k + 6 * ux, cy - a.y * k - 6 * uy, 3.5, "#000000",
                        std::to_string(a.number));
    }
    centre += line(cx - 4, cy, cx + 4, cy) + line(cx, cy - 4, cx, cy + 4);
    labels += words(cx, cy + 6, 3, "#000000", "centre");
    if (d.door) {
        const Vec3 l = d.sphere.positions[d.door->left], r = d.sphere.positions[d.door->right];
        door += line(cx + l.x * k, cy - l.y * k, cx + r.x * k, cy - r.y * k);
        const double mx = (l.x + r.x) / 2, my = (l.y + r.y) / 2, m = std::hypot(mx, my);
        labels +=
            words(cx + mx * k - 40 * mx / m, cy - my * k + 40 * my / m, 3.5, "#d00000",
                  "door " + humanLengthWithUnit(d.door->width, v.units) + " between hub centres");
    }
    // A scale bar of a round length, about a quarter of the drawing's width.
    const double target = roomW / 4 * scale; // real mm
    double barMm = std::pow(10.0, std::floor(std::log10(target)));
    for (double f : {5.0, 2.0}) {
        if (barMm * f <= target) {
            barMm *= f;
            break;
        }
    }
    const double bx = margin, by = H - margin - 6, len = barMm / scale;
    bar += line(bx, by, bx + len, by) + line(bx, by - 2, bx, by + 2) +
           line(bx + len, by - 2, bx + len, by + 2);
    labels += words(bx + len / 2, by - 4, 3, "#000000", formatLength(barMm / unitMm, v.units));
    const std::string scaleText = fmt::format("1:{}", scale);
    const std::string title =
        fmt::format("{} anchor plan, {} anchors, scale {} on a {:.0f} x {:.0f} mm sheet",
                    domeTitle(v), anchors.size(), scaleText, W, H);
    labels += words(W / 2, H - margin - 16, 4, "#000000", title);
    return {"footing.svg",
            document("svg_footing.svg.in", W, H, title,
                     "the ground hubs seen from above, numbered counter-clockwise from azimuth 0 "
                     "as in footing.csv; the ring joins them; the cross is the dome's centre",
                     {{"RING", ring},
                      {"CENTRE", centre},
                      {"DOOR", door},
                      {"ANCHORS", marks},
                      {"LABELS", labels},
                      {"SCALEBAR", bar},
                      {"SCALE", scaleText},
                      {"STROKE", num(stroke)},
                      {"DOOR_STROKE", num(2 * stroke)},
                      {"DASH", "3,2"}})};
}

SvgFile forcesSvg(const AnalysisView& v, const SheetOptions& o) {
    const StructuralModel& m = v.model;
    const AnalysisSummary sum = summarize(v);
    const CaseResult& c = v.cases[sum.worstCase];
    const double W = o.width * millimetresPer(v.dome.units),
                 H = o.height * millimetresPer(v.dome.units);
    const double legendW = std::min(0.3 * W, 90.0), pad = 0.04 * std::min(W, H);
    // The schematic's map: distance from the centre is the angle from the top.
    std::vector<Vec2> at(m.nodes.size());
    double reach = 0;
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const Vec3 q = m.nodes[i];
        const double polar = std::acos(std::clamp(q.z / norm(q), -1.0, 1.0)),
                     r = std::hypot(q.x, q.y);
        at[i] = r > 0 ? Vec2{polar * q.x / r, polar * q.y / r} : Vec2{};
        reach = std::max(reach, norm(at[i]));
    }
    const double scale = std::min((W - legendW - 2 * pad) / 2, (H - 2 * pad) / 2) / reach;
    const double cx = pad + (W - legendW - 2 * pad) / 2, cy = H / 2;
    auto X = [&](double x) { return num(cx + x * scale); };
    auto Y = [&](double y) { return num(cy - y * scale); };
    double biggest = 0;
    for (double f : c.forces) {
        biggest = std::max(biggest, std::abs(f));
    }
    const double stroke = std::clamp(0.004 * std::min(W, H), 0.3, 2.0);
    std::string struts, marks, labels, legend;
    for (std::size_t e = 0; e < m.members.size(); ++e) {
        const auto [a, b] = m.members[e];
        const double f = c.forces[e];
        const double share = biggest > 0 ? std::abs(f) / biggest : 0;
        struts += fillTemplate(templateText("svg_schematic_strut.in"),
                               {{"TYPE", m.memberTypes[e]},
                                {"X1", X(at[a].x)},
                                {"Y1", Y(at[a].y)},
                                {"X2", X(at[b].x)},
                                {"Y2", Y(at[b].y)},
                                {"COLOR", share < 1e-9 ? "#999999"
                                          : f < 0      ? "#1f4fd8"
                                                       : "#d82020"},
                                {"WIDTH", num(stroke * (0.4 + 3.6 * share))}});
    }
    {
        const auto [a, b] = m.members[sum.worstMember];
        const Vec2 mid = 0.5 * (at[a] + at[b]);
        marks += fillTemplate(
            templateText("svg_schematic_hub.in"),
            {{"TYPE", "worst"}, {"X", X(mid.x)}, {"Y", Y(mid.y)}, {"R", num(6 * stroke)}});
        labels += fillTemplate(templateText("svg_schematic_label.in"),
                               {{"X", X(mid.x)},
                                {"Y", num(cy - mid.y * scale - 10 * stroke)},
                                {"SIZE", num(std::clamp(5 * stroke, 1.5, 6.0))},
                                {"COLOR", "#000000"},
                                {"TEXT", "worst: " + m.memberTypes[sum.worstMember]}});
    }
    const double line = std::clamp(H / 40, 3.0, 8.0);
    Legend key{W - legendW, pad, line, legend};
    auto entry = [&](const std::string& colour, const std::string& words) {
        key.entry(colour, words);
    };
    entry("#ffffff", domeTitle(v.dome));
    entry("#ffffff", "case " + c.name);
    entry("#1f4fd8", "compression");
    entry("#d82020", "tension");
    entry("#ffffff", fmt::format("width by force, largest {:.3g} N", biggest));
    const auto [wa, wb] = m.members[sum.worstMember];
    entry("#ffffff", sum.verdict.substr(0, sum.verdict.find(" (")));
    entry("#ffffff",
          fmt::format("worst: strut {}, hubs {}-{}", m.memberTypes[sum.worstMember], wa, wb));
    entry("#ffffff", c.modes[sum.worstMember]);
    return {"forces.svg",
            document("svg_schematic.svg.in", W, H, domeTitle(v.dome) + " strut forces",
                     "each strut coloured by its axial force under " + c.name +
                         " (blue compression, red tension), width by magnitude; the worst strut "
                         "circled",
                     {{"STRUTS", struts},
                      {"HUBS", marks},
                      {"LABELS", labels},
                      {"LEGEND", legend},
                      {"HUB_STROKE", num(stroke / 2)},
                      {"LEGEND_SIZE", num(0.55 * line)}})};
}

} // namespace geodome
