// Mesh file formats for a Polyhedron or a dome as built: OFF (Antiprism, MeshLab),
// Wavefront OBJ, and JSON
// {"kind","m","n","radius",["dual",]["method",]["base",]["stretch",]"vertices":[[x,y,z],...],"faces":[[i,j,k],...]}.
// Numbers carry 17 significant digits, so they read back to the same doubles, and are
// written the same in every locale.
#pragma once

#include "core/polyhedron.hpp"
#include "fab/cutlist.hpp"

#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace geodome {

enum class MeshFormat { Off, Obj, Json };

/// "off", "obj" or "json"; nullopt for anything else.
std::optional<MeshFormat> parseMeshFormat(std::string_view name);

/// Writes p to out in 1 MB chunks; memory stays flat for any size of mesh.
void writeMesh(std::ostream& out, const Polyhedron& p, MeshFormat format);

/// Writes the dome as built: its hubs, panels and struts (OFF's edge count is the struts'),
/// and in JSON also "edges" [[a, b], ...] and the type names "strutTypes" (per edge),
/// "hubTypes" (per vertex) and "panelTypes" (per face).
void writeMesh(std::ostream& out, const BuiltDome& dome, MeshFormat format);

/// Appends x with 17 significant digits ("%.17g", but locale-free); -0 is written as 0.
void appendNumber(std::string& out, double x);

} // namespace geodome
