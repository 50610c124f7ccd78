// A dome: a polyhedron set upright and cut at a ring of hubs, the way dome builders cut
// (see ../shared/reference/class-I-published.md for the convention).
#pragma once

#include "core/polyhedron.hpp"
#include "units.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace geodome {

/// Which feature of the underlying base polyhedron is on top (+z).
enum class Up : std::uint8_t {
    Vertex, // GD: a 5-valent hub on top (4 or 3 on other bases); GP: a pentagon (square...)
    Face,   // a base face's centre on top
    Edge,   // a base edge's midpoint on top
};

struct DomeOptions {
    Up up = Up::Vertex;
    /// Fraction of the sphere's height to keep, in (0, 1]; none keeps the whole sphere.
    /// The cut is made at the nearest level whose base is clean.
    std::optional<double> cut;
    /// GD only: move the base hubs along their meridians onto the plane of the lowest one.
    bool flatBase = false;
    /// c/a (issue 27): every vertex moves along its ray onto the spheroid x^2/a^2 + y^2/a^2 +
    /// z^2/c^2 = 1 with a the radius, about the vertical axis once `up` is on top; 1 is the
    /// sphere, over 1 taller, under 1 flatter. In [0.25, 4].
    double stretch = 1.0;
    /// A riser wall this high below the lowest base hub (needs a cut): a vertical strut down
    /// from each base hub to a level ground ring, and a panel per bay.
    std::optional<double> riser;
    bool riserBracing = true; // a diagonal strut in each bay
    /// GD only (needs a cut): raise the highest hub over a base strut along its meridian
    /// until it stands this high above the ground, and open the panel below it as a door.
    std::optional<double> door;
    std::optional<double> doorAzimuth; // degrees: among the highest, the one nearest
    /// Instead of --door's height: raise the door hub as little as lets an upright rectangle
    /// this wide and high (width, height) stand in the opening (DoorReport::clear...).
    std::optional<std::array<double, 2>> doorClear;
    Unit units = Unit::Metre; // the lengths' unit, for messages
};

struct RiserReport {
    double height = 0;       // from the lowest base hub down to the ground ring
    double groundHeight = 0; // z of the ground ring
    double verticalMin = 0, verticalMax = 0;
    std::size_t bays = 0;
    bool braced = true;
};

struct DoorReport {
    std::uint32_t hub = 0;             // the raised hub (a vertex of Dome::sphere)
    double height = 0;                 // above the ground, as asked
    double raisedFrom = 0;             // where the hub stood above the ground
    double azimuth = 0;                // degrees, counter-clockwise from +x seen from above
    double maxHeight = 0;              // the highest the hub goes before a panel folds
    std::uint32_t panel = 0;           // the entrance panel, removed (a face of Dome::sphere)
    std::uint32_t left = 0, right = 0; // the ground hubs either side of the opening
    double width = 0;                  // between them, centre to centre
    /// The opening between the strut centres (the door panel, and with a riser the bay
    /// under it), seen square on from outside: the largest upright rectangle standing on the
    /// ground that fits in it (largest by area), and its width at kDoorCheckHeights.
    double clearWidth = 0, clearHeight = 0;
    std::array<double, 3> widthAt{}; // 0 where the opening ends below that height
    /// The opening's outline, seen square on: (along the threshold, above the ground).
    std::vector<std::array<double, 2>> opening;
};

/// The width of the widest upright rectangle of this height standing on the ground in the
/// door's opening; 0 if none.
double clearWidthAt(const DoorReport& door, double height);

/// The heights, in metres, a door's width is given at: a stoop, a shoulder, a head.
inline constexpr std::array<double, 3> kDoorCheckHeights = {1.0, 1.5, 1.8};

struct CutReport {
    double requested = 0;  // the fraction asked for
    double kept = 0;       // (R - lowest base hub's z) / 2R, the fraction actually kept
    double baseHeight = 0; // z of the lowest base hub (the floor)
    double baseRadius = 0; // mean distance of the base hubs from the vertical axis
    double baseSpread = 0; // highest minus lowest base hub; 0 after flatBase
    std::size_t baseHubs = 0;
    bool flatBase = false;
    /// The fewest struts a hub keeps: 4 for the guides' clean cut, 3 for a zigzag base
    /// (Class II and III, where no clean cut is near), 2 for GP domes.
    int minBaseStruts = 4;
};

struct Dome {
    Up up = Up::Vertex;
    Polyhedron sphere;   // set upright; after flatBase, with the base hubs moved
    Adjacency adjacency; // of sphere
    // Per vertex, edge and face of sphere: 1 if the dome keeps it.
    std::vector<std::uint8_t> hubKept, strutKept, panelKept;
    std::vector<std::uint8_t> baseHub; // per vertex: on the dome's base ring
    // The kept vertex, edge and face ids, ascending.
    std::vector<std::uint32_t> hubs, struts, panels;
    std::optional<CutReport> cut; // none for a whole sphere
    int baseRule = 4;             // GD: the fewest struts any kept hub has (4, or 3 zigzag)
    std::optional<RiserReport> riser;
    std::optional<DoorReport> door;
    /// With a riser: per vertex, 1 for the ground ring's hubs (their axis is horizontal).
    std::vector<std::uint8_t> wallFoot;
    /// With a door: per vertex, edge and face, 1 where the door changed the part.
    std::vector<std::uint8_t> doorHub, doorStrut, doorPanel;
    /// The hubs that stand on the ground, in increasing azimuth: the riser's ground ring, or
    /// the base ring; empty for a whole sphere.
    std::vector<std::uint32_t> groundHubs;

    /// Kept panels on edge e: 0, 1 (a base strut) or 2. A brace lies across one panel: 2.
    int panelsOn(std::uint32_t e) const {
        return panelKept[adjacency.edgeFaces[e][0]] + panelKept[adjacency.edgeFaces[e][1]];
    }
    /// A strut across a panel (a riser bay's diagonal), not between two.
    bool isBrace(std::uint32_t e) const {
        return adjacency.edgeFaces[e][0] == adjacency.edgeFaces[e][1];
    }
    /// The hub's axis: outward from the centre, but level for the foot of a riser wall.
    Vec3 hubAxis(std::uint32_t v) const {
        const Vec3 q = sphere.positions[v];
        return !wallFoot.empty() && wallFoot[v] ? normalized(Vec3{q.x, q.y, 0}) : normalized(q);
    }
    bool doorChanged(const std::vector<std::uint8_t>& flags, std::uint32_t i) const {
        return !flags.empty() && flags[i] != 0;
    }
};

/// Sets p upright and cuts it. Throws Error(InvalidInput) for a cut outside (0, 1] or a
/// flat base asked of a GP (its panels would no longer be flat) or of a whole sphere.
Dome makeDome(const Polyhedron& p, const DomeOptions& options);

/// The direction of the chosen feature of the base, in the core's frame.
Vec3 upDirection(Up up, Base base = Base::Icosahedron);

/// Degrees in [0, 360), counter-clockwise from +x seen from above.
double azimuthDegrees(Vec3 q);

} // namespace geodome
