// Sparse scans: long odometry motions between two updates. AMCL samples each motion in
// one step, with standard deviations proportional to it, so one 2 m motion spreads the
// particles four times as far as the same path driven in 0.5 m updates; with the few
// particles a tracking filter keeps, none is left near the true pose and the filter
// locks onto a wrong one. The motion model therefore samples a long motion as a chain of
// short arcs (MclParams::max_motion_step_d / _a).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include <tbb/global_control.h>
#include <tsl/robin_set.h>

#include "bioloc/core/mcl/kld_sampling.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "bioloc/core/mcl/odometry_motion_model.hpp"
#include "core/mcl/synthetic_world.hpp"

namespace bioloc {
namespace {

using mcl_test::castScan;
using mcl_test::positionError;
using mcl_test::SyntheticWorld;

constexpr double kPi = std::numbers::pi;

TEST(MclMotionSubsteps, CountArcLengthAndTurnAgainstTheLimits) {
  const mcl::MotionStepLimit limit{0.5, 0.5};
  EXPECT_EQ(mcl::motionSubsteps({0.3, 0.0, 0.2}, limit), 1u);
  EXPECT_EQ(mcl::motionSubsteps({0.5, 0.0, 0.0}, limit), 1u);  // at the limit: one step
  EXPECT_EQ(mcl::motionSubsteps({0.0, 0.0, 0.5}, limit), 1u);
  EXPECT_EQ(mcl::motionSubsteps({1.8, 0.0, 0.0}, limit), 4u);
  // Reversing counts by its distance, not as two half turns.
  EXPECT_EQ(mcl::motionSubsteps({-1.8, 0.0, 0.0}, limit), 4u);
  EXPECT_EQ(mcl::motionSubsteps({0.0, 0.0, 3.0}, limit), 6u);
  EXPECT_EQ(mcl::motionSubsteps({0.0, 0.0, -3.0}, limit), 6u);
  // A quarter circle of radius 1 counts its arc, π/2 (4 steps), not its chord √2 (3).
  EXPECT_EQ(mcl::motionSubsteps({1.0, 1.0, kPi / 2.0}, {0.5, 10.0}), 4u);
  // 0 leaves an axis unlimited: AMCL's single step.
  EXPECT_EQ(mcl::motionSubsteps({1.8, 0.0, 3.0}, {0.0, 0.0}), 1u);
  EXPECT_EQ(mcl::motionSubsteps({1.8, 0.0, 3.0}, {0.0, 0.5}), 6u);
  // Turning 3 rad on a 1.8 m chord is a 2.7 m arc.
  EXPECT_EQ(mcl::motionSubsteps({1.8, 0.0, 3.0}, {0.5, 0.0}), 6u);
  // An odometry jump cannot make the motion step arbitrarily slow.
  EXPECT_EQ(mcl::motionSubsteps({1e6, 0.0, 0.0}, limit), mcl::kMaxMotionSubsteps);
}

TEST(MclMotionSubsteps, FractionsChainBackToTheMotionWithinTheLimits) {
  const mcl::MotionStepLimit limit{0.5, 0.5};
  const std::vector<Pose2D> motions = {{1.8, 0.0, 0.0},  {-2.0, 0.1, 0.0}, {1.0, 1.0, kPi / 2.0},
                                       {0.3, -0.2, 3.1}, {0.0, 0.0, -3.0}, {2.0, 0.5, -1.2},
                                       {0.0, 0.0, kPi}};
  for (const Pose2D& m : motions) {
    const std::size_t k = mcl::motionSubsteps(m, limit);
    for (const std::size_t n : {k, std::size_t{2}, std::size_t{7}}) {
      const Pose2D step = mcl::motionFraction(m, n);
      Pose2D chained;
      for (std::size_t i = 0; i < n; ++i) chained = compose(chained, step);
      EXPECT_NEAR(chained.x, m.x, 1e-9) << m.x << ' ' << m.y << ' ' << m.theta << " k=" << n;
      EXPECT_NEAR(chained.y, m.y, 1e-9) << m.x << ' ' << m.y << ' ' << m.theta << " k=" << n;
      EXPECT_NEAR(normalizeAngle(chained.theta - m.theta), 0.0, 1e-9);
    }
    EXPECT_EQ(mcl::motionSubsteps(mcl::motionFraction(m, k), limit), 1u) << m.x << ' ' << m.theta;
    // One step is the motion itself, bit for bit (AMCL's model unchanged).
    const Pose2D one = mcl::motionFraction(m, 1);
    EXPECT_EQ(one.x, m.x);
    EXPECT_EQ(one.y, m.y);
    EXPECT_EQ(one.theta, m.theta);
  }
}

// The particles after one prediction from a single pose.
std::vector<Pose2D> predictFromOnePose(const MclParams& params, const Pose2D& motion) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGaussian({2.0, 2.5, 0.0}, 0.0, 0.0);
  mcl.predict(motion);
  return {mcl.particles().begin(), mcl.particles().end()};
}

double varianceOfX(const std::vector<Pose2D>& poses) {
  double mean = 0.0;
  for (const Pose2D& p : poses) mean += p.x;
  mean /= static_cast<double>(poses.size());
  double var = 0.0;
  for (const Pose2D& p : poses) var += (p.x - mean) * (p.x - mean);
  return var / static_cast<double>(poses.size());
}

// Heading variance about the noise-free heading (wrapped deviations, so a sample that
// crosses ±π counts by its true distance).
double headingVariance(const std::vector<Pose2D>& poses, double noise_free_heading) {
  double var = 0.0;
  for (const Pose2D& p : poses) {
    const double d = normalizeAngle(p.theta - noise_free_heading);
    var += d * d;
  }
  return var / static_cast<double>(poses.size());
}

MclParams manyParticles() {
  MclParams p;
  p.max_particles = 20000;
  p.min_particles = 20000;
  p.alpha1 = p.alpha2 = p.alpha3 = p.alpha4 = 0.0;
  return p;
}

TEST(MclSparseScans, ALongMotionIsAsNoisyAsTheSamePathInShortSteps) {
  // 20000 samples: the sample variance has a relative standard error of 1 %, so 5 % is
  // five standard errors.
  MclParams p = manyParticles();
  p.alpha3 = 0.2;  // translation noise only: along-track variance k·α3·(d/k)² = α3·d²/k
  p.max_motion_step_d = 0.5;
  EXPECT_NEAR(varianceOfX(predictFromOnePose(p, {2.0, 0.0, 0.0})), 0.2 * 4.0 / 4.0, 0.05 * 0.2);
  p.max_motion_step_d = 0.0;  // AMCL: one step, α3·d²
  EXPECT_NEAR(varianceOfX(predictFromOnePose(p, {2.0, 0.0, 0.0})), 0.2 * 4.0, 0.05 * 0.8);

  p = manyParticles();
  p.alpha2 = 0.2;  // rotation noise from translation: rot1 and rot2 each α2·(d/k)², k times
  p.max_motion_step_d = 0.25;
  EXPECT_NEAR(headingVariance(predictFromOnePose(p, {1.0, 0.0, 0.0}), 0.0), 2.0 * 0.2 / 4.0,
              0.05 * 0.1);
  p.max_motion_step_d = 0.0;
  EXPECT_NEAR(headingVariance(predictFromOnePose(p, {1.0, 0.0, 0.0}), 0.0), 2.0 * 0.2, 0.05 * 0.4);

  p = manyParticles();
  p.alpha1 = 0.2;  // a turn on the spot: k·α1·(θ/k)²
  p.max_motion_step_a = 0.5;
  EXPECT_NEAR(headingVariance(predictFromOnePose(p, {0.0, 0.0, 2.0}), 2.0), 0.2 * 4.0 / 4.0,
              0.05 * 0.2);
}

TEST(MclSparseScans, MotionsWithinTheLimitsAreSampledExactlyAsAmclDoes) {
  MclParams p;
  p.max_particles = 3000;
  MclParams amcl = p;
  amcl.max_motion_step_d = 0.0;
  amcl.max_motion_step_a = 0.0;
  for (const Pose2D& motion :
       {Pose2D{0.45, 0.05, 0.3}, Pose2D{-0.3, 0.0, 0.0}, Pose2D{0, 0, 0.5}}) {
    const std::vector<Pose2D> a = predictFromOnePose(p, motion);
    const std::vector<Pose2D> b = predictFromOnePose(amcl, motion);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].x, b[i].x) << i;
      ASSERT_EQ(a[i].y, b[i].y) << i;
      ASSERT_EQ(a[i].theta, b[i].theta) << i;
    }
  }
}

// Three laps through the asymmetric room in long strides (up to 2 m and 1.5 rad between
// two scans), as a sparse laser or a fast robot gives; every stop is in free space.
std::vector<Pose2D> stridePath() {
  const std::vector<Pose2D> lap = {{0.8, 2.6, 0.0},  {2.7, 2.7, 0.0},  {4.5, 2.6, 0.0},
                                   {6.0, 2.3, -0.4}, {7.3, 2.2, 0.9},  {7.2, 3.9, 1.7},
                                   {6.4, 4.5, 3.0},  {5.8, 2.6, -1.9}, {4.4, 2.0, 3.0},
                                   {3.0, 1.3, -2.0}, {1.5, 0.5, 3.1},  {0.6, 1.4, 1.6}};
  std::vector<Pose2D> path;
  for (int k = 0; k < 3; ++k) path.insert(path.end(), lap.begin(), lap.end());
  path.push_back(lap.front());
  return path;
}

struct TrackingErrors {
  double mean = 0.0;   // m, over the updates after the first three
  double worst = 0.0;  // m
};

// Position errors over a run on the stride path; odometry 4 % long and turning 0.03 rad
// too far per stride.
TrackingErrors trackingErrors(const MclParams& params) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  const std::vector<Pose2D> path = stridePath();
  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGaussian(path.front(), 0.3, 0.2);
  TrackingErrors errors;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const CellIndex cell = world.free_mask.geometry.worldToCell(path[k].x, path[k].y);
    EXPECT_NE(world.free_mask.at(cell.ix, cell.iy), 0) << "stop " << k;
    Pose2D odometry;
    if (k > 0) {
      const Pose2D step = between(path[k - 1], path[k]);
      odometry = {1.04 * step.x, 1.04 * step.y, step.theta + 0.03};
    }
    const PoseEstimate e = mcl.update(odometry, castScan(world, path[k], 181, 1.5 * kPi, 10.0));
    if (k >= 3) {
      errors.worst = std::max(errors.worst, positionError(e.pose, path[k]));
      errors.mean += positionError(e.pose, path[k]) / static_cast<double>(path.size() - 3);
    }
  }
  return errors;
}

TEST(MclSparseScans, TracksLongStridesBetterThanOneStepSampling) {
  // Eight seeds; measured: mean error 0.09-0.15 m (worst 0.59 m) with arcs, 0.16-0.37 m
  // (worst 2.4 m) with AMCL's one step per motion.
  double fixed_sum = 0.0;
  double amcl_sum = 0.0;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    MclParams params;
    params.seed = seed;
    const TrackingErrors fixed = trackingErrors(params);
    EXPECT_LT(fixed.mean, 0.2) << "seed " << seed;
    EXPECT_LT(fixed.worst, 0.75) << "seed " << seed;
    fixed_sum += fixed.mean;
    params.max_motion_step_d = 0.0;
    params.max_motion_step_a = 0.0;
    amcl_sum += trackingErrors(params).mean;
  }
  // The same runs with AMCL's single-step sampling: the checks above are not vacuous.
  EXPECT_GT(amcl_sum, 1.5 * fixed_sum);
}

// The particles after a few long strides with `threads` worker threads.
std::vector<Pose2D> stridesWithThreads(int threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  const std::vector<Pose2D> path = stridePath();
  MclParams params;
  params.seed = 3;
  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGaussian(path.front(), 0.3, 0.2);
  for (std::size_t k = 1; k < 8; ++k) {
    mcl.update(between(path[k - 1], path[k]), castScan(world, path[k], 91, 1.5 * kPi, 10.0));
  }
  return {mcl.particles().begin(), mcl.particles().end()};
}

TEST(MclSparseScans, ArcSamplingIsIdenticalForAnyThreadCount) {
  const std::vector<Pose2D> one = stridesWithThreads(1);
  const std::vector<Pose2D> two = stridesWithThreads(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].x, two[i].x) << i;
    ASSERT_EQ(one[i].y, two[i].y) << i;
    ASSERT_EQ(one[i].theta, two[i].theta) << i;
  }
}

// Occupied KLD bins of the first `count` particles.
std::size_t binsOf(std::span<const Pose2D> poses, std::size_t count) {
  tsl::robin_set<std::uint64_t, mcl::KldBinHash> bins;
  for (std::size_t i = 0; i < count; ++i) bins.insert(mcl::kldBinKey(poses[i]));
  return bins.size();
}

// A filter converged on the true pose by short updates, so KLD has shrunk its set.
void converge(MclLocalizer& mcl, const SyntheticWorld& world, Pose2D& truth) {
  mcl.initializeGaussian(truth, 0.1, 0.05);
  for (int k = 0; k < 6; ++k) {
    const Pose2D motion{0.2, 0.0, 0.0};
    truth = compose(truth, motion);
    mcl.update(motion, castScan(world, truth, 91, 1.5 * kPi, 10.0));
  }
}

TEST(MclSparseScans, KldBoundsThePredictedSetSoALongMotionGetsMoreParticles) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  MclParams params;
  params.kld_predicted = true;
  MclLocalizer mcl(world.field, world.free_mask, params);
  Pose2D truth{1.0, 2.6, 0.0};
  converge(mcl, world, truth);
  const std::size_t converged = mcl.particleCount();
  ASSERT_LT(converged, params.max_particles / 2);

  mcl.predict({0.2, 0.0, 0.0});  // a short motion keeps the set within its bound
  EXPECT_EQ(mcl.particleCount(), converged);

  MclLocalizer far(world.field, world.free_mask, params);
  Pose2D far_truth{1.0, 2.6, 0.0};
  converge(far, world, far_truth);
  ASSERT_EQ(far.particleCount(), converged);
  far.predict({2.0, 0.0, 0.8});
  const std::size_t n = far.particleCount();
  EXPECT_GT(n, converged + 100);
  // Fox's stopping rule: the first count that exceeds the bound of its own bins.
  const auto bound = [&](std::size_t count) {
    return mcl::kldSampleBound(binsOf(far.particles(), count), params.kld_err, params.kld_z,
                               params.min_particles, params.max_particles);
  };
  EXPECT_TRUE(n == params.max_particles || n > bound(n)) << n;
  EXPECT_LE(n - 1, bound(n - 1)) << n;
  ASSERT_EQ(far.weights().size(), n);
  for (const double w : far.weights()) ASSERT_DOUBLE_EQ(w, 1.0 / static_cast<double>(n));

  // AMCL's rule: only resampling sizes the set.
  MclParams amcl = params;
  amcl.kld_predicted = false;
  MclLocalizer fixed(world.field, world.free_mask, amcl);
  Pose2D fixed_truth{1.0, 2.6, 0.0};
  converge(fixed, world, fixed_truth);
  const std::size_t before = fixed.particleCount();
  fixed.predict({2.0, 0.0, 0.8});
  EXPECT_EQ(fixed.particleCount(), before);
}

}  // namespace
}  // namespace bioloc
