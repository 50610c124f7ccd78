#include "layout.hpp"

#include "core/error.hpp"
#include "core/measure.hpp"
#include "detail/occupied.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <string>

namespace geodome {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kOpenSheets = 4; // sheets a panel may still go on: the newest ones

} // namespace

void checkSheetOptions(const SheetOptions& o) {
    auto check = [&o](double v, bool positive, const char* what) {
        if (!std::isfinite(v) || v < 0 || (positive && v == 0)) {
            throw Error(ErrorCode::InvalidInput, std::string(what) + " must be a length " +
                                                     (positive ? "> 0" : ">= 0") + ": got " +
                                                     formatLength(v, o.units));
        }
    };
    check(o.width, true, "--sheet width");
    check(o.height, true, "--sheet height");
    check(o.margin, false, "--margin");
    check(o.gap, false, "--gap");
    check(o.kerf, false, "--kerf");
    if (2 * o.margin >= std::min(o.width, o.height)) {
        throw Error(ErrorCode::InvalidInput, "--margin leaves no room on the sheet");
    }
}

namespace {

Polygon2 moved(const Polygon2& p, Vec2 by) {
    return transformed(p, 0, by);
}

using detail::Occupied;

struct Placement {
    bool found = false;
    double angle = 0;
    Vec2 shift;
    double score[2] = {INFINITY, INFINITY};
};

// Bottom-left fill: start high up at a few x positions, then drop and slide left in turn.
Placement placeOn(const Occupied& sheet, const Polygon2& outline, const SheetOptions& o) {
    Placement best;
    const double tol = 1e-9 * std::max(o.width, o.height);
    std::vector<double> angles;
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const Vec2 e = outline[(i + 1) % outline.size()] - outline[i];
        angles.push_back(-std::atan2(e.y, e.x));
        angles.push_back(-std::atan2(e.y, e.x) + kPi);
    }
    for (double angle : angles) {
        const Polygon2 cut = offsetConvex(transformed(outline, angle, {}), o.kerf / 2);
        const Polygon2 foot = o.gap > 0 ? offsetConvex(cut, o.gap / 2) : cut;
        const Box2 cb = bounds(cut);
        const double w = cb.max.x - cb.min.x, h = cb.max.y - cb.min.y;
        if (w > o.width - 2 * o.margin + tol || h > o.height - 2 * o.margin + tol) {
            continue;
        }
        constexpr int kStarts = 16;
        for (int j = 0; j <= kStarts; ++j) {
            Vec2 shift{o.margin + (o.width - 2 * o.margin - w) * j / kStarts - cb.min.x,
                       o.height - o.margin - cb.max.y};
            if (sheet.hits(moved(foot, shift), tol)) {
                continue;
            }
            for (int step = 0; step < 40; ++step) {
                const double down = std::min(cb.min.y + shift.y - o.margin,
                                             sheet.travel(moved(foot, shift), {0, -1}));
                shift.y -= std::max(0.0, down);
                const double left = std::min(cb.min.x + shift.x - o.margin,
                                             sheet.travel(moved(foot, shift), {-1, 0}));
                shift.x -= std::max(0.0, left);
                if (down < tol && left < tol) {
                    break;
                }
            }
            const double score[2] = {cb.max.y + shift.y, cb.min.x + shift.x};
            if (!sheet.hits(moved(foot, shift), tol) &&
                (score[0] < best.score[0] - tol ||
                 (score[0] < best.score[0] + tol && score[1] < best.score[1] - tol))) {
                best = {true, angle, shift, {score[0], score[1]}};
            }
        }
    }
    return best;
}

// First fit over the open sheets: the last few, and not one `key` (a panel or plate type)
// has failed on (a sheet only fills up); else a new sheet. Older sheets are closed, so that
// a large dome costs each part a few sheets' tries, not every sheet's. Returns the sheet's
// index; throws Error(InvalidInput) naming `what` when even a fresh sheet is too small.
std::size_t placeFirstFit(std::vector<Occupied>& sheets, std::vector<std::set<std::size_t>>& failed,
                          std::size_t key, const Polygon2& outline, const SheetOptions& o,
                          const std::string& what, Placement& pl) {
    pl = {};
    std::size_t s = sheets.size() > kOpenSheets ? sheets.size() - kOpenSheets : 0;
    for (; s < sheets.size(); ++s) {
        if (!failed[s].count(key)) {
            pl = placeOn(sheets[s], outline, o);
            if (pl.found) {
                return s;
            }
            failed[s].insert(key);
        }
    }
    sheets.emplace_back();
    failed.emplace_back();
    pl = placeOn(sheets.back(), outline, o);
    if (!pl.found) {
        const Box2 b = bounds(outline);
        throw Error(ErrorCode::InvalidInput, "the sheet (" + formatLength(o.width, o.units) +
                                                 " x " + formatLength(o.height, o.units) +
                                                 ", margin " + formatLength(o.margin, o.units) +
                                                 ") is smaller than " + what + " (" +
                                                 formatLength(b.max.x - b.min.x, o.units) + " x " +
                                                 formatLength(b.max.y - b.min.y, o.units) + ")");
    }
    return sheets.size() - 1;
}

} // namespace

std::vector<std::size_t> panelSerials(const Dome& dome) {
    std::vector<std::size_t> serial(dome.sphere.faceCount(), 0);
    for (std::size_t i = 0; i < dome.panels.size(); ++i) {
        serial[dome.panels[i]] = i + 1;
    }
    return serial;
}

SheetLayout layOutPanels(const Dome& dome, const CutList& cl, const SheetOptions& o) {
    checkSheetOptions(o);
    const std::vector<std::size_t> serial = panelSerials(dome);
    std::vector<std::uint32_t> order(dome.panels.begin(), dome.panels.end());
    auto typeOf = [&](std::uint32_t f) { return static_cast<std::size_t>(cl.panelTypeOfFace[f]); };
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return cl.panels[typeOf(a)].area > cl.panels[typeOf(b)].area + 1e-12;
    });
    std::vector<Occupied> sheets;
    std::vector<std::set<std::size_t>> failed; // per sheet, the panel types that did not fit
    SheetLayout layout;
    layout.panels.resize(dome.panels.size());
    for (std::uint32_t f : order) {
        const PanelType& t = cl.panels[typeOf(f)];
        Polygon2 outline;
        for (const auto& c : t.outline) {
            outline.push_back({c[0], c[1]});
        }
        Placement pl;
        const std::size_t sheet =
            placeFirstFit(sheets, failed, typeOf(f), outline, o, "panel " + t.name, pl);
        PlacedPanel& p = layout.panels[serial[f] - 1];
        p.face = f;
        p.type = typeOf(f);
        p.serial = serial[f];
        p.sheet = sheet;
        p.outline = transformed(outline, pl.angle, pl.shift);
        p.cut = offsetConvex(p.outline, o.kerf / 2);
        sheets[p.sheet].add(o.gap > 0 ? offsetConvex(p.cut, o.gap / 2) : p.cut);
        layout.usedFraction += t.area;
    }
    layout.sheetCount = sheets.size();
    layout.usedFraction /=
        static_cast<double>(std::max<std::size_t>(1, sheets.size())) * o.width * o.height;
    return layout;
}

Vec2 PlacedPlate::place(Vec2 p) const {
    const Polygon2 one = transformed({inner ? Vec2{p.x, -p.y} : p}, angle, shift);
    return one.front();
}

PlateLayout layOutPlates(const std::vector<Polygon2>& outlines,
                         const std::vector<std::size_t>& counts,
                         const std::vector<std::string>& names, const SheetOptions& o) {
    checkSheetOptions(o);
    struct Copy {
        std::size_t plate, serial;
        bool inner;
    };
    std::vector<Copy> order;
    for (std::size_t i = 0; i < outlines.size(); ++i) {
        for (std::size_t k = 0; k < 2 * counts[i]; ++k) {
            order.push_back({i, k + 1, k >= counts[i]});
        }
    }
    std::stable_sort(order.begin(), order.end(), [&](const Copy& a, const Copy& b) {
        return area(outlines[a.plate]) > area(outlines[b.plate]) + 1e-12;
    });
    std::vector<Occupied> sheets;
    std::vector<std::set<std::size_t>> failed; // per sheet, the plates that did not fit
    PlateLayout layout;
    double used = 0;
    for (const Copy& c : order) {
        Polygon2 outline = outlines[c.plate];
        if (c.inner) { // mirrored, still counter-clockwise
            for (Vec2& v : outline) {
                v.y = -v.y;
            }
            std::reverse(outline.begin(), outline.end());
        }
        Placement pl;
        const std::size_t sheet =
            placeFirstFit(sheets, failed, c.plate, outline, o, "hub plate " + names[c.plate], pl);
        PlacedPlate p;
        p.plate = c.plate;
        p.serial = c.serial;
        p.inner = c.inner;
        p.sheet = sheet;
        p.angle = pl.angle;
        p.shift = pl.shift;
        p.outline = transformed(outline, pl.angle, pl.shift);
        p.cut = offsetConvex(p.outline, o.kerf / 2);
        sheets[p.sheet].add(o.gap > 0 ? offsetConvex(p.cut, o.gap / 2) : p.cut);
        used += area(outline);
        layout.plates.push_back(std::move(p));
    }
    layout.sheetCount = sheets.size();
    layout.usedFraction =
        used / (static_cast<double>(std::max<std::size_t>(1, sheets.size())) * o.width * o.height);
    return layout;
}

} // namespace geodome
