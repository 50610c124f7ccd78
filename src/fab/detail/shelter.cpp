// Riser wall and raised-hub door. The riser puts a vertical strut under each base hub down
// to a level ground ring and a planar trapezoid panel in each bay; the mesh is rebuilt as
// the kept cap, the bays and one (unkept) floor polygon, so that it is closed and every
// ring stays ordered. A bay's brace crosses its panel (Adjacency's diagonals). The door is
// the perturbed-vertex method: one hub over the base rises along its meridian, on the
// sphere, and the panel between it and the base (with the bay below it) is left open.
#include "shelter.hpp"

#include "core/error.hpp"
#include "core/measure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>

namespace geodome::detail {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// A length to suggest in a message, rounded up to a step one can measure (1 cm, or 1/2 in),
// so that asking for what the message says is enough.
double roundUpForMessage(double value, Unit units) {
    const double mm = units == Unit::Inch || units == Unit::Foot ? 12.7 : 10.0;
    const double step = mm / millimetresPer(units);
    return std::ceil(value / step - 1e-9) * step;
}

double circularGap(double a, double b) {
    const double g = std::abs(a - b);
    return std::min(g, 360.0 - g);
}

std::uint32_t edgeJoining(const Adjacency& adj, std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t i = adj.ringStart[a]; i < adj.ringStart[a + 1]; ++i) {
        if (adj.ringVertices[i] == b) {
            return adj.ringEdges[i];
        }
    }
    return kNone;
}

// The base hubs in increasing azimuth, each joined to the next by a base strut.
std::vector<std::uint32_t> baseRing(const Dome& d) {
    std::vector<std::uint32_t> ring;
    for (std::uint32_t v : d.hubs) {
        if (d.baseHub[v]) {
            ring.push_back(v);
        }
    }
    std::vector<double> az(d.sphere.vertexCount(), 0);
    for (std::uint32_t v : ring) {
        az[v] = azimuthDegrees(d.sphere.positions[v]);
    }
    std::sort(ring.begin(), ring.end(), [&](std::uint32_t a, std::uint32_t b) {
        return az[a] != az[b] ? az[a] < az[b] : a < b;
    });
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const std::uint32_t e = edgeJoining(d.adjacency, ring[i], ring[(i + 1) % ring.size()]);
        if (e == kNone || !d.strutKept[e] || d.panelsOn(e) != 1) {
            throw Error(ErrorCode::InvalidInput,
                        "this cut's base doubles back on itself, so it has no ring of ground hubs "
                        "in azimuth order for a riser, a door or an anchor plan; try another "
                        "--cut or --up");
        }
    }
    return ring;
}

// Whether every edge of the kept faces around v is convex: the far corners of the face
// across it lie on or below the plane of each face.
bool convexAround(const Polyhedron& p, const Adjacency& adj, const std::vector<std::uint8_t>& kept,
                  std::uint32_t v, double tol) {
    for (std::uint32_t g : adj.ringOfFaces(v)) {
        if (!kept[g]) {
            continue;
        }
        const Vec3 n = faceNormal(p, g);
        const auto c = p.face(g);
        for (std::size_t i = 0; i < c.size(); ++i) {
            const std::uint32_t a = c[i], b = c[(i + 1) % c.size()];
            const std::uint32_t e = edgeJoining(adj, a, b);
            const std::uint32_t h =
                adj.edgeFaces[e][0] == g ? adj.edgeFaces[e][1] : adj.edgeFaces[e][0];
            if (!kept[h]) {
                continue;
            }
            for (std::uint32_t w : p.face(h)) {
                if (w != a && w != b && dot(n, p.positions[w] - p.positions[a]) > tol) {
                    return false;
                }
            }
        }
    }
    return true;
}

struct DoorChoice {
    std::uint32_t hub = 0, panel = 0, threshold = 0;
};

// Kept hubs off the base that share a panel with a base strut; the highest (the smallest
// azimuth of ties, or the nearest to --door-azimuth); its panel over a base strut (of two,
// the one whose strut's midpoint is nearest the hub in azimuth).
DoorChoice chooseDoor(const Dome& d, const DomeOptions& o) {
    const Polyhedron& s = d.sphere;
    const double tol = 1e-9 * s.radius;
    std::vector<DoorChoice> cands;
    for (std::uint32_t e : d.struts) {
        if (d.panelsOn(e) != 1) {
            continue;
        }
        const auto [a, b] = d.adjacency.edgeVertices[e];
        const auto faces = d.adjacency.edgeFaces[e];
        const std::uint32_t f = d.panelKept[faces[0]] ? faces[0] : faces[1];
        for (std::uint32_t w : s.face(f)) {
            if (w != a && w != b && d.hubKept[w] && !d.baseHub[w]) {
                cands.push_back({w, f, e});
            }
        }
    }
    if (cands.empty()) {
        throw Error(ErrorCode::InvalidInput,
                    "--door: this dome has no hub above its base to raise into a door");
    }
    double top = -INFINITY;
    for (const DoorChoice& c : cands) {
        top = std::max(top, s.positions[c.hub].z);
    }
    const double want = o.doorAzimuth.value_or(0.0);
    std::optional<DoorChoice> best;
    double bestKey = INFINITY;
    for (const DoorChoice& c : cands) {
        const double az = azimuthDegrees(s.positions[c.hub]);
        const double key = o.doorAzimuth ? circularGap(az, want) : az;
        if (s.positions[c.hub].z >= top - tol && key < bestKey - 1e-9) {
            bestKey = key;
            best = c;
        }
    }
    const double hubAz = azimuthDegrees(s.positions[best->hub]);
    double bestGap = INFINITY;
    for (const DoorChoice& c : cands) {
        if (c.hub != best->hub) {
            continue;
        }
        const auto [a, b] = d.adjacency.edgeVertices[c.threshold];
        const double gap = circularGap(azimuthDegrees(s.positions[a] + s.positions[b]), hubAz);
        if (gap < bestGap - 1e-9) {
            bestGap = gap;
            best = c;
        }
    }
    return *best;
}

// Moves the door hub up its meridian, on its sphere, to groundZ + height; fills the report.
void raiseDoorHub(Dome& d, const DoorChoice& c, double groundZ, double height, const DomeOptions& o,
                  DoorReport& report) {
    Polyhedron& s = d.sphere;
    const double tol = 1e-9 * s.radius;
    const Vec3 q0 = s.positions[c.hub];
    const double rho0 = std::hypot(q0.x, q0.y);
    // Its meridian: the circle through it about the centre, or on a spheroid (issue 27) the
    // ellipse rho^2 + (z / k)^2 = radius^2 through it, which reaches up to z = k radius.
    const double k = s.stretch;
    const double radius = k == 1.0 ? norm(q0) : std::hypot(rho0, q0.z / k);
    auto place = [&](double z) {
        const double rho = k == 1.0 ? std::sqrt(std::max(0.0, radius * radius - z * z))
                                    : std::sqrt(std::max(0.0, radius * radius - z * z / (k * k)));
        s.positions[c.hub] = {q0.x / rho0 * rho, q0.y / rho0 * rho, z};
    };
    std::vector<std::uint8_t> kept = d.panelKept;
    kept[c.panel] = 0;
    auto convexAt = [&](double z) {
        place(z);
        return convexAround(s, d.adjacency, kept, c.hub, tol);
    };
    // The highest the hub goes before an edge around it folds: scan up, then bisect.
    const double top = k * radius * (1 - 1e-9);
    double good = q0.z, zmax = top;
    constexpr int kSteps = 512;
    for (int i = 1; i <= kSteps; ++i) {
        const double z = q0.z + (top - q0.z) * i / kSteps;
        if (!convexAt(z)) {
            double bad = z;
            for (int j = 0; j < 60; ++j) {
                const double mid = (good + bad) / 2;
                (convexAt(mid) ? good : bad) = mid;
            }
            zmax = good;
            break;
        }
        good = z;
    }
    const double target = groundZ + height;
    report.raisedFrom = q0.z - groundZ;
    report.maxHeight = zmax - groundZ;
    report.azimuth = azimuthDegrees(q0);
    report.height = height;
    if (target <= q0.z + tol) {
        place(q0.z);
        throw Error(ErrorCode::InvalidInput,
                    "--door " + formatLength(height, o.units) +
                        " is not above where the door hub already stands, " +
                        formatLength(report.raisedFrom, o.units) + " above the ground");
    }
    if (target > zmax) {
        place(q0.z);
        throw Error(ErrorCode::InvalidInput,
                    "--door " + formatLength(height, o.units) +
                        " would fold a panel at the door hub: this dome allows a door up to " +
                        formatLength(report.maxHeight, o.units) + "; for this door " +
                        (o.riser ? "raise --riser to " : "add --riser ") +
                        formatLength(roundUpForMessage(
                                         o.riser.value_or(0) + height - report.maxHeight, o.units),
                                     o.units) +
                        ", or use a larger --radius or a taller --cut");
    }
    place(target);
}

// The clear opening of a door (DoorReport): the polygon between the strut centres, put in the
// vertical plane through the threshold (u along it from the left ground hub, z above the
// ground), sliced every 1/2000 of its height. A rectangle standing on the ground of height h
// has the width that every slice up to h shares; the largest by area is the clear opening.
// The polygon's extent along u at height z (it is convex: a panel and the bay under it).
std::array<double, 2> openingSlice(const std::vector<std::array<double, 2>>& poly, double z) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        if ((a[1] - z) * (b[1] - z) > 0 || a[1] == b[1]) {
            if (a[1] == z) {
                lo = std::min(lo, a[0]);
                hi = std::max(hi, a[0]);
            }
            continue;
        }
        const double u = a[0] + (b[0] - a[0]) * (z - a[1]) / (b[1] - a[1]);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
    }
    return {lo, hi};
}

constexpr int kOpeningSteps = 2000;

// The opening's lowest and highest points above the ground.
std::array<double, 2> openingSpan(const std::vector<std::array<double, 2>>& poly) {
    double bottom = INFINITY, top = -INFINITY; // the threshold may stand above an uneven base
    for (const auto& p : poly) {
        bottom = std::min(bottom, p[1]);
        top = std::max(top, p[1]);
    }
    return {bottom, top};
}

void clearOpening(const std::vector<Vec3>& corners, double groundZ, Unit units, DoorReport& r) {
    const Vec3 origin = corners[0];
    Vec3 along = corners[1] - corners[0];
    along.z = 0;
    along = along / norm(along);
    r.opening.clear();
    for (const Vec3& c : corners) {
        r.opening.push_back({dot(c - origin, along), c.z - groundZ});
    }
    const auto [bottom, top] = openingSpan(r.opening);
    double left = -INFINITY, right = INFINITY, best = 0;
    for (int i = 0; i <= kOpeningSteps; ++i) {
        const double z = bottom + (top - bottom) * i / kOpeningSteps;
        const auto s = openingSlice(r.opening, z);
        left = std::max(left, s[0]);
        right = std::min(right, s[1]);
        if (right > left && z * (right - left) > best) {
            best = z * (right - left);
            r.clearWidth = right - left;
            r.clearHeight = z;
        }
    }
    for (std::size_t k = 0; k < kDoorCheckHeights.size(); ++k) {
        const double z = kDoorCheckHeights[k] * 1000.0 / millimetresPer(units);
        const auto s = openingSlice(r.opening, z);
        r.widthAt[k] = z <= top && s[1] > s[0] ? s[1] - s[0] : 0;
    }
}

// Struts where a kept panel is, hubs where a kept strut is, base where a strut has one.
void keepByPanels(Dome& d) {
    const Adjacency& adj = d.adjacency;
    const std::size_t nv = d.sphere.vertexCount(), ne = adj.edgeVertices.size();
    d.strutKept.assign(ne, 0);
    d.hubKept.assign(nv, 0);
    d.baseHub.assign(nv, 0);
    d.hubs.clear();
    d.struts.clear();
    d.panels.clear();
    for (std::uint32_t e = 0; e < ne; ++e) {
        if (d.panelsOn(e) >= 1) {
            d.strutKept[e] = 1;
            d.struts.push_back(e);
            for (std::uint32_t v : adj.edgeVertices[e]) {
                d.hubKept[v] = 1;
                if (d.panelsOn(e) == 1) {
                    d.baseHub[v] = 1;
                }
            }
        }
    }
    for (std::uint32_t v = 0; v < nv; ++v) {
        if (d.hubKept[v]) {
            d.hubs.push_back(v);
        }
    }
    for (std::uint32_t f = 0; f < d.panelKept.size(); ++f) {
        if (d.panelKept[f]) {
            d.panels.push_back(f);
        }
    }
}

} // namespace

void checkShelterOptions(const Polyhedron& p, const DomeOptions& o) {
    auto positive = [&](const std::optional<double>& h, const char* what) {
        if (h && !(*h > 0 && std::isfinite(*h))) {
            throw Error(ErrorCode::InvalidInput, std::string(what) + " must be a height > 0: got " +
                                                     formatLength(*h, o.units));
        }
    };
    positive(o.riser, "--riser");
    positive(o.door, "--door");
    if (o.riser && !o.cut) {
        throw Error(ErrorCode::InvalidInput,
                    "--riser needs a --cut: a riser wall stands under the base of a dome (add "
                    "--cut 1/2, or 5/8 for a taller dome)");
    }
    if (o.door && !o.cut) {
        throw Error(ErrorCode::InvalidInput,
                    "--door needs a --cut: a door opens from the base of a dome (add --cut 5/8, "
                    "or --cut 1/2 with a --riser)");
    }
    if (o.door && p.kind == PolyhedronKind::Goldberg) {
        throw Error(ErrorCode::InvalidInput, "--door raises a hub, which would bend GP panels out "
                                             "of flat; it is for GD domes");
    }
    if (o.doorAzimuth && !o.door && !o.doorClear) {
        throw Error(ErrorCode::InvalidInput, "--door-azimuth needs a --door");
    }
    if (o.doorAzimuth && !std::isfinite(*o.doorAzimuth)) {
        throw Error(ErrorCode::InvalidInput, "--door-azimuth must be an angle in degrees");
    }
}

void finishShelterForClearDoor(Dome& d, const DomeOptions& o);

// Where the walk-in parts stand, per base hub: its hub on the ground and the dome's base
// hub above it (the same without a riser), and the door's hub and panel, as numbered in
// the dome as built.
struct WalkInRing {
    std::vector<std::uint32_t> ground, domeBase;
    std::uint32_t doorHub = 0, doorPanel = 0;
};

// The riser wall under the base ring: the dome rebuilt as a polyhedron of its kept hubs and
// panels, a hub on the ground under each base hub, a bay between each two (the door's bay
// open), braced by --riser-bracing, and the floor.
void buildRiser(Dome& d, const DomeOptions& o, const std::vector<std::uint32_t>& ring,
                double groundZ, const std::optional<DoorChoice>& door, std::size_t doorBay,
                WalkInRing& w) {
    const std::size_t k = ring.size();
    std::vector<std::uint32_t>& ground = w.ground;
    std::vector<std::uint32_t>& domeBase = w.domeBase;
    std::uint32_t& doorHub = w.doorHub;
    std::uint32_t& doorPanel = w.doorPanel;
    const Polyhedron& s = d.sphere;
    Polyhedron q;
    q.kind = s.kind;
    q.m = s.m;
    q.n = s.n;
    q.radius = s.radius;
    q.dual = s.dual;
    q.method = s.method;
    q.base = s.base;
    q.stretch = s.stretch;
    std::vector<std::uint32_t> newId(s.vertexCount(), kNone);
    for (std::uint32_t v : d.hubs) {
        newId[v] = static_cast<std::uint32_t>(q.positions.size());
        q.positions.push_back(s.positions[v]);
    }
    const auto firstGround = static_cast<std::uint32_t>(q.positions.size());
    for (std::size_t i = 0; i < k; ++i) {
        const Vec3 b = s.positions[ring[i]];
        q.positions.push_back({b.x, b.y, groundZ});
        ground[i] = firstGround + static_cast<std::uint32_t>(i);
        domeBase[i] = newId[ring[i]];
    }
    std::vector<std::uint8_t> kept;
    auto addFace = [&](std::initializer_list<std::uint32_t> corners, bool keep) {
        q.faceVertices.insert(q.faceVertices.end(), corners);
        q.faceStart.push_back(static_cast<std::uint32_t>(q.faceVertices.size()));
        kept.push_back(keep ? 1 : 0);
        return static_cast<std::uint32_t>(kept.size() - 1);
    };
    for (std::uint32_t f : d.panels) {
        for (std::uint32_t v : s.face(f)) {
            q.faceVertices.push_back(newId[v]);
        }
        q.faceStart.push_back(static_cast<std::uint32_t>(q.faceVertices.size()));
        kept.push_back(!door || f != door->panel);
        if (door && f == door->panel) {
            doorPanel = static_cast<std::uint32_t>(kept.size() - 1);
        }
    }
    // Bay i, counter-clockwise seen from outside: base hub i, down, along, up.
    std::vector<std::array<std::uint32_t, 3>> braces;
    for (std::size_t i = 0; i < k; ++i) {
        const std::size_t j = (i + 1) % k;
        const std::uint32_t bay =
            addFace({newId[ring[i]], ground[i], ground[j], newId[ring[j]]}, i != doorBay);
        if (o.riserBracing) {
            braces.push_back({bay, newId[ring[i]], ground[j]});
        }
    }
    q.faceVertices.insert(q.faceVertices.end(), ground.rbegin(), ground.rend()); // floor
    q.faceStart.push_back(static_cast<std::uint32_t>(q.faceVertices.size()));
    kept.push_back(0);

    d.adjacency = computeAdjacency(q);
    addDiagonals(d.adjacency, q, braces);
    if (door) {
        doorHub = newId[door->hub];
    }
    d.sphere = std::move(q);
    d.panelKept = std::move(kept);
    d.wallFoot.assign(d.sphere.vertexCount(), 0);
    for (std::uint32_t g : ground) {
        d.wallFoot[g] = 1;
    }
    RiserReport rr;
    rr.height = *o.riser;
    rr.groundHeight = groundZ;
    rr.bays = k;
    rr.braced = o.riserBracing;
    rr.verticalMin = INFINITY;
    rr.verticalMax = -INFINITY;
    for (std::size_t i = 0; i < k; ++i) {
        const double h = d.sphere.positions[newId[ring[i]]].z - groundZ;
        rr.verticalMin = std::min(rr.verticalMin, h);
        rr.verticalMax = std::max(rr.verticalMax, h);
    }
    d.riser = rr;
}

// The door's parts marked (its hub, the struts and panels at it, the ground hubs beside its
// opening) and its opening measured.
void markDoor(Dome& d, const DomeOptions& o, double groundZ, std::size_t doorBay,
              const WalkInRing& w) {
    const std::size_t k = w.ground.size();
    const std::vector<std::uint32_t>& ground = w.ground;
    const std::vector<std::uint32_t>& domeBase = w.domeBase;
    const std::uint32_t doorHub = w.doorHub, doorPanel = w.doorPanel;
    const Adjacency& adj = d.adjacency;
    d.doorHub.assign(d.sphere.vertexCount(), 0);
    d.doorStrut.assign(adj.edgeVertices.size(), 0);
    d.doorPanel.assign(d.sphere.faceCount(), 0);
    d.doorHub[doorHub] = 1;
    for (std::uint32_t i = adj.ringStart[doorHub]; i < adj.ringStart[doorHub + 1]; ++i) {
        d.doorHub[adj.ringVertices[i]] = d.hubKept[adj.ringVertices[i]];
        d.doorStrut[adj.ringEdges[i]] = d.strutKept[adj.ringEdges[i]];
        d.doorPanel[adj.ringFaces[i]] = d.panelKept[adj.ringFaces[i]];
    }
    DoorReport& r = *d.door;
    r.hub = doorHub;
    r.panel = doorPanel;
    r.left = ground[doorBay];
    r.right = ground[(doorBay + 1) % k];
    d.doorHub[r.left] = d.doorHub[r.right] = 1; // they lose a strut (and a panel)
    r.width = norm(d.sphere.positions[r.right] - d.sphere.positions[r.left]);
    // The opening's outline, counter-clockwise seen from outside: the ground hubs, up
    // the riser's verticals (if any) to the base hubs, and the raised hub.
    const auto& at = d.sphere.positions;
    std::vector<Vec3> corners{at[r.left], at[r.right]};
    const std::uint32_t baseLeft = domeBase[doorBay], baseRight = domeBase[(doorBay + 1) % k];
    if (o.riser) {
        corners.push_back(at[baseRight]);
    }
    corners.push_back(at[doorHub]);
    if (o.riser) {
        corners.push_back(at[baseLeft]);
    }
    clearOpening(corners, groundZ, o.units, r);
}

void finishShelter(Dome& d, const DomeOptions& o) {
    if (o.doorClear) {
        finishShelterForClearDoor(d, o);
        return;
    }
    if (!d.cut || d.cut->baseHubs == 0) {
        if (o.riser || o.door) {
            throw Error(ErrorCode::InvalidInput,
                        "the nearest clean cut keeps the whole sphere: there is no base for a "
                        "riser or a door; ask for a smaller --cut");
        }
        return;
    }
    const std::vector<std::uint32_t> ring = baseRing(d);
    d.groundHubs = ring;
    if (!o.riser && !o.door) {
        return;
    }
    const double groundZ = d.cut->baseHeight - o.riser.value_or(0.0);
    const std::size_t k = ring.size();

    std::optional<DoorChoice> door;
    std::size_t doorBay = kNone; // bay i lies under ring[i] .. ring[i + 1]
    if (o.door) {
        door = chooseDoor(d, o);
        d.door = DoorReport{};
        raiseDoorHub(d, *door, groundZ, *o.door, o, *d.door);
        const auto ends = d.adjacency.edgeVertices[door->threshold];
        for (std::size_t i = 0; i < k; ++i) {
            const std::uint32_t a = ring[i], b = ring[(i + 1) % k];
            if ((a == ends[0] && b == ends[1]) || (a == ends[1] && b == ends[0])) {
                doorBay = i;
            }
        }
    }

    WalkInRing w{ring, ring, door ? door->hub : 0, door ? door->panel : 0};
    if (o.riser) {
        buildRiser(d, o, ring, groundZ, door, doorBay, w);
    } else if (door) {
        d.panelKept[door->panel] = 0;
    }
    keepByPanels(d);
    d.groundHubs = w.ground;
    // Base hubs are the dome's base ring (issue 22): on the ground, or on top of the riser;
    // not the edges of the door's opening, nor the raised door hub, which is a door hub.
    std::fill(d.baseHub.begin(), d.baseHub.end(), 0);
    for (std::uint32_t v : w.domeBase) {
        d.baseHub[v] = d.hubKept[v];
    }

    if (door) {
        markDoor(d, o, groundZ, doorBay, w);
    }
}

// --door-clear WxH: the lowest door hub height whose opening holds the rectangle. The hub's
// range comes from a first try (raiseDoorHub reports it before refusing a height), and the
// opening only widens as the hub rises, so the height is bisected.
void finishShelterForClearDoor(Dome& d, const DomeOptions& o) {
    const double w = (*o.doorClear)[0], h = (*o.doorClear)[1];
    if (o.door) {
        throw Error(
            ErrorCode::InvalidInput,
            "give --door (the door hub's height) or --door-clear (the opening's), not both");
    }
    DomeOptions q = o;
    q.doorClear.reset();
    const Dome base = d;
    auto attempt = [&](double height, Dome& out) {
        out = base;
        q.door = height;
        try {
            finishShelter(out, q);
            return true;
        } catch (const Error&) {
            return false;
        }
    };
    Dome probe;
    attempt(0, probe); // refused, having reported the hub's range
    if (!probe.door) {
        d = base;
        q.door = 1;
        finishShelter(d, q); // no door here at all: the refusal --door gets
        throw Error(ErrorCode::InvalidInput, "this dome has no door for --door-clear");
    }
    const double from = probe.door->raisedFrom, to = probe.door->maxHeight;
    Dome t;
    const auto holds = [&](double height) {
        return attempt(height, t) && clearWidthAt(*t.door, h) >= w;
    };
    if (!holds(to)) {
        // The lowest riser, in hundredths of the radius up to the radius, whose highest door
        // holds the rectangle: what to ask for instead.
        std::optional<double> riser;
        {
            DomeOptions r = q;
            const double step = base.sphere.radius / 100;
            for (int k = static_cast<int>(std::floor(o.riser.value_or(0) / step)) + 1;
                 k <= 100 && !riser; ++k) {
                r.riser = k * step;
                Dome p = base, c = base;
                r.door = 0;
                try {
                    finishShelter(p, r);
                } catch (const Error&) {
                }
                if (!p.door) {
                    continue;
                }
                r.door = p.door->maxHeight;
                try {
                    finishShelter(c, r);
                } catch (const Error&) {
                    continue;
                }
                if (clearWidthAt(*c.door, h) >= w) {
                    riser = k * step;
                }
            }
        }
        attempt(to, t);
        const std::string room =
            riser ? "; --riser " + formatLength(*riser, o.units) +
                        " makes room (its height is the opening's upright sides), as does a "
                        "higher frequency or a larger --radius"
                  : "; no --riser up to the radius makes room: a higher frequency or a larger "
                    "--radius might";
        throw Error(ErrorCode::InvalidInput,
                    "--door-clear " + formatLength(w, o.units) + " x " + formatLength(h, o.units) +
                        " does not fit: at its highest (" + formatLength(to, o.units) +
                        ") the door hub leaves an opening that holds " +
                        formatLength(t.door ? clearWidthAt(*t.door, h) : 0, o.units) +
                        " wide at that height, and at best " +
                        formatLength(t.door ? t.door->clearWidth : 0, o.units) + " x " +
                        formatLength(t.door ? t.door->clearHeight : 0, o.units) + room);
    }
    double lo = from, hi = to;
    for (int i = 0; i < 50; ++i) {
        const double mid = (lo + hi) / 2;
        (holds(mid) ? hi : lo) = mid;
    }
    if (!attempt(hi, d)) {
        finishShelter(d, q); // its own refusal, as --door would give it
    }
}

} // namespace geodome::detail

namespace geodome {

double clearWidthAt(const DoorReport& door, double height) {
    const auto [bottom, top] = detail::openingSpan(door.opening);
    if (door.opening.empty() || height > top || height <= bottom) {
        return 0;
    }
    double left = -INFINITY, right = INFINITY;
    for (int i = 0; i <= detail::kOpeningSteps; ++i) {
        const auto s = detail::openingSlice(door.opening,
                                            bottom + (height - bottom) * i / detail::kOpeningSteps);
        left = std::max(left, s[0]);
        right = std::min(right, s[1]);
    }
    return std::max(0.0, right - left);
}

} // namespace geodome
