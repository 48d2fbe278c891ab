#include "bioloc/core/localization_driver.hpp"

#include <chrono>

namespace bioloc {

LocalizationDriver::LocalizationDriver(Localizer& localizer, const UpdateGate& gate)
    : localizer_(localizer), gate_(gate) {}

StampedPose LocalizationDriver::processScan(const Pose2D& odom_pose, const LaserScan& scan) {
  ++scans_;
  // The motion is expressed in the robot frame of the last update, which is what both
  // localizers' motion models take.
  const Pose2D motion = has_update_ ? between(last_update_odom_, odom_pose) : Pose2D{};
  last_scan_updated_ = !has_update_ || gate_.admits(motion);
  if (!last_scan_updated_) return {scan.stamp, compose(last_estimate_.pose, motion)};

  const auto start = std::chrono::steady_clock::now();
  last_estimate_ = localizer_.update(motion, scan);
  update_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++updates_;
  has_update_ = true;
  last_update_odom_ = odom_pose;
  return {scan.stamp, last_estimate_.pose};
}

}  // namespace bioloc
