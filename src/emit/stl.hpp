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

} // namespace geodome
