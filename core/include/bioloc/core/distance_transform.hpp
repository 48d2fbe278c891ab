#pragma once

#include "bioloc/core/grid.hpp"
#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc {

/// @brief Exact Euclidean distance from every cell centre to the nearest Occupied cell centre.
///
/// Felzenszwalb–Huttenlocher: the 1D squared-distance lower envelope of parabolas, run over
/// columns and then rows, in O(cells). Unknown cells count as not occupied.
/// @return metres, over the map's geometry; +inf everywhere when no cell is Occupied.
Grid2D<float> distanceToOccupied(const OccupancyGrid& map);

}  // namespace bioloc
