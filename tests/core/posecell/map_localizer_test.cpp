// bioloc::makeLocalizer (bioloc/bioloc.hpp): the same streaming rules for both methods.
// Here rather than in test_core because it drives both engines on the synthetic room.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bioloc/bioloc.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "core/posecell/synthetic_world.hpp"

namespace bioloc {
namespace {

using posecell::synthetic::makeLRoom;
using posecell::synthetic::simulateScan;
using posecell::synthetic::SyntheticWorld;

const SyntheticWorld& room() {
  static const SyntheticWorld world = makeLRoom();
  return world;
}

// The room as an occupancy map: walls Occupied, the inside Free, the rest Unknown.
OccupancyGrid roomMap() {
  const SyntheticWorld& w = room();
  OccupancyGrid map(w.occupied.geometry);
  for (int iy = 0; iy < w.occupied.geometry.height; ++iy) {
    for (int ix = 0; ix < w.occupied.geometry.width; ++ix) {
      if (w.occupied.at(ix, iy) != 0) map.set(ix, iy, Occupancy::Occupied);
      if (w.free.at(ix, iy) != 0) map.set(ix, iy, Occupancy::Free);
    }
  }
  return map;
}

LocalizationConfig smallConfig() {
  LocalizationConfig c = localizationPreset("default");
  c.posecell.network.init_samples = 500;
  c.mcl.min_particles = 200;
  c.mcl.max_particles = 1000;
  return c;
}

struct Step {
  Pose2D motion;
  LaserScan scan;
};

// A short drive along the room's long axis, below the pillar, with its scans.
std::vector<Step> drive() {
  std::mt19937 rng(7);
  std::vector<Step> steps;
  Pose2D pose{2.0, 1.0, 0.0};
  const Pose2D motion{0.05, 0.0, 0.01};
  for (int i = 0; i < 10; ++i) {
    pose = compose(pose, motion);
    steps.push_back({i == 0 ? Pose2D{} : motion, simulateScan(room(), pose, 180, 0.01, rng)});
  }
  return steps;
}

void expectSameEstimate(const PoseEstimate& a, const PoseEstimate& b) {
  EXPECT_EQ(a.pose.x, b.pose.x);
  EXPECT_EQ(a.pose.y, b.pose.y);
  EXPECT_EQ(a.pose.theta, b.pose.theta);
  EXPECT_EQ(a.confidence, b.confidence);
  EXPECT_EQ(a.covariance, b.covariance);
}

class MapLocalizerTest : public testing::TestWithParam<LocalizationMethod> {};

TEST_P(MapLocalizerTest, UpdateBeforeInitializationStartsGlobally) {
  const OccupancyGrid map = roomMap();
  auto implicit = makeLocalizer(GetParam(), smallConfig(), map);
  auto explicit_start = makeLocalizer(GetParam(), smallConfig(), map);
  EXPECT_FALSE(implicit->initialized());
  explicit_start->initializeGlobal();
  for (const Step& s : drive()) {
    expectSameEstimate(implicit->update(s.motion, s.scan),
                       explicit_start->update(s.motion, s.scan));
  }
  EXPECT_TRUE(implicit->initialized());
}

TEST_P(MapLocalizerTest, UpdateReturnsTheEstimate) {
  auto localizer = makeLocalizer(GetParam(), smallConfig(), roomMap());
  localizer->initializeGaussian({2.0, 1.0, 0.0}, 0.2, 0.1);
  for (const Step& s : drive()) {
    const PoseEstimate returned = localizer->update(s.motion, s.scan);
    expectSameEstimate(returned, localizer->estimate());
    EXPECT_GT(returned.confidence, 0.0);
  }
}

TEST_P(MapLocalizerTest, OutlivesTheMapItWasBuiltOn) {
  std::unique_ptr<MapLocalizer> localizer;
  {
    const OccupancyGrid map = roomMap();  // gone before the first update: nothing may dangle
    localizer = makeLocalizer(GetParam(), smallConfig(), map);
  }
  localizer->initializeGaussian({2.0, 1.0, 0.0}, 0.2, 0.1);
  PoseEstimate last;
  for (const Step& s : drive()) last = localizer->update(s.motion, s.scan);
  // The drive ends near (2.5, 1.0): a localizer reading freed grids would not track it.
  EXPECT_NEAR(last.pose.x, 2.5, 0.2);
  EXPECT_NEAR(last.pose.y, 1.0, 0.2);
}

TEST_P(MapLocalizerTest, GateAndEngineFollowTheMethod) {
  LocalizationConfig c = smallConfig();
  c.posecell.gate = {0.1, 0.05};
  c.mcl.gate = {0.3, 0.4};
  auto localizer = makeLocalizer(GetParam(), c, roomMap());
  EXPECT_EQ(localizer->method(), GetParam());
  if (GetParam() == LocalizationMethod::PoseCell) {
    EXPECT_EQ(localizer->gate().min_distance, 0.1);
    EXPECT_EQ(localizer->gate().min_angle, 0.05);
    EXPECT_NE(localizer->poseCells(), nullptr);
    EXPECT_EQ(localizer->mcl(), nullptr);
  } else {
    EXPECT_EQ(localizer->gate().min_distance, 0.3);
    EXPECT_EQ(localizer->gate().min_angle, 0.4);
    EXPECT_EQ(localizer->poseCells(), nullptr);
    EXPECT_NE(localizer->mcl(), nullptr);
  }
}

TEST_P(MapLocalizerTest, RefusesParametersOutsideTheirRanges) {
  LocalizationConfig c = smallConfig();
  c.posecell.gate.min_distance = -1.0;
  c.mcl.gate.min_angle = -1.0;
  EXPECT_THROW(makeLocalizer(GetParam(), c, roomMap()), ConfigError);
}

TEST_P(MapLocalizerTest, RefusesAMapWithoutFreeSpace) {
  const OccupancyGrid unknown(room().occupied.geometry);
  EXPECT_THROW(makeLocalizer(GetParam(), smallConfig(), unknown), ConfigError);
}

TEST_P(MapLocalizerTest, TracksAKnownStartAndNoticesAKidnap) {
  auto localizer = makeLocalizer(GetParam(), smallConfig(), roomMap());
  localizer->initializeGaussian({2.0, 1.0, 0.0}, 0.2, 0.1);
  EXPECT_EQ(localizer->estimate().status, LocalizationStatus::Tracking);
  for (const Step& s : drive()) {
    const PoseEstimate e = localizer->update(s.motion, s.scan);
    EXPECT_EQ(e.status, LocalizationStatus::Tracking);
    EXPECT_EQ(e.hypothesis_count, 1u);
    EXPECT_GT(e.fit, 0.5);
    ASSERT_FALSE(e.hypotheses.empty());
    EXPECT_EQ(e.hypotheses.front().pose.x, e.pose.x);
  }
  // Carried to the other end of the room without odometry: the scans stop fitting where
  // the belief is, and within lost_after updates it must say so.
  std::mt19937 rng(11);
  const Pose2D elsewhere{6.5, 1.0, 2.0};
  const StatusParams rules;
  bool noticed = false;
  for (std::size_t i = 0; i < rules.lost_after && !noticed; ++i) {
    const PoseEstimate e = localizer->update({}, simulateScan(room(), elsewhere, 180, 0.01, rng));
    noticed = e.status != LocalizationStatus::Tracking;
  }
  EXPECT_TRUE(noticed);
}

TEST_P(MapLocalizerTest, AGlobalStartSaysInitializingUntilItSettles) {
  auto localizer = makeLocalizer(GetParam(), smallConfig(), roomMap());
  localizer->initializeGlobal();
  EXPECT_EQ(localizer->estimate().status, LocalizationStatus::Initializing);
  const std::vector<Step> steps = drive();
  const PoseEstimate first = localizer->update(steps[0].motion, steps[0].scan);
  EXPECT_NE(first.status, LocalizationStatus::Tracking) << "one scan confirms nothing";
  PoseEstimate last;
  for (std::size_t i = 1; i < steps.size(); ++i)
    last = localizer->update(steps[i].motion, steps[i].scan);
  if (GetParam() == LocalizationMethod::PoseCell) {
    // The pose cells settle on the first scan in this asymmetric room.
    EXPECT_EQ(last.status, LocalizationStatus::Tracking);
    EXPECT_NEAR(last.pose.x, 2.5, 0.2);
  } else {
    // 1000 particles over the room: wherever they are, the status must not claim a pose
    // that does not fit.
    if (last.status == LocalizationStatus::Tracking) {
      EXPECT_NEAR(last.pose.x, 2.5, 0.3);
    }
  }
}

std::string testName(const testing::TestParamInfo<LocalizationMethod>& param) {
  return param.param == LocalizationMethod::PoseCell ? "PoseCell" : "Mcl";
}

INSTANTIATE_TEST_SUITE_P(BothMethods, MapLocalizerTest,
                         testing::Values(LocalizationMethod::PoseCell, LocalizationMethod::Mcl),
                         testName);

TEST(LocalizationMethodNames, RoundTripAndRefuseOthers) {
  EXPECT_EQ(parseLocalizationMethod("posecell"), LocalizationMethod::PoseCell);
  EXPECT_EQ(parseLocalizationMethod("mcl"), LocalizationMethod::Mcl);
  EXPECT_EQ(methodName(LocalizationMethod::Mcl), "mcl");
  EXPECT_EQ(methodName(LocalizationMethod::PoseCell), "posecell");
  EXPECT_THROW((void)parseLocalizationMethod("amcl"), ConfigError);
}

TEST(MapLocalizerPaperPreset, ReadsTheOccupancyMaxGrid) {
  LocalizationConfig c = localizationPreset("paper");
  c.posecell.network.init_samples = 500;
  auto localizer = makeLocalizer(LocalizationMethod::PoseCell, c, roomMap());
  localizer->initializeGaussian({2.0, 1.0, 0.0}, 0.2, 0.1);
  PoseEstimate last;
  for (const Step& s : drive()) last = localizer->update(s.motion, s.scan);
  EXPECT_NEAR(last.pose.x, 2.5, 0.3);
}

}  // namespace
}  // namespace bioloc
