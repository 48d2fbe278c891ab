// MCL refuses a map grid outside the documented bounds (resolution 1e9 m per cell used to
// run and answer poses 1.5e11 m away), rejects a bad Gaussian prior naming the value, and
// re-initializes (counted) when an odometry jump carries every particle off the map: after a
// 1e6 m jump it used to end at (-2727, 2741) on an 8 m map, with no warning.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "synthetic_world.hpp"

namespace bioloc {
namespace {

using mcl_test::asymmetricRoom;

MclParams smallFilter() {
  MclParams p;
  p.min_particles = 200;
  p.max_particles = 1000;
  return p;
}

// A uniform field of `cells` x `cells` at `resolution`, everything free.
struct FlatWorld {
  LikelihoodGrid field;
  Grid2D<std::uint8_t> free_mask;
};
FlatWorld flatWorld(int cells, double resolution) {
  GridGeometry g;
  g.resolution = resolution;
  g.width = g.height = cells;
  return {{Grid2D<float>(g, 0.5f), 0.1f}, Grid2D<std::uint8_t>(g, 1)};
}

std::string constructionError(const FlatWorld& w) {
  try {
    MclLocalizer localizer(w.field, w.free_mask, smallFilter());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(MclMapLimits, AGigametrePerCellMapIsRefused) {
  const std::string what = constructionError(flatWorld(150, 1e9));
  EXPECT_NE(what.find("MCL"), std::string::npos) << what;
  EXPECT_NE(what.find("resolution"), std::string::npos) << what;
}

TEST(MclMapLimits, ANanometrePerCellMapIsRefused) {
  const std::string what = constructionError(flatWorld(150, 1e-9));
  EXPECT_NE(what.find("resolution"), std::string::npos) << what;
}

TEST(MclPrior, NonFiniteMeanIsAnErrorNamingIt) {
  const auto& w = asymmetricRoom();
  MclLocalizer localizer(w.field, w.free_mask, smallFilter());
  try {
    localizer.initializeGaussian({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, 0.3, 0.2);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("initial pose (nan, 0, 0)"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(localizer.initialized());
}

TEST(MclPrior, NegativeSigmaIsAnErrorNamingIt) {
  const auto& w = asymmetricRoom();
  MclLocalizer localizer(w.field, w.free_mask, smallFilter());
  try {
    localizer.initializeGaussian({2.0, 2.0, 0.0}, -1.0, 0.2);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("initial sigma_xy = -1 m"), std::string::npos) << e.what();
  }
}

TEST(MclReinitialization, AJumpOffTheMapReinitializesAndIsCounted) {
  const auto& w = asymmetricRoom();
  MclLocalizer localizer(w.field, w.free_mask, smallFilter());
  const Pose2D start{1.0, 2.5, 0.0};
  localizer.initializeGaussian(start, 0.1, 0.05);
  localizer.update({}, mcl_test::castScan(w, start, 60, 2.0 * M_PI, 10.0));
  EXPECT_EQ(localizer.reinitializations(), 0u);
  localizer.update({1e6, 0.0, 0.0}, mcl_test::castScan(w, start, 60, 2.0 * M_PI, 10.0));
  EXPECT_EQ(localizer.reinitializations(), 1u);
  ASSERT_TRUE(localizer.lastReinitialization().has_value());
  EXPECT_EQ(localizer.lastReinitialization()->update, 2u);
  // Spread over the free space again: the estimate is back on the 8 m x 5 m map.
  const Pose2D p = localizer.estimate().pose;
  EXPECT_GE(p.x, 0.0);
  EXPECT_LE(p.x, 8.0);
  EXPECT_GE(p.y, 0.0);
  EXPECT_LE(p.y, 5.0);
  // The jump alone counts, not every update after it.
  localizer.update({}, mcl_test::castScan(w, start, 60, 2.0 * M_PI, 10.0));
  EXPECT_EQ(localizer.reinitializations(), 1u);
}

TEST(MclReinitialization, APriorOffTheMapStartsGloballyWithoutCounting) {
  const auto& w = asymmetricRoom();
  MclLocalizer localizer(w.field, w.free_mask, smallFilter());
  localizer.initializeGaussian({1000.0, -1000.0, 0.0}, 0.3, 0.2);
  const auto on_map = [](const Pose2D& p) { return p.x >= 0 && p.x <= 8 && p.y >= 0 && p.y <= 5; };
  for (const Pose2D& p : localizer.particles()) ASSERT_TRUE(on_map(p));
  EXPECT_EQ(localizer.reinitializations(), 0u);
}

}  // namespace
}  // namespace bioloc
