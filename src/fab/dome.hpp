// A dome: a polyhedron set upright and cut at a ring of hubs, the way dome builders cut
// (see ../shared/reference/class-I-published.md for the convention).
#pragma once

#include "core/polyhedron.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace geodome {

/// Which feature of the underlying icosahedron is on top (+z).
enum class Up : std::uint8_t {
    Vertex, // GD: a 5-valent hub on top; GP: a pentagon centred on top
    Face,   // an icosahedron face's centre on top
    Edge,   // an icosahedron edge's midpoint on top
};

struct DomeOptions {
    Up up = Up::Vertex;
    /// Fraction of the sphere's height to keep, in (0, 1]; none keeps the whole sphere.
    /// The cut is made at the nearest level whose base is clean.
    std::optional<double> cut;
    /// GD only: move the base hubs along their meridians onto the plane of the lowest one.
    bool flatBase = false;
};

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

    /// Kept panels on edge e: 0, 1 (a base strut) or 2.
    int panelsOn(std::uint32_t e) const {
        return panelKept[adjacency.edgeFaces[e][0]] + panelKept[adjacency.edgeFaces[e][1]];
    }
};

/// Sets p upright and cuts it. Throws Error(InvalidInput) for a cut outside (0, 1] or a
/// flat base asked of a GP (its panels would no longer be flat) or of a whole sphere.
Dome makeDome(const Polyhedron& p, const DomeOptions& options);

/// The direction of the chosen icosahedron feature, in the core's frame.
Vec3 upDirection(Up up);

} // namespace geodome
