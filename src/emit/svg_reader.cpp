#include "svg_reader.hpp"

#include "core/error.hpp"

#include <charconv>
#include <map>
#include <string_view>

namespace geodome {
namespace {

// Our own SVG, read back: the tags in order, each with its attributes.
struct Tag {
    std::string name;
    std::map<std::string, std::string> attributes;
    bool closing = false, selfClosing = false;
    std::string textAfter; // character data up to the next tag
};

std::string unescape(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '&') {
            const std::size_t semi = s.find(';', i);
            const std::string_view e = s.substr(i + 1, semi - i - 1);
            out += e == "amp" ? "&" : e == "lt" ? "<" : e == "gt" ? ">" : e == "quot" ? "\"" : "'";
            i = semi;
        } else {
            out += s[i];
        }
    }
    return out;
}

std::vector<Tag> tags(const std::string& svg) {
    std::vector<Tag> out;
    std::size_t at = 0;
    while ((at = svg.find('<', at)) != std::string::npos) {
        if (svg.compare(at, 4, "<!--") == 0) {
            at = svg.find("-->", at);
            continue;
        }
        const std::size_t end = svg.find('>', at);
        if (end == std::string::npos) {
            break;
        }
        std::string_view body(svg.data() + at + 1, end - at - 1);
        Tag t;
        if (!body.empty() && (body[0] == '?' || body[0] == '!')) {
            at = end;
            continue;
        }
        if (!body.empty() && body[0] == '/') {
            t.closing = true;
            body.remove_prefix(1);
        }
        if (!body.empty() && body.back() == '/') {
            t.selfClosing = true;
            body.remove_suffix(1);
        }
        const std::size_t space = body.find_first_of(" \n\t");
        t.name = std::string(body.substr(0, space));
        for (std::size_t p = space; p != std::string_view::npos && p < body.size();) {
            const std::size_t eq = body.find("=\"", p);
            if (eq == std::string_view::npos) {
                break;
            }
            const std::size_t close = body.find('"', eq + 2);
            std::string_view key = body.substr(p, eq - p);
            while (!key.empty() && (key.front() == ' ' || key.front() == '\n')) {
                key.remove_prefix(1);
            }
            t.attributes[std::string(key)] = unescape(body.substr(eq + 2, close - eq - 2));
            p = close + 1;
        }
        const std::size_t next = svg.find('<', end);
        t.textAfter = unescape(std::string_view(svg).substr(end + 1, next - end - 1));
        out.push_back(std::move(t));
        at = end;
    }
    return out;
}

double number(const std::map<std::string, std::string>& a, const std::string& key) {
    const auto it = a.find(key);
    if (it == a.end()) {
        return 0;
    }
    double v = 0;
    std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
    return v;
}

// A path of M, L and Z with "x,y" pairs (all geodome writes): its subpaths.
struct Subpath {
    std::vector<std::array<double, 2>> points;
    bool closed = false;
};
std::vector<Subpath> subpaths(const std::string& d) {
    std::vector<Subpath> out;
    const char* p = d.data();
    const char* end = p + d.size();
    while (p < end) {
        const char c = *p;
        if (c == 'M') {
            out.emplace_back();
            ++p;
        } else if (c == 'L' || c == ' ' || c == ',') {
            ++p;
        } else if (c == 'Z' || c == 'z') {
            if (!out.empty()) {
                out.back().closed = true;
            }
            ++p;
        } else {
            double x = 0, y = 0;
            auto r = std::from_chars(p, end, x);
            if (r.ec != std::errc() || r.ptr >= end || *r.ptr != ',') {
                throw Error(ErrorCode::InvalidInput, "an SVG path geodome cannot read: " + d);
            }
            r = std::from_chars(r.ptr + 1, end, y);
            if (out.empty()) {
                out.emplace_back();
            }
            out.back().points.push_back({x, y});
            p = r.ptr;
        }
    }
    return out;
}

} // namespace

namespace {

// The drawing's size: its viewBox's width and height.
void readSize(const std::vector<Tag>& all, Drawing& out) {
    for (const Tag& t : all) {
        if (t.name == "svg" && !t.closing) {
            const std::string box = t.attributes.count("viewBox") ? t.attributes.at("viewBox") : "";
            double v[4] = {0, 0, 0, 0};
            const char* p = box.data();
            for (double& x : v) {
                while (p < box.data() + box.size() && *p == ' ') {
                    ++p;
                }
                p = std::from_chars(p, box.data() + box.size(), x).ptr;
            }
            out.width = v[2];
            out.height = v[3];
            break;
        }
    }
}

// The <g>s open where a tag stands: its layer (the innermost cut or score group, else a
// label) and what it inherits from them.
struct OpenGroups {
    std::vector<const Tag*> groups;
    std::string layer() const {
        for (auto it = groups.rbegin(); it != groups.rend(); ++it) {
            const auto id = (*it)->attributes.find("id");
            if (id != (*it)->attributes.end() && (id->second == "cut" || id->second == "score")) {
                return id->second == "cut" ? std::string("CUT") : std::string("SCORE");
            }
        }
        return std::string("LABEL");
    }
    std::string inherited(const Tag& t, const std::string& key) const {
        if (const auto it = t.attributes.find(key); it != t.attributes.end()) {
            return it->second;
        }
        for (auto it = groups.rbegin(); it != groups.rend(); ++it) {
            if (const auto a = (*it)->attributes.find(key); a != (*it)->attributes.end()) {
                return a->second;
            }
        }
        return "";
    }
};

// A <text>: where, how big, turned how far, anchored how, and its words.
DrawnItem textItem(const Tag& t, const OpenGroups& g) {
    const auto& a = t.attributes;
    auto inherited = [&](const Tag& tag, const std::string& key) { return g.inherited(tag, key); };
    const double x = number(a, "x"), y = number(a, "y");
    double size = number(a, "font-size");
    if (size <= 0) {
        const std::string inheritedSize = inherited(t, "font-size");
        std::from_chars(inheritedSize.data(), inheritedSize.data() + inheritedSize.size(), size);
    }
    double angle = 0; // rotate(A X Y): clockwise in the SVG's y-down frame
    if (const auto tr = a.find("transform"); tr != a.end()) {
        const std::string& s = tr->second;
        const std::size_t open = s.find("rotate(");
        if (open != std::string::npos) {
            std::from_chars(s.data() + open + 7, s.data() + s.size(), angle);
        }
    }
    const int h = inherited(t, "text-anchor") == "middle" ? 1
                  : inherited(t, "text-anchor") == "end"  ? 2
                                                          : 0;
    const int v = inherited(t, "dominant-baseline") == "central" ? 2 : 0;
    DrawnItem it;
    it.kind = DrawnItem::Text;
    it.layer = "LABEL";
    it.x = x;
    it.y = y;
    it.size = size;
    it.angle = angle;
    it.hAlign = h;
    it.vAlign = v;
    it.text = t.textAfter;
    return it;
}

} // namespace

Drawing readDrawing(const std::string& svg) {
    Drawing out;
    const std::vector<Tag> all = tags(svg);
    readSize(all, out);
    OpenGroups open; // the open <g>s
    std::vector<const Tag*>& groups = open.groups;
    int defs = 0, skipText = 0;
    auto layer = [&] { return open.layer(); };
    auto inherited = [&](const Tag& t, const std::string& key) { return open.inherited(t, key); };
    auto polyline = [&](const std::vector<std::array<double, 2>>& points, bool closed) {
        DrawnItem it;
        it.layer = layer();
        it.points = points;
        it.closed = closed;
        out.items.push_back(std::move(it));
    };
    for (const Tag& t : all) {
        if (t.name == "defs" || t.name == "title" || t.name == "desc") {
            if (!t.selfClosing) {
                int& depth = t.name == "defs" ? defs : skipText;
                depth += t.closing ? -1 : 1;
            }
            continue;
        }
        if (t.name == "g") {
            if (t.closing) {
                groups.pop_back();
            } else if (!t.selfClosing) {
                groups.push_back(&t);
            }
            continue;
        }
        if (t.closing || defs > 0 || skipText > 0) {
            continue;
        }
        const auto& a = t.attributes;
        if (t.name == "path") {
            for (const Subpath& s : subpaths(a.count("d") ? a.at("d") : "")) {
                polyline(s.points, s.closed);
            }
        } else if (t.name == "line") {
            DrawnItem it;
            it.kind = DrawnItem::Line;
            it.layer = layer();
            it.points = {{number(a, "x1"), number(a, "y1")}, {number(a, "x2"), number(a, "y2")}};
            out.items.push_back(std::move(it));
        } else if (t.name == "circle") {
            DrawnItem it;
            it.kind = DrawnItem::Circle;
            it.layer = layer();
            it.x = number(a, "cx");
            it.y = number(a, "cy");
            it.size = number(a, "r");
            out.items.push_back(std::move(it));
        } else if (t.name == "rect") {
            // The sheet's white ground is paper, not a cut.
            const bool ground = inherited(t, "fill") == "#ffffff" && inherited(t, "stroke").empty();
            if (!ground) {
                const double x = number(a, "x"), y = number(a, "y"), rw = number(a, "width"),
                             rh = number(a, "height");
                polyline({{x, y}, {x + rw, y}, {x + rw, y + rh}, {x, y + rh}}, true);
            }
        } else if (t.name == "text") {
            out.items.push_back(textItem(t, open));
        }
    }
    return out;
}

} // namespace geodome
