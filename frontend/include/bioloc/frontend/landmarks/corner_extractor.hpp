#pragma once

#include <Eigen/Core>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/viewcells/landmark.hpp"
#include "bioloc/core/viewcells/view_cell_params.hpp"
#include "bioloc/frontend/landmarks/corner_detection.hpp"

namespace bioloc {

/// @brief The valid beams of a scan as points in the robot frame (sensor_offset applied), in
/// beam order.
std::vector<Eigen::Vector2f> scanPointsInRobotFrame(const LaserScan& scan);

/// @brief Whether the scan's beams cover the full circle, so its last beam neighbours its
/// first.
bool coversFullCircle(const LaserScan& scan);

/// @brief The local view cells' landmark extractor: corner points of a 2D LiDAR scan.
///
/// Algorithm (docs/LANDMARKS.md has the details and the parameters' meaning):
/// 1. The valid beams become points in the robot frame (scanPointsInRobotFrame).
/// 2. PCL VoxelGrid (leaf = voxel_size) evens out their density, so that near walls, where
///    beams crowd, do not dominate and the same place gives the same samples from any range
///    or beam count.
/// 3. VoxelGrid returns voxels in grid order: the samples are sorted again by bearing around
///    the sensor, and the sequence starts after the largest bearing gap (the unseen back of a
///    partial scan), so that neighbours along the scan are neighbours in the array.
/// 4. detectCornersAlongScan: cuts at range discontinuities (no window spans one; a
///    surface's end is no corner), surface-variation curvature over ±curvature_neighbours
///    samples, peaks of at least corner_curvature_min, each moved to its window's vertex,
///    non-maximum suppression within corner_suppression_radius, the max_corners strongest,
///    refined to the intersection of the two arms when both are straight.
///
/// Corners come out in scan order (by bearing), in the robot frame. Deterministic; const and
/// safe to call from several threads at once.
class CornerExtractor final : public LandmarkExtractor {
 public:
  /// @brief Takes every extraction field of params (voxel_size, curvature_neighbours,
  /// corner_curvature_min, corner_suppression_radius, max_corners, break_distance,
  /// break_range_fraction, refine_at_arm_intersection, refine_max_arm_residual,
  /// occluding_edges).
  /// @throws ConfigError when one is out of range (validateCornerExtraction).
  explicit CornerExtractor(const ViewCellParams& params);

  /// @brief The corners of one scan; none for an empty or all-invalid scan.
  [[nodiscard]] Landmark extract(const LaserScan& scan) const override;

  /// @brief Steps 2–4 on points given directly (any order, robot frame), seen from a sensor
  /// at sensor_origin (robot frame); `full_circle` when they come from a 360° sweep.
  /// Non-finite points are skipped.
  [[nodiscard]] std::vector<Corner> cornersOf(const std::vector<Eigen::Vector2f>& points,
                                              const Eigen::Vector2f& sensor_origin,
                                              bool full_circle) const;

 private:
  ViewCellParams params_;
};

}  // namespace bioloc
