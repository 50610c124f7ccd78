// geodome's geometry core: the one public header of src/core.
//
// buildGeodesic / buildGoldberg make GD(m,n) and GP(m,n) (geodesic.hpp); computeAdjacency
// gives rings and edges (polyhedron.hpp); measure.hpp measures. The core throws
// geodome::Error (error.hpp) for bad input, and knows nothing of files, JSON or argv.
#pragma once

#include "base_net.hpp"
#include "error.hpp"
#include "geodesic.hpp"
#include "isometric.hpp"
#include "measure.hpp"
#include "polyhedron.hpp"
#include "primary_triangle.hpp"
#include "vec3.hpp"
