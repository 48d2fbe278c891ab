// Relocalization when lost (docs/MCL.md, "Relocalization"): the scans stop fitting the
// belief, and the filter starts globally again instead of staying lost.
#include <gtest/gtest.h>

#include <cstdint>
#include <numbers>
#include <vector>

#include "bioloc/core/mcl/mcl_localizer.hpp"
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

std::vector<Pose2D> straight(const Pose2D& start, int steps, double forward) {
  std::vector<Pose2D> path{start};
  for (int i = 0; i < steps; ++i) path.push_back(compose(path.back(), {forward, 0.0, 0.0}));
  return path;
}

// Tracks along y = 2.5 eastwards, then is carried to (4, 3.8) facing west and drives on:
// the odometry never sees the carry.
struct KidnapRun {
  std::size_t updates_to_relocalize = 0;  // 0 = never
  std::size_t updates_to_find = 0;        // first update within 0.15 m from then on; 0 = never
  PoseEstimate final_estimate;
  Pose2D final_truth;
  std::size_t reinitializations = 0;
  std::size_t searches = 0;
  bool settling = false;
};

KidnapRun kidnap(const MclParams& params) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  const std::vector<Pose2D> before = straight({0.8, 2.5, 0.0}, 8, 0.25);
  const std::vector<Pose2D> after = straight({4.0, 3.8, std::numbers::pi}, 16, 0.15);
  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGaussian(before.front(), 0.1, 0.05);
  for (std::size_t k = 1; k < before.size(); ++k) {
    mcl.update(between(before[k - 1], before[k]),
               castScan(world, before[k], kBeams, kFov, kRangeMax));
  }
  EXPECT_LT(positionError(mcl.estimate().pose, before.back()), 0.1);
  EXPECT_EQ(mcl.reinitializations(), 0u);  // tracking never relocalizes
  KidnapRun run;
  for (std::size_t k = 1; k < after.size(); ++k) {
    mcl.update(between(after[k - 1], after[k]), castScan(world, after[k], kBeams, kFov, kRangeMax));
    if (run.updates_to_relocalize == 0 && mcl.reinitializations() > 0)
      run.updates_to_relocalize = k;
    const bool near = positionError(mcl.estimate().pose, after[k]) < 0.15;
    if (!near) run.updates_to_find = 0;
    if (near && run.updates_to_find == 0) run.updates_to_find = k;
  }
  run.final_estimate = mcl.estimate();
  run.final_truth = after.back();
  run.reinitializations = mcl.reinitializations();
  run.searches = mcl.relocalizationSearches();
  run.settling = mcl.settling();
  return run;
}

TEST(MclRelocalize, AKidnappedFilterStartsOverAndFindsTheNewPlace) {
  for (std::uint64_t seed : {1u, 2u}) {
    MclParams params;
    params.relocalize_from_prior = true;
    params.seed = seed;
    const KidnapRun run = kidnap(params);
    EXPECT_EQ(run.reinitializations, 1u) << "seed " << seed;
    // relocalize_after = 1: the first poorly fitting scan starts the search.
    EXPECT_EQ(run.updates_to_relocalize, params.relocalize_after) << "seed " << seed;
    EXPECT_LT(positionError(run.final_estimate.pose, run.final_truth), 0.15)
        << "seed " << seed << " settling " << run.settling << " confidence "
        << run.final_estimate.confidence;
    EXPECT_LT(headingError(run.final_estimate.pose, run.final_truth), 0.1) << "seed " << seed;
  }
}

TEST(MclRelocalize, WithoutItTheFilterStaysWhereItWas) {
  MclParams off;
  off.relocalize_drop = 0.0;  // AMCL
  MclParams not_from_prior;   // a run from a prior as AMCL's filter
  not_from_prior.relocalize_from_prior = false;
  for (const MclParams& base : {off, not_from_prior}) {
    MclParams params = base;
    params.seed = 1;
    const KidnapRun run = kidnap(params);
    EXPECT_EQ(run.reinitializations, 0u);
    EXPECT_GT(positionError(run.final_estimate.pose, run.final_truth), 0.5);
  }
}

TEST(MclRelocalize, AGlobalStartRelocalizesAfterAKidnapByDefault) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  // Out along y = 2.5, a half turn on the spot and back: enough for the start to settle.
  std::vector<Pose2D> before = straight({0.8, 2.5, 0.0}, 10, 0.25);
  for (int i = 0; i < 8; ++i)
    before.push_back(compose(before.back(), {0.0, 0.0, std::numbers::pi / 8.0}));
  for (int i = 0; i < 10; ++i) before.push_back(compose(before.back(), {0.25, 0.0, 0.0}));
  const std::vector<Pose2D> after = straight({4.0, 3.8, std::numbers::pi}, 16, 0.15);
  MclParams params;
  params.seed = 1;
  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGlobal();
  for (std::size_t k = 1; k < before.size(); ++k) {
    mcl.update(between(before[k - 1], before[k]),
               castScan(world, before[k], kBeams, kFov, kRangeMax));
  }
  ASSERT_FALSE(mcl.settling());
  ASSERT_LT(positionError(mcl.estimate().pose, before.back()), 0.1);
  for (std::size_t k = 1; k < after.size(); ++k) {
    mcl.update(between(after[k - 1], after[k]), castScan(world, after[k], kBeams, kFov, kRangeMax));
  }
  EXPECT_EQ(mcl.reinitializations(), 1u);
  EXPECT_LT(positionError(mcl.estimate().pose, after.back()), 0.15);
}

// Tracks along y = 2.5 eastwards; scans [4, 16) read 6 cm on their first half (a covered
// window): valid readings that fit nowhere. Returns the filter after the drive.
struct CoveredRun {
  std::size_t reinitializations = 0;
  double final_error = 0.0;
};

CoveredRun coveredHalf(const MclParams& params) {
  const SyntheticWorld& world = mcl_test::asymmetricRoom();
  const std::vector<Pose2D> path = straight({0.8, 2.5, 0.0}, 20, 0.25);
  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGaussian(path.front(), 0.1, 0.05);
  for (std::size_t k = 1; k < path.size(); ++k) {
    LaserScan scan = castScan(world, path[k], kBeams, kFov, kRangeMax);
    if (k >= 4 && k < 16) {
      for (std::size_t i = 0; i < scan.ranges.size() / 2; ++i) scan.ranges[i] = 0.06f;
    }
    mcl.update(between(path[k - 1], path[k]), scan);
  }
  return {mcl.reinitializations(), positionError(mcl.estimate().pose, path.back())};
}

TEST(MclRelocalize, ACoveredSensorDoesNotStartTheSearch) {
  for (std::uint64_t seed : {1u, 2u}) {
    MclParams params;  // relocalizes from a prior by default
    params.seed = seed;
    const CoveredRun run = coveredHalf(params);
    EXPECT_EQ(run.reinitializations, 0u) << "seed " << seed;
    EXPECT_LT(run.final_error, 0.15) << "seed " << seed;
  }
  // Without the through-wall test the same scans start the search.
  MclParams every_poor_scan;
  every_poor_scan.seed = 1;
  every_poor_scan.relocalize_through_share = 0.0;
  EXPECT_GE(coveredHalf(every_poor_scan).reinitializations, 1u);
}

TEST(MclRelocalize, AKidnapFromAPriorRelocalizesByDefault) {
  MclParams params;
  params.seed = 1;
  const KidnapRun run = kidnap(params);
  EXPECT_EQ(run.reinitializations, 1u);
  EXPECT_LT(positionError(run.final_estimate.pose, run.final_truth), 0.15);
}

TEST(MclRelocalize, ClimbingFindsTheNewPlaceSooner) {
  for (std::uint64_t seed : {1u, 2u}) {
    // A sparse search (2000 particles over the room's 40 m² and all headings), where few
    // particles start inside the product likelihood's basin.
    MclParams climbing;
    climbing.seed = seed;
    climbing.global_particles = 2000;
    MclParams tempered_only = climbing;
    tempered_only.global_climb_particles = 0;  // the search as it was: tempering alone
    const KidnapRun fast = kidnap(climbing);
    const KidnapRun slow = kidnap(tempered_only);
    ASSERT_NE(fast.updates_to_find, 0u) << "seed " << seed;
    EXPECT_LE(fast.updates_to_find, 3u) << "seed " << seed;
    EXPECT_TRUE(slow.updates_to_find == 0 || slow.updates_to_find > fast.updates_to_find)
        << "seed " << seed << ": " << slow.updates_to_find << " against " << fast.updates_to_find;
  }
}

TEST(MclRelocalize, StartsOverOnlyWhenTheSearchFitsClearlyBetter) {
  MclParams params;
  params.seed = 1;
  EXPECT_EQ(kidnap(params).reinitializations, 1u);
  // A margin no search can clear: the belief is kept, however badly it fits.
  params.relocalize_margin = 100.0;
  const KidnapRun kept = kidnap(params);
  EXPECT_EQ(kept.reinitializations, 0u);
  // A search the belief won costs a global start's scoring: the next one waits 5 weighed
  // updates, so the 15 updates after the kidnap run at most one search in five.
  EXPECT_GE(kept.searches, 1u);
  EXPECT_LE(kept.searches, 4u);
}

TEST(MclRelocalize, MoreUpdatesBelowTheDropAreAskedFor) {
  MclParams params;
  params.seed = 1;
  params.relocalize_from_prior = true;
  params.relocalize_after = 4;
  const KidnapRun run = kidnap(params);
  EXPECT_EQ(run.updates_to_relocalize, 4u);
}

}  // namespace
}  // namespace bioloc
