// The global start beyond AMCL (docs/MCL.md, "Global start"): a fixed large set and a
// tempered weighing until one place holds the belief, then AMCL's filter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "core/mcl/synthetic_world.hpp"

namespace bioloc {
namespace {

using mcl_test::Box;
using mcl_test::castScan;
using mcl_test::headingError;
using mcl_test::positionError;
using mcl_test::SyntheticWorld;

using mcl_test::kBeams;
using mcl_test::kFov;
using mcl_test::kRangeMax;
// Few particles for the room, so that few land in the full likelihood's basin (about
// ±0.2 m × ±0.05 rad) of the true pose: in AMCL's start and in ours alike.
constexpr std::size_t kFewParticles = 600;

// AMCL's global start: max_particles uniform poses, every scan weighed at full strength.
MclParams amclGlobalStart(std::uint64_t seed) {
  MclParams p;
  p.global_particles = 0;
  p.global_tempering_ess = 0.0;
  p.global_climb_particles = 0;
  p.seed = seed;
  return p;
}

MclParams defaultsWithSeed(std::uint64_t seed) {
  MclParams p;
  p.seed = seed;
  return p;
}

// East along y = 2.5, a half turn on the spot, and back west: free space in both rooms.
std::vector<Pose2D> outAndBack(const Pose2D& start) {
  std::vector<Pose2D> path{start};
  const auto go = [&](int steps, double forward, double turn) {
    for (int i = 0; i < steps; ++i) path.push_back(compose(path.back(), {forward, 0.0, turn}));
  };
  go(10, 0.25, 0.0);
  go(8, 0.0, std::numbers::pi / 8.0);
  go(10, 0.25, 0.0);
  return path;
}

// Runs the filter along `path` from a global start.
void driveGlobal(MclLocalizer& mcl, const SyntheticWorld& world, const std::vector<Pose2D>& path) {
  mcl.initializeGlobal();
  for (std::size_t k = 1; k < path.size(); ++k) {
    mcl.update(between(path[k - 1], path[k]), castScan(world, path[k], kBeams, kFov, kRangeMax));
  }
}

double weightNear(const PoseEstimate& e, const Pose2D& where) {
  double w = 0.0;
  for (const Hypothesis& h : e.hypotheses) {
    if (positionError(h.pose, where) < 0.5 && headingError(h.pose, where) < 0.3) w += h.weight;
  }
  return w;
}

// An 8 m × 5 m room whose two blocks are each other's half turn about the centre: every
// pose looks exactly like its half turn (x, y, θ) -> (8 - x, 5 - y, θ + π).
const SyntheticWorld& pointSymmetricRoom() {
  static const SyntheticWorld world =
      mcl_test::makeRoom(8.0, 5.0, 0.05, {{1.5, 0.6, 2.5, 1.4}, {5.5, 3.6, 6.5, 4.4}});
  return world;
}

Pose2D halfTurn(const Pose2D& p) {
  return {8.0 - p.x, 5.0 - p.y, normalizeAngle(p.theta + std::numbers::pi)};
}

bool confidentlyWrong(const PoseEstimate& e, const Pose2D& truth) {
  return positionError(e.pose, truth) > 0.5 && e.confidence > 0.9;
}

TEST(MclGlobalStart, FindsTheTruePlaceWhereAmclsStartLocksOntoAWrongOne) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  const std::vector<Pose2D> path = outAndBack({0.8, 2.5, 0.0});
  const Pose2D truth = path.back();
  int amcl_wrong = 0;
  int tempered_wrong = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    MclLocalizer ours(world.field, world.free_mask, defaultsWithSeed(seed));
    driveGlobal(ours, world, path);
    const PoseEstimate e = ours.estimate();
    EXPECT_LT(positionError(e.pose, truth), 0.15) << "seed " << seed;
    EXPECT_LT(headingError(e.pose, truth), 0.1) << "seed " << seed;

    // The same few particles for both: the tempering alone makes the difference.
    MclParams tempered = defaultsWithSeed(seed);
    tempered.global_particles = kFewParticles;
    MclLocalizer few(world.field, world.free_mask, tempered);
    driveGlobal(few, world, path);
    if (confidentlyWrong(few.estimate(), truth)) ++tempered_wrong;

    MclParams full_strength = amclGlobalStart(seed);
    full_strength.max_particles = kFewParticles;
    full_strength.min_particles = kFewParticles / 2;
    MclLocalizer amcl(world.field, world.free_mask, full_strength);
    driveGlobal(amcl, world, path);
    if (confidentlyWrong(amcl.estimate(), truth)) ++amcl_wrong;
  }
  // AMCL's start picks the best wrong pose it has and holds it with all its weight; the
  // tempered one still finds the truth from some of those starts (4 of 6 against 2 of 6
  // when this was written).
  EXPECT_GE(amcl_wrong, 3);
  EXPECT_LT(tempered_wrong, amcl_wrong);
}

TEST(MclGlobalStart, SettlesThenHandsOverToAmclsKldSizing) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  MclLocalizer mcl(world.field, world.free_mask, defaultsWithSeed(1));
  mcl.initializeGlobal();
  EXPECT_TRUE(mcl.settling());
  EXPECT_EQ(mcl.particleCount(), MclParams{}.global_particles);
  const std::vector<Pose2D> path = outAndBack({0.8, 2.5, 0.0});
  bool tempered = false;
  for (std::size_t k = 1; k < path.size(); ++k) {
    mcl.update(between(path[k - 1], path[k]), castScan(world, path[k], kBeams, kFov, kRangeMax));
    if (mcl.settling()) {
      tempered = tempered || mcl.lastTempering() < 1.0;
      EXPECT_EQ(mcl.particleCount(), MclParams{}.global_particles) << "update " << k;
    }
  }
  EXPECT_TRUE(tempered);
  EXPECT_FALSE(mcl.settling());
  EXPECT_EQ(mcl.lastTempering(), 1.0);
  EXPECT_LE(mcl.particleCount(), MclParams{}.max_particles);
}

TEST(MclGlobalStart, TemperingKeepsTheRequestedEffectiveSampleShare) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  for (double share : {0.2, 0.5}) {
    MclParams p = defaultsWithSeed(3);
    p.global_tempering_ess = share;
    MclLocalizer mcl(world.field, world.free_mask, p);
    mcl.initializeGlobal();
    ASSERT_TRUE(mcl.weigh(castScan(world, {0.8, 2.5, 0.0}, kBeams, kFov, kRangeMax)));
    ASSERT_LT(mcl.lastTempering(), 1.0);
    double sum_sq = 0.0;
    for (double w : mcl.weights()) sum_sq += w * w;
    const double ess_share = 1.0 / sum_sq / static_cast<double>(mcl.particleCount());
    EXPECT_GE(ess_share, share * (1.0 - 1e-6)) << share;
    EXPECT_LT(ess_share, share + 0.01) << share;  // the largest exponent that keeps it
  }
}

TEST(MclGlobalStart, KeepsBothCopiesOfAPointSymmetricRoom) {
  const SyntheticWorld& world = pointSymmetricRoom();
  const std::vector<Pose2D> path = outAndBack({0.8, 2.5, 0.0});
  const Pose2D truth = path.back();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    MclLocalizer ours(world.field, world.free_mask, defaultsWithSeed(seed));
    driveGlobal(ours, world, path);
    const PoseEstimate e = ours.estimate();
    // The scans cannot tell the copies apart: the belief must keep both, and say so.
    EXPECT_TRUE(ours.settling()) << "seed " << seed;
    EXPECT_GT(weightNear(e, truth), 0.2) << "seed " << seed;
    EXPECT_GT(weightNear(e, halfTurn(truth)), 0.2) << "seed " << seed;
  }
  // AMCL's start keeps one copy with all the weight: right or wrong by the toss of a coin.
  MclLocalizer amcl(world.field, world.free_mask, amclGlobalStart(1));
  driveGlobal(amcl, world, path);
  EXPECT_GT(amcl.estimate().confidence, 0.9);
}

TEST(MclGlobalStart, AGaussianStartIsAmclsFilterBitForBit) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  const std::vector<Pose2D> path = outAndBack({0.8, 2.5, 0.0});
  MclLocalizer ours(world.field, world.free_mask, defaultsWithSeed(4));
  MclLocalizer amcl(world.field, world.free_mask, amclGlobalStart(4));
  ours.initializeGaussian(path.front(), 0.3, 0.2);
  amcl.initializeGaussian(path.front(), 0.3, 0.2);
  EXPECT_FALSE(ours.settling());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Pose2D motion = between(path[k - 1], path[k]);
    const LaserScan scan = castScan(world, path[k], kBeams, kFov, kRangeMax);
    ours.update(motion, scan);
    amcl.update(motion, scan);
    EXPECT_EQ(ours.lastTempering(), 1.0);
  }
  ASSERT_EQ(ours.particleCount(), amcl.particleCount());
  for (std::size_t i = 0; i < ours.particleCount(); ++i) {
    EXPECT_EQ(ours.particles()[i].x, amcl.particles()[i].x);
    EXPECT_EQ(ours.particles()[i].theta, amcl.particles()[i].theta);
    EXPECT_EQ(ours.weights()[i], amcl.weights()[i]);
  }
}

}  // namespace
}  // namespace bioloc
