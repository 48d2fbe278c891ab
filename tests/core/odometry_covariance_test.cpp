// A pose moved by odometry alone (a scan the update gate skips): its heading's
// uncertainty swings the position, and the noise grows with the motion.
#include "bioloc/core/odometry_covariance.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace bioloc {
namespace {

TEST(OdometryCovariance, StandingStillWithoutNoiseKeepsTheCovariance) {
  Eigen::Matrix3d c;
  c << 0.04, 0.01, 0.002, 0.01, 0.09, -0.003, 0.002, -0.003, 0.01;
  EXPECT_EQ(propagateByOdometry(c, {1.0, 2.0, 0.7}, {}, {0.05, 0.2}), c);
}

TEST(OdometryCovariance, HeadingUncertaintySwingsThePositionSideways) {
  const Eigen::Matrix3d c = Eigen::Vector3d(0.0, 0.0, 0.01).asDiagonal();
  // 1 m forward while facing +x: a heading error of d rad moves the pose by d metres in y.
  const Eigen::Matrix3d moved = propagateByOdometry(c, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {});
  EXPECT_NEAR(moved(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(moved(1, 1), 0.01, 1e-15);
  EXPECT_NEAR(moved(1, 2), 0.01, 1e-15);
  EXPECT_NEAR(moved(2, 2), 0.01, 1e-15);
  // Facing +y, the same motion swings x.
  const Eigen::Matrix3d north =
      propagateByOdometry(c, {0.0, 0.0, std::numbers::pi / 2}, {1.0, 0.0, 0.0}, {});
  EXPECT_NEAR(north(0, 0), 0.01, 1e-15);
  EXPECT_NEAR(north(1, 1), 0.0, 1e-15);
}

TEST(OdometryCovariance, NoiseGrowsWithTheMotionsLength) {
  const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  const OdometryNoise noise{0.05, 0.2};
  // 0.3 m and 0.4 rad: 0.5 "metres" of motion.
  const Eigen::Matrix3d moved = propagateByOdometry(zero, {}, {0.3, 0.0, 0.4}, noise);
  EXPECT_NEAR(moved(0, 0), 0.05 * 0.05 * 0.25, 1e-15);
  EXPECT_NEAR(moved(1, 1), 0.05 * 0.05 * 0.25, 1e-15);
  EXPECT_NEAR(moved(2, 2), 0.2 * 0.2 * 0.25, 1e-15);
  EXPECT_EQ(moved(0, 1), 0.0);
}

}  // namespace
}  // namespace bioloc
