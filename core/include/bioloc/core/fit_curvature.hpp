#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <span>

#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief How sharply a scan's fit to the map pins a pose down, from the scan's endpoints
/// on the smooth field F (bilinear, interpolateField) at that pose.
struct FitCurvature {
  /// @brief The mean over the endpoints of J Jᵀ, J the gradient of F at the endpoint with
  /// respect to the pose (x, y, yaw): the Gauss-Newton curvature, per endpoint, of the
  /// fit's cost mean (1 - F)² / 2. Large along a direction that moves the endpoints off the
  /// walls, zero along one that slides them along the walls (a corridor's length);
  /// endpoints far from any wall (F flat) add nothing. 1/m², 1/(m rad), 1/rad².
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  /// @brief The mean over the endpoints of (1 - F)²: 0 when every endpoint lies on a
  /// wall, 1 when none is near one.
  double mean_squared_residual = 1.0;
  /// @brief How many endpoints were measured.
  std::size_t endpoints = 0;
};

/// @brief The fit's curvature at `pose` of the endpoints (end_x[k], end_y[k]), robot frame
/// (m); both spans have the same length. No endpoints: zero information, residual 1.
[[nodiscard]] FitCurvature fitCurvature(const LikelihoodGrid& field, const Pose2D& pose,
                                        std::span<const double> end_x,
                                        std::span<const double> end_y);

}  // namespace bioloc
