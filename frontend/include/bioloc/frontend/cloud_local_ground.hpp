#pragma once

#include <cstddef>

#include "bioloc/frontend/cloud_types.hpp"
#include "bioloc/maps/ground_surface.hpp"

namespace bioloc {

/// @brief The ground under one cloud, for a band of heights above it (`project-scan
/// --z-reference ground`). Unlike one RANSAC plane, it follows hills, ramps and steps.
struct LocalGroundParams {
  double cell_size = 0.25;  ///< m: the grid of lowest points
  double extent = 30.0;     ///< m: only points with |x|, |y| below this make the grid
  /// The filtering of estimateGroundSurface. Its tolerance is the height noise of the sensor
  /// on the ground; the radii are in metres, so they do not depend on cell_size.
  GroundSurfaceParams surface{30.0, 0.05, 0.5, 1.0};
};

/// @brief Estimates the ground under a cloud given in a frame whose +z is up (the robot
/// frame): per cell of a grid centred on the origin, the lowest point; then
/// estimateGroundSurface (object tops dropped, holes filled, median-smoothed). Non-finite
/// points and points beyond `extent` are left out.
/// @returns a surface with no cells for a cloud without usable points.
/// @throws ConfigError for invalid parameters.
GroundSurface estimateLocalGround(const Cloud3D& cloud, const LocalGroundParams& params = {});

/// @brief Checks the parameters as estimateLocalGround does, for option checks up front.
/// @throws ConfigError naming the parameter.
void checkLocalGroundParams(const LocalGroundParams& params);

/// @brief The height of a point above a ground surface: z minus the ground height of the cell
/// under (x, y); NaN off the grid or where the cell has no ground estimate.
double heightAboveGround(const GroundSurface& ground, const Eigen::Vector3f& point);

}  // namespace bioloc
