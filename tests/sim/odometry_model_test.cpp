#include "bioloc/frontend/sim/odometry_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bioloc/core/error.hpp"
#include "sim/sim_test_support.hpp"

namespace bioloc::sim {
namespace {

TEST(OdometryModel, DecomposeThenComposeGivesTheIncrementBack) {
  SimRandom rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Pose2D inc{rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5),
                     rng.uniform(-std::numbers::pi, std::numbers::pi)};
    const Pose2D back = composeMotion(decomposeMotion(inc));
    EXPECT_NEAR(back.x, inc.x, 1e-12);
    EXPECT_NEAR(back.y, inc.y, 1e-12);
    EXPECT_NEAR(normalizeAngle(back.theta - inc.theta), 0.0, 1e-12);
  }
}

TEST(OdometryModel, DecomposesATurnThenDriveThenTurn) {
  // Turn 90°, drive 2 m (to (0, 2)), turn another 45°.
  const OdometryDelta d = decomposeMotion({0.0, 2.0, 3 * std::numbers::pi / 4});
  EXPECT_NEAR(d.rot1, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(d.trans, 2.0, 1e-12);
  EXPECT_NEAR(d.rot2, std::numbers::pi / 4, 1e-12);
}

TEST(OdometryModel, ATurnOnTheSpotHasNoFirstRotation) {
  // The rounding residue of between() for a pure rotation must not become a random rot1.
  const Pose2D a{3.7, -1.2, 0.4};
  const Pose2D b{3.7, -1.2, 0.9};
  const OdometryDelta d = decomposeMotion(between(a, b));
  EXPECT_DOUBLE_EQ(d.rot1, 0.0);
  EXPECT_NEAR(d.rot2, 0.5, 1e-12);
  EXPECT_LT(d.trans, 1e-9);
}

TEST(OdometryModel, VariancesFollowTheAmclFormulas) {
  const OdometryNoise n{0.1, 0.2, 0.3, 0.4};
  const OdometryVariances v = odometryVariances({0.1, 0.5, -0.2}, n);
  EXPECT_NEAR(v.rot1, 0.1 * 0.01 + 0.2 * 0.25, 1e-15);
  EXPECT_NEAR(v.trans, 0.3 * 0.25 + 0.4 * (0.01 + 0.04), 1e-15);
  EXPECT_NEAR(v.rot2, 0.1 * 0.04 + 0.2 * 0.25, 1e-15);
  // Driving backwards: rot1 = π - 0.1 counts as 0.1.
  const OdometryVariances back = odometryVariances({std::numbers::pi - 0.1, 0.5, -0.2}, n);
  EXPECT_NEAR(back.rot1, v.rot1, 1e-12);
}

TEST(OdometryModel, ZeroAlphasAddNoNoise) {
  SimRandom rng(2);
  const OdometryDelta d{0.3, 0.2, -0.1};
  const OdometryDelta noisy = sampleNoisyMotion(d, OdometryNoise{0, 0, 0, 0}, rng);
  EXPECT_EQ(noisy.rot1, d.rot1);
  EXPECT_EQ(noisy.trans, d.trans);
  EXPECT_EQ(noisy.rot2, d.rot2);
}

TEST(OdometryModel, NoisyStepsHaveZeroMeanAndTheModelsVariance) {
  SimRandom rng(3);
  const OdometryNoise n;  // the defaults
  const OdometryDelta d{0.08, 0.03, -0.05};
  const OdometryVariances expected = odometryVariances(d, n);
  const std::size_t count = 100000;
  std::vector<double> e1, et, e2;
  for (std::size_t i = 0; i < count; ++i) {
    const OdometryDelta s = sampleNoisyMotion(d, n, rng);
    e1.push_back(s.rot1 - d.rot1);
    et.push_back(s.trans - d.trans);
    e2.push_back(s.rot2 - d.rot2);
  }
  const test::Moments m1 = test::moments(e1);
  const test::Moments mt = test::moments(et);
  const test::Moments m2 = test::moments(e2);
  EXPECT_NEAR(m1.mean, 0.0, test::meanTolerance(expected.rot1, count));
  EXPECT_NEAR(mt.mean, 0.0, test::meanTolerance(expected.trans, count));
  EXPECT_NEAR(m2.mean, 0.0, test::meanTolerance(expected.rot2, count));
  EXPECT_NEAR(m1.variance, expected.rot1, test::varianceTolerance(expected.rot1, count));
  EXPECT_NEAR(mt.variance, expected.trans, test::varianceTolerance(expected.trans, count));
  EXPECT_NEAR(m2.variance, expected.rot2, test::varianceTolerance(expected.rot2, count));
}

TEST(OdometrySimulator, WithoutNoiseItAccumulatesTheTrueIncrements) {
  SimRandom rng(4);
  OdometrySimulator odom(OdometryNoise{0, 0, 0, 0}, {1.0, 2.0, 0.5});
  Pose2D truth{1.0, 2.0, 0.5};
  for (int i = 0; i < 2000; ++i) {
    const Pose2D inc{rng.uniform(0.0, 0.03), rng.uniform(-0.002, 0.002), rng.uniform(-0.05, 0.05)};
    truth = compose(truth, inc);
    odom.step(inc, rng);
  }
  EXPECT_NEAR(odom.pose().x, truth.x, 1e-9);
  EXPECT_NEAR(odom.pose().y, truth.y, 1e-9);
  EXPECT_NEAR(normalizeAngle(odom.pose().theta - truth.theta), 0.0, 1e-9);
}

TEST(OdometrySimulator, WithNoiseItDriftsAndStandingStillStaysStill) {
  SimRandom rng(5);
  OdometrySimulator odom(OdometryNoise{});
  Pose2D truth;
  for (int i = 0; i < 2000; ++i) {
    const Pose2D inc{0.02, 0.0, 0.01};
    truth = compose(truth, inc);
    odom.step(inc, rng);
  }
  EXPECT_GT(std::hypot(odom.pose().x - truth.x, odom.pose().y - truth.y), 1e-3);
  const Pose2D before = odom.pose();
  for (int i = 0; i < 100; ++i) odom.step({0.0, 0.0, 0.0}, rng);
  EXPECT_DOUBLE_EQ(odom.pose().x, before.x);
  EXPECT_DOUBLE_EQ(odom.pose().y, before.y);
  EXPECT_DOUBLE_EQ(odom.pose().theta, before.theta);
}

TEST(OdometryModel, RejectsNegativeOrNonFiniteAlphas) {
  EXPECT_NO_THROW(validateOdometryNoise(OdometryNoise{}));
  EXPECT_THROW(validateOdometryNoise(OdometryNoise{-0.1, 0, 0, 0}), ConfigError);
  EXPECT_THROW(validateOdometryNoise(OdometryNoise{0, 0, std::nan(""), 0}), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
