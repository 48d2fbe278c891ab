#include "bioloc/core/posecell/pose_cell_localizer.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "bioloc/core/error.hpp"
#include "core/posecell/synthetic_world.hpp"

namespace bioloc {
namespace {

using posecell::synthetic::SyntheticWorld;

const SyntheticWorld& room() {
  static const SyntheticWorld w = posecell::synthetic::makeLRoom(0.1);
  return w;
}
const SyntheticWorld& smoothRoom() {
  static const SyntheticWorld w = posecell::synthetic::makeLRoom(0.15);
  return w;
}

PoseCellLocalizer makeLocalizer(const PoseCellParams& params = PoseCellParams{}) {
  return PoseCellLocalizer(room().field, smoothRoom().field, room().free, params);
}

// A loop through the L-shaped room: along the bottom, up, back along the middle.
std::vector<Pose2D> loopTrajectory() {
  std::vector<Pose2D> poses;
  Pose2D p{0.8, 0.8, 0.0};
  poses.push_back(p);
  auto drive = [&](int steps, double forward, double turn) {
    for (int i = 0; i < steps; ++i) {
      p = compose(p, {forward, 0.0, turn});
      poses.push_back(p);
    }
  };
  drive(28, 0.15, 0.0);
  drive(8, 0.08, std::numbers::pi / 16);
  drive(10, 0.15, 0.0);
  drive(8, 0.08, std::numbers::pi / 16);
  drive(20, 0.15, 0.0);
  return poses;
}

struct RunResult {
  double mean_raw = 0.0;
  double mean_refined = 0.0;
  double final_error = 0.0;
  double final_confidence = 0.0;
};

RunResult drive(PoseCellLocalizer& loc, const std::vector<Pose2D>& truth, std::size_t skip,
                unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  RunResult r;
  std::size_t counted = 0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2D motion = between(truth[i - 1], truth[i]);
    motion.x *= 1.0 + 0.03 * noise(rng);
    motion.theta += 0.01 * noise(rng);
    const LaserScan scan = posecell::synthetic::simulateScan(room(), truth[i], 180, 0.01, rng);
    loc.update(motion, scan);
    const PoseEstimate raw = loc.rawEstimate();
    const PoseEstimate out = loc.estimate();
    const double e_raw = std::hypot(raw.pose.x - truth[i].x, raw.pose.y - truth[i].y);
    const double e_out = std::hypot(out.pose.x - truth[i].x, out.pose.y - truth[i].y);
    if (i > skip) {
      r.mean_raw += e_raw;
      r.mean_refined += e_out;
      ++counted;
    }
    r.final_error = e_out;
    r.final_confidence = out.confidence;
  }
  r.mean_raw /= static_cast<double>(counted);
  r.mean_refined /= static_cast<double>(counted);
  return r;
}

TEST(PoseCellLocalizer, TracksALoopFromAKnownStart) {
  PoseCellLocalizer loc = makeLocalizer();
  const std::vector<Pose2D> truth = loopTrajectory();
  loc.initializeGaussian(truth[0], 0.1, 0.05);
  const RunResult r = drive(loc, truth, 0, 1);
  EXPECT_LT(r.mean_raw, 0.06);
  EXPECT_LT(r.mean_refined, 0.03);
  EXPECT_LT(r.mean_refined, r.mean_raw);  // refinement pays
  EXPECT_GT(r.final_confidence, 0.5);
  EXPECT_EQ(loc.reinitializations(), 0u);
  EXPECT_EQ(loc.updateCount(), truth.size() - 1);
  const PoseCellStageTimings& t = loc.lastTimings();
  EXPECT_GT(t.total_ms, 0.0);
  EXPECT_GE(t.total_ms, t.observation_ms + t.refinement_ms);
}

TEST(PoseCellLocalizer, GlobalStartConvergesToTheTruePose) {
  PoseCellLocalizer loc = makeLocalizer();
  const std::vector<Pose2D> truth = loopTrajectory();
  loc.initializeGlobal();
  EXPECT_EQ(loc.activeCellCount(),
            loc.freeCellCount() * static_cast<std::size_t>(loc.network().geometry().ntheta));
  const std::vector<Pose2D> start(truth.begin(), truth.begin() + 31);
  const RunResult r = drive(loc, start, 20, 2);
  EXPECT_LT(r.final_error, 0.05);
  EXPECT_LT(r.mean_refined, 0.05);  // converged within 20 scans and stayed
  EXPECT_GT(r.final_confidence, 0.5);
  EXPECT_LT(loc.activeCellCount(), 20000u);  // one packet left, not the free space
}

TEST(PoseCellLocalizer, ReinitializesGloballyWhenTheScanMatchesNowhere) {
  PoseCellLocalizer loc = makeLocalizer();
  loc.initializeGaussian({2.0, 3.0, 0.0}, 0.1, 0.05);
  LaserScan far;
  far.angle_increment = 0.1;
  far.range_max = 100.0;
  far.ranges.assign(60, 50.0f);  // every endpoint far outside the map: p = 0 everywhere
  loc.update({0.0, 0.0, 0.0}, far);
  EXPECT_EQ(loc.reinitializations(), 1u);
  ASSERT_TRUE(loc.lastReinitialization().has_value());
  EXPECT_EQ(loc.lastReinitialization()->update, 1u);
  EXPECT_FALSE(loc.lastReinitialization()->reason.empty());
  EXPECT_EQ(loc.activeCellCount(),
            loc.freeCellCount() * static_cast<std::size_t>(loc.network().geometry().ntheta));
  // A good scan afterwards is processed normally.
  std::mt19937 rng(4);
  loc.update({0.0, 0.0, 0.0},
             posecell::synthetic::simulateScan(room(), {2.0, 3.0, 0.0}, 180, 0.0, rng));
  EXPECT_EQ(loc.reinitializations(), 1u);
  EXPECT_LT(loc.activeCellCount(), loc.freeCellCount() * 72u);
}

TEST(PoseCellLocalizer, InjectionAddsACompetingHypothesis) {
  PoseCellLocalizer loc = makeLocalizer();
  loc.initializeGaussian({2.0, 3.0, 0.0}, 0.05, 0.03);
  const double before = loc.network().activity().sum();
  loc.inject({6.0, 1.5, 1.0}, 0.5);
  EXPECT_NEAR(loc.network().activity().sum(), before + 0.5, 1e-5);
  EXPECT_GT(loc.network().activity().value(59, 14, 11) + loc.network().activity().value(60, 15, 11),
            0.0f);
}

TEST(PoseCellLocalizer, PaperPresetRunsWithoutRefinement) {
  PoseCellLocalizer loc = makeLocalizer(poseCellPreset("paper"));
  const std::vector<Pose2D> truth = loopTrajectory();
  loc.initializeGaussian(truth[0], 0.1, 0.05);
  const std::vector<Pose2D> part(truth.begin(), truth.begin() + 15);
  const RunResult r = drive(loc, part, 0, 3);
  EXPECT_FALSE(loc.refinementAccepted());
  EXPECT_DOUBLE_EQ(r.mean_raw, r.mean_refined);  // no refinement: output is the centroid
  EXPECT_LT(r.final_error, 0.3);
}

TEST(PoseCellLocalizer, RejectsAMaskWithoutFreeSpace) {
  Grid2D<std::uint8_t> none(room().free.geometry, 0);
  EXPECT_THROW(PoseCellLocalizer(room().field, smoothRoom().field, none, PoseCellParams{}),
               ConfigError);
}

}  // namespace
}  // namespace bioloc

namespace bioloc {
namespace {

TEST(PoseCellLocalizer, WithoutReinitializationADeathIsCountedOnceAndTheEstimateKept) {
  PoseCellParams params;
  params.reinitialize_when_dead = false;
  PoseCellLocalizer loc = makeLocalizer(params);
  loc.initializeGaussian({2.0, 3.0, 0.0}, 0.05, 0.03);
  const Pose2D before = loc.estimate().pose;
  LaserScan far;
  far.angle_increment = 0.1;
  far.range_max = 100.0;
  far.ranges.assign(60, 50.0f);
  loc.update({0.0, 0.0, 0.0}, far);
  loc.update({0.0, 0.0, 0.0}, far);
  EXPECT_EQ(loc.reinitializations(), 1u);
  EXPECT_EQ(loc.activeCellCount(), 0u);
  EXPECT_NEAR(loc.estimate().pose.x, before.x, 0.05);
  EXPECT_NEAR(loc.estimate().pose.y, before.y, 0.05);
}

}  // namespace
}  // namespace bioloc
