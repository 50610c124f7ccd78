// The SVG a laser cutter and a folder read: parsed with a real XML parser (pugixml, and
// xmllint), rendered by rsvg-convert, and measured exactly.
#include "cli_harness.hpp"
#include "core/core.hpp"
#include "fab/fab.hpp"

#include <cmath>
#include <cstdlib>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace geodome;
using namespace geodome::test;

namespace {

// Exact coordinates: the files carry 9 decimals, so nanometres are integers.
using I = long long;
__extension__ typedef __int128 I2; // products of nanometre coordinates need 81 bits
struct P {
    I x, y;
};
I toNano(const std::string& s) {
    const auto dot = s.find('.');
    std::string whole = s.substr(0, dot), frac = dot == std::string::npos ? "" : s.substr(dot + 1);
    frac.resize(9, '0');
    const bool neg = !whole.empty() && whole[0] == '-';
    const I w = std::llabs(std::stoll(whole.empty() || whole == "-" ? "0" : whole));
    const I v = w * 1000000000LL + std::stoll(frac);
    return neg ? -v : v;
}
std::vector<P> parsePoints(const std::string& d) {
    std::vector<P> out;
    std::string token;
    std::istringstream in(d);
    while (in >> token) {
        if (token == "Z") {
            continue;
        }
        if (token[0] == 'M' || token[0] == 'L') {
            token = token.substr(1);
        }
        const auto comma = token.find(',');
        out.push_back({toNano(token.substr(0, comma)), toNano(token.substr(comma + 1))});
    }
    return out;
}

// Exact: do two convex polygons' interiors overlap? No separating edge-normal axis.
bool overlapExact(const std::vector<P>& a, const std::vector<P>& b) {
    for (const auto* poly : {&a, &b}) {
        const auto& p = *poly;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const P e0 = p[i], e1 = p[(i + 1) % p.size()];
            const I nx = e1.y - e0.y, ny = -(e1.x - e0.x);
            I2 aMin = 0, aMax = 0, bMin = 0, bMax = 0;
            bool first = true;
            for (const P& v : a) {
                const I2 t = I2(v.x) * nx + I2(v.y) * ny;
                aMin = first ? t : std::min(aMin, t);
                aMax = first ? t : std::max(aMax, t);
                first = false;
            }
            first = true;
            for (const P& v : b) {
                const I2 t = I2(v.x) * nx + I2(v.y) * ny;
                bMin = first ? t : std::min(bMin, t);
                bMax = first ? t : std::max(bMax, t);
                first = false;
            }
            if (aMax <= bMin || bMax <= aMin) {
                return false;
            }
        }
    }
    return true;
}

std::vector<Vec2> toMm(const std::vector<P>& p) {
    std::vector<Vec2> out;
    for (const P& q : p) {
        out.push_back({static_cast<double>(q.x) * 1e-9, static_cast<double>(q.y) * 1e-9});
    }
    return out;
}

struct Svg {
    pugi::xml_document doc;
    double width = 0, height = 0;
};

// Parses with pugixml and xmllint, renders with rsvg-convert, checks the mm size.
void loadSvg(const fs::path& file, Svg& svg) {
    INFO(file.string());
    REQUIRE(svg.doc.load_file(file.c_str()));
    const std::string lint = "xmllint --noout " + file.string() + " 2>/dev/null";
    CHECK(std::system(lint.c_str()) == 0);
    const fs::path png = scratch() / (file.stem().string() + ".png");
    const std::string render =
        "rsvg-convert -w 400 " + file.string() + " -o " + png.string() + " 2>/dev/null";
    CHECK(std::system(render.c_str()) == 0);
    CHECK(fs::file_size(png) > 0);
    const pugi::xml_node root = svg.doc.child("svg");
    const std::string w = root.attribute("width").value(), h = root.attribute("height").value();
    REQUIRE(w.size() > 2);
    REQUIRE(w.substr(w.size() - 2) == "mm");
    REQUIRE(h.substr(h.size() - 2) == "mm");
    svg.width = std::stod(w.substr(0, w.size() - 2));
    svg.height = std::stod(h.substr(0, h.size() - 2));
    std::istringstream vb(root.attribute("viewBox").value());
    double x0 = 1, y0 = 1, vw = 0, vh = 0;
    vb >> x0 >> y0 >> vw >> vh;
    CHECK(x0 == 0);
    CHECK(y0 == 0);
    CHECK(vw == svg.width);
    CHECK(vh == svg.height);
}

pugi::xml_node layer(const Svg& svg, const char* id) {
    return svg.doc.child("svg").find_child_by_attribute("g", "id", id);
}

std::vector<fs::path> filesLike(const fs::path& dir, const std::string& prefix) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.rfind(prefix, 0) == 0 && e.path().extension() == ".svg") {
            out.push_back(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

struct Build {
    fs::path dir;
    nlohmann::json cut;
};
Build build(const std::string& name, const std::string& args) {
    const fs::path dir = scratch() / name;
    const Run r = runGeodome("build " + args + " -o " + dir.string());
    INFO(r.err);
    REQUIRE(r.code == 0);
    return {dir, nlohmann::json::parse(slurp(dir / "cutlist.json"))};
}

// Panel sheets: all there once, true size, kerf offsets, inside the margin, no overlaps.
void checkPanelSheets(const Build& b, double kerf, double margin) {
    INFO(b.dir.filename().string());
    std::map<std::string, const nlohmann::json*> types;
    std::size_t expected = 0;
    for (const auto& t : b.cut["panels"]) {
        types[t["type"]] = &t;
        expected += t["count"].get<std::size_t>();
    }
    std::set<std::size_t> serials;
    std::map<std::string, std::size_t> perType;
    double worstLength = 0, worstOffset = 0;
    for (const fs::path& f : filesLike(b.dir, "panels-")) {
        Svg svg;
        loadSvg(f, svg);
        std::vector<std::vector<P>> cuts;
        std::set<std::string> labels;
        for (const auto& t : layer(svg, "engrave").children("text")) {
            labels.insert(t.text().get());
        }
        const I lo = toNano(std::to_string(margin)),
                hiX = toNano(std::to_string(svg.width - margin)),
                hiY = toNano(std::to_string(svg.height - margin));
        for (const auto& path : layer(svg, "cut").children("path")) {
            const std::string type = path.attribute("data-type").value();
            const std::size_t serial = path.attribute("data-serial").as_ullong();
            CHECK(serials.insert(serial).second);
            ++perType[type];
            CHECK(labels.count(type + "-" + std::to_string(serial)) == 1);
            const std::vector<P> cut = parsePoints(path.attribute("d").value());
            std::vector<P> outline;
            std::istringstream o(path.attribute("data-outline").value());
            std::string pt;
            while (o >> pt) {
                const auto comma = pt.find(',');
                outline.push_back({toNano(pt.substr(0, comma)), toNano(pt.substr(comma + 1))});
            }
            REQUIRE(types.count(type) == 1);
            const auto& edges = (*types[type])["edges"];
            REQUIRE(cut.size() == edges.size());
            REQUIRE(outline.size() == edges.size());
            const auto cm = toMm(cut), om = toMm(outline);
            for (std::size_t i = 0; i < edges.size(); ++i) {
                const Vec2 a = om[i], bb = om[(i + 1) % om.size()];
                const double want = edges[i]["length"].get<double>();
                worstLength = std::max(worstLength, std::abs(norm(bb - a) - want));
                if (kerf == 0) {
                    worstLength = std::max(worstLength,
                                           std::abs(norm(cm[(i + 1) % cm.size()] - cm[i]) - want));
                }
                // Both cut corners of edge i lie kerf/2 outside the outline's edge line
                // (outside is to the right in the page's y-down frame... by distance).
                for (const Vec2& q : {cm[i], cm[(i + 1) % cm.size()]}) {
                    const double dist = std::abs(cross(bb - a, q - a)) / norm(bb - a);
                    worstOffset = std::max(worstOffset, std::abs(dist - kerf / 2));
                }
            }
            for (const P& q : cut) {
                CHECK((q.x >= lo && q.x <= hiX && q.y >= lo && q.y <= hiY));
            }
            cuts.push_back(cut);
        }
        for (std::size_t i = 0; i < cuts.size(); ++i) {
            for (std::size_t j = i + 1; j < cuts.size(); ++j) {
                CHECK_FALSE(overlapExact(cuts[i], cuts[j]));
            }
        }
    }
    CHECK(worstLength < 1e-6);
    CHECK(worstOffset < 1e-6);
    CHECK(serials.size() == expected);
    CHECK(*serials.rbegin() == expected);
    for (const auto& [name, t] : types) {
        CHECK(perType[name] == (*t)["count"].get<std::size_t>());
    }
}

// 3D faces of the same dome, through the library, for re-folding.
Dome sameDome(const nlohmann::json& cut, double radius) {
    const int m = cut["polyhedron"]["m"], n = cut["polyhedron"]["n"];
    const bool gd = cut["polyhedron"]["kind"] == "GD";
    DomeOptions o;
    if (!cut["cut"].is_null()) {
        o.cut = cut["cut"]["requested"].get<double>();
    }
    return makeDome(gd ? buildGeodesic(m, n, {radius}) : buildGoldberg(m, n, {radius}), o);
}

Vec3 rotateAbout(Vec3 v, Vec3 axis, double angle) { // Rodrigues, axis unit
    return std::cos(angle) * v + std::sin(angle) * cross(axis, v) +
           (1 - std::cos(angle)) * dot(axis, v) * axis;
}

// The net: no overlaps, a tree per piece, every face once, numbers on both sides, and it
// folds back into the dome.
void checkNet(const Build& b, double radiusMm) {
    INFO(b.dir.filename().string());
    const Dome d = sameDome(b.cut, radiusMm);
    const Polyhedron& p = d.sphere;
    std::set<std::uint32_t> seen;
    std::map<std::string, int> numbers;
    double worst = 0;
    for (const fs::path& f : filesLike(b.dir, "net-")) {
        Svg svg;
        loadSvg(f, svg);
        // Faces (in <defs>) back to the sheet's y-up frame, so they are counter-clockwise.
        std::map<std::uint32_t, std::vector<P>> faces;
        std::map<std::uint32_t, std::string> piece;
        std::map<std::uint32_t, std::int64_t> parent;
        const I H = toNano(std::to_string(svg.height));
        for (const auto& path : svg.doc.child("svg").child("defs").children("path")) {
            const auto face = static_cast<std::uint32_t>(path.attribute("data-face").as_ullong());
            auto pts = parsePoints(path.attribute("d").value());
            for (P& q : pts) {
                q.y = H - q.y;
            }
            CHECK(seen.insert(face).second);
            faces[face] = pts;
            piece[face] = path.attribute("data-piece").value();
            const std::string par = path.attribute("data-parent").value();
            parent[face] = par.empty() ? -1 : std::stoll(par);
        }
        std::vector<std::vector<P>> shapes;
        for (const auto& [face, pts] : faces) {
            shapes.push_back(pts);
        }
        for (const auto& path : layer(svg, "cut").children("path")) {
            const int number = path.attribute("data-number").as_int();
            if (number > 0) {
                ++numbers[std::to_string(number)];
            }
            if (!path.attribute("data-tab-face").empty()) {
                auto pts = parsePoints(path.attribute("d").value());
                for (P& q : pts) {
                    q.y = H - q.y;
                }
                shapes.push_back(pts);
            }
        }
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            for (std::size_t j = i + 1; j < shapes.size(); ++j) {
                CHECK_FALSE(overlapExact(shapes[i], shapes[j]));
            }
        }
        // The folds of each piece form a spanning tree of its faces.
        std::map<std::string, std::pair<std::size_t, std::size_t>> pieceCounts; // faces, folds
        for (const auto& [face, pc] : piece) {
            ++pieceCounts[pc].first;
        }
        std::map<std::uint32_t, std::set<std::uint32_t>> folds;
        for (const auto& path : layer(svg, "score").children("path")) {
            std::istringstream ab(path.attribute("data-fold").value());
            std::string a, bb;
            ab >> a >> bb;
            if (bb == "tab") {
                continue;
            }
            ++pieceCounts[path.attribute("data-piece").value()].second;
            folds[static_cast<std::uint32_t>(std::stoul(a))].insert(
                static_cast<std::uint32_t>(std::stoul(bb)));
            CHECK(parent[static_cast<std::uint32_t>(std::stoul(bb))] == std::stoll(a));
        }
        for (const auto& [pc, counts] : pieceCounts) {
            CHECK(counts.second + 1 ==
                  counts.first); // connected (every non-root has its parent) and acyclic
        }
        // Re-fold each piece from its root: each face's plane map, 2D sheet (mm) -> 3D.
        struct Frame {
            Vec3 o, a, b; // x -> o + x.x a + x.y b
        };
        std::map<std::uint32_t, Frame> frames;
        std::vector<std::uint32_t> queue;
        for (const auto& [face, par] : parent) {
            if (par < 0) {
                const auto pts = toMm(faces[face]);
                const auto c = p.face(face);
                const Vec2 e = (1 / norm(pts[1] - pts[0])) * (pts[1] - pts[0]), en{-e.y, e.x};
                const Vec3 A = normalized(p.positions[c[1]] - p.positions[c[0]]),
                           B = cross(faceNormal(p, face), A);
                // o + pts0 maps to corner 0: the 2D basis (e, en) goes to (A, B).
                const Vec3 ax = e.x * A + en.x * B, bx = e.y * A + en.y * B;
                frames[face] = {p.positions[c[0]] - (pts[0].x * ax + pts[0].y * bx), ax, bx};
                queue.push_back(face);
            }
        }
        for (std::size_t qi = 0; qi < queue.size(); ++qi) {
            const std::uint32_t here = queue[qi];
            for (std::uint32_t g : folds[here]) {
                const Frame& F = frames[here];
                auto lay = [&](const Frame& fr, Vec2 x) { return fr.o + x.x * fr.a + x.y * fr.b; };
                // The fold line: the corners g shares with f.
                const auto gc = p.face(g), fc = p.face(here);
                std::vector<std::size_t> shared;
                for (std::size_t i = 0; i < gc.size(); ++i) {
                    if (std::find(fc.begin(), fc.end(), gc[i]) != fc.end()) {
                        shared.push_back(i);
                    }
                }
                REQUIRE(shared.size() == 2);
                const auto gpts = toMm(faces[g]);
                const Vec3 u = lay(F, gpts[shared[0]]), v = lay(F, gpts[shared[1]]);
                const Vec3 axis = normalized(v - u);
                // Fold by the outside angle between the two faces, toward the inside.
                const double dihedral =
                    std::acos(std::clamp(dot(faceNormal(p, here), faceNormal(p, g)), -1.0, 1.0));
                Vec3 centre{};
                for (const Vec2& q : gpts) {
                    centre = centre + lay(F, q);
                }
                centre = (1.0 / static_cast<double>(gpts.size())) * centre;
                const Vec3 fn = cross(F.a, F.b);
                double angle = dihedral;
                if (dot(rotateAbout(centre - u, axis, angle), fn) > 0) {
                    angle = -angle;
                }
                const Frame G{u + rotateAbout(F.o - u, axis, angle), rotateAbout(F.a, axis, angle),
                              rotateAbout(F.b, axis, angle)};
                frames[g] = G;
                for (std::size_t i = 0; i < gc.size(); ++i) {
                    worst = std::max(worst, norm(lay(G, gpts[i]) - p.positions[gc[i]]));
                }
                queue.push_back(g);
            }
        }
    }
    CHECK(seen.size() == d.panels.size());
    CHECK(worst < 1e-9 * radiusMm);
    for (const auto& [edge, count] : numbers) {
        const auto n = edge;
        INFO("edge number " << n);
        CHECK(count == 2);
    }
}

// A face's true shape in its own plane, from the polyhedron: corner i of the face, in order.
std::vector<Vec2> ownShape(const Polyhedron& p, std::uint32_t f) {
    const auto c = p.face(f);
    const Vec3 o = p.positions[c[0]], x = normalized(p.positions[c[1]] - o),
               y = cross(faceNormal(p, f), x);
    std::vector<Vec2> out;
    for (std::uint32_t v : c) {
        out.push_back({dot(p.positions[v] - o, x), dot(p.positions[v] - o, y)});
    }
    return out;
}

// Does convex polygon a (counter-clockwise) contain every point of b, within tol?
bool containsAll(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tol) {
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Vec2 e0 = a[i], e1 = a[(i + 1) % a.size()];
        const Vec2 t = (1 / norm(e1 - e0)) * (e1 - e0);
        for (const Vec2& q : b) {
            if (cross(t, q - e0) < -tol) {
                return false;
            }
        }
    }
    return true;
}

struct TabCount {
    std::size_t pairs = 0, tabbed = 0, pieces = 0;
};

// Glue tabs, read back from the sheets and measured against the polyhedron: each glued
// pair has exactly one, at least minTab high off its edge, lying along that edge; folded
// onto the face across the seam it lies inside that face, and the tabs folded onto one face
// do not overlap there. Pieces are labelled P1.. once each, P1 the largest.
TabCount checkTabs(const Build& b, double radiusMm, double minTab) {
    INFO(b.dir.filename().string());
    const Dome d = sameDome(b.cut, radiusMm);
    const Polyhedron& p = d.sphere;
    std::map<std::uint32_t, std::vector<Vec2>> sheetFace; // face -> corners on its sheet (mm)
    std::map<int, std::vector<std::uint32_t>> facesOfNumber;
    struct Tab {
        std::uint32_t host;
        int number;
        std::vector<Vec2> pts;
    };
    std::vector<Tab> tabs;
    std::map<std::string, std::size_t> pieceFaces, labels;
    std::map<std::uint32_t, std::int64_t> parentOf;
    std::map<std::uint32_t, std::size_t> sheetOf;
    std::map<std::uint32_t, std::string> pieceOfFace;
    std::size_t sheet = 0;
    for (const fs::path& f : filesLike(b.dir, "net-")) {
        ++sheet;
        Svg svg;
        REQUIRE(svg.doc.load_file(f.c_str()));
        const std::string h = svg.doc.child("svg").attribute("height").value();
        const double H = std::stod(h.substr(0, h.size() - 2));
        auto pts = [H](const std::string& path) {
            std::vector<Vec2> out;
            for (const Vec2& q : toMm(parsePoints(path))) {
                out.push_back({q.x, H - q.y});
            }
            return out;
        };
        for (const auto& path : svg.doc.child("svg").child("defs").children("path")) {
            const auto face = static_cast<std::uint32_t>(path.attribute("data-face").as_ullong());
            sheetFace[face] = pts(path.attribute("d").value());
            ++pieceFaces[path.attribute("data-piece").value()];
            const std::string par = path.attribute("data-parent").value();
            parentOf[face] = par.empty() ? -1 : std::stoll(par);
            sheetOf[face] = sheet;
            pieceOfFace[face] = path.attribute("data-piece").value();
        }
        for (const auto& path : layer(svg, "cut").children("path")) {
            const int number = path.attribute("data-number").as_int();
            if (!path.attribute("data-tab-face").empty()) {
                tabs.push_back(
                    {static_cast<std::uint32_t>(path.attribute("data-tab-face").as_ullong()),
                     number, pts(path.attribute("d").value())});
                facesOfNumber[number].push_back(tabs.back().host);
            } else if (number > 0) {
                facesOfNumber[number].push_back(
                    static_cast<std::uint32_t>(path.attribute("data-face").as_ullong()));
            }
        }
        for (const auto& t : layer(svg, "engrave").children("text")) {
            const std::string words = t.text().get();
            if (words.size() > 1 && words[0] == 'N') {
                ++labels[words.substr(1)];
            }
        }
    }
    // No slit: two faces of a piece that meet along a side on the sheet are folded there.
    std::map<
        std::tuple<std::size_t, std::pair<long long, long long>, std::pair<long long, long long>>,
        std::vector<std::uint32_t>>
        sides; // (sheet, corner, corner) -> faces
    auto key = [](Vec2 q) {
        return std::pair{std::llround(q.x * 1e4), std::llround(q.y * 1e4)}; // 0.1 um
    };
    for (const auto& [face, pts] : sheetFace) {
        for (std::size_t i = 0; i < pts.size(); ++i) {
            auto a = key(pts[i]), bb = key(pts[(i + 1) % pts.size()]);
            sides[{sheetOf[face], std::min(a, bb), std::max(a, bb)}].push_back(face);
        }
    }
    std::size_t slits = 0;
    for (const auto& [segment, faces] : sides) {
        if (faces.size() == 2 && parentOf[faces[0]] != static_cast<std::int64_t>(faces[1]) &&
            parentOf[faces[1]] != static_cast<std::int64_t>(faces[0])) {
            ++slits;
            MESSAGE("slit between faces " << faces[0] << " and " << faces[1]);
        }
    }
    // Nor a wedge too narrow for a tab: at each corner point of a piece, the gap between two
    // faces that meet there without a fold is at least 20 degrees.
    std::map<std::tuple<std::size_t, std::string, std::pair<long long, long long>>,
             std::vector<std::pair<double, double>>>
        wedges; // (sheet, piece, point) -> (start, width) in degrees, counter-clockwise
    for (const auto& [face, pts] : sheetFace) {
        const std::size_t k = pts.size();
        for (std::size_t i = 0; i < k; ++i) {
            const Vec2 q = pts[i], next = pts[(i + 1) % k] - q, prev = pts[(i + k - 1) % k] - q;
            const double start = std::atan2(next.y, next.x) * 180 / M_PI;
            double width = (std::atan2(prev.y, prev.x) - std::atan2(next.y, next.x)) * 180 / M_PI;
            width += width < 0 ? 360 : 0;
            wedges[{sheetOf[face], pieceOfFace[face], key(q)}].push_back(
                {start < 0 ? start + 360 : start, width});
        }
    }
    double narrowest = 360;
    for (auto& [at, list] : wedges) {
        if (list.size() < 2) {
            continue;
        }
        std::sort(list.begin(), list.end());
        for (std::size_t i = 0; i < list.size(); ++i) {
            const auto& [s0, w0] = list[i];
            const double s1 = list[(i + 1) % list.size()].first + (i + 1 == list.size() ? 360 : 0);
            const double gap = s1 - (s0 + w0);
            CHECK(gap > -1e-6); // faces never overlap at a corner
            if (gap > 1e-6) {
                narrowest = std::min(narrowest, gap);
            }
        }
    }
    CHECK(slits == 0);
    CHECK(narrowest >= 20);
    TabCount out;
    out.pieces = pieceFaces.size();
    for (const auto& [piece, n] : pieceFaces) {
        CHECK(labels[piece] == 1);
        CHECK(n <= pieceFaces["1"]);
    }
    std::map<int, std::size_t> tabsOfNumber;
    std::map<std::uint32_t, std::vector<std::vector<Vec2>>> under; // mate -> tabs, in its plane
    double lowest = INFINITY;
    for (const Tab& t : tabs) {
        ++tabsOfNumber[t.number];
        const auto& faces = facesOfNumber[t.number];
        REQUIRE(faces.size() == 2);
        const std::uint32_t mate = faces[0] == t.host ? faces[1] : faces[0];
        // The host's side on the seam: corners i, i + 1 shared with the mate.
        const auto hc = p.face(t.host), mc = p.face(mate);
        std::size_t side = hc.size();
        for (std::size_t i = 0; i < hc.size(); ++i) {
            const bool a = std::find(mc.begin(), mc.end(), hc[i]) != mc.end(),
                       bb = std::find(mc.begin(), mc.end(), hc[(i + 1) % hc.size()]) != mc.end();
            if (a && bb) {
                side = i;
            }
        }
        REQUIRE(side < hc.size());
        const std::vector<Vec2>& hs = sheetFace[t.host];
        const Vec2 a = hs[side], bb = hs[(side + 1) % hs.size()];
        const Vec2 u = (1 / norm(bb - a)) * (bb - a);
        // Height: the outer corners' distance from the edge's line (outside is to the right).
        double height = INFINITY;
        for (const Vec2& q : t.pts) {
            const double along = dot(q - a, u), off = -cross(u, q - a);
            CHECK(along > -1e-6);
            CHECK(along < norm(bb - a) + 1e-6);
            CHECK(off > -1e-9);
            if (off > 1e-3) {
                height = std::min(height, off);
            }
        }
        lowest = std::min(lowest, height);
        CHECK(height >= minTab - 1e-6);
        // Folded under the mate: the rigid motion taking the host's edge a -> b onto the
        // mate's own corners at the same vertices.
        const std::vector<Vec2> ms = ownShape(p, mate);
        const auto at = [&](std::uint32_t v) {
            return ms[static_cast<std::size_t>(std::find(mc.begin(), mc.end(), v) - mc.begin())];
        };
        const Vec2 ma = at(hc[side]), mb = at(hc[(side + 1) % hc.size()]);
        const Vec2 mu = (1 / norm(mb - ma)) * (mb - ma), mn{-mu.y, mu.x}, n{-u.y, u.x};
        std::vector<Vec2> folded;
        for (const Vec2& q : t.pts) {
            const double x = dot(q - a, u), y = dot(q - a, n);
            folded.push_back(ma + x * mu + y * mn);
        }
        std::vector<Vec2> mateCcw(ms.begin(), ms.end());
        CHECK(containsAll(mateCcw, folded, 1e-6));
        under[mate].push_back(folded);
    }
    for (const auto& [mate, list] : under) {
        for (std::size_t i = 0; i < list.size(); ++i) {
            for (std::size_t j = i + 1; j < list.size(); ++j) {
                CHECK_FALSE(convexOverlap(list[i], list[j], 1e-6));
            }
        }
    }
    for (const auto& [edge, faces] : facesOfNumber) {
        const auto number = edge;
        INFO("edge " << number);
        CHECK(faces.size() == 2);
        ++out.pairs;
        out.tabbed += tabsOfNumber[number] == 1 ? 1 : 0;
        CHECK(tabsOfNumber[number] == 1);
    }
    MESSAGE(b.dir.filename().string()
            << ": " << out.tabbed << " of " << out.pairs << " glued pairs tabbed, the lowest tab "
            << lowest << " mm, " << out.pieces << " pieces, the narrowest gap " << narrowest
            << " deg");
    return out;
}

} // namespace

TEST_CASE("panel sheets: true size, every panel once, labelled, nothing overlapping") {
    checkPanelSheets(build("gd30", "gd 3 0 --cut 5/8 --radius 250mm"), 0, 10);
    checkPanelSheets(
        build("gd30k", "gd 3 0 --cut 5/8 --radius 250mm --kerf 0.2mm --margin 5mm --gap 1mm"), 0.2,
        5);
    checkPanelSheets(build("gp21", "gp 2 1 --radius 150mm --strut-diameter 4mm"), 0, 10);
    checkPanelSheets(build("gd52", "gd 5 2 --radius 300mm --strut-diameter 3mm --sheet 500x300"), 0,
                     10);
    checkPanelSheets(build("gd21", "gd 2 1 --cut 1/2 --radius 200mm --kerf 0.15mm"), 0.15, 10);
}

TEST_CASE("nets: no overlaps, a tree per piece, numbered cut edges, and they fold back") {
    checkNet(build("net30", "gd 3 0 --cut 5/8 --radius 250mm"), 250);
    checkNet(build("netgp", "gp 2 1 --radius 150mm --strut-diameter 4mm --tabs"), 150);
    checkNet(build("net52", "gd 5 2 --radius 300mm --strut-diameter 3mm --tabs"), 300);
    checkNet(build("net31", "gd 3 1 --cut 5/8 --radius 200mm --tabs --tab-height 4mm"), 200);
}

TEST_CASE("nets a paper modeller can glue: a tab of at least 4 mm on every seam") {
    struct Case {
        const char* name;
        const char* args;
        double radius;
    };
    for (const Case& c : {
             Case{"paper52", "gd 5 2 --radius 120mm --strut-diameter 2mm --sheet 8.5x11in --tabs",
                  120},
             Case{"lamp21", "gp 2 1 --radius 150mm --strut-diameter 4mm --tabs", 150},
             Case{"dome3v", "gd 3 0 --cut 5/8 --radius 250mm --sheet 210x297 --tabs --net on", 250},
             Case{"class2", "gd 3 3 --radius 150mm --strut-diameter 3mm --sheet 8.5x11in --tabs",
                  150},
         }) {
        const Build b = build(c.name, c.args);
        checkNet(b, c.radius); // no overlaps on the sheet (exact), and it refolds
        const TabCount t = checkTabs(b, c.radius, 4.0);
        CHECK(t.pairs > 0);
        CHECK(t.tabbed == t.pairs);
    }
}

TEST_CASE("nets in gluing order, named N, no text under 2 mm (issue 24)") {
    struct Case {
        std::string first, second;
        double radius;
        std::size_t mostPieces, mostSheets; // the targets, or the count before it
        bool filled;                        // every sheet but the last at least 40% used
    };
    for (const Case& c : std::vector<Case>{
             // Issue 24: at most a third of the 114 pieces, and no more than 10 sheets.
             {"order52", "gd 5 2 --radius 120mm --strut-diameter 2mm --sheet 8.5x11in --tabs", 120,
              38, 10, true},
             // Not yet the 6 pieces on 5 sheets: no worse than its 15 on 8.
             {"order21", "gp 2 1 --radius 100mm --strut-diameter 2mm --sheet A4 --tabs", 100, 15, 8,
              false},
             {"order30", "gd 3 0 --cut 5/8 --radius 250mm --sheet 210x297 --tabs --net on", 250,
              SIZE_MAX, SIZE_MAX, false},
             {"order33", "gd 3 3 --radius 150mm --strut-diameter 3mm --sheet 8.5x11in --tabs", 150,
              SIZE_MAX, SIZE_MAX, true}}) {
        INFO(c.first);
        const Build b = build(c.first, c.second);
        {
            // No piece of one face, and no V-notch: no vertex inside the dome has all its
            // faces in one piece. Each sheet's faces and tabs cover its printable area.
            const Dome d = sameDome(b.cut, c.radius);
            std::map<std::uint32_t, std::string> pieceOf;
            std::map<std::string, std::size_t> facesOf;
            std::vector<double> used;
            for (int k = 1; fs::exists(b.dir / ("net-" + std::to_string(k) + ".svg")); ++k) {
                Svg svg;
                loadSvg(b.dir / ("net-" + std::to_string(k) + ".svg"), svg);
                double area = 0;
                auto add = [&area](const std::vector<P>& pts) {
                    const std::vector<Vec2> q = toMm(pts);
                    for (std::size_t i = 0; i < q.size(); ++i) {
                        area += 0.5 * cross(q[i], q[(i + 1) % q.size()]);
                    }
                };
                for (const auto& path : svg.doc.child("svg").child("defs").children("path")) {
                    const auto face =
                        static_cast<std::uint32_t>(path.attribute("data-face").as_ullong());
                    pieceOf[face] = path.attribute("data-piece").value();
                    ++facesOf[pieceOf[face]];
                    add(parsePoints(path.attribute("d").value()));
                }
                for (const auto& path : layer(svg, "cut").children("path")) {
                    if (!path.attribute("data-tab-face").empty()) {
                        add(parsePoints(path.attribute("d").value()));
                    }
                }
                used.push_back(std::abs(area) / ((svg.width - 20) * (svg.height - 20)));
            }
            CHECK(facesOf.size() <= c.mostPieces);
            CHECK(used.size() <= c.mostSheets);
            for (const auto& piece : facesOf) {
                INFO("N" << piece.first);
                CHECK(piece.second > 1);
            }
            for (std::size_t k = 0; c.filled && k + 1 < used.size(); ++k) {
                INFO("sheet " << k + 1);
                CHECK(used[k] >= 0.40);
            }
            std::vector<std::set<std::string>> around(d.sphere.positions.size());
            std::vector<std::size_t> fan(d.sphere.positions.size(), 0), kept = fan;
            for (std::uint32_t f = 0; f < d.sphere.faceCount(); ++f) {
                for (const std::uint32_t v : d.sphere.face(f)) {
                    ++fan[v];
                    if (d.panelKept[f]) {
                        ++kept[v];
                        around[v].insert(pieceOf.at(f));
                    }
                }
            }
            std::size_t inside = 0;
            for (std::size_t v = 0; v < fan.size(); ++v) {
                if (kept[v] == fan[v] && fan[v] > 0) {
                    ++inside;
                    INFO("vertex " << v);
                    CHECK(around[v].size() >= 2);
                }
            }
            CHECK(inside > 0);
        }
        std::size_t last = 0, pieces = 0;
        for (int k = 1; fs::exists(b.dir / ("net-" + std::to_string(k) + ".svg")); ++k) {
            const std::string svg = slurp(b.dir / ("net-" + std::to_string(k) + ".svg"));
            // Every piece on this sheet comes after every piece on the sheets before.
            std::size_t least = SIZE_MAX, most = 0;
            for (std::size_t at = 0; (at = svg.find("data-piece=\"", at)) != std::string::npos;) {
                at += 12;
                const std::size_t n = std::stoul(svg.substr(at));
                least = std::min(least, n);
                most = std::max(most, n);
            }
            CHECK(least > last);
            pieces = std::max(pieces, most);
            last = most;
            // Text: at least 2 mm high; piece names N1, N2, ... (P is the panel types).
            for (std::size_t at = 0; (at = svg.find("<text ", at)) != std::string::npos; ++at) {
                const std::size_t fs = svg.find("font-size=\"", at) + 11;
                CHECK(std::stod(svg.substr(fs)) >= 2 - 1e-9);
                const std::size_t body = svg.find('>', at) + 1;
                const std::string words = svg.substr(body, svg.find('<', body) - body);
                CHECK(words.find('P') == std::string::npos);
            }
            CHECK((svg.find(">N1<") == std::string::npos || k == 1));
        }
        CHECK(pieces > 0);
        CHECK(slurp(b.dir / "net-1.svg").find(">N1<") != std::string::npos);
        // Each seam between two pieces names the other: "12 N3" beside edge 12 of a piece
        // glued to N3. Which pieces hold each numbered edge, from the faces' data-piece.
        std::map<std::string, std::string> pieceOfFace;
        std::map<int, std::set<std::string>> piecesOfEdge;
        std::vector<std::pair<int, std::string>> labels;
        for (int k = 1; fs::exists(b.dir / ("net-" + std::to_string(k) + ".svg")); ++k) {
            const std::string svg = slurp(b.dir / ("net-" + std::to_string(k) + ".svg"));
            auto attr = [&](std::size_t at, const std::string& key) {
                const std::size_t q = svg.find(key + "=\"", at) + key.size() + 2;
                return svg.substr(q, svg.find('"', q) - q);
            };
            for (std::size_t at = 0; (at = svg.find("<path id=\"face-", at)) != std::string::npos;
                 ++at) {
                pieceOfFace[attr(at, "data-face")] = attr(at, "data-piece");
            }
            for (const std::string key : {"data-face", "data-tab-face"}) { // a cut or a tab
                for (std::size_t at = 0;
                     (at = svg.find("<path " + key + "=\"", at)) != std::string::npos; ++at) {
                    const int number = std::stoi(attr(at, "data-number"));
                    if (number > 0) {
                        piecesOfEdge[number].insert(pieceOfFace[attr(at, key)]);
                    }
                }
            }
            for (std::size_t at = 0; (at = svg.find("<text ", at)) != std::string::npos; ++at) {
                const std::size_t body = svg.find('>', at) + 1;
                const std::string words = svg.substr(body, svg.find('<', body) - body);
                const std::size_t space = words.find(" N");
                if (space != std::string::npos && words.rfind("on ", 0) != 0) {
                    labels.push_back({std::stoi(words), words.substr(space + 2)});
                }
            }
        }
        CHECK(!labels.empty());
        for (const auto& label : labels) {
            INFO("edge " << label.first << " names N" << label.second);
            const auto& holders = piecesOfEdge[label.first];
            CHECK(holders.size() == 2);
            CHECK(holders.count(label.second) == 1);
        }
    }
}

TEST_CASE("--net auto|on|off and --min-tab") {
    const fs::path dir = scratch() / "netauto";
    Run r = runGeodome("build gd 3 0 --cut 5/8 --radius 300mm --sheet 210x297 --tabs -o " +
                       dir.string());
    REQUIRE(r.code == 0);
    CHECK(filesLike(dir, "net-").empty());
    // A net of more sheets than 20 is left out, saying how many it would take.
    const std::size_t at = r.out.find("no net: it would take ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stoi(r.out.substr(at + 22)) > 20);
    CHECK(r.out.find("more than the 20 of --net auto") != std::string::npos);
    r = runGeodome("build gd 2 0 --radius 150mm --net off -o " + (scratch() / "netoff").string());
    REQUIRE(r.code == 0);
    CHECK(filesLike(scratch() / "netoff", "net-").empty());
    CHECK(!filesLike(scratch() / "netoff", "panels-").empty());
    for (const char* bad : {"--net sometimes", "--tabs --min-tab 8mm", "--tabs --min-tab 0"}) {
        r = runGeodome(std::string("build gd 2 0 --radius 150mm ") + bad + " -o " +
                       (scratch() / "netbad").string());
        INFO(bad << " -> " << r.err);
        CHECK(r.code == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    CHECK(!fs::exists(scratch() / "netbad"));
}

TEST_CASE("the schematic draws every strut by type with a legend of counts") {
    const Build b = build("sch", "gd 3 0 --cut 5/8 --radius 250mm");
    Svg svg;
    loadSvg(b.dir / "schematic.svg", svg);
    std::map<std::string, std::size_t> drawn;
    for (const auto& line : layer(svg, "struts").children("line")) {
        ++drawn[line.attribute("data-strut").value()];
    }
    std::string legend;
    for (const auto& t : layer(svg, "legend").children("text")) {
        legend += std::string(t.text().get()) + "\n";
    }
    for (const auto& s : b.cut["struts"]) {
        CHECK(drawn[s["type"]] == s["count"].get<std::size_t>());
        CHECK(legend.find(s["type"].get<std::string>() + " x " +
                          std::to_string(s["count"].get<int>())) != std::string::npos);
    }
    const auto circles = layer(svg, "hubs").children("circle");
    const auto hubs = static_cast<std::size_t>(std::distance(circles.begin(), circles.end()));
    CHECK(hubs == b.cut["counts"]["hubs"].get<std::size_t>());
}

TEST_CASE("bad sheet input: one clear line and a non-zero exit") {
    auto rejected = [](const std::string& args, const std::string& mentions) {
        const Run r = runGeodome("build " + args + " -o " + (scratch() / "bad").string());
        INFO(args << " -> " << r.err);
        CHECK(r.code == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.find(mentions) != std::string::npos);
    };
    rejected("gd 3 0 --cut 5/8 --radius 250mm --sheet 80x60", "smaller than panel");
    rejected("gd 3 0 --radius 250mm --kerf -0.1mm", "--kerf must be 0 or from 0.001 mm to 1 m");
    rejected("gd 3 0 --radius 250mm --gap -1mm", "--gap must be 0 or from 0.001 mm to 10 m");
    rejected("gd 3 0 --radius 250mm --sheet 600by400", "--sheet must be WxH");
    CHECK(!fs::exists(scratch() / "bad"));
}
