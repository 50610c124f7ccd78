#include "flat_plate.hpp"

#include "core/error.hpp"
#include "core/measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace geodome {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEndRadiusStepMm = 0.5; // as socket hubs' offsets, so that near ones agree
// The steepest strut flat plates take: a tube bent further is no longer a flat joint, and a
// timber seat would cut most of the strut away.
constexpr double kMostElevation = 30;

} // namespace

PlateFixings plateFixings(const FlatPlateOptions& o) {
    const double mm = 1 / millimetresPer(o.units); // 1 mm in the dome's units
    PlateFixings f;
    const double db = o.boltHole;
    if (!o.timber) {
        f.bolt = 1.5 * db;
        f.reach = f.bolt + 1.5 * db;
        f.halfWidth = std::max(o.width / 2, 1.5 * db);
        return f;
    }
    if (o.screw > 0) {
        f.screws = {12 * o.screw, 17 * o.screw};
    }
    f.bolt = std::max({7 * db, 80 * mm, f.screws.empty() ? 0.0 : f.screws.back() + 5 * db});
    f.reach = f.bolt + 3 * db;
    f.halfWidth = std::max(o.width / 2, 3 * db);
    return f;
}

std::vector<double> flatPlateEndRadii(const Dome& d, const FlatPlateOptions& o) {
    const Adjacency& adj = d.adjacency;
    const double mm = millimetresPer(o.units);
    std::vector<double> out(d.sphere.vertexCount(), 0.0);
    std::vector<double> az;
    for (std::uint32_t v : d.hubs) {
        const Vec3 z = d.hubAxis(v);
        const Vec3 q = d.sphere.positions[v];
        az.clear();
        Vec3 x{};
        for (std::uint32_t i = adj.ringStart[v]; i < adj.ringStart[v] + adj.valence(v); ++i) {
            if (!d.strutKept[adj.ringEdges[i]]) {
                continue;
            }
            const Vec3 u = d.sphere.positions[adj.ringVertices[i]] - q;
            const Vec3 flat = u - dot(u, z) * z;
            if (az.empty()) {
                x = normalized(flat);
            }
            az.push_back(std::atan2(dot(flat, cross(z, x)), dot(flat, x)));
        }
        if (az.size() < 2) {
            continue;
        }
        std::sort(az.begin(), az.end());
        double step = az.front() + 2 * kPi - az.back();
        for (std::size_t j = 1; j < az.size(); ++j) {
            step = std::min(step, az[j] - az[j - 1]);
        }
        if (!(step > 1e-6)) {
            throw Error(ErrorCode::InvalidInput,
                        "two struts leave a hub at the same azimuth: flat plates cannot hold them");
        }
        const double r = (o.width / 2) / std::tan(step / 2) + o.gap / (2 * std::sin(step / 2));
        out[v] = kEndRadiusStepMm * std::ceil(std::max(0.0, r) * mm / kEndRadiusStepMm - 1e-9) / mm;
    }
    return out;
}

FabricationOptions withFlatPlates(FabricationOptions o, const Dome& d, const FlatPlateOptions& fp) {
    const PlateFixings f = plateFixings(fp);
    o.hubOffsets = flatPlateEndRadii(d, fp);
    o.plateReach.assign(o.hubOffsets.size(), 0.0);
    for (std::uint32_t v : d.hubs) {
        o.plateReach[v] = o.hubOffsets[v] + f.reach;
    }
    o.flatPlateEnd = PlateEnd{f.bolt, f.reach, fp.timber};
    o.boltHole = fp.boltHole;
    o.flatPlates = fp;
    return o;
}

std::vector<FlatPlate> flatPlates(const CutList& cl) {
    std::vector<FlatPlate> out;
    if (!cl.options.flatPlates) {
        return out;
    }
    const FlatPlateOptions& o = *cl.options.flatPlates;
    const PlateFixings f = plateFixings(o);
    for (std::size_t i = 0; i < cl.hubs.size(); ++i) {
        const HubType& h = cl.hubs[i];
        double steepest = 0;
        for (const HubStrut& s : h.struts) {
            steepest = std::max(steepest, std::abs(s.elevation));
        }
        if (steepest > kMostElevation) {
            char angle[32];
            std::snprintf(angle, sizeof angle, "%.1f", steepest);
            throw Error(ErrorCode::InvalidInput,
                        "hub " + h.name + "'s struts leave it up to " + angle +
                            " degrees from its plates' plane; flat plates hold struts within " +
                            std::to_string(static_cast<int>(kMostElevation)) +
                            " degrees of it: use --hub-style socket or plate");
        }
        FlatPlate p;
        p.hub = i;
        p.endRadius = INFINITY;
        std::vector<Vec2> pts;
        for (const HubStrut& s : h.struts) {
            const double a = s.azimuth * kPi / 180;
            const Vec2 along{std::cos(a), std::sin(a)}, across{-std::sin(a), std::cos(a)};
            // Each arm from where its strut type ends (one cut length a type: at least the
            // hub's own end radius), its fixings as far on from there as at every hub.
            p.ends.push_back(s.end);
            p.endRadius = std::min(p.endRadius, s.end);
            p.boltRadius = std::max(p.boltRadius, s.end + f.bolt);
            p.reachRadius = std::max(p.reachRadius, s.end + f.reach);
            for (double r : {s.end, s.end + f.reach}) {
                pts.push_back(r * along + f.halfWidth * across);
                pts.push_back(r * along - f.halfWidth * across);
            }
            p.holes.push_back({(s.end + f.bolt) * along, o.boltHole, true});
            for (double sc : f.screws) {
                p.holes.push_back({(s.end + sc) * along, o.screw, false});
            }
            p.armEnds.push_back((s.end + f.reach) * along);
        }
        p.outline = convexHull(std::move(pts), 1e-12 * p.reachRadius * p.reachRadius);
        if (o.timber) {
            // Heights along the hub's axis, from the hub centre; a strut's axis falls by
            // tan(elevation) for each unit out.
            auto top = [&](double e, double r) {
                return -r * std::tan(e) + o.depth / 2 / std::cos(e);
            };
            auto bottom = [&](double e, double r) {
                return -r * std::tan(e) - o.depth / 2 / std::cos(e);
            };
            double outer = INFINITY, inner = -INFINITY;
            for (const HubStrut& s : h.struts) {
                const double e = s.elevation * kPi / 180;
                // Both ends of the seat: a strut that rises from its hub (a riser's foot)
                // is highest at the plate's edge.
                outer = std::min({outer, top(e, s.end), top(e, s.end + f.reach)});
                inner = std::max({inner, bottom(e, s.end), bottom(e, s.end + f.reach)});
            }
            p.seatThickness = outer - inner;
            if (p.seatThickness < o.depth / 3) {
                throw Error(
                    ErrorCode::InvalidInput,
                    "hub " + h.name +
                        "'s struts fall too steeply over its plates: the "
                        "seat cut to lay them flat would leave " +
                        formatLength(p.seatThickness, o.units) + " of their " +
                        formatLength(o.depth, o.units) +
                        " depth; use deeper struts, a higher frequency or --hub-style socket");
            }
            for (const HubStrut& s : h.struts) {
                const double e = s.elevation * kPi / 180;
                p.seats.push_back({top(e, s.end) - outer, inner - bottom(e, s.end + f.reach)});
            }
        }
        out.push_back(std::move(p));
    }
    return out;
}

PlateLayout layOutFlatPlates(const CutList& cl, const std::vector<FlatPlate>& plates,
                             const SheetOptions& sheet) {
    std::vector<Polygon2> outlines;
    std::vector<std::size_t> counts;
    std::vector<std::string> names;
    for (const FlatPlate& pl : plates) {
        outlines.push_back(pl.outline);
        counts.push_back(cl.hubs[pl.hub].count);
        names.push_back(cl.hubs[pl.hub].name);
    }
    return layOutPlates(outlines, counts, names, sheet);
}

} // namespace geodome
