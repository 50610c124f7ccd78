// The dome as glTF 2.0 binary (dome.glb), written with tinygltf: one mesh per strut, hub and
// panel type ("strut A", "hub H3", "panel P2"), each part a node that places its type's
// mesh; metres, +Y up.
#pragma once

#include "cutlist_writer.hpp"

#include <string>

namespace geodome {

/// The .glb bytes; struts are cylinders of strutDiameter (in the dome's units).
std::string domeGlb(const CutListView& view, double strutDiameter);

} // namespace geodome
