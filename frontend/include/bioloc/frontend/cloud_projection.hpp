#pragma once

#include <cstddef>
#include <numbers>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/frontend/cloud_filters.hpp"
#include "bioloc/frontend/cloud_local_ground.hpp"
#include "bioloc/frontend/cloud_types.hpp"
#include "bioloc/maps/z_reference.hpp"

namespace bioloc {

/// @brief How projected points become beams: `beams` equal bins over [angle_min, angle_max].
///
/// Bin i holds the bearings [e_i, e_(i+1)) with e_i = angle_min + i * angle_increment and
/// angle_increment = (angle_max - angle_min) / beams; the last bin also holds angle_max
/// itself. Bearings are atan2(y, x), in [-pi, pi]. The edges may lie up to 1e-4 rad beyond
/// -pi and pi, so that typed values such as 3.1416 are accepted.
struct ScanBinning {
  int beams = 360;                       ///< number of bins (beams of the output scan)
  double angle_min = -std::numbers::pi;  ///< rad: lower edge of the first bin, >= -pi
  double angle_max = std::numbers::pi;   ///< rad: upper edge of the last bin, <= pi
  double range_min = 0.1;                ///< m: nearer points are dropped
  double range_max = 30.0;               ///< m: points this far or farther are dropped
};

/// @brief The whole 3D-to-2D projection.
struct CloudProjectionParams {
  /// The sensor's pose in the robot frame (x forward, z up, origin where the 2D pose is);
  /// points are moved into the robot frame before anything else.
  PoseRPY mount;
  double z_min = 0.1;  ///< m, robot frame: lowest point kept (inclusive)
  double z_max = 1.0;  ///< m, robot frame: highest point kept (inclusive)
  /// Absolute: z_min, z_max are z in the robot frame. Ground: heights above the local ground
  /// under each point (estimateLocalGround over the cloud in the robot frame); points over
  /// cells without a ground estimate count as outside the band.
  ZReference z_reference = ZReference::Absolute;
  LocalGroundParams local_ground = {};  ///< the local ground, with ZReference::Ground only
  GroundRemovalParams ground;           ///< applied before the height band
  double voxel_size = 0.0;  ///< m: VoxelGrid leaf applied to the band's points; 0 is off
  ScanBinning binning;      ///< bins, field of view and range limits of the planar scan
};

/// @brief What happened to the points of one projection.
struct ProjectionStats {
  std::size_t input = 0;          ///< points given
  std::size_t non_finite = 0;     ///< dropped: a NaN or infinite coordinate
  std::size_t ground = 0;         ///< dropped: on the ground plane
  std::size_t outside_band = 0;   ///< dropped: z outside [z_min, z_max]
  std::size_t binning_input = 0;  ///< points that reached the binning (after the voxel grid)
  std::size_t outside_fov = 0;    ///< dropped: bearing outside [angle_min, angle_max]
  std::size_t outside_range = 0;  ///< dropped: planar range outside [range_min, range_max)
  std::size_t binned = 0;         ///< points that fell into a bin
  std::size_t filled_beams = 0;   ///< beams with a return
};

/// @brief Bins points (robot frame) into a planar scan, keeping the nearest return per bin,
/// as pointcloud_to_laserscan does: the planar range is hypot(x, y) (z is ignored), and a
/// bin without a return holds NaN.
///
/// The scan's angle_min is the centre of the first bin (angle_min + angle_increment / 2),
/// so that each beam's bearing is its bin's centre; range_min and range_max are the
/// binning's; sensor_offset is zero (ranges are measured from the robot frame's origin);
/// stamp is 0. Ranges are stored as float, and a point is kept only if its float range r
/// satisfies range_min <= r < range_max, so every filled beam is valid (LaserScan::isValid).
/// @param stats if not null, its binning counters are incremented.
/// @throws ConfigError for invalid binning parameters.
LaserScan binPoints(const Cloud3D& points, const ScanBinning& binning,
                    ProjectionStats* stats = nullptr);

/// @brief Checks every option of a projection (mount, height band, voxel size, binning,
/// local ground) without projecting anything.
/// @throws ConfigError naming the first bad option.
void checkProjection(const CloudProjectionParams& params);

/// @brief Projects a cloud given in the sensor frame: mount transform, drop non-finite
/// points, the local ground (ZReference::Ground, from all these points), optional ground
/// removal, height band, optional voxel grid, then binPoints.
/// @param stats if not null, overwritten with the counts of this projection.
/// @param binning_input if not null, receives the points handed to binPoints (robot frame:
/// the band's points after the voxel grid), e.g. to draw them.
/// @throws ConfigError for invalid parameters.
LaserScan projectCloud(const Cloud3D& cloud, const CloudProjectionParams& params,
                       ProjectionStats* stats = nullptr, Cloud3D* binning_input = nullptr);

}  // namespace bioloc
