#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/sim/world.hpp"

namespace bioloc::sim {

/// @brief How many beams of `scan`, taken from `robot_pose`, first meet one of the world's
/// cues (World::addCue) nearer than the scan's range_max.
///
/// Exact ray casting along the scan's own beam bearings from robot_pose ⊕ sensor_offset,
/// without noise or dropout: whether the cue is in the sensor's line of sight, not whether a
/// noisy beam happened to return from it.
std::size_t cueBeams(const World& world, const LaserScan& scan, const Pose2D& robot_pose);

/// @brief Merges a time-ordered series of scans into the stamp intervals [first, last] of
/// the runs of consecutive scans that are marked (e.g. that see the cue).
class StampIntervals {
 public:
  /// @brief The next scan, later than the previous one.
  void add(double stamp, bool marked);
  /// @brief The intervals so far; a single marked scan between unmarked ones is [t, t].
  [[nodiscard]] const std::vector<std::array<double, 2>>& intervals() const { return intervals_; }

 private:
  std::vector<std::array<double, 2>> intervals_;
  bool open_ = false;  // whether the previous scan was marked
};

}  // namespace bioloc::sim
