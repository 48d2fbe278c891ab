#pragma once

#include <Eigen/Core>

#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief How fast the uncertainty of a pose moved by odometry alone grows: per metre
/// travelled and per radian turned (one radian counts as one metre of motion), the
/// standard deviation added to each position axis (`xy`, m) and to the heading (`yaw`,
/// rad). Zero: the covariance only turns with the motion.
struct OdometryNoise {
  double xy = 0.0;   ///< m per metre of motion
  double yaw = 0.0;  ///< rad per metre of motion
};

/// @brief The covariance of `from` (world frame, covariance `covariance`) moved by
/// `motion` (its robot frame) by odometry alone, without a scan: the first-order
/// propagation through compose(from, motion), where the heading's uncertainty swings the
/// position, plus `noise` times the motion's length sqrt(dx² + dy² + dθ²), squared.
[[nodiscard]] Eigen::Matrix3d propagateByOdometry(const Eigen::Matrix3d& covariance,
                                                  const Pose2D& from, const Pose2D& motion,
                                                  const OdometryNoise& noise);

}  // namespace bioloc
