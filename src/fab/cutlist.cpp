// Struts, hubs and panels of a dome grouped into types, and a first-fit-decreasing
// cutting plan. Two parts are one type when every number that shapes them agrees: to
// 1e-9 of the radius for lengths, 1e-7 degrees for angles.
#include "cutlist.hpp"

#include "bolts.hpp"
#include "core/error.hpp"
#include "core/measure.hpp"
#include "detail/row_grouper.hpp"
#include "hubs/plate.hpp"

#include <algorithm>
#include <cmath>
#include <future>
#include <string>

namespace geodome {
namespace {

using detail::groupRows;
using detail::RowTable;

constexpr double kPi = 3.14159265358979323846;
constexpr double kAngleTol = 1e-7; // degrees
double degrees(double rad) {
    return rad * 180.0 / kPi;
}
double angleBetween(Vec3 a, Vec3 b) {
    return degrees(std::atan2(norm(cross(a, b)), dot(a, b)));
}

// A cyclic sequence of fixed-size tokens, rotated to start at token `start`, appended to out.
void appendRotated(const std::vector<double>& tokens, std::size_t tokenSize, std::size_t start,
                   std::vector<double>& out) {
    const std::size_t k = tokens.size() / tokenSize;
    for (std::size_t i = 0; i < k; ++i) {
        const auto at = static_cast<std::ptrdiff_t>(((start + i) % k) * tokenSize);
        out.insert(out.end(), tokens.begin() + at,
                   tokens.begin() + at + static_cast<std::ptrdiff_t>(tokenSize));
    }
}

// The rotation (start index) of a cyclic sequence of fixed-size tokens that is smallest,
// comparing element by element, equal within tol; the first of equals.
std::size_t smallestRotation(const std::vector<double>& tokens, std::size_t tokenSize, double tol) {
    const std::size_t n = tokens.size(), k = n / tokenSize;
    // -1, 0, 1 comparing the rotations starting at tokens s and t.
    auto compare = [&](std::size_t s, std::size_t t) {
        for (std::size_t i = 0; i < n; ++i) {
            const double a = tokens[(s * tokenSize + i) % n], b = tokens[(t * tokenSize + i) % n];
            if (a < b - tol) {
                return -1;
            }
            if (a > b + tol) {
                return 1;
            }
        }
        return 0;
    };
    std::size_t best = 0;
    for (std::size_t s = 1; s < k; ++s) {
        if (compare(s, best) < 0) {
            best = s;
        }
    }
    return best;
}

void checkOptions(const FabricationOptions& o) {
    auto nonNegative = [&o](double v, const char* what) {
        if (!std::isfinite(v) || v < 0) {
            throw Error(ErrorCode::InvalidInput, std::string(what) +
                                                     " must be a length >= 0: got " +
                                                     formatLength(v, o.units));
        }
    };
    nonNegative(o.hubOffset, "--hub-offset");
    for (const double h : o.hubOffsets) {
        nonNegative(h, "a hub's offset");
    }
    nonNegative(o.overlap, "--overlap");
    nonNegative(o.panelThickness, "--panel-thickness");
    nonNegative(o.kerf, "--saw-kerf");
    if (o.stock && (!std::isfinite(*o.stock) || *o.stock <= 0)) {
        throw Error(ErrorCode::InvalidInput,
                    "--stock must be a length > 0: got " + formatLength(*o.stock, o.units));
    }
}

// ---- struts ----------------------------------------------------------------------------

struct StrutEnds {
    double bendA, bendB; // at edgeVertices[0], [1]
};

StrutEnds strutEnds(const Dome& d, std::uint32_t a, std::uint32_t b) {
    const Vec3 u = normalized(d.sphere.positions[b] - d.sphere.positions[a]);
    return {degrees(std::asin(std::min(1.0, std::abs(dot(u, d.hubAxis(a)))))),
            degrees(std::asin(std::min(1.0, std::abs(dot(u, d.hubAxis(b))))))};
}

// Each face's outward unit normal, computed once: struts and panels ask for each many times.
std::vector<Vec3> faceNormals(const Polyhedron& p) {
    std::vector<Vec3> n(p.faceCount());
    for (std::size_t f = 0; f < p.faceCount(); ++f) {
        n[f] = faceNormal(p, f);
    }
    return n;
}

StrutRole strutRole(const Dome& d, std::uint32_t e) {
    if (d.isBrace(e)) {
        return StrutRole::Brace;
    }
    if (d.wallFoot.empty()) {
        return StrutRole::Dome;
    }
    const auto [a, b] = d.adjacency.edgeVertices[e];
    const int feet = d.wallFoot[a] + d.wallFoot[b];
    return feet == 2 ? StrutRole::Ground : feet == 1 ? StrutRole::Vertical : StrutRole::Dome;
}

// The angle between the normals of the panels on each edge (degrees), where two kept panels
// meet there; NaN elsewhere. The struts' dihedral angles and the panels' bevels both come
// from it, each computed once.
std::vector<double> foldAngles(const Dome& d, const std::vector<Vec3>& normal) {
    const Adjacency& adj = d.adjacency;
    std::vector<double> fold(adj.edgeFaces.size(), NAN);
    for (std::size_t e = 0; e < fold.size(); ++e) {
        if (d.panelsOn(static_cast<std::uint32_t>(e)) == 2) {
            fold[e] = angleBetween(normal[adj.edgeFaces[e][0]], normal[adj.edgeFaces[e][1]]);
        }
    }
    return fold;
}

double hubOffsetAt(const FabricationOptions& o, std::uint32_t v) {
    return o.hubOffsets.empty() ? o.hubOffset : o.hubOffsets[v];
}

// A strut the door changed, or one that meets a hub it changed: the door's hubs have angles
// of their own, which must not set where the dome's other struts end.
bool meetsDoor(const Dome& d, std::uint32_t e) {
    const auto [a, b] = d.adjacency.edgeVertices[e];
    return d.doorChanged(d.doorStrut, e) || d.doorChanged(d.doorHub, a) ||
           d.doorChanged(d.doorHub, b);
}

// How many ends of a dome strut meet the top of a riser wall, whose braces make tight
// corners there: 0, 1 (a strut up from it) or 2 (along it).
int riserEnds(const Dome& d, std::uint32_t e) {
    const auto [a, b] = d.adjacency.edgeVertices[e];
    if (d.wallFoot.empty() || strutRole(d, e) != StrutRole::Dome) {
        return 0;
    }
    return (d.baseHub[a] != 0 ? 1 : 0) + (d.baseHub[b] != 0 ? 1 : 0);
}

// Where a strut ends along itself, from the hub centre, at a hub where it bends by `bend`.
double endOffset(const FabricationOptions& o, std::uint32_t v, double bend) {
    const double end = hubOffsetAt(o, v);
    if (o.plateReach.empty()) {
        return end;
    }
    const double c = std::cos(bend * kPi / 180);
    return o.flatPlates->timber ? end / c : end - o.plateReach[v] * (1 - c);
}

// The strut's chord and the bends at its two ends, smaller first.
struct StrutChord {
    double length, bendMin, bendMax;
};

StrutChord strutChord(const Dome& d, std::uint32_t e) {
    const auto [a, b] = d.adjacency.edgeVertices[e];
    const StrutEnds s = strutEnds(d, a, b);
    return {norm(d.sphere.positions[b] - d.sphere.positions[a]), std::min(s.bendA, s.bendB),
            std::max(s.bendA, s.bendB)};
}

// A type's order: by role, then by cut length (A the shortest); door and riser struts after
// others of their length.
bool typeBefore(const StrutType& a, const StrutType& b) {
    if (a.role != b.role) {
        return a.role < b.role;
    }
    if (a.cutLength != b.cutLength) {
        return a.cutLength < b.cutLength;
    }
    if (a.door != b.door) {
        return !a.door;
    }
    if (a.atDoor != b.atDoor) {
        return !a.atDoor;
    }
    if (a.atRiser != b.atRiser) {
        return !a.atRiser;
    }
    return a.edges.front() < b.edges.front();
}

void mergeStrutTypes(CutList& out, double within);

void typeStruts(const Dome& d, const std::vector<double>& fold, CutList& out) {
    const Adjacency& adj = d.adjacency;
    const FabricationOptions& o = out.options;
    const std::vector<std::uint32_t> group = strutClasses(d);
    const std::size_t types =
        d.struts.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
    std::vector<StrutType> found(types);
    // Where each strut's own two hubs would let it end, at edgeVertices[0] and [1].
    std::vector<std::array<double, 2>> own(d.struts.size());
    for (std::size_t i = 0; i < d.struts.size(); ++i) {
        const std::uint32_t e = d.struts[i];
        StrutType& t = found[group[i]];
        const auto [a, b] = adj.edgeVertices[e];
        const StrutEnds ends = strutEnds(d, a, b);
        own[i] = {endOffset(o, a, ends.bendA), endOffset(o, b, ends.bendB)};
        // One cut length a class: its nearer ends where the furthest-out of them needs, and
        // its further ends likewise.
        const double nearer = std::min(own[i][0], own[i][1]);
        const double further = std::max(own[i][0], own[i][1]);
        if (t.edges.empty()) {
            const StrutChord k = strutChord(d, e);
            t.length = k.length;
            t.bend = {k.bendMin, k.bendMax};
            t.axial = {90.0 - k.bendMin, 90.0 - k.bendMax};
            t.door = d.doorChanged(d.doorStrut, e);
            t.atDoor = !t.door && meetsDoor(d, e);
            t.atRiser = riserEnds(d, e) > 0;
            t.role = strutRole(d, e);
            t.hubOffsets = {nearer, further};
        }
        t.hubOffsets = {std::max(t.hubOffsets[0], nearer), std::max(t.hubOffsets[1], further)};
        t.edges.push_back(e);
        if (!std::isnan(fold[e]) && !d.isBrace(e)) {
            const double dihedral = 180.0 - fold[e];
            t.dihedralMin = std::min(t.dihedralMin.value_or(dihedral), dihedral);
            t.dihedralMax = std::max(t.dihedralMax.value_or(dihedral), dihedral);
        }
    }
    for (StrutType& t : found) {
        t.cutLength = t.length - t.hubOffsets[0] - t.hubOffsets[1] + 2 * o.overlap;
    }
    std::vector<std::size_t> order(types);
    for (std::size_t i = 0; i < types; ++i) {
        order[i] = i;
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t x, std::size_t y) { return typeBefore(found[x], found[y]); });
    std::vector<std::int32_t> rank(types);
    out.struts.clear();
    for (std::size_t i = 0; i < types; ++i) {
        rank[order[i]] = static_cast<std::int32_t>(i);
        out.struts.push_back(std::move(found[order[i]]));
    }
    out.strutTypeOfEdge.assign(adj.edgeVertices.size(), -1);
    out.strutEnds.assign(adj.edgeVertices.size(), {0.0, 0.0});
    const double tie = 1e-9 * d.sphere.radius;
    for (std::size_t i = 0; i < d.struts.size(); ++i) {
        const std::uint32_t e = d.struts[i];
        out.strutTypeOfEdge[e] = rank[group[i]];
        // The end at the hub that needs more takes the type's further end; where both need
        // alike, either could, and each takes half the two.
        const auto& h = out.struts[static_cast<std::size_t>(rank[group[i]])].hubOffsets;
        const double mid = (h[0] + h[1]) / 2;
        out.strutEnds[e] = std::abs(own[i][0] - own[i][1]) <= tie ? std::array{mid, mid}
                           : own[i][0] < own[i][1]                ? std::array{h[0], h[1]}
                                                                  : std::array{h[1], h[0]};
    }
    for (std::size_t i = 0; i < types; ++i) {
        StrutType& t = out.struts[i];
        t.name = strutLetter(i);
        t.count = t.edges.size();
        t.chordFactor = t.length / d.sphere.radius;
        if (!(t.cutLength > 0)) {
            const std::string ends =
                o.hubOffsets.empty() ? "--hub-offset " + formatLength(o.hubOffset, o.units)
                                     : "hub offsets of " + formatLength(t.hubOffsets[0], o.units) +
                                           " and " + formatLength(t.hubOffsets[1], o.units);
            throw Error(ErrorCode::InvalidInput, ends + " leave strut " + t.name + " (" +
                                                     formatLength(t.length, o.units) +
                                                     " hub to hub) with no length");
        }
        if (o.flatPlateEnd) {
            if (o.flatPlateEnd->flatLength > t.cutLength / 2) {
                throw Error(ErrorCode::InvalidInput,
                            "strut " + t.name + " (cut to " + formatLength(t.cutLength, o.units) +
                                ") is too short for flat plates at both ends, which hold " +
                                formatLength(o.flatPlateEnd->flatLength, o.units) +
                                " of each end; use a larger --radius or a smaller --bolt-hole");
            }
            t.plateEnd = o.flatPlateEnd;
        } else if (o.boltCircle > 0) {
            t.plateEnd = plateEnd(t, o); // plate hubs have one offset: both ends alike
        }
        if (t.plateEnd) {
            // Along the strut before its ends are bent, which bending does not change.
            t.plateEnd->holeToHole = t.cutLength - 2 * t.plateEnd->holeFromEnd;
        }
        if (o.flatPlates && o.flatPlates->timber) {
            const double lean = o.flatPlates->depth / 2 *
                                (std::tan(t.bend[0] * kPi / 180) + std::tan(t.bend[1] * kPi / 180));
            t.saw = SawCuts{t.bend, t.cutLength + lean, t.cutLength - lean};
        }
    }
    if (o.mergeWithin > 0) {
        mergeStrutTypes(out, o.mergeWithin);
    }
}

// --merge-within: within a role (and the door's, the riser's), each run of types whose cut
// lengths lie within `within` of its shortest is cut to the shortest; the others' struts end
// further out by half the difference at each end, where their sockets reach (typeHubs).
void mergeStrutTypes(CutList& out, double within) {
    std::vector<StrutType> kept;
    std::vector<std::int32_t> into(out.struts.size(), -1);
    auto sameKind = [](const StrutType& a, const StrutType& b) {
        return a.role == b.role && a.door == b.door && a.atDoor == b.atDoor &&
               a.atRiser == b.atRiser;
    };
    for (std::size_t i = 0; i < out.struts.size(); ++i) {
        const StrutType& t = out.struts[i];
        if (into[i] >= 0) {
            continue;
        }
        into[i] = static_cast<std::int32_t>(kept.size());
        StrutType base = t;
        for (std::size_t j = i + 1; j < out.struts.size(); ++j) {
            const StrutType& m = out.struts[j];
            if (into[j] >= 0 || !sameKind(t, m) || !(m.cutLength - t.cutLength < within)) {
                continue;
            }
            into[j] = into[i];
            const double moved = (m.cutLength - t.cutLength) / 2;
            base.merged.push_back({m.length,
                                   m.count,
                                   m.cutLength,
                                   moved,
                                   {m.hubOffsets[0] + moved, m.hubOffsets[1] + moved},
                                   m.bend});
            base.count += m.count;
            for (std::uint32_t e : m.edges) {
                out.strutEnds[e] = {out.strutEnds[e][0] + moved, out.strutEnds[e][1] + moved};
                base.edges.push_back(e);
            }
            if (m.dihedralMin) {
                base.dihedralMin =
                    std::min(base.dihedralMin.value_or(*m.dihedralMin), *m.dihedralMin);
                base.dihedralMax =
                    std::max(base.dihedralMax.value_or(*m.dihedralMax), *m.dihedralMax);
            }
        }
        kept.push_back(std::move(base));
    }
    // The kept types are still in order (each keeps its own cut length): letter them again.
    for (std::size_t i = 0; i < kept.size(); ++i) {
        kept[i].name = strutLetter(i);
        std::sort(kept[i].edges.begin(), kept[i].edges.end());
    }
    for (std::int32_t& t : out.strutTypeOfEdge) {
        if (t >= 0) {
            t = into[static_cast<std::size_t>(t)];
        }
    }
    out.struts = std::move(kept);
}

// Where strut e ends along itself at its hub v (CutList::strutEnds).
double endAlong(const CutList& cl, const Adjacency& adj, std::uint32_t e, std::uint32_t v) {
    return cl.strutEnds[e][adj.edgeVertices[e][0] == v ? 0 : 1];
}

// Where strut e ends at its hub v, as HubType::hubOffset measures it: along the strut, or
// for flat plates in their plane (endOffset solved for the plates' end radius).
double strutEndAt(const CutList& cl, std::uint32_t v, std::uint32_t e, const Adjacency& adj,
                  double elevation) {
    const FabricationOptions& o = cl.options;
    const double along = endAlong(cl, adj, e, v);
    if (o.plateReach.empty()) {
        return along;
    }
    const double c = std::cos(elevation * kPi / 180);
    const double reach = o.plateReach[v] - hubOffsetAt(o, v); // the plates' edge past the end
    return o.flatPlates->timber ? along * c : (along + reach * (1 - c)) / c;
}

// ---- hubs ------------------------------------------------------------------------------

struct HubShape {
    std::vector<std::uint32_t> ringIndex; // the kept struts, in fan or ring order
    bool base = false;
};

// The kept struts around v, counter-clockwise from outside; for a base hub, the fan from
// the base strut that follows the open sector. Fills h (reused from hub to hub).
void hubShape(const Dome& d, std::uint32_t v, HubShape& h) {
    const Adjacency& adj = d.adjacency;
    const std::uint32_t begin = adj.ringStart[v];
    const auto k = static_cast<std::uint32_t>(adj.valence(v));
    h.ringIndex.clear();
    h.base = d.baseHub[v] != 0;
    std::uint32_t start = 0;
    if (h.base) {
        for (std::uint32_t i = 0; i < k; ++i) {
            const std::uint32_t before = adj.ringFaces[begin + (i + k - 1) % k];
            if (!d.panelKept[before] && d.strutKept[adj.ringEdges[begin + i]]) {
                start = i;
                break;
            }
        }
    }
    for (std::uint32_t j = 0; j < k; ++j) {
        const std::uint32_t i = (start + j) % k;
        if (d.strutKept[adj.ringEdges[begin + i]]) {
            h.ringIndex.push_back(i);
        }
        if (h.base && j > 0 && !d.panelKept[adj.ringFaces[begin + i]] &&
            d.strutKept[adj.ringEdges[begin + i]]) {
            break; // the other base strut closes the fan
        }
    }
}

struct HubGeometry {
    std::vector<double> azimuth, elevation; // per kept strut in hubShape order
};

// Fills g (reused from hub to hub, to allocate once).
void hubGeometry(const Dome& d, std::uint32_t v, const std::vector<std::uint32_t>& ringIndex,
                 std::size_t first, HubGeometry& g) {
    const Polyhedron& p = d.sphere;
    const Adjacency& adj = d.adjacency;
    const Vec3 hub = p.positions[v];
    const Vec3 z = d.hubAxis(v);
    auto dir = [&](std::uint32_t i) {
        return normalized(p.positions[adj.ringVertices[adj.ringStart[v] + i]] - hub);
    };
    const Vec3 u0 = dir(ringIndex[first]);
    const Vec3 x = normalized(u0 - dot(u0, z) * z);
    const Vec3 y = cross(z, x);
    g.azimuth.clear();
    g.elevation.clear();
    for (std::size_t j = 0; j < ringIndex.size(); ++j) {
        const Vec3 u = dir(ringIndex[(first + j) % ringIndex.size()]);
        double az = j == 0 ? 0.0 : degrees(std::atan2(dot(u, y), dot(u, x)));
        if (az < 0) {
            az += 360.0;
        }
        g.azimuth.push_back(az);
        g.elevation.push_back(degrees(std::asin(std::clamp(-dot(u, z), -1.0, 1.0))));
    }
}

// A hub's row: (door, valence, base, then a token per strut: its type, elevation, the
// azimuth step to the next strut and where it ends), rotated to the smallest start for a full ring.
// Returns the start.
std::size_t hubRow(const Dome& d, const CutList& out, std::uint32_t v, const HubShape& h,
                   HubGeometry& g, std::vector<double>& tokens, std::vector<double>& row) {
    const std::size_t k = h.ringIndex.size();
    hubGeometry(d, v, h.ringIndex, 0, g);
    tokens.clear();
    for (std::size_t j = 0; j < k; ++j) {
        const double step =
            j + 1 < k ? g.azimuth[j + 1] - g.azimuth[j] : (h.base ? 0.0 : 360.0 - g.azimuth[j]);
        const std::uint32_t e = d.adjacency.ringEdge(v, h.ringIndex[j]);
        tokens.insert(tokens.end(), {static_cast<double>(out.strutTypeOfEdge[e]), g.elevation[j],
                                     step, endAlong(out, d.adjacency, e, v)});
    }
    const std::size_t first = h.base ? 0 : smallestRotation(tokens, 4, kAngleTol);
    row.insert(row.end(), {d.doorChanged(d.doorHub, v) ? 1.0 : 0.0, static_cast<double>(k),
                           h.base ? 1.0 : 0.0});
    appendRotated(tokens, 4, first, row);
    return first;
}

// A hub row's mirror image: the same struts in the opposite turn (hubRow's tokens of 4,
// unrotated), as hubRow would write the mirrored hub's row after `header`.
std::vector<double> mirroredRow(const std::vector<double>& tokens, bool base,
                                const std::vector<double>& header) {
    const std::size_t k = tokens.size() / 4;
    std::vector<double> mirrored;
    for (std::size_t j = 0; j < k; ++j) {
        const std::size_t i = base ? k - 1 - j : (k - j) % k;
        // The step from mirrored strut j to j + 1 is the original's from i - 1 to i.
        const double step =
            base ? (j + 1 < k ? tokens[4 * (i - 1) + 2] : 0.0) : tokens[4 * ((i + k - 1) % k) + 2];
        mirrored.insert(mirrored.end(),
                        {tokens[4 * i], tokens[4 * i + 1], step, tokens[4 * i + 3]});
    }
    std::vector<double> row = header;
    appendRotated(mirrored, 4, base ? 0 : smallestRotation(mirrored, 4, kAngleTol), row);
    return row;
}

bool sameRow(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::abs(a[i] - b[i]) > kAngleTol) {
            return false;
        }
    }
    return true;
}

// Names each chiral hub type's mirror twin: a later type whose row is the mirror image of an
// earlier one's is its mirror (rows[i] and tokens[i]: type i's, from hubRow).
void nameMirrors(CutList& out, const std::vector<std::vector<double>>& rows,
                 const std::vector<std::vector<double>>& tokens) {
    for (std::size_t i = 0; i < out.hubs.size(); ++i) {
        const std::vector<double> header(rows[i].begin(), rows[i].begin() + 3);
        const std::vector<double> mirror = mirroredRow(tokens[i], out.hubs[i].base, header);
        if (sameRow(mirror, rows[i])) {
            continue; // its own mirror image
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (!out.hubs[j].mirrorOf && sameRow(mirror, rows[j])) {
                out.hubs[i].mirrorOf = j;
                break;
            }
        }
    }
}

void typeHubs(const Dome& d, CutList& out) {
    const Polyhedron& p = d.sphere;
    const Adjacency& adj = d.adjacency;
    out.hubTypeOfVertex.assign(p.vertexCount(), -1);
    out.hubFirstStrut.assign(p.vertexCount(), 0);
    std::size_t valence = 0;
    for (std::uint32_t v : d.hubs) {
        valence = std::max(valence, adj.valence(v));
    }
    RowTable rows(d.hubs.size(), 3 + 4 * valence);
    std::vector<double> tokens;
    HubShape h;
    HubGeometry g;
    for (std::uint32_t v : d.hubs) {
        hubShape(d, v, h);
        const std::size_t first = hubRow(d, out, v, h, g, tokens, rows.values());
        rows.endRow();
        out.hubFirstStrut[v] = h.ringIndex[first];
    }
    const auto group = groupRows(rows, {0.5, 0.5, 0.5, 0.5, kAngleTol, kAngleTol});
    const std::size_t types =
        d.hubs.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
    out.hubs.assign(types, {});
    std::vector<double> row;
    std::vector<std::vector<double>> typeRows(types), typeTokens(types);
    for (std::size_t i = 0; i < d.hubs.size(); ++i) {
        const std::uint32_t v = d.hubs[i];
        HubType& t = out.hubs[group[i]];
        out.hubTypeOfVertex[v] = static_cast<std::int32_t>(group[i]);
        if (t.vertices.empty()) {
            hubShape(d, v, h);
            row.clear();
            const std::size_t first = hubRow(d, out, v, h, g, tokens, row);
            typeRows[group[i]] = row;
            typeTokens[group[i]] = tokens;
            hubGeometry(d, v, h.ringIndex, first, g);
            t.valence = h.ringIndex.size();
            t.base = h.base;
            t.door = d.doorChanged(d.doorHub, v);
            t.ground = !d.wallFoot.empty() && d.wallFoot[v];
            t.hubOffset = hubOffsetAt(out.options, v);
            const Vec3 hub = p.positions[v];
            std::vector<Vec3> dirs;
            for (std::size_t j = 0; j < t.valence; ++j) {
                const std::uint32_t ri = h.ringIndex[(first + j) % t.valence];
                const std::uint32_t edge = adj.ringEdge(v, ri);
                const auto type = static_cast<std::size_t>(out.strutTypeOfEdge[edge]);
                const double end =
                    std::max(t.hubOffset, strutEndAt(out, v, edge, adj, g.elevation[j]));
                t.struts.push_back({type, g.azimuth[j], g.elevation[j], end});
                t.growth = std::max(t.growth, end - t.hubOffset);
                dirs.push_back(
                    normalized(p.positions[adj.ringVertices[adj.ringStart[v] + ri]] - hub));
            }
            for (std::size_t j = 0; j + (t.base ? 1 : 0) < t.valence; ++j) {
                t.neighbourAngles.push_back(angleBetween(dirs[j], dirs[(j + 1) % t.valence]));
            }
        }
        t.vertices.push_back(v);
    }
    for (std::size_t i = 0; i < types; ++i) {
        out.hubs[i].name = "H" + std::to_string(i + 1);
        out.hubs[i].count = out.hubs[i].vertices.size();
    }
    nameMirrors(out, typeRows, typeTokens);
}

// ---- panels ----------------------------------------------------------------------------

using PanelFrame = PanelPlacement;

PanelFrame panelFrame(const Polyhedron& p, std::uint32_t f, std::size_t first, Vec3 n) {
    const auto c = p.face(f);
    const Vec3 o = p.positions[c[first]], next = p.positions[c[(first + 1) % c.size()]];
    const Vec3 x = normalized((next - o) - dot(next - o, n) * n);
    return {o, x, cross(n, x), n};
}

// A panel's corners in the face's order: each the length of its edge to the next corner, the
// corner's angle, the edge's bevel (half the fold between the panels) and the edge.
struct Corner {
    double length, angle, bevel;
    std::uint32_t edge;
};

void panelCorners(const Dome& d, const std::vector<double>& fold, std::uint32_t f,
                  std::vector<Corner>& corners) {
    const Polyhedron& p = d.sphere;
    const auto c = p.face(f);
    const std::size_t k = c.size();
    corners.clear();
    for (std::size_t i = 0; i < k; ++i) {
        const Vec3 a = p.positions[c[i]], b = p.positions[c[(i + 1) % k]],
                   z = p.positions[c[(i + k - 1) % k]];
        const std::uint32_t e = d.adjacency.edgeBetween(c[i], c[(i + 1) % k]);
        corners.push_back(
            {norm(b - a), angleBetween(b - a, z - a), std::isnan(fold[e]) ? 0.0 : fold[e] / 2, e});
    }
}

void typePanels(const Dome& d, const std::vector<Vec3>& normal, const std::vector<double>& fold,
                CutList& out) {
    const Polyhedron& p = d.sphere;
    const double tolLength = 1e-9 * p.radius;
    const bool bevelled = out.options.panelThickness > 0;
    out.panelTypeOfFace.assign(p.faceCount(), -1);
    out.panelFirstCorner.assign(p.faceCount(), 0);
    std::size_t sides = 0;
    for (std::uint32_t f : d.panels) {
        sides = std::max(sides, p.face(f).size());
    }
    RowTable rows(d.panels.size(), 2 + 3 * sides);
    std::vector<Corner> corners;
    std::vector<double> tokens;
    for (std::uint32_t f : d.panels) {
        panelCorners(d, fold, f, corners);
        tokens.clear();
        for (const Corner& c : corners) {
            tokens.insert(tokens.end(), {c.length, c.angle, bevelled ? c.bevel : 0.0});
        }
        const std::size_t first = smallestRotation(tokens, 3, 1e-7);
        rows.values().insert(rows.values().end(), {d.doorChanged(d.doorPanel, f) ? 1.0 : 0.0,
                                                   static_cast<double>(corners.size())});
        appendRotated(tokens, 3, first, rows.values());
        rows.endRow();
        out.panelFirstCorner[f] = static_cast<std::uint32_t>(first);
    }
    const auto group = groupRows(rows, {0.5, 0.5, tolLength, kAngleTol, kAngleTol});
    const std::size_t types =
        d.panels.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
    out.panels.assign(types, {});
    out.panelArea = 0;
    std::vector<std::array<double, 2>> outline;
    for (std::size_t i = 0; i < d.panels.size(); ++i) {
        const std::uint32_t f = d.panels[i];
        PanelType& t = out.panels[group[i]];
        out.panelTypeOfFace[f] = static_cast<std::int32_t>(group[i]);
        const std::size_t first = out.panelFirstCorner[f];
        const auto c = p.face(f);
        const std::size_t k = c.size();
        const PanelFrame fr = panelFrame(p, f, first, normal[f]);
        outline.clear();
        double area2 = 0, flat = 0;
        for (std::size_t j = 0; j < k; ++j) {
            const Vec3 q = p.positions[c[(first + j) % k]] - fr.origin;
            outline.push_back({dot(q, fr.x), dot(q, fr.y)});
            flat = std::max(flat, std::abs(dot(q, fr.normal)));
        }
        for (std::size_t j = 0; j < k; ++j) {
            const auto& a = outline[j];
            const auto& b = outline[(j + 1) % k];
            area2 += a[0] * b[1] - a[1] * b[0];
        }
        out.panelArea += area2 / 2;
        if (!t.faces.empty()) {
            t.faces.push_back(f);
            continue;
        }
        t.sides = k;
        t.door = d.doorChanged(d.doorPanel, f);
        t.wall = !d.wallFoot.empty() && std::any_of(c.begin(), c.end(), [&](std::uint32_t v) {
            return d.wallFoot[v] != 0;
        });
        t.area = area2 / 2;
        t.outline = outline;
        t.flatness = flat;
        panelCorners(d, fold, f, corners);
        for (std::size_t j = 0; j < k; ++j) {
            const Corner& cj = corners[(first + j) % k];
            std::optional<double> dihedral;
            if (d.panelsOn(cj.edge) == 2) {
                dihedral = 180.0 - 2 * cj.bevel;
            }
            t.edges.push_back({cj.length, static_cast<std::size_t>(out.strutTypeOfEdge[cj.edge]),
                               cj.bevel, dihedral});
            t.cornerAngles.push_back(cj.angle);
        }
        if (bevelled) {
            // Each edge line moves inward by thickness * tan(bevel); consecutive lines meet
            // at the inner corners.
            const double th = out.options.panelThickness;
            for (std::size_t j = 0; j < k; ++j) {
                const std::size_t jp = (j + k - 1) % k;
                auto line = [&](std::size_t e) {
                    const auto& a = outline[e];
                    const auto& b = outline[(e + 1) % k];
                    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
                    const double dx = (b[0] - a[0]) / len, dy = (b[1] - a[1]) / len;
                    const double off = th * std::tan(t.edges[e].bevel * kPi / 180.0);
                    return std::array<double, 4>{a[0] - dy * off, a[1] + dx * off, dx, dy};
                };
                const auto l1 = line(jp), l2 = line(j);
                // Solve l1.p + s l1.d = l2.p + u l2.d for s.
                const double den = l1[2] * l2[3] - l1[3] * l2[2];
                const double s = ((l2[0] - l1[0]) * l2[3] - (l2[1] - l1[1]) * l2[2]) / den;
                t.innerOutline.push_back({l1[0] + s * l1[2], l1[1] + s * l1[3]});
            }
            for (std::size_t j = 0; j < k; ++j) {
                const auto& a = t.innerOutline[j];
                const auto& b = t.innerOutline[(j + 1) % k];
                const auto& oa = outline[j];
                const auto& ob = outline[(j + 1) % k];
                // An inner edge that flips direction means the panel is too thick.
                if ((b[0] - a[0]) * (ob[0] - oa[0]) + (b[1] - a[1]) * (ob[1] - oa[1]) <= 0) {
                    throw Error(ErrorCode::InvalidInput,
                                "--panel-thickness " + formatLength(th, out.options.units) +
                                    " is too thick for the panels: their inner faces vanish");
                }
            }
        }
        t.faces.push_back(f);
    }
    for (std::size_t i = 0; i < types; ++i) {
        out.panels[i].name = "P" + std::to_string(i + 1);
        out.panels[i].count = out.panels[i].faces.size();
    }
}

// ---- cutting plan ----------------------------------------------------------------------

CuttingPlan planCuts(const CutList& cl) {
    std::vector<double> lengths;
    std::vector<std::size_t> counts;
    double longest = 0;
    for (const StrutType& t : cl.struts) {
        lengths.push_back(t.cutLength);
        counts.push_back(t.count);
        longest = std::max(longest, t.cutLength);
    }
    if (longest + cl.options.kerf > *cl.options.stock) {
        throw Error(ErrorCode::InvalidInput,
                    "--stock " + formatLength(*cl.options.stock, cl.options.units) +
                        " is shorter than the longest strut plus kerf (" +
                        formatLength(longest + cl.options.kerf, cl.options.units) + ")");
    }
    return packStock(lengths, counts, *cl.options.stock, cl.options.kerf);
}

} // namespace

CuttingPlan packStock(const std::vector<double>& lengths, const std::vector<std::size_t>& counts,
                      double stock, double kerf) {
    CuttingPlan plan;
    plan.stock = stock;
    plan.kerf = kerf;
    std::vector<std::size_t> pieces;
    for (std::size_t t = 0; t < lengths.size(); ++t) {
        pieces.insert(pieces.end(), counts[t], t);
    }
    // First fit decreasing: longest first, each into the first stock piece it fits.
    std::stable_sort(pieces.begin(), pieces.end(),
                     [&](std::size_t a, std::size_t b) { return lengths[a] > lengths[b]; });
    const double slack = 1e-9 * plan.stock;
    for (std::size_t t : pieces) {
        const double need = lengths[t] + plan.kerf;
        auto it = std::find_if(plan.pieces.begin(), plan.pieces.end(), [&](const StockPiece& s) {
            return s.used + need <= plan.stock + slack;
        });
        if (it == plan.pieces.end()) {
            plan.pieces.emplace_back();
            it = plan.pieces.end() - 1;
        }
        it->cuts.push_back(t);
        it->used += need;
    }
    for (StockPiece& s : plan.pieces) {
        s.offcut = std::max(0.0, plan.stock - s.used);
        plan.waste += s.offcut;
    }
    return plan;
}

PanelPlacement panelPlacement(const Dome& dome, const CutList& cutList, std::uint32_t face) {
    return panelFrame(dome.sphere, face, cutList.panelFirstCorner[face],
                      faceNormal(dome.sphere, face));
}

std::string strutLetter(std::size_t index) {
    std::string s;
    for (std::size_t i = index + 1; i > 0; i = (i - 1) / 26) {
        s.insert(s.begin(), static_cast<char>('A' + (i - 1) % 26));
    }
    return s;
}

namespace {

// Plate hubs bolt each flattened end to a printed plate (the library's 5 mm); round struts
// on flat plates are bolted between two plates. Either way the end is two walls thick.
std::optional<StrutBolt> strutBolt(const FabricationOptions& o) {
    const double mm = millimetresPer(o.units);
    const bool round = o.flatPlates && !o.flatPlates->timber;
    if (!(o.boltCircle > 0) && !round) {
        return std::nullopt;
    }
    constexpr double kPrintedPlate = 5; // geodome.scad's plate_thickness
    StrutBolt b;
    const std::optional<Metric> m = boltFor((round ? o.flatPlates->boltHole : o.boltHole) * mm);
    b.size = m ? m->size : 0;
    b.plates = round ? 2 * o.flatPlates->thickness * mm : kPrintedPlate;
    b.wall = o.strutWall * mm;
    b.wallFrom = o.strutWallFrom;
    if (m && b.wall > 0) {
        const BoltLength len = boltLength(*m, b.plates + 2 * b.wall);
        b.need = len.need;
        b.length = len.length;
    }
    return b;
}

} // namespace

CutList makeCutList(const Dome& dome, const FabricationOptions& options) {
    checkOptions(options);
    if (!options.hubOffsets.empty() && options.hubOffsets.size() != dome.sphere.vertexCount()) {
        throw Error(ErrorCode::InvalidInput, "the hub offsets are not one per vertex");
    }
    CutList cl;
    cl.options = options;
    const std::vector<Vec3> normal = faceNormals(dome.sphere);
    const std::vector<double> fold = foldAngles(dome, normal);
    typeStruts(dome, fold, cl);
    // Hubs and panels both name their struts' types, and write only their own fields: on a
    // large dome the panels are typed on a second thread while the hubs are typed on this
    // one. The result is the same as one after the other.
    if (dome.panels.size() > 20000) {
        auto panels = std::async(std::launch::async, [&] { typePanels(dome, normal, fold, cl); });
        typeHubs(dome, cl);
        panels.get(); // rethrows what the panels' thread threw
    } else {
        typeHubs(dome, cl);
        typePanels(dome, normal, fold, cl);
    }
    if (options.stock) {
        requireFrame(options); // a cutting plan of struts nobody makes is no plan
        cl.plan = planCuts(cl);
    }
    cl.bolt = strutBolt(options);
    return cl;
}

const std::vector<StrutType>& frameStruts(const CutList& cl) {
    static const std::vector<StrutType> none;
    return cl.options.frame ? cl.struts : none;
}

const std::vector<HubType>& frameHubs(const CutList& cl) {
    static const std::vector<HubType> none;
    return cl.options.frame ? cl.hubs : none;
}

std::string edgeStrutName(const CutList& cl, const PanelEdge& e) {
    return cl.options.frame ? cl.struts[e.strutType].name : "";
}

void requireFrame(const FabricationOptions& o) {
    if (!o.frame) {
        throw Error(ErrorCode::InvalidInput, o.noFrameRefusal);
    }
}

std::vector<std::uint32_t> strutClasses(const Dome& d) {
    RowTable rows(d.struts.size(), 4);
    for (std::uint32_t e : d.struts) {
        const StrutChord k = strutChord(d, e);
        rows.values().insert(rows.values().end(), {16.0 * static_cast<double>(strutRole(d, e)) +
                                                       (d.doorChanged(d.doorStrut, e) ? 1
                                                        : meetsDoor(d, e)             ? 2
                                                                                      : 0) +
                                                       4 * riserEnds(d, e),
                                                   k.length, k.bendMin, k.bendMax});
        rows.endRow();
    }
    return groupRows(rows, {0.5, 1e-9 * d.sphere.radius, kAngleTol});
}

const char* strutRoleName(StrutRole r) {
    switch (r) {
    case StrutRole::Dome:
        return "dome";
    case StrutRole::Vertical:
        return "vertical";
    case StrutRole::Ground:
        return "ground";
    case StrutRole::Brace:
        return "brace";
    }
    return "dome";
}

std::vector<Anchor> anchorPlan(const Dome& dome, const CutList& cl) {
    const Polyhedron& p = dome.sphere;
    std::vector<Anchor> out;
    double lowest = INFINITY;
    for (std::uint32_t v : dome.groundHubs) {
        lowest = std::min(lowest, p.positions[v].z);
    }
    const std::size_t k = dome.groundHubs.size();
    for (std::size_t i = 0; i < k; ++i) {
        const std::uint32_t v = dome.groundHubs[i];
        const Vec3 q = p.positions[v];
        Anchor a;
        a.number = i + 1;
        a.vertex = v;
        a.hubType = cl.hubs[static_cast<std::size_t>(cl.hubTypeOfVertex[v])].name;
        a.x = q.x;
        a.y = q.y;
        a.height = q.z - lowest;
        a.distance = std::hypot(q.x, q.y);
        a.azimuth = azimuthDegrees(q);
        a.toNext = norm(p.positions[dome.groundHubs[(i + 1) % k]] - q);
        out.push_back(std::move(a));
    }
    return out;
}

BuiltDome builtDome(const Dome& dome, const CutList& cl) {
    const Polyhedron& p = dome.sphere;
    BuiltDome b;
    b.mesh.kind = p.kind;
    b.mesh.m = p.m;
    b.mesh.n = p.n;
    b.mesh.radius = p.radius;
    b.mesh.dual = p.dual;
    b.mesh.method = p.method;
    b.mesh.base = p.base;
    b.mesh.stretch = p.stretch;
    std::vector<std::uint32_t> index(p.vertexCount(), 0);
    for (std::uint32_t v : dome.hubs) {
        index[v] = static_cast<std::uint32_t>(b.mesh.positions.size());
        b.mesh.positions.push_back(p.positions[v]);
        b.hubTypes.push_back(cl.hubs[static_cast<std::size_t>(cl.hubTypeOfVertex[v])].name);
    }
    for (std::uint32_t f : dome.panels) {
        for (std::uint32_t v : p.face(f)) {
            b.mesh.faceVertices.push_back(index[v]);
        }
        b.mesh.faceStart.push_back(static_cast<std::uint32_t>(b.mesh.faceVertices.size()));
        b.panelTypes.push_back(cl.panels[static_cast<std::size_t>(cl.panelTypeOfFace[f])].name);
    }
    for (std::uint32_t e : dome.struts) {
        const auto [a, c] = dome.adjacency.edgeVertices[e];
        b.edges.push_back({index[a], index[c]}); // ascending ids keep their order
        b.strutTypes.push_back(cl.struts[static_cast<std::size_t>(cl.strutTypeOfEdge[e])].name);
    }
    return b;
}

} // namespace geodome
