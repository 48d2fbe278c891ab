#include "bioloc/frontend/sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

// A 4 m × 3 m room whose 0.2 m walls straddle the outline: inner faces at x = 0.1, 3.9 and
// y = 0.1, 2.9.
World room() {
  World w("room", {{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  w.addThickSegment({0, 0}, {4, 0}, 0.2);
  w.addThickSegment({4, 0}, {4, 3}, 0.2);
  w.addThickSegment({4, 3}, {0, 3}, 0.2);
  w.addThickSegment({0, 3}, {0, 0}, 0.2);
  return w;
}

// Distance from (x, y) inside the inner box [x0, x1] × [y0, y1] to its border along angle.
double boxExit(double x, double y, double angle, double x0, double y0, double x1, double y1) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  double t = std::numeric_limits<double>::infinity();
  if (c > 0) t = std::min(t, (x1 - x) / c);
  if (c < 0) t = std::min(t, (x0 - x) / c);
  if (s > 0) t = std::min(t, (y1 - y) / s);
  if (s < 0) t = std::min(t, (y0 - y) / s);
  return t;
}

TEST(World, RayCastInARoomMatchesTheAnalyticDistance) {
  const World w = room();
  for (int k = 0; k < 720; ++k) {
    const double angle = -std::numbers::pi + k * std::numbers::pi / 360.0;
    for (const auto& [x, y] : {std::pair{2.0, 1.5}, std::pair{0.5, 2.5}, std::pair{3.7, 0.3}}) {
      EXPECT_NEAR(w.castRay(x, y, angle, 100.0), boxExit(x, y, angle, 0.1, 0.1, 3.9, 2.9), 1e-12)
          << "from (" << x << ", " << y << ") at " << angle;
    }
  }
  EXPECT_NEAR(w.castRay(2.0, 1.5, 0.0, 100.0), 1.9, 1e-12);
  EXPECT_NEAR(w.castRay(2.0, 1.5, std::numbers::pi / 2, 100.0), 1.4, 1e-12);
}

TEST(World, RayCastStopsAtMaxRangeAndIsZeroInsideAWall) {
  const World w = room();
  EXPECT_DOUBLE_EQ(w.castRay(2.0, 1.5, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(w.castRay(0.0, 1.5, 0.0, 10.0), 0.0);
}

TEST(World, PillarShadowsTheWallBehindIt) {
  World w = room();
  w.addBox({2.5, 1.4, 2.7, 1.6});
  EXPECT_NEAR(w.castRay(1.0, 1.5, 0.0, 100.0), 1.5, 1e-12);
  EXPECT_NEAR(w.castRay(1.0, 1.5, std::numbers::pi, 100.0), 0.9, 1e-12);
  // Just past the pillar's corner the ray reaches the far wall.
  const double past = std::atan2(0.11, 1.5);
  EXPECT_NEAR(w.castRay(1.0, 1.5, past, 100.0), 2.9 / std::cos(past), 1e-12);
}

TEST(World, ClearanceIsTheDistanceToTheNearestFace) {
  World w = room();
  EXPECT_NEAR(w.clearance(2.0, 1.5), 1.4, 1e-12);
  EXPECT_NEAR(w.clearance(0.5, 0.6), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(w.clearance(0.0, 1.0), 0.0);
  w.addBox({1.0, 1.0, 1.2, 1.2});
  EXPECT_NEAR(w.clearance(1.5, 1.5), std::hypot(0.3, 0.3), 1e-12);  // to the box's corner
}

TEST(World, InteriorWallsAndFreeSpace) {
  const World w = room();
  EXPECT_TRUE(w.isInterior(2.0, 1.5));
  EXPECT_FALSE(w.isInterior(5.0, 1.5));
  EXPECT_TRUE(w.isInsideWall(0.05, 1.5));
  EXPECT_TRUE(w.isFree(2.0, 1.5));
  EXPECT_FALSE(w.isFree(0.05, 1.5));
  EXPECT_FALSE(w.isFree(-0.5, 1.5));
}

TEST(World, ThickSegmentsAreExtendedByHalfTheirThickness) {
  World w("t", {{0, 0}, {4, 0}, {4, 3}});
  w.addThickSegment({1, 1}, {2, 1}, 0.2);
  EXPECT_TRUE(w.isInsideWall(0.95, 1.0));
  EXPECT_TRUE(w.isInsideWall(2.09, 1.09));
  EXPECT_FALSE(w.isInsideWall(0.85, 1.0));
  EXPECT_FALSE(w.isInsideWall(1.5, 1.15));
}

TEST(World, WallsAreStoredCounterClockwiseAndValidated) {
  World w("t", {{0, 0}, {1, 0}, {0, 1}});
  w.addWall({{0, 0}, {0, 1}, {1, 1}, {1, 0}});  // clockwise
  EXPECT_GT(signedArea(w.walls().front()), 0.0);
  EXPECT_THROW(w.addWall({{0, 0}, {1, 0}}), ConfigError);
  EXPECT_THROW(w.addWall({{0, 0}, {1, 0}, {2, 0}}), ConfigError);
  EXPECT_THROW(w.addWall({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}), ConfigError);  // dent
  EXPECT_THROW(w.addThickSegment({1, 1}, {1, 1}, 0.1), ConfigError);
  EXPECT_THROW(World("bad", {{0, 0}, {1, 1}}), ConfigError);
}

TEST(World, BoundsCoverInteriorAndWalls) {
  const Box2 b = room().bounds();
  // Half the 0.2 m thickness beyond the outline, plus the same at the walls' ends.
  EXPECT_NEAR(b.x0, -0.1, 1e-12);
  EXPECT_NEAR(b.y0, -0.1, 1e-12);
  EXPECT_NEAR(b.x1, 4.1, 1e-12);
  EXPECT_NEAR(b.y1, 3.1, 1e-12);
}

}  // namespace
}  // namespace bioloc::sim
