#pragma once

#include <Eigen/Core>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief A localizer's belief summarised as one pose.
struct PoseEstimate {
  Pose2D pose;
  /// Covariance of (x, y, theta), m² and rad².
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  /// Share of the belief (activity or particle weight) that supports this pose, in [0, 1].
  double confidence = 0.0;
};

/// @brief The interface the localization driver uses for both methods (pose cells, MCL).
///
/// Called once per accepted scan, never per beam, so a virtual call costs nothing here.
class Localizer {
 public:
  virtual ~Localizer() = default;

  /// @brief Belief spread over all free space: no idea where the robot is.
  virtual void initializeGlobal() = 0;
  /// @brief Belief around a known pose with standard deviations sigma_xy (m), sigma_theta (rad).
  virtual void initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) = 0;
  /// @brief One filter step: move by the odometry motion (robot frame of the previous
  /// update) and weigh against the scan.
  virtual void update(const Pose2D& motion, const LaserScan& scan) = 0;
  /// @brief The current best pose.
  [[nodiscard]] virtual PoseEstimate estimate() const = 0;
};

}  // namespace bioloc
