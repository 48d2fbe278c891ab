#include "bioloc/core/localization_driver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace bioloc {
namespace {

// A localizer that believes in pure odometry from a fixed start, and records its calls.
class DeadReckoning : public Localizer {
 public:
  void initializeGlobal() override {}
  void initializeGaussian(const Pose2D& mean, double, double) override { pose_ = mean; }
  PoseEstimate update(const Pose2D& motion, const LaserScan&) override {
    motions.push_back(motion);
    pose_ = compose(pose_, motion);
    return estimate();
  }
  [[nodiscard]] PoseEstimate estimate() const override {
    PoseEstimate e;
    e.pose = pose_;
    return e;
  }
  std::vector<Pose2D> motions;

 private:
  Pose2D pose_;
};

LaserScan scanAt(double stamp) {
  LaserScan s;
  s.stamp = stamp;
  return s;
}

TEST(LocalizationDriver, FirstScanAlwaysUpdatesWithZeroMotion) {
  DeadReckoning loc;
  LocalizationDriver driver(loc, UpdateGate{});
  const StampedPose out = driver.processScan({5.0, 1.0, 0.3}, scanAt(10.0));
  ASSERT_EQ(loc.motions.size(), 1u);
  EXPECT_DOUBLE_EQ(loc.motions[0].x, 0.0);
  EXPECT_DOUBLE_EQ(loc.motions[0].theta, 0.0);
  EXPECT_DOUBLE_EQ(out.stamp, 10.0);
  EXPECT_EQ(driver.updates(), 1u);
}

TEST(LocalizationDriver, GatesSmallMotionAndPropagatesByOdometry) {
  DeadReckoning loc;
  loc.initializeGaussian({1.0, 2.0, std::numbers::pi / 2}, 0, 0);
  LocalizationDriver driver(loc, UpdateGate{0.25, 0.2});
  driver.processScan({0.0, 0.0, 0.0}, scanAt(0.0));
  // 0.1 m forward in odometry: gated; the report moves along the estimate's heading (+y).
  const StampedPose gated = driver.processScan({0.1, 0.0, 0.0}, scanAt(0.1));
  EXPECT_EQ(driver.updates(), 1u);
  EXPECT_FALSE(driver.lastScanUpdated());
  EXPECT_NEAR(gated.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(gated.pose.y, 2.1, 1e-12);
  // 0.3 m in total: passes the distance gate; the localizer sees the whole motion at once.
  const StampedPose updated = driver.processScan({0.3, 0.0, 0.0}, scanAt(0.2));
  EXPECT_TRUE(driver.lastScanUpdated());
  ASSERT_EQ(loc.motions.size(), 2u);
  EXPECT_NEAR(loc.motions[1].x, 0.3, 1e-12);
  EXPECT_NEAR(updated.pose.y, 2.3, 1e-12);
  EXPECT_EQ(driver.scans(), 3u);
}

TEST(LocalizationDriver, RotationAlonePassesTheAngleGate) {
  DeadReckoning loc;
  LocalizationDriver driver(loc, UpdateGate{0.25, 0.2});
  driver.processScan({0.0, 0.0, 0.0}, scanAt(0.0));
  driver.processScan({0.0, 0.0, 0.1}, scanAt(0.1));
  EXPECT_EQ(driver.updates(), 1u);
  driver.processScan({0.0, 0.0, -0.25}, scanAt(0.2));
  EXPECT_EQ(driver.updates(), 2u);
  EXPECT_NEAR(loc.motions[1].theta, -0.25, 1e-12);
}

TEST(LocalizationDriver, AGatedScansCovarianceGrowsWithTheOdometry) {
  DeadReckoning loc;  // its estimates carry the identity covariance
  LocalizationDriver driver(loc, UpdateGate{0.25, 0.2}, OdometryNoise{0.05, 0.2});
  driver.processScan({0.0, 0.0, 0.0}, scanAt(0.0));
  EXPECT_EQ(driver.currentEstimate().covariance, Eigen::Matrix3d::Identity());
  const StampedPose gated = driver.processScan({0.1, 0.0, 0.0}, scanAt(0.1));
  ASSERT_FALSE(driver.lastScanUpdated());
  const PoseEstimate& current = driver.currentEstimate();
  EXPECT_EQ(current.pose.x, gated.pose.x);
  EXPECT_EQ(current.pose.y, gated.pose.y);
  const Eigen::Matrix3d expected = propagateByOdometry(
      Eigen::Matrix3d::Identity(), driver.lastEstimate().pose, {0.1, 0.0, 0.0}, {0.05, 0.2});
  EXPECT_EQ(current.covariance, expected);
  EXPECT_GT(current.covariance(1, 1), 1.0);  // the heading's swing over 0.1 m, and noise
  EXPECT_EQ(driver.lastEstimate().covariance, Eigen::Matrix3d::Identity());
  // An update answers with the localizer's own estimate again.
  driver.processScan({0.3, 0.0, 0.0}, scanAt(0.2));
  ASSERT_TRUE(driver.lastScanUpdated());
  EXPECT_EQ(driver.currentEstimate().covariance, Eigen::Matrix3d::Identity());
  EXPECT_EQ(driver.currentEstimate().pose.y, driver.lastEstimate().pose.y);
}

TEST(LocalizationDriver, ZeroGateUpdatesEveryScan) {
  DeadReckoning loc;
  LocalizationDriver driver(loc, UpdateGate{0.0, 0.0});
  for (int i = 0; i < 5; ++i) driver.processScan({0.0, 0.0, 0.0}, scanAt(i));
  EXPECT_EQ(driver.updates(), 5u);
}

}  // namespace
}  // namespace bioloc
