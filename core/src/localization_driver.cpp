#include "bioloc/core/localization_driver.hpp"

#include <chrono>

namespace bioloc {

LocalizationDriver::LocalizationDriver(Localizer& localizer, const UpdateGate& gate,
                                       const OdometryNoise& noise)
    : localizer_(localizer), gate_(gate), noise_(noise) {}

StampedPose LocalizationDriver::processScan(const Pose2D& odom_pose, const LaserScan& scan) {
  ++scans_;
  // The motion is expressed in the robot frame of the last update, which is what both
  // localizers' motion models take.
  const Pose2D motion = has_update_ ? between(last_update_odom_, odom_pose) : Pose2D{};
  last_scan_updated_ = !has_update_ || gate_.admits(motion);
  if (!last_scan_updated_) {
    current_estimate_ = last_estimate_;
    current_estimate_.pose = compose(last_estimate_.pose, motion);
    current_estimate_.covariance =
        propagateByOdometry(last_estimate_.covariance, last_estimate_.pose, motion, noise_);
    return {scan.stamp, current_estimate_.pose};
  }

  const auto start = std::chrono::steady_clock::now();
  last_estimate_ = localizer_.update(motion, scan);
  update_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++updates_;
  has_update_ = true;
  last_update_odom_ = odom_pose;
  current_estimate_ = last_estimate_;
  return {scan.stamp, last_estimate_.pose};
}

}  // namespace bioloc
