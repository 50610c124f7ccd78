#include "report_writer.hpp"

#include "report_palette.hpp"
#include "templates.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace geodome {
namespace {

constexpr std::size_t kMaxThumbnails = 12; // the rest of the drawings are linked
constexpr double kPi = 3.14159265358979323846;
using Json = nlohmann::ordered_json;

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string table(const std::string& id, const std::string& caption,
                  const std::vector<std::string>& head, const std::vector<std::string>& rows);

// What the analysis found, where it found it (issue 22): the largest deflection and its hub,
// the most used struts with their hubs, and each anchor's reactions, by the hub numbers
// the schematic and the 3D view show.
std::string analysisFindings(const AnalysisView& a, const AnalysisSummary& s) {
    std::string out = fmt::format(
        "<p id=\"deflection\">Largest deflection {:.3f} mm at hub {}{}.</p>", s.deflection * 1000,
        s.deflectionNode,
        a.cases.size() > 1 ? " under " + escape(caseTitle(a.cases[s.deflectionCase])) : "");
    // The most used members over the design cases, most first.
    struct Use {
        double u;
        std::size_t member, c;
    };
    std::vector<Use> uses;
    for (std::size_t m = 0; m < a.model.members.size(); ++m) {
        Use best{-1, m, 0};
        for (std::size_t c = 0; c < a.cases.size(); ++c) {
            if (a.cases[c].use != CaseUse::Deflection && a.cases[c].utilization[m] > best.u) {
                best = {a.cases[c].utilization[m], m, c};
            }
        }
        uses.push_back(best);
    }
    std::stable_sort(uses.begin(), uses.end(),
                     [](const Use& x, const Use& y) { return x.u > y.u; });
    std::vector<std::string> rows;
    for (std::size_t i = 0; i < std::min<std::size_t>(5, uses.size()); ++i) {
        const Use& w = uses[i];
        const auto& ends = a.model.members[w.member];
        rows.push_back(fmt::format(
            "<tr><td>{}</td><td>{}-{}</td><td>{}</td><td>{:.1f}</td><td class=\"{}\">{:.3f}</td>"
            "<td>{}</td></tr>",
            escape(a.model.memberTypes[w.member]), ends[0], ends[1], escape(a.cases[w.c].name),
            a.cases[w.c].forces[w.member], w.u <= 1 ? "ok" : "fails", w.u,
            escape(a.cases[w.c].modes[w.member])));
    }
    out += table("worst", "The most used struts (force in N, tension positive)",
                 {"strut", "hubs", "case", "force", "utilization", "governs"}, rows);
    // Each anchor: the hub it holds, and over the design cases the most it is pushed down, pulled
    // up and pushed sideways (the reaction on the dome: +z holds it up).
    // In the anchor plan's order and numbers (footing.svg, footing.csv).
    rows.clear();
    const std::vector<std::uint32_t>& hubs = a.dome.dome.hubs;
    for (const Anchor& anchor : anchorPlan(a.dome.dome, a.dome.cutList)) {
        const auto node = static_cast<std::uint32_t>(
            std::lower_bound(hubs.begin(), hubs.end(), anchor.vertex) - hubs.begin());
        const auto k = static_cast<std::size_t>(
            std::lower_bound(a.model.supports.begin(), a.model.supports.end(), node) -
            a.model.supports.begin());
        if (k >= a.model.supports.size() || a.model.supports[k] != node) {
            continue;
        }
        double down = 0, up = 0, side = 0;
        for (const CaseResult& c : a.cases) {
            if (c.use == CaseUse::Deflection) {
                continue; // anchors are designed for the design loads
            }
            const Vec3 f = c.reactions[k];
            down = std::max(down, f.z);
            up = std::max(up, -f.z);
            side = std::max(side, std::hypot(f.x, f.y));
        }
        rows.push_back(fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.1f}</td>"
                                   "<td>{:.1f}</td><td>{:.1f}</td></tr>",
                                   anchor.number, node, escape(anchor.hubType), down, up, side));
    }
    out += table("reactions", "Anchor reactions over the design cases (N)",
                 {"anchor", "hub", "type", "bears (down)", "uplift", "sideways"}, rows);
    return out;
}

std::string table(const std::string& id, const std::string& caption,
                  const std::vector<std::string>& head, const std::vector<std::string>& rows) {
    std::string s = fmt::format("<table id=\"{}\"><caption>{}</caption><thead><tr>", id, caption);
    for (const std::string& h : head) {
        s += "<th>" + h + "</th>";
    }
    s += "</tr></thead><tbody>\n";
    for (const std::string& r : rows) {
        s += r + "\n";
    }
    return s + "</tbody></table>\n";
}

// The dome's volume and its outer surface: the kept panels, closed by the floor.
double enclosedVolume(const Dome& d) {
    const Polyhedron& p = d.sphere;
    double v = 0;
    Vec3 floor{};
    for (std::uint32_t g : d.groundHubs) {
        floor = floor + p.positions[g];
    }
    if (!d.groundHubs.empty()) {
        floor = floor / static_cast<double>(d.groundHubs.size());
    }
    for (std::uint32_t f : d.panels) {
        const auto c = p.face(f);
        for (std::size_t i = 1; i + 1 < c.size(); ++i) {
            const Vec3 a = p.positions[c[0]] - floor, b = p.positions[c[i]] - floor,
                       e = p.positions[c[i + 1]] - floor;
            v += dot(a, cross(b, e)) / 6;
        }
    }
    return std::abs(v);
}

// The DXF that build writes beside each SVG drawing.
std::string dxfName(const std::string& svg) {
    return svg.substr(0, svg.size() - 4) + ".dxf";
}

// A drawing inline, as a thumbnail: the SVG element without the file's prolog, sized by the
// page (no width and height in mm), its ids prefixed so that several on one page stay apart.
std::string thumbnail(const std::string& svg, const std::string& prefix) {
    const std::size_t start = svg.find("<svg");
    if (start == std::string::npos) {
        return "";
    }
    std::string s = svg.substr(start);
    const std::size_t close = s.find('>');
    std::string head = s.substr(0, close);
    for (const char* attribute : {" width=\"", " height=\""}) {
        const std::size_t at = head.find(attribute);
        if (at != std::string::npos) {
            const std::size_t end = head.find('"', at + std::string(attribute).size());
            head.erase(at, end + 1 - at);
        }
    }
    s = head + " role=\"img\"" + s.substr(close);
    std::string out;
    out.reserve(s.size() + s.size() / 20);
    for (std::size_t i = 0; i < s.size(); ++i) {
        out += s[i];
        for (const std::string_view mark :
             {std::string_view(" id=\""), std::string_view("href=\"#"),
              std::string_view("url(#")}) {
            if (out.size() >= mark.size() &&
                std::string_view(out).substr(out.size() - mark.size()) == mark) {
                out += prefix;
            }
        }
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) {
        out.pop_back();
    }
    return out;
}

// The report's sections, each from the same cut list (and analysis) as every other file.

// The dome in one paragraph.
std::string reportSummary(const ReportView& r) {
    const CutListView& v = r.dome;
    const Dome& d = v.dome;
    const CutList& cl = v.cutList;
    const Polyhedron& p = d.sphere;
    const std::string u(unitName(v.units));
    auto lenU = [&](double x) { return humanLengthWithUnit(x, v.units); };
    double top = -INFINITY, bottom = INFINITY;
    for (std::uint32_t h : d.hubs) {
        top = std::max(top, p.positions[h].z);
        bottom = std::min(bottom, p.positions[h].z);
    }
    double floorRadius = 0;
    for (std::uint32_t g : d.groundHubs) {
        floorRadius += std::hypot(p.positions[g].x, p.positions[g].y);
    }
    floorRadius = d.groundHubs.empty() ? 0 : floorRadius / static_cast<double>(d.groundHubs.size());
    const std::string frame =
        cl.options.frame
            ? fmt::format("{} struts of {} types, {} hubs of {} types, ", d.struts.size(),
                          cl.struts.size(), d.hubs.size(), cl.hubs.size())
            : "";
    std::string summary = fmt::format(
        "A {} polyhedron {}, class {}, T = {}, radius {}, {}: {}{} panels of {} types{}. Height {}",
        p.kind == PolyhedronKind::Geodesic ? "geodesic" : "Goldberg", polyhedronName(p),
        polyhedronClass(p.m, p.n), p.triangulationNumber(), lenU(p.radius),
        d.cut ? fmt::format("{:.4f} of the sphere's height kept", d.cut->kept) : "the whole sphere",
        frame, d.panels.size(), cl.panels.size(),
        cl.options.frame ? "" : " (" + cl.options.noFrame + ")", lenU(top - bottom));
    if (!d.groundHubs.empty()) {
        summary += fmt::format(", floor diameter {} and area {} {}^2, volume {} {}^3",
                               lenU(2 * floorRadius),
                               fmt::format("{:.4g}", kPi * floorRadius * floorRadius), u,
                               fmt::format("{:.4g}", enclosedVolume(d)), u);
    }
    summary += fmt::format(", surface {:.4g} {}^2.", cl.panelArea, u);
    if (d.riser) {
        summary += fmt::format(" A riser wall {} high, {}.", lenU(d.riser->height),
                               d.riser->braced ? "braced" : "not braced");
    }
    if (d.door) {
        summary +=
            fmt::format(" A door {} high, {} wide at the ground; clear opening {}.",
                        lenU(d.door->height), lenU(d.door->width), doorClearText(*d.door, v.units));
    }
    if (!r.sheets.empty()) {
        summary += " " + r.sheets;
    }

    return summary;
}

// The struts, with where to drill and flatten each end for plate hubs.
std::string strutsTable(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    auto len = [&](double x) { return humanLength(x, v.units); };
    std::vector<std::string> rows;
    // Plate hubs: where to drill each end and how far to flatten it, as the cut list says.
    const bool plates = !frameStruts(cl).empty() && frameStruts(cl).front().plateEnd.has_value();
    const bool sockets = !plates && cl.options.socketDepth > 0 && !(cl.options.insertBore > 0);
    for (std::size_t t = 0; t < frameStruts(cl).size(); ++t) {
        const StrutType& s = cl.struts[t];
        const std::string ends =
            plates    ? fmt::format("<td>{}{} hole {} from each end, holes {} apart, {} {}{}</td>",
                                 s.saw ? fmt::format("mitre {:.1f}/{:.1f} deg, long point {} "
                                                           "(outer face), short point {}; ",
                                                        s.saw->mitre[0], s.saw->mitre[1],
                                                        benchLength(s.saw->longPoint, v.units),
                                                        benchLength(s.saw->shortPoint, v.units))
                                          : std::string(),
                                    benchLength(cl.options.boltHole, v.units),
                                    benchLength(s.plateEnd->holeFromEnd, v.units),
                                    benchLength(s.plateEnd->holeToHole, v.units),
                                 s.plateEnd->seat ? "seat" : "flat",
                                    benchLength(s.plateEnd->flatLength, v.units),
                                 cl.bolt ? "; " + strutBoltName(*cl.bolt) : std::string())
               : sockets ? "<td>" + socketEndText(cl.options, v.units) + "</td>"
                      : "";
        rows.push_back(fmt::format(
            "<tr data-kind=\"strut\" data-type=\"{}\"><td><span class=\"swatch\" "
            "style=\"background:{}\"></span>{}</td><td class=\"count\">{}</td><td>{}</td><td>{}"
            "</td><td>{:.2f} / {:.2f}</td>{}<td>{}</td></tr>",
            s.name, reportColour(t), s.name, s.count, len(s.length), len(s.cutLength), s.bend[0],
            s.bend[1], ends,
            std::string(s.role == StrutRole::Dome ? (s.door      ? "door"
                                                     : s.atDoor  ? "at door"
                                                     : s.atRiser ? "riser top"
                                                                 : "")
                                                  : strutRoleName(s.role)) +
                (s.merged.empty() ? "" : " also " + mergedText(s, v.units))));
    }
    std::vector<std::string> heads = {"type", "count", "length", "cut length", "bends (deg)"};
    if (plates) {
        heads.push_back(cl.options.flatPlates && cl.options.flatPlates->timber
                            ? "saw, drill and seat (flat plates)"
                            : "drill and flatten (plate hubs)");
    } else if (sockets) {
        heads.push_back("insertion mark (socket hubs)");
    }
    heads.push_back("where");
    std::string tables = table("struts", fmt::format("Struts ({})", u), heads, rows);
    return tables;
}

std::string hubsTable(const CutListView& v) {
    const CutList& cl = v.cutList;
    std::vector<std::string> rows;
    for (const HubType& h : frameHubs(cl)) {
        std::string angles;
        for (const HubStrut& x : h.struts) {
            angles += fmt::format("{}{} {:.1f}/{:.1f}", angles.empty() ? "" : ", ",
                                  cl.struts[x.strutType].name, x.azimuth, x.elevation);
        }
        rows.push_back(
            fmt::format("<tr data-kind=\"hub\" data-type=\"{}\"><td>{}</td><td "
                        "class=\"count\">{}</td><td>{}</td><td>{}</td><td>{}</td>"
                        "<td>{}</td><td>{}</td></tr>",
                        h.name, h.name, h.count, h.valence, benchLength(h.hubOffset, v.units),
                        benchLength(h.growth, v.units),
                        std::string(h.ground ? "ground"
                                    : h.base ? "base"
                                             : (h.door ? "door" : "")) +
                            (h.mirrorOf ? " mirror of " + cl.hubs[*h.mirrorOf].name : ""),
                        angles));
    }
    return table("hubs",
                 fmt::format("Hubs (offset: hub centre to the nearest strut end{}; grows: "
                             "the most a socket or arm reaches past it, to where its strut type "
                             "ends; socket azimuth/elevation, degrees)",
                             cl.options.leastHubOffset
                                 ? ", the least that keeps the flattened ends apart at every hub"
                                 : ""),
                 {"type", "count", "struts", "offset", "grows", "where", "sockets"}, rows);
}

// Flat hub plates, two a hub; "" for other hubs.
std::string platesTable(const CutListView& v) {
    const CutList& cl = v.cutList;
    auto len = [&](double x) { return benchLength(x, v.units); }; // lengths to cut and drill
    std::vector<std::string> rows;
    std::string tables;
    if (const auto& fp = cl.options.flatPlates) {
        for (const FlatPlate& plate : flatPlates(cl)) {
            const HubType& h = cl.hubs[plate.hub];
            const Box2 b = bounds(plate.outline);
            std::string seats;
            for (std::size_t i = 0; i < plate.seats.size(); ++i) {
                seats += fmt::format(
                    "{}{} {}/{}", seats.empty() ? "" : ", ", cl.struts[h.struts[i].strutType].name,
                    len(plate.seats[i].outerAtEnd), len(plate.seats[i].innerAtReach));
            }
            rows.push_back(fmt::format(
                "<tr data-kind=\"plate\" data-type=\"{}\"><td>{}</td><td class=\"count\">{}"
                "</td><td>{}</td><td>{}</td><td>{}</td><td>{} x {}</td><td>{}</td></tr>",
                h.name, h.name, 2 * h.count, len(plate.endRadius), len(plate.boltRadius),
                len(plate.reachRadius), len(b.max.x - b.min.x), len(b.max.y - b.min.y),
                fp->timber ? len(plate.seatThickness) + ": " + seats
                           : std::string("flattened end")));
        }
        tables += table(
            "plates",
            fmt::format("Hub plates (two a hub, {} thick, cut from plates-N.svg or .dxf; "
                        "radii from the hub centre, to the nearest strut end and the furthest "
                        "bolt and edge; seat: between the plates, then what comes off each "
                        "strut's outer face at its end / inner face at the plate's edge, a taper "
                        "at the strut's bend)",
                        len(fp->thickness)),
            {"hub", "plates", "struts end", "bolts", "plate edge", "size", "seat"}, rows);
        rows.clear();
    }
    return tables;
}

std::string panelsTable(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    auto len = [&](double x) { return humanLength(x, v.units); };
    std::vector<std::string> rows;
    for (const PanelType& t : cl.panels) {
        std::string edges;
        for (const PanelEdge& e : t.edges) {
            edges += (edges.empty() ? "" : ", ") + edgeStrutName(cl, e) +
                     (cl.options.frame ? " " : "") + len(e.length);
        }
        rows.push_back(
            fmt::format("<tr data-kind=\"panel\" data-type=\"{}\"><td>{}</td><td "
                        "class=\"count\">{}</td><td>{}</td><td>{:.4g}</td><td>{}</td></tr>",
                        t.name, t.name, t.count, t.sides, t.area, edges));
    }
    return table("panels", fmt::format("Panels ({}, {}^2)", u, u),
                 {"type", "count", "sides", "area", "edges"}, rows);
}

// The cutting plan of the stock, by pattern; "" without --stock.
std::string planTable(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    auto lenU = [&](double x) { return humanLengthWithUnit(x, v.units); };
    std::vector<std::string> rows;
    std::string tables;
    if (cl.plan) {
        rows.clear();
        std::map<std::vector<std::size_t>, std::size_t> patterns;
        for (const StockPiece& s : cl.plan->pieces) {
            ++patterns[s.cuts];
        }
        for (const auto& [cuts, n] : patterns) {
            std::string names;
            for (std::size_t c : cuts) {
                names += (names.empty() ? "" : " ") + cl.struts[c].name;
            }
            rows.push_back(
                fmt::format("<tr><td class=\"pieces\">{}</td><td>{}</td></tr>", n, names));
        }
        tables += table("plan",
                        fmt::format("Cutting plan: {} pieces of {}", cl.plan->pieces.size(),
                                    lenU(cl.plan->stock)),
                        {"pieces", "cuts"}, rows);
    }
    return tables;
}

// The bill of materials; "" without one.
std::string bomHtmlTable(const ReportView& r) {
    std::vector<std::string> rows;
    std::string tables;
    if (r.bom) {
        rows.clear();
        for (const BomLine& l : *r.bom) {
            // The filament row is filled in by report.js from print-list.js once rendered.
            rows.push_back(fmt::format(
                "<tr data-kind=\"{}\"{}><td>{}</td><td class=\"count\">{}</td><td>{}</td><td>{}"
                "</td><td>{}</td></tr>",
                escape(l.kind), l.price ? fmt::format(" data-price=\"{:.2f}\"", *l.price) : "",
                escape(l.item), bomQuantityText(l), escape(l.unit),
                l.price ? fmt::format("{:.2f}", *l.price * l.quantity) : "", escape(l.note)));
        }
        if (const auto total = bomTotal(*r.bom)) {
            rows.push_back(fmt::format(
                "<tr data-kind=\"total\"><td>total</td><td></td><td></td><td>{:.2f}</td><td></td>"
                "</tr>",
                *total));
        }
        tables += table("bom", "Bill of materials: <a href=\"bom.csv\">bom.csv</a>",
                        {"item", "quantity", "unit", "cost", "note"}, rows);
    }
    return tables;
}

// The print list, whose last four columns report.js fills from print-list.js.
std::string printTable(const ReportView& r) {
    std::vector<std::string> rows;
    std::string tables;
    for (const ProjectPart& part : r.parts) {
        const std::string file = r.stl ? part.stl : part.scad;
        rows.push_back(fmt::format(
            "<tr data-stl=\"{}\"><td>{}</td><td>{}</td><td class=\"parts\">{}</td><td><a "
            "href=\"{}\">{}</a></td><td class=\"volume\"></td><td class=\"mass\"></td><td "
            "class=\"time\"></td><td class=\"filament\"></td></tr>",
            escape(part.stl), part.kind, escape(part.name), part.count, escape(file),
            escape(file)));
    }
    // The last four columns come from print-list.js, which a render writes (report.js).
    tables += table("print", r.stl ? "Print list" : "Print list (render with --stl for STL)",
                    {"kind", "part", "count", "file", "volume cm<sup>3</sup>", "mass g",
                     "print time", "filament cm<sup>3</sup>"},
                    rows);
    tables += "<p id=\"print-total\"></p>\n";
    // The full beds of a render with --slice, which report.js fills from print-list.js.
    std::string plates = table(
        "plates", "Plates: the hubs on full beds, as the slicer arranges them",
        {"G-code", "hubs", "print it", "print time", "filament cm<sup>3</sup>", "mass g"}, {});
    plates.replace(0, std::string_view("<table id=\"plates\"").size(),
                   "<table id=\"plates\" hidden");
    tables += plates;
    return tables;
}

// The anchor plan, for a dome with a ground ring; "" for a sphere.
std::string anchorsTable(const CutListView& v) {
    const CutList& cl = v.cutList;
    const std::string u(unitName(v.units));
    auto len = [&](double x) { return humanLength(x, v.units); };
    std::vector<std::string> rows;
    std::string tables;
    const Dome& d = v.dome;
    if (!d.groundHubs.empty() && cl.options.frame) {
        rows.clear();
        for (const Anchor& a : anchorPlan(d, cl)) {
            rows.push_back(fmt::format(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.2f}"
                "</td><td>{}</td></tr>",
                a.number, a.hubType, len(a.x), len(a.y), len(a.height), len(a.distance), a.azimuth,
                len(a.toNext)));
        }
        tables +=
            table("anchors",
                  fmt::format("Anchor plan ({}): footing.csv; height above the lowest "
                              "anchor",
                              u),
                  {"anchor", "hub", "x", "y", "height", "from centre", "azimuth", "to next"}, rows);
    }

    return tables;
}

// The one-sheet drawings first (schematic, footing, forces), then a plate build's hub plates
// (what it cuts first), then the other numbered sheets.
std::string drawingsHtml(const ReportView& r) {
    std::vector<std::pair<std::string, std::string>> drawings = r.drawings;
    auto rank = [](const std::string& name) {
        return name.find_first_of("0123456789") == std::string::npos ? 0
               : name.rfind("plates-", 0) == 0                       ? 1
                                                                     : 2;
    };
    std::stable_sort(drawings.begin(), drawings.end(),
                     [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
    std::string images, more;
    for (std::size_t i = 0; i < drawings.size(); ++i) {
        const auto& [name, svg] = drawings[i];
        if (i < kMaxThumbnails) {
            images += fmt::format("<figure class=\"thumb\"><a href=\"{0}\" title=\"{0}, true to "
                                  "size\">{1}</a><figcaption><a href=\"{0}\">{0}</a> &middot; <a "
                                  "href=\"{2}\">{2}</a></figcaption></figure>\n",
                                  escape(name), thumbnail(svg, "d" + std::to_string(i + 1) + "-"),
                                  escape(dxfName(name)));
        } else {
            more += fmt::format("<li><a href=\"{0}\">{0}</a> &middot; <a href=\"{1}\">{1}</a></li>",
                                escape(name), escape(dxfName(name)));
        }
    }
    if (!more.empty()) {
        images += fmt::format("<p>{} more drawings:</p><ul id=\"more-drawings\">{}</ul>\n",
                              drawings.size() - kMaxThumbnails, more);
    }
    return images;
}

// The joints: each printed hub type's proof load, each joint's mode with its utilization, how
// each resistance was worked out, and what was not checked.
std::string jointsHtml(const JointCheck& j) {
    std::vector<std::string> rows;
    for (const ProofLoad& p : j.proofs) {
        rows.push_back(
            fmt::format("<tr><td>{}</td><td>{:.1f}</td><td>{:.1f}</td><td>{:.1f}</td></tr>",
                        escape(p.hub), p.tension, p.compression, p.proof));
    }
    std::string out;
    if (!rows.empty()) {
        out += table("proof-loads",
                     fmt::format("Printed hubs: the design forces in their struts and the proof "
                                 "load to pull-test one of each type to ({:g} x the larger; N)",
                                 kPrintedFactor),
                     {"hub", "tension", "compression", "proof load"}, rows);
    }
    rows.clear();
    std::vector<std::string> how;
    for (const JointResult& x : j.results) {
        rows.push_back(fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.1f}</td><td>{:.1f}"
                                   "</td><td class=\"{}\">{:.3f}</td></tr>",
                                   escape(x.hub), escape(x.strut), escape(x.mode),
                                   x.tension ? x.force : -x.force, x.resistance,
                                   x.utilization <= 1 ? "ok" : "fails", x.utilization));
        const std::string line = escape(x.mode) + ": " + escape(x.inputs);
        if (std::find(how.begin(), how.end(), line) == how.end()) {
            how.push_back(line);
        }
    }
    out += table("joints",
                 "Joints (" + escape(j.kind) +
                     "): each strut end where its hub holds it, over the design cases (N, "
                     "tension positive)",
                 {"hub", "strut", "mode", "force", "resistance", "utilization"}, rows);
    for (const std::string& h : how) {
        out += "<p class=\"joint-inputs\">" + h + "</p>";
    }
    for (const std::string& n : j.notChecked) {
        out += "<p class=\"not-checked\">Not checked: " + escape(n) + ".</p>";
    }
    return out;
}

// "Will it stand?": the verdict, the anchors, the cases and the strut forces; "" without
// an analysis.
std::string analysisHtml(const ReportView& r) {
    const CutList& cl = r.dome.cutList;
    std::string analysis;
    if (r.analysis) {
        const AnalysisSummary s = summarize(*r.analysis);
        analysis = fmt::format("<h2>Will it stand?</h2><p id=\"verdict\" class=\"{}\">{}</p>",
                               s.ok ? "ok" : "fails", escape(s.verdict));
        if (!r.analysis->model.supports.empty()) {
            analysis +=
                "<p id=\"anchors\">anchors: " + escape(anchorDemand(*r.analysis).text) + "</p>";
        }
        analysis += fmt::format(
            "<p>{} with {} of {}; cases: ",
            r.analysis->options.joints == Joints::Rigid ? "Rigid joints" : "Pinned joints",
            escape(r.analysis->options.section.text), escape(r.analysis->options.material.name));
        for (std::size_t i = 0; i < r.analysis->cases.size(); ++i) {
            analysis += (i ? ", " : "") + escape(r.analysis->cases[i].name);
        }
        analysis += ". The force map is <a href=\"forces.svg\">forces.svg</a>, the numbers <a "
                    "href=\"analysis.json\">analysis.json</a>.</p>";
        if (!r.analysis->options.loadBasis.empty()) {
            analysis +=
                "<p id=\"load-basis\">Loads: " + escape(r.analysis->options.loadBasis) + ".</p>";
        }
        if (const std::string w = windText(*r.analysis); !w.empty()) {
            analysis += "<p id=\"wind\">Wind: " + escape(w) + ".</p>";
        }
        std::vector<std::string> forceRows;
        const auto results = strutTypeResults(*r.analysis);
        for (const StrutType& t : frameStruts(cl)) {
            const auto it = results.find(t.name);
            if (it == results.end()) {
                continue;
            }
            const StrutTypeResult& x = it->second;
            forceRows.push_back(fmt::format("<tr><td>{}</td><td>{:.1f}</td><td>{:.1f}</td><td "
                                            "class=\"{}\">{:.3f}</td><td>{}</td></tr>",
                                            t.name, x.tension, x.compression,
                                            x.utilization <= 1 ? "ok" : "fails", x.utilization,
                                            escape(x.mode)));
        }
        analysis += table("forces", "Strut forces over the design cases (N, tension positive)",
                          {"type", "tension", "compression", "utilization", "governs"}, forceRows);
        analysis += analysisFindings(*r.analysis, s);
        analysis += jointsHtml(r.analysis->joints);
    }

    return analysis;
}

// The data island for the 3D view: positions in the dome's units, z up, as JSON that a
// script element can hold.
std::string dataIsland(const ReportView& r, const std::string& title) {
    const CutListView& v = r.dome;
    const Dome& d = v.dome;
    const CutList& cl = v.cutList;
    const Polyhedron& p = d.sphere;
    const std::string u(unitName(v.units));
    Json data;
    data["units"] = u;
    data["title"] = title;
    Json hubs = Json::array(), struts = Json::array(), panels = Json::array();
    std::vector<std::int64_t> index(p.vertexCount(), -1);
    for (std::uint32_t h : d.hubs) {
        index[h] = static_cast<std::int64_t>(hubs.size());
        const Vec3 q = p.positions[h];
        hubs.push_back({q.x, q.y, q.z, cl.options.frame ? cl.hubTypeOfVertex[h] : -1});
    }
    for (std::uint32_t e : cl.options.frame ? d.struts : std::vector<std::uint32_t>{}) {
        const auto [a, b] = d.adjacency.edgeVertices[e];
        struts.push_back({index[a], index[b], cl.strutTypeOfEdge[e]});
    }
    for (std::uint32_t f : d.panels) {
        Json corners = Json::array();
        for (std::uint32_t c : p.face(f)) {
            corners.push_back(index[c]);
        }
        panels.push_back({{"type", cl.panelTypeOfFace[f]}, {"corners", std::move(corners)}});
    }
    data["hubs"] = std::move(hubs);
    data["struts"] = std::move(struts);
    data["panels"] = std::move(panels);
    Json st = Json::array(), ht = Json::array(), pt = Json::array();
    for (std::size_t t = 0; t < frameStruts(cl).size(); ++t) {
        st.push_back({{"name", cl.struts[t].name},
                      {"count", cl.struts[t].count},
                      {"length", cl.struts[t].length},
                      {"cutLength", cl.struts[t].cutLength},
                      {"role", strutRoleName(cl.struts[t].role)},
                      {"colour", reportColour(t)}});
    }
    for (const HubType& h : frameHubs(cl)) {
        Json angles = Json::array();
        for (const HubStrut& x : h.struts) {
            angles.push_back({cl.struts[x.strutType].name, x.azimuth, x.elevation});
        }
        ht.push_back({{"name", h.name},
                      {"colour", hubColour(ht.size())},
                      {"count", h.count},
                      {"valence", h.valence},
                      {"hubOffset", h.hubOffset},
                      {"growth", h.growth},
                      {"mirrorOf", h.mirrorOf ? Json(cl.hubs[*h.mirrorOf].name) : Json(nullptr)},
                      {"sockets", std::move(angles)}});
    }
    for (const PanelType& t : cl.panels) {
        pt.push_back({{"name", t.name}, {"count", t.count}, {"sides", t.sides}, {"area", t.area}});
    }
    data["strutTypes"] = std::move(st);
    data["hubTypes"] = std::move(ht);
    data["panelTypes"] = std::move(pt);
    data["totals"] = {{"struts", cl.options.frame ? d.struts.size() : 0},
                      {"hubs", cl.options.frame ? d.hubs.size() : 0},
                      {"panels", d.panels.size()}};
    data["groundHubs"] = Json::array();
    for (std::uint32_t g : d.groundHubs) {
        data["groundHubs"].push_back(index[g]);
    }
    if (d.door) {
        data["door"] = {{"hub", index[d.door->hub]},
                        {"left", index[d.door->left]},
                        {"right", index[d.door->right]}};
    }
    if (r.analysis) {
        const AnalysisSummary s = summarize(*r.analysis);
        data["forces"] = r.analysis->cases[s.worstCase].forces;
    }
    std::string island = data.dump();
    // A "</" inside the JSON would end the script element early.
    for (std::size_t at = island.find("</"); at != std::string::npos; at = island.find("</", at)) {
        island.replace(at, 2, "<\\/");
    }
    return island;
}

} // namespace

// A fraction as builders write a cut: 5/8, 1/2, 3/8 (to sixteenths), else 0.6.
std::string cutFraction(double f) {
    for (const int den : {2, 4, 8, 16}) {
        const double num = f * den;
        if (std::abs(num - std::round(num)) < 1e-9) {
            const int n = static_cast<int>(std::lround(num));
            if (n % 2 != 0 || den == 2) {
                return fmt::format("{}/{}", n, den);
            }
        }
    }
    return fmt::format("{}", f);
}

// The page's title as builders say it: a Class I geodesic dome is "3V 5/8 dome (GD(3,0),
// 0.5938 of the sphere's height)"; others by their indices.
std::string reportTitle(const CutListView& v) {
    const Polyhedron& p = v.dome.sphere;
    const std::string radius = humanLengthWithUnit(p.radius, v.units);
    if (!v.dome.cut) {
        return fmt::format("{} sphere, radius {}", polyhedronName(p), radius);
    }
    const CutReport& c = *v.dome.cut;
    if (p.kind == PolyhedronKind::Geodesic && p.n == 0) {
        return fmt::format("{}V {} dome ({}, {:.4f} of the sphere's height), radius {}", p.m,
                           cutFraction(c.requested), polyhedronName(p), c.kept, radius);
    }
    return fmt::format("{} dome ({:.4f} of the sphere's height), radius {}", polyhedronName(p),
                       c.kept, radius);
}

std::string reportHtml(const ReportView& r) {
    const CutListView& v = r.dome;
    const std::string title = reportTitle(v);
    const std::string summary = reportSummary(r);
    // Tables; every count cell is marked so a reader (and the test) can add them up.
    // Without a frame, no strut or hub table (and no plan: it needs struts).
    const std::string tables =
        (v.cutList.options.frame ? strutsTable(v) + hubsTable(v) + platesTable(v) : "") +
        panelsTable(v) + planTable(v) + bomHtmlTable(r) + printTable(r) + anchorsTable(v);
    const std::string images = drawingsHtml(r);
    const std::string analysis = analysisHtml(r);
    const std::string island = dataIsland(r, title);
    return fillTemplate(templateText("report.html.in"),
                        {{"TITLE", escape(title)},
                         {"SUMMARY", escape(summary)},
                         {"TABLES", tables},
                         {"DRAWINGS", images},
                         {"ANALYSIS", analysis},
                         {"CSS", std::string(templateText("report.css"))},
                         {"DATA", island}});
}

std::vector<std::pair<std::string, std::string>> reportScripts() {
    return {{"three.min.js", std::string(templateText("three.min.js"))},
            {"OrbitControls.js", std::string(templateText("OrbitControls.js"))},
            {"report.js", std::string(templateText("report.js"))},
            // Until a render writes what it measured (volumes, masses, slicing) in its place.
            {"print-list.js", "window.geodomePrintList = null;\n"}};
}

} // namespace geodome
