#pragma once

#include <cstddef>

#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc {

/// @brief Ground removal: RANSAC fit of a near-horizontal plane among the low points.
struct GroundRemovalParams {
  bool enabled = false;              ///< off by default: a height band above the floor suffices
  double max_height = 0.3;           ///< m: only points with z below this are ground candidates
  double distance_threshold = 0.05;  ///< m: candidates this close to the plane are ground
  double max_tilt = 0.15;            ///< rad: largest angle between the plane normal and +z
  int max_iterations = 200;          ///< RANSAC iterations
  std::size_t min_inliers = 50;      ///< a plane with fewer inliers is not taken for ground
};

/// @brief Removes the ground plane (PCL SACSegmentation, perpendicular-plane model about +z,
/// deterministic seed). Points are in a frame whose +z is up (the robot frame). Nothing is
/// removed when fewer than min_inliers candidates fit a plane.
/// @param removed if not null, receives how many points were removed.
/// @throws ConfigError for invalid parameters.
Cloud3D removeGround(const Cloud3D& cloud, const GroundRemovalParams& params,
                     std::size_t* removed = nullptr);

/// @brief Voxel-grid downsampling (PCL VoxelGrid's rule): one point per occupied cube of
/// edge `leaf_size`, the centroid of the points inside it, in the order of the cubes'
/// linear index. Cubes are aligned to multiples of leaf_size. Non-finite points are
/// skipped.
/// @throws ConfigError for a leaf size that is not positive and finite, or so small that
///         the cloud's extent holds more than 9e18 cubes.
Cloud3D voxelDownsample(const Cloud3D& cloud, double leaf_size);

}  // namespace bioloc
