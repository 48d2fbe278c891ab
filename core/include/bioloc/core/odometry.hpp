#pragma once

#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief One wheel-odometry reading: the robot's pose in the odometry frame at a time.
///
/// Only differences between two readings carry meaning (see between()).
struct OdometryReading {
  double stamp = 0.0;  ///< seconds
  Pose2D pose;         ///< pose in the odometry frame
  double tv = 0.0;     ///< translational velocity, m/s (informational)
  double rv = 0.0;     ///< rotational velocity, rad/s (informational)
};

}  // namespace bioloc
