#include "bioloc/core/mcl/mcl_localizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "bioloc/core/error.hpp"
#include "core/mcl/synthetic_world.hpp"

namespace bioloc {
namespace {

using mcl_test::castScan;
using mcl_test::headingError;
using mcl_test::positionError;
using mcl_test::SyntheticWorld;

using mcl_test::kBeams;
using mcl_test::kFov;
using mcl_test::kRangeMax;

// A loop through the free part of the asymmetric room, as (forward metres, turn radians)
// steps; every step leaves the robot in free space.
std::vector<Pose2D> loopPath(const Pose2D& start) {
  std::vector<Pose2D> path{start};
  const auto go = [&](int steps, double forward, double turn) {
    for (int i = 0; i < steps; ++i) {
      path.push_back(compose(path.back(), {forward, 0.0, turn}));
    }
  };
  go(10, 0.25, 0.0);                    // east along y = 2.5
  go(6, 0.1, std::numbers::pi / 12.0);  // turn north
  go(3, 0.25, 0.0);
  go(6, 0.1, std::numbers::pi / 12.0);  // turn west
  go(10, 0.25, 0.0);
  return path;
}

class MclLocalizerTest : public ::testing::Test {
 protected:
  const SyntheticWorld& world_ = mcl_test::asymmetricRoom();
};

TEST_F(MclLocalizerTest, ConvergedFilterOnAStaticRobotStaysPut) {
  const Pose2D sensor_offset{0.2, 0.05, 0.1};
  Pose2D truth{3.2, 2.4, 0.4};
  MclLocalizer mcl(world_.field, world_.free_mask, MclParams{});
  mcl.initializeGaussian(truth, 0.2, 0.1);
  // Converge while rocking back and forth, so the motion noise lets particles find the peak.
  for (int k = 0; k < 10; ++k) {
    const Pose2D motion{k % 2 == 0 ? 0.1 : -0.1, 0.0, 0.0};
    truth = compose(truth, motion);
    mcl.update(motion, castScan(world_, truth, kBeams, kFov, kRangeMax, sensor_offset));
  }
  const LaserScan scan = castScan(world_, truth, kBeams, kFov, kRangeMax, sensor_offset);
  mcl.update({}, scan);
  const Pose2D converged = mcl.estimate().pose;
  for (int step = 0; step < 50; ++step) {
    mcl.update({}, scan);
    const PoseEstimate e = mcl.estimate();
    ASSERT_LT(positionError(e.pose, truth), 0.05) << "step " << step;
    ASSERT_LT(headingError(e.pose, truth), 0.03) << "step " << step;
    ASSERT_LT(positionError(e.pose, converged), 0.03) << "step " << step;
    ASSERT_GT(e.confidence, 0.99) << "step " << step;
    ASSERT_GE(mcl.particleCount(), MclParams{}.min_particles);
  }
}

TEST_F(MclLocalizerTest, IgnoringTheSensorOffsetWouldBeWrong) {
  // The same scan read as if the laser sat at the robot's centre puts the estimate
  // visibly off: proof that the offset is applied, not silently dropped.
  const Pose2D truth{3.2, 2.4, 0.4};
  const Pose2D sensor_offset{0.4, 0.0, 0.0};
  LaserScan scan = castScan(world_, truth, kBeams, kFov, kRangeMax, sensor_offset);
  scan.sensor_offset = {};
  MclLocalizer mcl(world_.field, world_.free_mask, MclParams{});
  mcl.initializeGaussian(truth, 0.3, 0.1);
  for (int step = 0; step < 10; ++step) {
    mcl.update({}, scan);
  }
  EXPECT_GT(positionError(mcl.estimate().pose, truth), 0.2);
  EXPECT_LT(positionError(mcl.estimate().pose, compose(truth, sensor_offset)), 0.1);
}

TEST_F(MclLocalizerTest, GlobalLocalizationConvergesInAnAsymmetricRoom) {
  // The product likelihood of 60 beams is sharp: its basin around the truth is about
  // ±0.2 m × ±0.05 rad, so the uniform start must put a particle there. In this 34 m²
  // room 20000 particles missed it for 3 seeds of 30 and locked onto the near-mirror pose;
  // 100000 converged for all 30 (docs/MCL.md). KLD then shrinks the set. This is AMCL's
  // global start (no tempering, max_particles); mcl_global_start_test.cpp checks ours.
  const std::vector<Pose2D> path = loopPath({0.8, 2.5, 0.0});
  for (std::uint64_t seed : {1u, 2u}) {
    MclParams params;
    params.global_particles = 0;
    params.global_tempering_ess = 0.0;
    params.max_particles = 100000;
    params.seed = seed;
    MclLocalizer mcl(world_.field, world_.free_mask, params);
    mcl.initializeGlobal();
    ASSERT_EQ(mcl.particleCount(), 100000u);
    // Uniform particles fill every bin, so AMCL-style clustering sees one huge cluster.
    EXPECT_GT(mcl.estimate().covariance.trace(), 1.0);
    for (std::size_t k = 1; k < path.size(); ++k) {
      mcl.update(between(path[k - 1], path[k]), castScan(world_, path[k], kBeams, kFov, kRangeMax));
    }
    const PoseEstimate e = mcl.estimate();
    EXPECT_LT(positionError(e.pose, path.back()), 0.15) << "seed " << seed;
    EXPECT_LT(headingError(e.pose, path.back()), 0.1) << "seed " << seed;
    EXPECT_GT(e.confidence, 0.9) << "seed " << seed;
    EXPECT_LT(mcl.particleCount(), 5000u) << "seed " << seed;
  }
}

TEST_F(MclLocalizerTest, AugmentedMclInjectsRandomParticlesWhenTheScanStopsMatching) {
  const Pose2D believed{6.5, 2.2, std::numbers::pi / 2.0};
  const Pose2D actual{1.0, 3.5, 0.0};
  const LaserScan scan_believed = castScan(world_, believed, kBeams, kFov, kRangeMax);
  const LaserScan scan_actual = castScan(world_, actual, kBeams, kFov, kRangeMax);
  for (const char* preset : {"augmented", "amcl"}) {
    SCOPED_TRACE(preset);
    const bool augmented = std::string_view(preset) == "augmented";
    MclParams params = mclPreset(preset);
    params.relocalize_drop = 0.0;  // AMCL's recovery alone (mcl_relocalize_test.cpp: ours)
    MclLocalizer mcl(world_.field, world_.free_mask, params);
    mcl.initializeGaussian(believed, 0.1, 0.05);
    for (int i = 0; i < 5; ++i) {
      mcl.update({}, scan_believed);
    }
    ASSERT_LT(positionError(mcl.estimate().pose, believed), 0.1);
    EXPECT_EQ(mcl.lastRecoveryProbability(), 0.0);  // the scans keep matching

    // Kidnapped, standing still: without motion nothing but recovery moves a particle
    // away from the believed pose. w_slow still remembers the poor likelihoods of the
    // start (α_slow = 0.001 is a time constant of 1000 updates), so it takes w_fast a few
    // dozen updates to fall below it.
    bool injected = false;
    for (int i = 0; i < 100 && !injected; ++i) {
      mcl.update({}, scan_actual);
      const double w_diff = mcl.lastRecoveryProbability();
      std::size_t far = 0;
      for (const Pose2D& p : mcl.particles()) {
        far += positionError(p, believed) > 1.0 ? 1 : 0;
      }
      if (!augmented) {
        EXPECT_EQ(w_diff, 0.0);
        EXPECT_EQ(far, 0u);
        continue;
      }
      if (w_diff == 0.0) {
        EXPECT_EQ(far, 0u);
        continue;
      }
      injected = true;
      // Each slot turns random with probability w_diff; at most ~10% of the free space
      // lies within 1 m of the believed pose.
      const auto n = static_cast<double>(mcl.particleCount());
      EXPECT_GT(static_cast<double>(far), 0.5 * w_diff * n);
      EXPECT_LT(static_cast<double>(far), w_diff * n + 5.0 * std::sqrt(w_diff * n) + 1.0);
    }
    EXPECT_EQ(injected, augmented);
  }
}

TEST_F(MclLocalizerTest, ResampleIntervalDefersResampling) {
  MclParams params;
  params.resample_interval = 3;
  const Pose2D truth{3.2, 2.4, 0.4};
  const LaserScan scan = castScan(world_, truth, kBeams, kFov, kRangeMax);
  MclLocalizer mcl(world_.field, world_.free_mask, params);
  mcl.initializeGaussian(truth, 0.3, 0.2);
  const auto uniform = [&] {
    for (double w : mcl.weights()) {
      if (w != mcl.weights()[0]) {
        return false;
      }
    }
    return true;
  };
  const auto poses = [&] {
    std::vector<std::pair<double, double>> xy;
    for (const Pose2D& p : mcl.particles()) {
      xy.emplace_back(p.x, p.y);
    }
    return xy;
  };
  const auto initial = poses();
  // Zero motion moves nothing, so only resampling can change the particle set.
  mcl.update({}, scan);
  EXPECT_FALSE(uniform());
  EXPECT_EQ(poses(), initial);
  mcl.update({}, scan);
  EXPECT_FALSE(uniform());
  EXPECT_EQ(poses(), initial);
  mcl.update({}, scan);  // third weighing: resampled, equal weights again
  EXPECT_TRUE(uniform());
  EXPECT_NE(poses(), initial);
}

TEST_F(MclLocalizerTest, WeightsStayNormalised) {
  const Pose2D truth{3.2, 2.4, 0.4};
  MclParams params;
  params.resample_interval = 4;
  MclLocalizer mcl(world_.field, world_.free_mask, params);
  mcl.initializeGlobal();
  for (int i = 0; i < 3; ++i) {
    mcl.update({}, castScan(world_, truth, kBeams, kFov, kRangeMax));
    double sum = 0.0;
    for (double w : mcl.weights()) {
      sum += w;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST_F(MclLocalizerTest, ScanWithoutUsableBeamsOnlyMovesTheParticles) {
  MclLocalizer mcl(world_.field, world_.free_mask, MclParams{});
  mcl.initializeGaussian({3.0, 2.0, 0.0}, 0.2, 0.1);
  LaserScan empty = castScan(world_, {3.0, 2.0, 0.0}, 20, 1.0, kRangeMax);
  for (float& r : empty.ranges) {
    r = std::numeric_limits<float>::quiet_NaN();
  }
  const std::vector<double> before(mcl.weights().begin(), mcl.weights().end());
  mcl.update({}, empty);
  EXPECT_EQ(std::vector<double>(mcl.weights().begin(), mcl.weights().end()), before);
  EXPECT_EQ(mcl.particleCount(), MclParams{}.max_particles);
}

TEST_F(MclLocalizerTest, GaussianInitialisationHasTheRequestedSpread) {
  MclParams params;
  params.max_particles = 20000;
  MclLocalizer mcl(world_.field, world_.free_mask, params);
  const Pose2D mean{3.0, 2.0, 3.0};
  mcl.initializeGaussian(mean, 0.3, 0.2);
  double sx = 0, sy = 0, sxx = 0, stt = 0;
  for (const Pose2D& p : mcl.particles()) {
    sx += p.x;
    sy += p.y;
    sxx += (p.x - mean.x) * (p.x - mean.x);
    const double dt = normalizeAngle(p.theta - mean.theta);
    stt += dt * dt;
  }
  const double n = 20000.0;
  EXPECT_NEAR(sx / n, mean.x, 5.0 * 0.3 / std::sqrt(n));
  EXPECT_NEAR(sy / n, mean.y, 5.0 * 0.3 / std::sqrt(n));
  EXPECT_NEAR(sxx / n, 0.09, 5.0 * 0.09 * std::sqrt(2.0 / n));
  EXPECT_NEAR(stt / n, 0.04, 5.0 * 0.04 * std::sqrt(2.0 / n));
}

TEST_F(MclLocalizerTest, MisuseIsReported) {
  MclLocalizer mcl(world_.field, world_.free_mask, MclParams{});
  EXPECT_EQ(mcl.estimate().confidence, 0.0);
  EXPECT_THROW(mcl.predict({}), std::logic_error);
  EXPECT_THROW(mcl.initializeGaussian({}, -1.0, 0.1), ConfigError);
  MclParams bad;
  bad.max_particles = 10;
  EXPECT_THROW(MclLocalizer(world_.field, world_.free_mask, bad), ConfigError);
  EXPECT_THROW(MclLocalizer(LikelihoodGrid{}, world_.free_mask, MclParams{}), ConfigError);
  LikelihoodGrid poisoned = world_.field;
  poisoned.values.cells[17] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(MclLocalizer(poisoned, world_.free_mask, MclParams{}), ConfigError);
  poisoned = world_.field;
  poisoned.outside_value = 1.5f;
  EXPECT_THROW(MclLocalizer(poisoned, world_.free_mask, MclParams{}), ConfigError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mcl.initializeGaussian({nan, 0.0, 0.0}, 0.1, 0.1), ConfigError);
  mcl.initializeGaussian({3.0, 2.0, 0.0}, 0.1, 0.1);
  EXPECT_THROW(mcl.update({0.1, nan, 0.0}, LaserScan{}), ConfigError);
}

}  // namespace
}  // namespace bioloc
