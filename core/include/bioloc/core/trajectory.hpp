#pragma once

#include <vector>

#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief A pose at a time.
struct StampedPose {
  double stamp = 0.0;  ///< seconds
  Pose2D pose;
};

/// @brief A time-ordered sequence of poses (what TUM files hold, restricted to the plane).
using Trajectory = std::vector<StampedPose>;

}  // namespace bioloc
