#pragma once

#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/frontend/sim/world.hpp"

namespace bioloc::sim {

/// @brief How to rasterise a world into a map.
struct WorldRasterParams {
  double resolution = 0.05;  ///< metres per cell
  double margin = 0.25;      ///< metres of Unknown border around the world's bounding box
};

/// @brief The map of a world: a cell is Occupied if it shares area with a wall, else Free if
/// its centre lies inside the world's interior, else Unknown.
///
/// The grid's origin is a whole multiple of the resolution, so walls whose faces lie on such
/// multiples (the built-in worlds') cover whole cells. Throws ConfigError for a resolution or
/// margin that is not positive and finite.
OccupancyGrid rasterizeWorld(const World& world, const WorldRasterParams& params = {});

}  // namespace bioloc::sim
