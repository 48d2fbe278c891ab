#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <numbers>
#include <vector>

#include <tbb/global_control.h>

#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "core/mcl/synthetic_world.hpp"

namespace bioloc {
namespace {

using mcl_test::castScan;
using mcl_test::SyntheticWorld;

struct FilterRun {
  std::vector<Pose2D> particles;
  std::vector<double> weights;
  std::vector<PoseEstimate> estimates;
};

// Global start, then a short drive with recovery on and a resample interval of 2, so every
// randomised stage (init, motion, KLD size, systematic draw, recovery) takes part.
FilterRun runFilter(const SyntheticWorld& world, std::uint64_t seed, int threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  MclParams params = mclPreset("augmented");
  params.max_particles = 6000;
  params.resample_interval = 2;
  params.seed = seed;
  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGlobal();
  FilterRun run;
  Pose2D robot{0.8, 2.5, 0.0};
  for (int k = 0; k < 12; ++k) {
    const Pose2D motion{0.2, 0.0, k % 3 == 0 ? 0.1 : 0.0};
    robot = compose(robot, motion);
    mcl.update(motion, castScan(world, robot, 91, 1.5 * std::numbers::pi, 10.0));
    run.estimates.push_back(mcl.estimate());
  }
  run.particles.assign(mcl.particles().begin(), mcl.particles().end());
  run.weights.assign(mcl.weights().begin(), mcl.weights().end());
  return run;
}

// Bit patterns, not values: -0.0 == 0.0 would hide a difference, NaN != NaN would invent one.
std::uint64_t bitsOf(double v) { return std::bit_cast<std::uint64_t>(v); }

// Appends the bits of everything a run produced, in order.
std::vector<std::uint64_t> fingerprint(const FilterRun& run) {
  std::vector<std::uint64_t> bits;
  const auto addPose = [&](const Pose2D& p) {
    bits.push_back(bitsOf(p.x));
    bits.push_back(bitsOf(p.y));
    bits.push_back(bitsOf(p.theta));
  };
  for (const Pose2D& p : run.particles) {
    addPose(p);
  }
  for (double w : run.weights) {
    bits.push_back(bitsOf(w));
  }
  for (const PoseEstimate& e : run.estimates) {
    addPose(e.pose);
    bits.push_back(bitsOf(e.confidence));
    for (int k = 0; k < 9; ++k) {
      bits.push_back(bitsOf(e.covariance(k / 3, k % 3)));
    }
  }
  return bits;
}

bool bitIdentical(const FilterRun& a, const FilterRun& b) {
  return a.particles.size() == b.particles.size() && fingerprint(a) == fingerprint(b);
}

class MclDeterminismTest : public ::testing::Test {
 protected:
  const SyntheticWorld& world_ = mcl_test::asymmetricRoom();
};

TEST_F(MclDeterminismTest, SameSeedTwiceIsBitIdentical) {
  EXPECT_TRUE(bitIdentical(runFilter(world_, 7, 2), runFilter(world_, 7, 2)));
}

TEST_F(MclDeterminismTest, OneAndTwoThreadsAreBitIdentical) {
  EXPECT_TRUE(bitIdentical(runFilter(world_, 7, 1), runFilter(world_, 7, 2)));
}

TEST_F(MclDeterminismTest, DifferentSeedsDiffer) {
  const FilterRun a = runFilter(world_, 7, 2);
  const FilterRun b = runFilter(world_, 8, 2);
  EXPECT_FALSE(bitIdentical(a, b));
  ASSERT_FALSE(a.particles.empty());
  ASSERT_FALSE(b.particles.empty());
  EXPECT_NE(a.particles.front().x, b.particles.front().x);
}

}  // namespace
}  // namespace bioloc
