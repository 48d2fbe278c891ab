#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief One planar LiDAR sweep, in the convention of sensor_msgs/LaserScan.
///
/// Beam i points at angle_min + i * angle_increment in the sensor frame. A range that
/// is NaN, infinite, below range_min or at/above range_max is not a reading (a dropout
/// or "no return"); readers keep such beams so that beam indices stay aligned.
struct LaserScan {
  double stamp = 0.0;            ///< seconds
  double angle_min = 0.0;        ///< radians
  double angle_increment = 0.0;  ///< radians
  double range_min = 0.0;        ///< metres
  double range_max = 0.0;        ///< metres
  std::vector<float> ranges;     ///< metres, one per beam
  Pose2D sensor_offset;          ///< the sensor's pose in the robot frame

  /// @brief Whether beam i holds a usable reading.
  [[nodiscard]] bool isValid(std::size_t i) const {
    const float r = ranges[i];
    // Without short-circuits: loops over a scan's beams (valid and invalid at random) stay
    // free of mispredicted branches.
    return (static_cast<int>(std::isfinite(r)) & static_cast<int>(r >= range_min) &
            static_cast<int>(r < range_max)) != 0;
  }

  /// @brief The bearing of beam i in the sensor frame.
  [[nodiscard]] double angle(std::size_t i) const {
    return angle_min + static_cast<double>(i) * angle_increment;
  }

  /// @brief How many beams hold a usable reading.
  [[nodiscard]] std::size_t validCount() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < ranges.size(); ++i) n += isValid(i) ? 1 : 0;
    return n;
  }
};

}  // namespace bioloc
