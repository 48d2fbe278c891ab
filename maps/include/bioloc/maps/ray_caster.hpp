#pragma once

#include "bioloc/core/grid.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/maps/segment_traversal.hpp"

namespace bioloc {

/// @brief Distance from (x, y) along `angle` to where the ray enters the first Occupied cell.
///
/// Exact on the grid (Amanatides–Woo, see traverseSegment). Returns max_range when no Occupied
/// cell lies within max_range; a ray that leaves the grid finds nothing beyond it, and a ray
/// starting off the grid may enter it. A start inside an Occupied cell (worldToCell of the
/// start) returns 0. max_range may be +inf (then +inf means "no hit").
/// @throws ConfigError when x, y or angle is not finite or max_range is negative or NaN.
double castRay(const OccupancyGrid& map, double x, double y, double angle, double max_range);

}  // namespace bioloc
