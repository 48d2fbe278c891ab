#pragma once

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/frontend/cloud_projection.hpp"
#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc {

/// @brief The online 3D-to-2D step of a robot with a 3D LiDAR: one cloud in, one LaserScan
/// out, for the localizer's update().
///
/// The options are `bioloc project-scan`'s (CloudProjectionParams: mount, height band,
/// ground removal, voxel grid, binning), checked once at construction so that the loop
/// never throws for them. Each scan is the projection of projectCloud(), stamped; no file
/// I/O. One thread drives one projector.
class CloudScanProjector {
 public:
  /// @throws ConfigError for invalid parameters (the message names the bad option).
  explicit CloudScanProjector(const CloudProjectionParams& params);

  /// @brief The planar scan of `cloud` (sensor frame), stamped `stamp` (seconds).
  [[nodiscard]] LaserScan project(const Cloud3D& cloud, double stamp = 0.0);

  /// @brief What happened to the points of the last projection.
  [[nodiscard]] const ProjectionStats& lastStats() const { return stats_; }
  /// @brief The parameters in use.
  [[nodiscard]] const CloudProjectionParams& params() const { return params_; }

 private:
  CloudProjectionParams params_;
  ProjectionStats stats_;
};

}  // namespace bioloc
