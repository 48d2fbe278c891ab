#pragma once

#include <cstddef>
#include <cstdint>

#include "bioloc/core/grid.hpp"

namespace bioloc {

/// @brief How a ground surface is made from the lowest surface seen in each cell.
struct GroundSurfaceParams {
  /// Degrees: ground that slopes or steps more steeply than this is an obstacle, and a cell
  /// standing higher above its surroundings than this slope allows is not ground (a wall, a
  /// post, a table). 30 degrees is about what wheeled outdoor robots are rated to climb.
  double max_slope_deg = 30.0;
  /// Metres: height differences this small are noise or quantization, never a step. The
  /// OctoMap ground uses one voxel edge.
  double tolerance = 0.05;
  /// Metres: radius of the connected surface patch a plane is fitted to, for the smoothed
  /// height and the slope of each cell.
  double smoothing_radius = 0.3;
  /// Metres: cells without ground this close to measured ground get an interpolated height
  /// (under objects, in gaps of the data); farther ones keep none.
  double fill_radius = 1.0;
};

/// @brief A ground height map over a grid of cells, and where the ground is not drivable.
struct GroundSurface {
  /// Metres: the smoothed ground height of each cell; NaN where there is no estimate.
  Grid2D<float> height;
  /// 1 where the ground steps up from a neighbour or slopes more than max_slope_deg.
  Grid2D<std::uint8_t> steep;
  std::size_t measured = 0;     ///< cells with a lowest surface
  std::size_t rejected = 0;     ///< of those, not taken for ground (tops of objects)
  std::size_t filled = 0;       ///< cells with a height but no ground of their own
  std::size_t steep_cells = 0;  ///< cells marked steep
};

/// @brief Estimates the ground from the lowest surface height of each cell (NaN: none seen).
///
/// 1. A cell is ground if no other cell is lower than the slope limit allows:
///    z(c) <= min over q of (z(q) + tan(max_slope) * d(c, q)) + tolerance, with d a chamfer
///    distance (slope-based filtering, after Vosselman 2000). This drops the tops of walls,
///    posts and furniture, which stand above their surroundings.
/// 2. Dropped cells that join ground through a chain of 4-neighbours no more than one step
///    limit apart (tolerance + tan(max_slope) * cell) are ground again: the edge of a terrace
///    above a step, whose far side is ground.
/// 3. Each cell's height is the (lower) median of the ground cells within smoothing_radius:
///    robust to the voxel noise of real floors, and a straight step edge stays in place.
/// 4. Cells still without a height within fill_radius of one get the mean of their known
///    neighbours, ring by ring (under objects, gaps in the data).
/// 5. Where step 3 gave a height, a cell higher than an 8-neighbour (also from step 3) by more
///    than tolerance + tan(max_slope) * distance is steep (the top of a step), and so is a
///    cell whose least-squares plane, fitted to the surface connected to it within
///    smoothing_radius without crossing a step, is steeper than max_slope. Interpolated
///    heights (step 4) say nothing about the ground's shape and are never steep.
/// Deterministic and single-threaded: the same input gives the same output bit for bit.
/// @throws ConfigError for parameters out of range (slope in (0, 90) degrees, tolerance and
/// radii >= 0 and finite), a grid without a positive resolution or a bound of another size.
/// @param free_bottom if not null, per cell the lowest height known to be free (NaN: none),
/// over the same geometry. The ground cannot lie above it, so it joins the lowest surface in
/// step 1's minimum: a table top whose floor was never seen, only the free space above it,
/// is still no ground.
GroundSurface estimateGroundSurface(const Grid2D<float>& lowest_surface,
                                    const GroundSurfaceParams& params,
                                    const Grid2D<float>* free_bottom = nullptr);

/// @brief Checks the parameters as estimateGroundSurface does, for option checks up front.
/// @throws ConfigError naming the parameter.
void checkGroundSurfaceParams(const GroundSurfaceParams& params);

}  // namespace bioloc
