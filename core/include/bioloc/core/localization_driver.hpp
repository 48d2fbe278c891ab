#pragma once

#include <cstddef>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/odometry_covariance.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/trajectory.hpp"
#include "bioloc/core/update_gate.hpp"

namespace bioloc {

/// @brief Feeds a stream of (odometry pose, scan) pairs to a Localizer and yields one pose
/// per scan, whether or not the scan passed the gate.
///
/// A gated scan is answered with the last estimate moved by the odometry since that
/// update, so the output has one pose per laser message, as evaluators expect; its
/// covariance grows with that motion by `noise` (propagateByOdometry).
class LocalizationDriver {
 public:
  /// @brief Drive `localizer` (not owned; must outlive the driver) with the given gate;
  /// the covariance of a gated scan's pose grows by `noise`.
  LocalizationDriver(Localizer& localizer, const UpdateGate& gate, const OdometryNoise& noise = {});

  /// @brief Process one scan taken when odometry read `odom_pose`; returns the pose to report.
  StampedPose processScan(const Pose2D& odom_pose, const LaserScan& scan);

  /// @brief Scans seen so far.
  [[nodiscard]] std::size_t scans() const { return scans_; }
  /// @brief Scans that passed the gate and updated the localizer.
  [[nodiscard]] std::size_t updates() const { return updates_; }
  /// @brief Wall-clock seconds spent inside Localizer::update, summed over all updates.
  [[nodiscard]] double updateSeconds() const { return update_seconds_; }
  /// @brief The estimate of the most recent update (before odometry propagation).
  [[nodiscard]] const PoseEstimate& lastEstimate() const { return last_estimate_; }
  /// @brief The estimate of the scan just processed, whose pose processScan returned: the
  /// last update's, for a gated scan moved by the odometry since, its covariance grown.
  [[nodiscard]] const PoseEstimate& currentEstimate() const { return current_estimate_; }
  /// @brief Whether the scan just processed updated the localizer.
  [[nodiscard]] bool lastScanUpdated() const { return last_scan_updated_; }

 private:
  Localizer& localizer_;
  UpdateGate gate_;
  OdometryNoise noise_;
  bool has_update_ = false;
  bool last_scan_updated_ = false;
  Pose2D last_update_odom_;
  PoseEstimate last_estimate_;
  PoseEstimate current_estimate_;
  std::size_t scans_ = 0;
  std::size_t updates_ = 0;
  double update_seconds_ = 0.0;
};

}  // namespace bioloc
