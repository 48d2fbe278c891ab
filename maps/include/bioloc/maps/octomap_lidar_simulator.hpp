#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <numbers>
#include <vector>

#include "bioloc/maps/octomap_tree.hpp"

namespace bioloc {

/// @brief A spinning multi-beam LiDAR (Velodyne VLP-16 by default): `rings` beams evenly
/// spread over [elevation_min, elevation_max], swept through a full turn in azimuth steps.
struct SpinningLidarModel {
  int rings = 16;                                         ///< beams stacked vertically
  double elevation_min = -15.0 * std::numbers::pi / 180;  ///< rad, lowest beam (up is +)
  double elevation_max = 15.0 * std::numbers::pi / 180;   ///< rad, highest beam
  double azimuth_step = 0.2 * std::numbers::pi / 180;     ///< rad between firings
  double range_min = 0.5;                                 ///< m, nearer hits are dropped
  double range_max = 30.0;                                ///< m, farther hits are dropped
  double range_noise = 0.0;                               ///< m, std. dev. along the beam
};

/// @brief Simulates one sweep by casting every beam through the tree (octomap castRay).
///
/// A beam returns where it first enters an occupied voxel, on the voxel's face; unknown
/// voxels are passed through as free. Beams that hit nothing within range_max, or hit
/// nearer than range_min, return nothing. Firing k of ring r points at azimuth
/// k * azimuth_step (k = 0 .. ceil(2 pi / azimuth_step) - 1) and elevation
/// elevation_min + r * (elevation_max - elevation_min) / (rings - 1) in the sensor frame
/// (x forward, z up). Noise is Gaussian, drawn from `seed` and the firing's indices, so the
/// same call gives the same cloud on any number of threads.
/// @param sensor_pose the sensor's pose in the tree's frame.
/// @returns the hit points in the sensor frame, ring-major within each azimuth, in firing
/// order.
/// @throws ConfigError for an invalid model; std::invalid_argument for an unsupported tree.
std::vector<Eigen::Vector3f> simulateSpinningLidar(const octomap::AbstractOccupancyOcTree& tree,
                                                   const Eigen::Isometry3d& sensor_pose,
                                                   const SpinningLidarModel& model,
                                                   std::uint64_t seed = 0);

}  // namespace bioloc
