// geodome's fabrication layer: the one public header of src/fab. It stands on the core
// and knows nothing of fmt, JSON, files or argv.
//
// makeDome sets a polyhedron upright and cuts it (dome.hpp); makeCutList types its struts,
// hubs and panels and plans the cuts (cutlist.hpp); units.hpp reads lengths with units.
// Whether the frame stands is the analysis layer's (src/analysis), which stands on this one.
#pragma once

#include "cutlist.hpp"
#include "dome.hpp"
#include "fit.hpp"
#include "frame_mesh.hpp"
#include "hubs/flat_plate.hpp"
#include "hubs/plate.hpp"
#include "hubs/socket.hpp"
#include "layout/layout.hpp"
#include "net/net.hpp"
#include "units.hpp"
