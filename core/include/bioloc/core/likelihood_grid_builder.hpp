#pragma once

#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc {

/// @brief Shape of the likelihood field (AMCL's `laser_likelihood_max_dist` and `sigma_hit`).
struct LikelihoodFieldParams {
  double sigma = 0.2;         ///< metres, standard deviation of the endpoint error; > 0
  double max_distance = 2.0;  ///< metres, distances beyond this count as this; > 0
  /// Distances to the obstacles' surface (obstacleSurface), not to any Occupied cell: the
  /// field then peaks on the face of a filled obstacle instead of being flat inside it.
  /// false = AMCL's field.
  bool from_surfaces = false;
};

/// @brief The likelihood field: exp(-d^2 / (2 sigma^2)) per cell, d the distance to the
/// nearest Occupied cell (of the obstacles' surface, with from_surfaces) clamped to
/// max_distance, over the map's own geometry.
///
/// Endpoints off the map score exp(-max_distance^2 / (2 sigma^2)), as if far from any wall.
/// @throws ConfigError when sigma or max_distance is not a positive finite number.
LikelihoodGrid buildLikelihoodField(const OccupancyGrid& map, const LikelihoodFieldParams& params);

/// @brief The paper's observation model (eq. 5): the max of the occupancy (Occupied = 1, else 0)
/// over the 2x2 map cells whose centres surround a beam endpoint.
///
/// Precomputed on a grid shifted by half a cell (origin - res/2, one more row and column), so
/// that atWorld(x, y) on the result is exactly that 2x2 max: shifted cell (jx, jy) covers the
/// points whose four nearest map cells are (jx-1..jx, jy-1..jy). Map cells off the map count as
/// 0, and so do endpoints beyond the shifted grid (outside_value = 0).
LikelihoodGrid buildOccupancyMaxGrid(const OccupancyGrid& map);

}  // namespace bioloc
