#pragma once

#include <cmath>

#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief When a scan is worth a filter update: after this much motion since the last one.
///
/// Same rule as AMCL's update_min_d / update_min_a, and the one gate both methods use
/// (`mcl.update_min_d`, `posecell.update_min_d`, ...). Both zero means every scan updates.
struct UpdateGate {
  double min_distance = 0.25;  ///< metres travelled since the last update
  double min_angle = 0.2;      ///< radians turned since the last update

  /// @brief Whether `motion` (since the last update, in that update's robot frame) is
  /// enough for another update.
  [[nodiscard]] bool admits(const Pose2D& motion) const {
    return std::hypot(motion.x, motion.y) >= min_distance || std::abs(motion.theta) >= min_angle;
  }
};

}  // namespace bioloc
