#pragma once

#include <cstddef>
#include <functional>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc {

/// @brief Exact Euclidean distance from every cell centre to the nearest Occupied cell centre.
///
/// Felzenszwalb–Huttenlocher: the 1D squared-distance lower envelope of parabolas, run over
/// columns and then rows, in O(cells), in parallel (strips of columns, then rows); every
/// cell's value is computed the same way whatever the thread count, so the result has the
/// same bits on any number of threads. Unknown cells count as not occupied.
/// @return metres, over the map's geometry; +inf everywhere when no cell is Occupied.
Grid2D<float> distanceToOccupied(const OccupancyGrid& map);

/// @brief Receives one row of squared distances in cells: sink(iy, squared) with squared[ix]
/// for ix in [0, width). Called concurrently for different rows, in any order.
using SquaredDistanceRowSink = std::function<void(std::size_t iy, const double* squared)>;

/// @brief The transform of distanceToOccupied, as squared distances in cells (exact
/// integers in doubles, +inf without any Occupied cell), handed out row by row.
///
/// site_limit bounds the work for callers that clamp the distance: a cell whose squared
/// distance is below site_limit gets it exactly; any other cell gets a value >= site_limit
/// (possibly +inf). Pass +inf for the exact transform everywhere.
void forEachSquaredDistanceRow(const OccupancyGrid& map, double site_limit,
                               const SquaredDistanceRowSink& sink);

}  // namespace bioloc
