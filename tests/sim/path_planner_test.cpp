#include "bioloc/frontend/sim/path_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc::sim {
namespace {

double routeLength(const std::vector<Point2>& route) {
  double length = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) {
    length += std::hypot(route[i].x - route[i - 1].x, route[i].y - route[i - 1].y);
  }
  return length;
}

class PlannerOnWorld : public ::testing::TestWithParam<const char*> {};

TEST_P(PlannerOnWorld, RoutesAreConnectedAndKeepTheirClearance) {
  const World world = makeWorld(GetParam(), 1);
  const PlannerParams params;
  const PathPlanner planner(world, params);
  SimRandom rng(2);
  for (int n = 0; n < 20; ++n) {
    const Point2 a = planner.randomPoint(rng);
    const Point2 b = planner.randomPoint(rng);
    const std::vector<Point2> route = planner.plan(a, b);
    ASSERT_FALSE(route.empty());
    EXPECT_NEAR(route.front().x, a.x, 1e-9);
    EXPECT_NEAR(route.back().y, b.y, 1e-9);
    EXPECT_GE(routeLength(route), std::hypot(b.x - a.x, b.y - a.y) - 1e-9);
    for (std::size_t i = 0; i < route.size(); ++i) {
      ASSERT_GE(world.clearance(route[i].x, route[i].y), params.min_clearance - 1e-9);
      ASSERT_TRUE(planner.isUsable(route[i]));
      if (i == 0) continue;
      const double step = std::hypot(route[i].x - route[i - 1].x, route[i].y - route[i - 1].y);
      ASSERT_LE(step, planner.params().step * std::sqrt(2.0) + 1e-9);
      // Between two nodes the clearance can drop by at most half a diagonal step.
      const double mx = 0.5 * (route[i].x + route[i - 1].x);
      const double my = 0.5 * (route[i].y + route[i - 1].y);
      ASSERT_GE(world.clearance(mx, my), params.min_clearance - params.step);
      ASSERT_GE(world.clearance(mx, my),
                planner.params().min_clearance - 0.5 * std::sqrt(2.0) * planner.params().step);
    }
  }
}

// All free space with enough clearance is one region: every room and corridor is reachable.
TEST_P(PlannerOnWorld, EveryWideEnoughPlaceIsReachable) {
  const World world = makeWorld(GetParam(), 1);
  const PlannerParams params;
  const PathPlanner planner(world, params);
  const GridGeometry& g = planner.geometry();
  std::size_t wide_enough = 0;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.cellCenterX(ix);
      const double y = g.cellCenterY(iy);
      if (world.isFree(x, y) && world.clearance(x, y) >= planner.params().min_clearance) {
        ++wide_enough;
      }
    }
  }
  EXPECT_GT(planner.usableCount(), 1000u);
  EXPECT_GE(static_cast<double>(planner.usableCount()), 0.99 * static_cast<double>(wide_enough));
}

TEST_P(PlannerOnWorld, PointsAtADistanceLieInTheirBand) {
  const World world = makeWorld(GetParam(), 1);
  const PathPlanner planner(world);
  SimRandom rng(3);
  const Point2 from = planner.randomPoint(rng);
  for (int n = 0; n < 50; ++n) {
    const auto p = planner.randomPointAtDistance(from, 1.0, 3.0, rng);
    ASSERT_TRUE(p.has_value());
    const double d = std::hypot(p->x - from.x, p->y - from.y);
    EXPECT_GE(d, 1.0);
    EXPECT_LE(d, 3.0);
    EXPECT_TRUE(planner.isUsable(*p));
  }
  const Box2 b = world.bounds();
  const double beyond = std::hypot(b.x1 - b.x0, b.y1 - b.y0) + 1.0;
  EXPECT_FALSE(planner.randomPointAtDistance(from, beyond, beyond + 100.0, rng).has_value());
}

INSTANTIATE_TEST_SUITE_P(BuiltInWorlds, PlannerOnWorld,
                         ::testing::Values("maze", "office", "hall", "campus"));

TEST(PathPlanner, OpenRoomRoutesAreNearlyStraight) {
  World w("room", {{0, 0}, {6, 0}, {6, 6}, {0, 6}});
  w.addThickSegment({0, 0}, {6, 0}, 0.1);
  w.addThickSegment({6, 0}, {6, 6}, 0.1);
  w.addThickSegment({6, 6}, {0, 6}, 0.1);
  w.addThickSegment({0, 6}, {0, 0}, 0.1);
  const PathPlanner planner(w, {0.1, 0.4, 0.7, 3.0});
  const std::vector<Point2> route = planner.plan({1.5, 1.5}, {4.5, 3.0});
  const double straight = std::hypot(3.0, 1.5);
  // An 8-connected route is at most (√2 - 1)·min(dx, dy) longer than the straight line.
  EXPECT_LE(routeLength(route), straight + (std::sqrt(2.0) - 1.0) * 1.5 + 0.3);
  EXPECT_THROW(PathPlanner(w, {0.1, 5.0, 0.7, 3.0}), ConfigError);  // nowhere that wide
  EXPECT_THROW(PathPlanner(w, {0.0, 0.4, 0.7, 3.0}), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
