#include "svg_writer.hpp"

#include "templates.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace geodome {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

std::string domeTitle(const CutListView& v) {
    const Polyhedron& p = v.dome.sphere;
    return fmt::format("{}({},{}) radius {} {}", p.kind == PolyhedronKind::Geodesic ? "GD" : "GP",
                       p.m, p.n, humanLength(p.radius, v.units), unitName(v.units));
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

std::vector<SvgFile> netSvg(const CutListView& v, const Net& net, const NetOptions& o) {
    const double mm = millimetresPer(v.units);
    const Page pg{mm, o.sheet.height * mm};
    std::vector<std::string> defs(net.sheetCount), cut(net.sheetCount), score(net.sheetCount),
        engrave(net.sheetCount);
    for (std::size_t pi = 0; pi < net.pieces.size(); ++pi) {
        const NetPiece& piece = net.pieces[pi];
        const std::size_t s = piece.sheet;
        for (const NetFace& f : piece.faces) {
            defs[s] += fillTemplate(
                templateText("svg_net_face.in"),
                {{"FACE", std::to_string(f.face)},
                 {"PIECE", std::to_string(pi + 1)},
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
                                      {"PIECE", std::to_string(pi + 1)},
                                      {"D", pg.path({f.p, f.q}, false)}});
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
                                          {"PIECE", std::to_string(pi + 1)},
                                          {"D", pg.path({t[0], t[3]}, false)}});
                // Where the tab covers only part of the edge, the rest of the edge is cut.
                const double from = tab->second->from, to = tab->second->to;
                for (const auto& [p0, p1] :
                     {std::pair{a, a + from * (b - a)}, std::pair{a + to * (b - a), b}}) {
                    if (norm(p1 - p0) > 0) {
                        cut[s] += fillTemplate(templateText("svg_net_cut.in"),
                                               {{"FACE", std::to_string(piece.faces[c.face].face)},
                                                {"NUMBER", "0"},
                                                {"D", pg.path({p0, p1}, false)}});
                    }
                }
                cut[s] += fillTemplate(templateText("svg_net_tab.in"),
                                       {{"FACE", std::to_string(piece.faces[c.face].face)},
                                        {"NUMBER", std::to_string(c.number)},
                                        {"OUTLINE", pg.points(t)},
                                        {"D", pg.path(t, false)}});
            } else {
                cut[s] += fillTemplate(templateText("svg_net_cut.in"),
                                       {{"FACE", std::to_string(piece.faces[c.face].face)},
                                        {"NUMBER", std::to_string(c.number)},
                                        {"D", pg.path({a, b}, false)}});
            }
            if (c.number > 0) {
                const double size = std::clamp(0.25 * inradius(outline), 0.6 / mm, 5 / mm);
                engrave[s] += text(pg, edgeLabelAt(outline, c.side, 0.9 * size), b - a, size,
                                   std::to_string(c.number));
            }
        }
    }
    std::vector<SvgFile> out;
    for (std::size_t s = 0; s < net.sheetCount; ++s) {
        out.push_back(
            {fmt::format("net-{}.svg", s + 1),
             document("svg_sheet.svg.in", o.sheet.width * mm, o.sheet.height * mm,
                      fmt::format("{}: net sheet {} of {}", domeTitle(v), s + 1, net.sheetCount),
                      "fold along the dashed blue lines, glue edges with equal numbers",
                      {{"DEFS", defs[s]},
                       {"CUT", cut[s]},
                       {"SCORE", score[s]},
                       {"DASH", "2,1"},
                       {"ENGRAVE", engrave[s]}})});
    }
    return out;
}

SvgFile schematicSvg(const CutListView& v, const SheetOptions& o) {
    static const char* kColours[] = {"#e6194b", "#3cb44b", "#4363d8", "#f58231",
                                     "#911eb4", "#42d4f4", "#f032e6", "#9a6324",
                                     "#808000", "#000075", "#469990", "#800000"};
    const Dome& d = v.dome;
    const Polyhedron& p = d.sphere;
    const CutList& cl = v.cutList;
    const double W = o.width * millimetresPer(v.units), H = o.height * millimetresPer(v.units);
    const double legendW = std::min(0.3 * W, 90.0), pad = 0.04 * std::min(W, H);
    // Seen from above, unrolled: an azimuthal equidistant map, a hub's distance from the
    // centre proportional to its angle from the top, so the rings below the equator of a
    // 5/8 dome spread outward instead of folding back under the rim. A whole sphere shows
    // its upper half.
    std::vector<std::uint8_t> shown(p.vertexCount(), 0);
    std::vector<Vec2> at(p.vertexCount());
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
    const double scale =
        std::min((W - legendW - 2 * pad) / 2, (H - 2 * pad) / 2) / reach; // mm per unit
    const double cx = pad + (W - legendW - 2 * pad) / 2, cy = H / 2;
    auto X = [&](double x) { return num(cx + x * scale); };
    auto Y = [&](double y) { return num(cy - y * scale); };
    const double stroke = std::clamp(0.004 * std::min(W, H), 0.3, 2.0);
    std::string struts, hubs, labels, legend;
    for (std::uint32_t e : d.struts) {
        const auto [a, b] = d.adjacency.edgeVertices[e];
        if (!shown[a] || !shown[b]) {
            continue;
        }
        const auto t = static_cast<std::size_t>(cl.strutTypeOfEdge[e]);
        const Vec2 pa = at[a], pb = at[b];
        struts += fillTemplate(templateText("svg_schematic_strut.in"), {{"TYPE", cl.struts[t].name},
                                                                        {"X1", X(pa.x)},
                                                                        {"Y1", Y(pa.y)},
                                                                        {"X2", X(pb.x)},
                                                                        {"Y2", Y(pb.y)},
                                                                        {"COLOR", kColours[t % 12]},
                                                                        {"WIDTH", num(stroke)}});
        const double len = std::hypot(pb.x - pa.x, pb.y - pa.y) * scale;
        labels += fillTemplate(templateText("svg_schematic_label.in"),
                               {{"X", X((pa.x + pb.x) / 2)},
                                {"Y", Y((pa.y + pb.y) / 2)},
                                {"SIZE", num(std::clamp(0.25 * len, 1.0, 6.0))},
                                {"COLOR", kColours[t % 12]},
                                {"TEXT", cl.struts[t].name}});
    }
    for (std::uint32_t h : d.hubs) {
        if (!shown[h]) {
            continue;
        }
        const auto t = static_cast<std::size_t>(cl.hubTypeOfVertex[h]);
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
    const double line = std::clamp(H / 40, 3.0, 8.0);
    double y = pad;
    const double lx = W - legendW;
    auto entry = [&](const std::string& colour, const std::string& words) {
        legend +=
            fillTemplate(templateText("svg_schematic_swatch.in"), {{"X", num(lx)},
                                                                   {"Y", num(y)},
                                                                   {"W", num(line)},
                                                                   {"H", num(0.7 * line)},
                                                                   {"COLOR", colour},
                                                                   {"TX", num(lx + 1.4 * line)},
                                                                   {"TY", num(y + 0.35 * line)},
                                                                   {"TEXT", words}});
        y += line;
    };
    entry("#ffffff", domeTitle(v));
    entry("#ffffff", fmt::format("{} struts, {} hubs", d.struts.size(), d.hubs.size()));
    for (std::size_t t = 0; t < cl.struts.size(); ++t) {
        const StrutType& s = cl.struts[t];
        entry(kColours[t % 12], fmt::format("{} x {}: {} {}", s.name, s.count,
                                            humanLength(s.length, v.units), unitName(v.units)));
    }
    for (const HubType& h : cl.hubs) {
        entry("#ffffff",
              fmt::format("{} x {}: {}-way{}", h.name, h.count, h.valence, h.base ? ", base" : ""));
    }
    return {"schematic.svg",
            document("svg_schematic.svg.in", W, H, domeTitle(v) + " seen from above",
                     "struts coloured and lettered by type, hubs labelled by type; an azimuthal "
                     "equidistant map: distance from the centre is the angle from the top",
                     {{"STRUTS", struts},
                      {"HUBS", hubs},
                      {"LABELS", labels},
                      {"LEGEND", legend},
                      {"HUB_STROKE", num(stroke / 2)},
                      {"LEGEND_SIZE", num(0.55 * line)}})};
}

} // namespace geodome
