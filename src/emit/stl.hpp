// Reading STL (binary or ASCII) and checking that it is a printable solid: what the
// renderer checks every openscad output for, since openscad exports bad meshes unchecked.
#pragma once

#include "core/vec3.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace geodome {

/// Triangles as read; each corner is a position.
using TriangleSoup = std::vector<std::array<Vec3, 3>>;

/// Parses binary or ASCII STL; nullopt if it is neither.
std::optional<TriangleSoup> parseStl(std::string_view bytes);

/// A binary STL with its facets in one order: each facet's corners turned (keeping their
/// order round the facet) to start at the least, facets sorted, attribute bytes zeroed.
/// openscad 2021.01 writes the same mesh's facets in an order that changes from run to run;
/// this makes the same input give the same bytes. nullopt if it is not binary STL.
std::optional<std::string> canonicalBinaryStl(std::string_view bytes);

struct MeshCheck {
    std::size_t vertices = 0, edges = 0, triangles = 0; // after welding equal positions
    std::size_t openEdges = 0; // edges not in exactly two triangles, in opposite directions
    std::size_t shells = 0;    // connected components
    double volume = 0;         // signed; > 0 for outward faces
    Vec3 min{}, max{};         // bounding box
    long long euler() const {
        return static_cast<long long>(vertices) - static_cast<long long>(edges) +
               static_cast<long long>(triangles);
    }
    bool closed() const { return openEdges == 0 && triangles > 0; }
};

/// Welds corners at equal positions and checks the result.
MeshCheck checkMesh(const TriangleSoup& soup);

/// How a part is printed: the profile geodome slices with (render --slice) and estimates
/// with. Lengths in mm.
struct PrintProfile {
    double layerHeight = 0.2;
    double nozzle = 0.4;
    double filamentDiameter = 1.75;
    int perimeters = 2;
    int topLayers = 5, bottomLayers = 4;
    double infill = 0.15;      // sparse infill's share of the inside
    double perimeterWidth = 0; // a perimeter's extrusion width; 0: PrusaSlicer's 1.125 nozzles
    /// The perimeter's extrusion width: perimeterWidth, or 1.125 nozzles.
    double perimeterLine() const { return perimeterWidth > 0 ? perimeterWidth : 1.125 * nozzle; }
    /// A perimeter's share of the wall: its extrusion width less the rounded edges'
    /// (1 - pi/4) layer heights.
    double perimeterSpacing() const;
};

/// A socket's wall when --wall is left out, in mm: whole perimeters, the profile's loops
/// from both faces meeting with no infill between them, 2 x perimeters x extrusion width
/// (1.8 mm on the generic profile, 2.0 mm on the MK3S's 0.30 mm DRAFT); more pairs of loops
/// while that is under a twelfth of the strut's diameter `strut` (mm).
double socketWallFor(double strut, const PrintProfile& profile);

/// A socket's depth when --socket-depth is left out, in mm: the strut's diameter rounded up
/// to half a millimetre, about a plumbing socket's for the same pipe (ASTM D2466's for
/// 1/2 inch, 21.3 mm pipe: 0.875 in, 22.2 mm), and never under 10 mm.
double socketDepthFor(double strut);

/// The plastic a slicer lays down for a solid, in mm^3, without slicing it: its surface
/// carries walls and skins, each triangle of area A with an outward normal of vertical
/// share n_z giving A sqrt(1 - n_z^2) x perimeters x spacing of walls (in plan, the loops)
/// and A |n_z| x top or bottom layers x layer height of skin (in section, the solid layers),
/// but never more than half the part's thickness behind it along its normal (where a thin
/// wall's two faces meet, as a hollow prong's do); the rest of the volume is filled at the
/// infill share. Walls and skin never exceed the volume. Within 15% of PrusaSlicer for the
/// README dome's socket and insert hubs (test_scad checks).
double estimateFilament(const TriangleSoup& soup, const PrintProfile& profile);

} // namespace geodome
