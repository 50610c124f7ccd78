#include "scad_project.hpp"

#include "core/error.hpp"
#include "file_names.hpp"
#include "templates.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <set>
#include <sstream>
#include <string_view>

namespace geodome {
namespace {

using Json = nlohmann::json;

std::string number(double x) {
    return Json(x).dump();
}

std::string domeName(const Dome& d) {
    const Polyhedron& p = d.sphere;
    std::string s = polyhedronName(p);
    if (d.cut) {
        s += fmt::format(", {:.4f} of the height", d.cut->kept);
    }
    return s;
}

void checkOptions(const ScadOptions& o) {
    auto positive = [](double v, const char* what) {
        if (!std::isfinite(v) || v <= 0) {
            throw Error(ErrorCode::InvalidInput, std::string(what) + " must be a length > 0");
        }
    };
    auto nonNegative = [](double v, const char* what) {
        if (!std::isfinite(v) || v < 0) {
            throw Error(ErrorCode::InvalidInput, std::string(what) + " must be a length >= 0");
        }
    };
    positive(o.strutDiameter, "--strut-diameter");
    positive(o.socketDepth, "--socket-depth");
    positive(o.wall, "--wall");
    positive(o.panelThickness, "--panel-thickness");
    nonNegative(o.clearance, "--clearance");
    nonNegative(o.boltHole, "--bolt-hole");
    if (!o.plateHubs && o.boltHole >= o.socketDepth) {
        throw Error(ErrorCode::InvalidInput, "--bolt-hole must be smaller than --socket-depth");
    }
}

} // namespace

std::string partsCsv(const std::vector<ProjectPart>& parts) {
    std::string s = "scad,stl,kind,name,count\n";
    for (const ProjectPart& p : parts) {
        s += fmt::format("{},{},{},{},{}\n", p.scad, p.stl, p.kind, p.name, p.count);
    }
    return s;
}

std::vector<ProjectPart> parsePartsCsv(const std::string& text) {
    std::vector<ProjectPart> out;
    std::set<std::string> names;
    std::size_t row = 0, at = 0;
    auto fail = [&](const std::string& why) {
        throw Error(ErrorCode::InvalidInput, fmt::format("parts.csv row {}: {}", row, why));
    };
    while (at < text.size()) {
        const std::size_t eol = std::min(text.find('\n', at), text.size());
        std::string_view line(text.data() + at, eol - at);
        at = eol + 1;
        ++row;
        if (!line.empty() && line.back() == '\r') { // saved on Windows
            line.remove_suffix(1);
        }
        if (row == 1) {
            if (line != "scad,stl,kind,name,count") {
                fail("the header is not scad,stl,kind,name,count");
            }
            continue;
        }
        if (line.empty() && at >= text.size()) {
            break; // the last line's newline
        }
        std::vector<std::string_view> cells;
        for (std::size_t from = 0;;) {
            const std::size_t comma = line.find(',', from);
            cells.push_back(line.substr(from, comma - from));
            if (comma == std::string_view::npos) {
                break;
            }
            from = comma + 1;
        }
        if (cells.size() != 5) {
            fail(fmt::format("has {} fields, not 5 (scad,stl,kind,name,count)", cells.size()));
        }
        ProjectPart p{std::string(cells[0]), std::string(cells[1]), std::string(cells[2]),
                      std::string(cells[3]), 0};
        for (const auto& [name, ext] : {std::pair{&p.scad, ".scad"}, std::pair{&p.stl, ".stl"}}) {
            if (const std::string why = fileNameProblem(*name, ext); !why.empty()) {
                fail(why);
            }
            if (!names.insert(*name).second) {
                fail("'" + *name + "' is named twice");
            }
        }
        if (p.kind != "hub" && p.kind != "panel" && p.kind != "frame" && p.kind != "strut") {
            fail("the kind must be hub, panel, frame or strut");
        }
        if (!fileNameProblem(p.name + ".x", ".x").empty() || p.name.find(',') != p.name.npos) {
            fail("the part's name is not a plain name");
        }
        const std::string_view count = cells[4];
        const auto [ptr, ec] = std::from_chars(count.data(), count.data() + count.size(), p.count);
        if (ec != std::errc() || ptr != count.data() + count.size() || p.count == 0) {
            fail("the count must be a whole number >= 1");
        }
        out.push_back(std::move(p));
    }
    if (row == 0) {
        fail("the file is empty");
    }
    return out;
}

namespace {

// The part types as dome_data.scad lists them, in mm: struts, hubs with their sockets, and
// panels with their outlines, bevels and struts.
struct TypesJson {
    Json struts, hubs, panels;
};

TypesJson typesJson(const CutList& cl, double mm) {
    const bool frame = cl.options.frame; // else panels alone, their edges unnamed
    Json strutTypes = Json::array();
    for (const StrutType& s : cl.struts) {
        if (frame) {
            strutTypes.push_back({s.name, s.length * mm, s.cutLength * mm});
        }
    }
    Json hubTypes = Json::array();
    for (const HubType& h : frameHubs(cl)) {
        Json sockets = Json::array();
        for (const HubStrut& s : h.struts) {
            sockets.push_back({s.azimuth, s.elevation, cl.struts[s.strutType].name, s.end * mm});
        }
        hubTypes.push_back({h.name, h.count, h.base, sockets, h.hubOffset * mm});
    }
    Json panelTypes = Json::array();
    for (const PanelType& t : cl.panels) {
        Json outline = Json::array(), bevels = Json::array(), struts = Json::array();
        for (std::size_t i = 0; i < t.sides; ++i) {
            outline.push_back({t.outline[i][0] * mm, t.outline[i][1] * mm});
            bevels.push_back(t.edges[i].bevel);
            struts.push_back(frame ? cl.struts[t.edges[i].strutType].name : "");
        }
        panelTypes.push_back({t.name, t.count, outline, bevels, struts});
    }
    return {std::move(strutTypes), std::move(hubTypes), std::move(panelTypes)};
}

// Each panel's type and its placement on the dome, a 4 x 4 matrix in mm.
Json panelPlacesJson(const Dome& d, const CutList& cl, double mm) {
    Json places = Json::array();
    for (std::uint32_t f : d.panels) {
        const PanelPlacement pl = panelPlacement(d, cl, f);
        const Vec3 o3 = mm * pl.origin;
        places.push_back({cl.panels[static_cast<std::size_t>(cl.panelTypeOfFace[f])].name,
                          {{pl.x.x, pl.y.x, pl.normal.x, o3.x},
                           {pl.x.y, pl.y.y, pl.normal.y, o3.y},
                           {pl.x.z, pl.y.z, pl.normal.z, o3.z},
                           {0, 0, 0, 1}}});
    }
    return places;
}

// The frame for dome_data.scad: its hubs and struts, and the fused mesh's points and faces.
struct FrameJson {
    Json hubs, struts, points, faces;
};

FrameJson frameJson(const Dome& d, const TriangleMesh& frame, double mm) {
    Json hubs = Json::array(), struts = Json::array();
    std::vector<std::int64_t> hubIndex(d.sphere.vertexCount(), -1);
    for (std::uint32_t v : d.hubs) {
        hubIndex[v] = static_cast<std::int64_t>(hubs.size());
        const Vec3 q = mm * d.sphere.positions[v];
        hubs.push_back({q.x, q.y, q.z});
    }
    for (std::uint32_t e : d.struts) {
        struts.push_back(
            {hubIndex[d.adjacency.edgeVertices[e][0]], hubIndex[d.adjacency.edgeVertices[e][1]]});
    }
    Json points = Json::array(), faces = Json::array();
    for (const Vec3& q : frame.points) {
        points.push_back({q.x * mm, q.y * mm, q.z * mm});
    }
    for (const auto& t : frame.triangles) {
        faces.push_back({t[0], t[2], t[1]}); // OpenSCAD wants faces clockwise from outside
    }

    return {std::move(hubs), std::move(struts), std::move(points), std::move(faces)};
}

// dome_data.scad: every part type, the panels' places and the fused frame, and the options
// the library reads.
ProjectFile domeData(const CutListView& view, const ScadOptions& o, const std::string& dome) {
    const Dome& d = view.dome;
    const CutList& cl = view.cutList;
    const double mm = millimetresPer(view.units); // the project is in mm
    FrameMeshOptions frameOptions;
    frameOptions.strutDiameter = o.strutDiameter;
    frameOptions.sides = o.frameSides;
    frameOptions.nodeFactor = o.nodeFactor;
    frameOptions.units = view.units;
    const bool built = cl.options.frame;
    const TriangleMesh frame = built ? fuseFrame(d, frameOptions) : TriangleMesh{};
    double node = 0;
    for (std::uint32_t v : built ? d.hubs : std::vector<std::uint32_t>{}) {
        node = std::max(node, nodeDistance(d, v, frameOptions));
    }

    const TypesJson types = typesJson(cl, mm);
    const Json places = panelPlacesJson(d, cl, mm);
    const FrameJson fj =
        built ? frameJson(d, frame, mm)
              : FrameJson{Json::array(), Json::array(), Json::array(), Json::array()};
    const Json &strutTypes = types.struts, &hubTypes = types.hubs, &panelTypes = types.panels;
    const Json &hubs = fj.hubs, &struts = fj.struts, &points = fj.points, &faces = fj.faces;
    return {"dome_data.scad",
            fillTemplate(
                templateText("dome_data.scad.in"),
                {{"DOME", dome},
                 {"STRUT_DIAMETER", number(o.strutDiameter * mm)},
                 {"CLEARANCE", number(o.clearance * mm)},
                 {"SOCKET_DEPTH", number(o.socketDepth * mm)},
                 {"WALL", number(o.wall * mm)},
                 {"HUB_STYLE", o.strutBore > 0 ? "\"insert\"" : "\"socket\""},
                 {"STRUT_BORE", number(o.strutBore > 0 ? o.strutBore * mm : 16.1)},
                 {"BOLT_HOLE", number(o.plateHubs ? 0 : o.boltHole * mm)},
                 {"PLATE_BOLT", number(o.plateHubs && o.boltHole > 0 ? o.boltHole * mm : 6.5)},
                 {"PLATE_BOLT_CIRCLE", number(o.boltCircle > 0 ? o.boltCircle * mm : 45)},
                 {"CORE", Json(o.cylinderCore ? "cylinder" : "sphere").dump()},
                 {"LABELS", o.labels ? "true" : "false"},
                 {"SUPPORT_FREE", o.supportFree ? "true" : "false"},
                 {"PANEL_THICKNESS", number(o.panelThickness * mm)},
                 {"FRAME_STRUT_DIAMETER", number(o.strutDiameter * mm)},
                 {"FRAME_NODE_DIAMETER", number(2 * std::hypot(node, o.strutDiameter / 2) * mm)},
                 {"STRUT_TYPES", strutTypes.dump()},
                 {"HUB_TYPES", hubTypes.dump()},
                 {"PANEL_TYPES", panelTypes.dump()},
                 {"PANEL_PLACES", places.dump()},
                 {"FRAME_HUBS", hubs.dump()},
                 {"FRAME_STRUTS", struts.dump()},
                 {"FRAME_SUMMARY",
                  built ? fmt::format("{} hubs, {} struts, {}-sided, {} points, {} triangles",
                                      d.hubs.size(), d.struts.size(), o.frameSides,
                                      frame.points.size(), frame.triangles.size())
                        : cl.options.noFrame},
                 {"FRAME_POINTS", points.dump()},
                 {"FRAME_FACES", faces.dump()}})};
}

// The flat hub plates' .scad files (cut from sheet: not parts to render).
void addFlatPlates(ScadProject& project, const std::vector<FlatPlate>& plates, const CutList& cl,
                   const std::string& dome, double mm) {
    for (const FlatPlate& fp : plates) {
        const HubType& h = cl.hubs[fp.hub];
        std::string outline, holes;
        for (const Vec2& c : fp.outline) {
            outline += fmt::format("{}[{}, {}]", outline.empty() ? "" : ", ", number(c.x * mm),
                                   number(c.y * mm));
        }
        for (const PlateHole& hole : fp.holes) {
            holes +=
                fmt::format("{}[{}, {}, {}]", holes.empty() ? "" : ", ", number(hole.at.x * mm),
                            number(hole.at.y * mm), number(hole.diameter * mm));
        }
        const std::string stem = "plate_" + h.name;
        project.files.push_back(
            {stem + ".scad",
             fillTemplate(templateText("part_flat_plate.scad.in"),
                          {{"NAME", h.name},
                           {"DOME", dome},
                           {"COUNT", std::to_string(2 * h.count)},
                           {"STEM", stem},
                           {"THICKNESS", number(cl.options.flatPlates->thickness * mm)},
                           {"OUTLINE", "[" + outline + "]"},
                           {"HOLES", "[" + holes + "]"}})});
    }
}

} // namespace

ScadProject makeScadProject(const CutListView& view, const ScadOptions& o) {
    checkOptions(o);
    const CutList& cl = view.cutList;
    const double mm = millimetresPer(view.units); // the project is in mm
    const std::string dome = domeName(view.dome);
    ScadProject project;
    project.files.push_back({"geodome.scad", std::string(templateText("geodome.scad"))});
    project.files.push_back(domeData(view, o, dome));
    auto part = [&](const std::string& tpl, const std::string& stem, const std::string& kind,
                    const std::string& name, std::size_t count, bool render) {
        project.files.push_back(
            {stem + ".scad", fillTemplate(templateText(tpl), {{"NAME", name},
                                                              {"DOME", dome},
                                                              {"COUNT", std::to_string(count)},
                                                              {"STEM", stem}})});
        if (render) {
            project.parts.push_back({stem + ".scad", stem + ".stl", kind, name, count});
        }
    };
    const std::vector<FlatPlate> plates = flatPlates(cl);
    addFlatPlates(project, plates, cl, dome, mm);
    for (const HubType& h : frameHubs(cl)) {
        if (!plates.empty()) {
            continue; // cut from sheet, not printed
        }
        if (o.plateHubs) {
            part("part_hub_plate.scad.in", "hub_" + h.name, "hub", h.name, h.count, true);
        } else {
            part("part_hub.scad.in", "hub_" + h.name, "hub", h.name, h.count, true);
        }
    }
    for (const PanelType& t : cl.panels) {
        part("part_panel.scad.in", "panel_" + t.name, "panel", t.name, t.count, true);
    }
    if (cl.options.frame) {
        for (const StrutType& s : cl.struts) {
            part("part_strut.scad.in", "strut_" + s.name, "strut", s.name, s.count, false);
        }
        project.files.push_back({"frame.scad", fillTemplate(templateText("part_frame.scad.in"),
                                                            {{"DOME", dome}, {"STEM", "frame"}})});
        project.parts.push_back({"frame.scad", "frame.stl", "frame", "frame", 1});
    }
    project.files.push_back(
        {"shell.scad", fillTemplate(templateText("part_shell.scad.in"), {{"DOME", dome}})});
    project.files.push_back({"parts.csv", partsCsv(project.parts)});
    return project;
}

} // namespace geodome
