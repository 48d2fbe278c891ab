#pragma once

#include <cstddef>
#include <vector>

#include "bioloc/core/laser_scan.hpp"

namespace bioloc::posecell {

/// @brief Beam endpoints in the robot frame (sensor_offset ⊕ beam), with the per-beam
/// trigonometry cached across scans of the same geometry.
///
/// A LiDAR's beam angles do not change from scan to scan, so cos/sin of each beam angle
/// and of the sensor's mounting yaw are computed once and reused while angle_min,
/// angle_increment, the beam count and the mounting yaw stay the same. The arithmetic is
/// compose(sensor_offset, {r cos a, r sin a, 0}) term for term: the same bits.
class BeamEndpoints {
 public:
  /// @brief Endpoints of `beams` (indices into scan.ranges) into x, y (metres, resized).
  void compute(const LaserScan& scan, const std::vector<std::size_t>& beams, std::vector<double>& x,
               std::vector<double>& y);

 private:
  void refreshTrig(const LaserScan& scan);

  double angle_min_ = 0.0;
  double angle_increment_ = 0.0;
  double mount_theta_ = 0.0;
  std::size_t count_ = 0;
  bool valid_ = false;
  double mount_cos_ = 1.0;
  double mount_sin_ = 0.0;
  std::vector<double> cos_;  // per raw beam index
  std::vector<double> sin_;
};

}  // namespace bioloc::posecell
