#include "bioloc/frontend/sim/lidar_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/sim/path_planner.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"
#include "bioloc/frontend/sim/world_raster.hpp"
#include "bioloc/maps/ray_caster.hpp"
#include "sim/sim_test_support.hpp"

namespace bioloc::sim {
namespace {

World room() {
  World w("room", {{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  w.addThickSegment({0, 0}, {4, 0}, 0.2);
  w.addThickSegment({4, 0}, {4, 3}, 0.2);
  w.addThickSegment({4, 3}, {0, 3}, 0.2);
  w.addThickSegment({0, 3}, {0, 0}, 0.2);
  return w;
}

LidarParams exact() {
  LidarParams p;
  p.range_noise = 0.0;
  p.dropout = 0.0;
  p.quantum = 0.0;
  return p;
}

TEST(LidarModel, BeamLayoutForFullCircleAndPartialFieldOfView) {
  LidarParams p;
  EXPECT_DOUBLE_EQ(lidarAngleMin(p), -std::numbers::pi);
  EXPECT_DOUBLE_EQ(lidarAngleIncrement(p), 2.0 * std::numbers::pi / 360.0);
  p.fov = std::numbers::pi;
  p.beams = 181;
  EXPECT_DOUBLE_EQ(lidarAngleMin(p), -std::numbers::pi / 2);
  EXPECT_NEAR(lidarAngleMin(p) + 180 * lidarAngleIncrement(p), std::numbers::pi / 2, 1e-12);
  SimRandom rng(1);
  const LaserScan scan = simulateScan(room(), p, {2, 1.5, 0}, 3.5, rng);
  EXPECT_EQ(scan.ranges.size(), 181u);
  EXPECT_DOUBLE_EQ(scan.stamp, 3.5);
  EXPECT_DOUBLE_EQ(scan.range_max, p.range_max);
}

TEST(LidarModel, NoiseFreeRangesAreTheExactRayCasts) {
  const World w = room();
  SimRandom rng(2);
  const Pose2D pose{1.2, 0.9, 0.7};
  const LaserScan scan = simulateScan(w, exact(), pose, 0.0, rng);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double expected = w.castRay(pose.x, pose.y, pose.theta + scan.angle(i), 12.0);
    EXPECT_EQ(scan.ranges[i], static_cast<float>(expected)) << "beam " << i;
  }
}

TEST(LidarModel, SensorOffsetMovesAndTurnsTheRays) {
  const World w = room();
  LidarParams offset = exact();
  offset.sensor_offset = {0.3, -0.1, std::numbers::pi / 2};
  SimRandom a(3);
  SimRandom b(3);
  const Pose2D robot{2.0, 1.5, 0.4};
  const LaserScan with_offset = simulateScan(w, offset, robot, 0.0, a);
  const LaserScan at_sensor =
      simulateScan(w, exact(), compose(robot, offset.sensor_offset), 0.0, b);
  EXPECT_DOUBLE_EQ(with_offset.sensor_offset.x, 0.3);
  for (std::size_t i = 0; i < at_sensor.ranges.size(); ++i) {
    EXPECT_FLOAT_EQ(with_offset.ranges[i], at_sensor.ranges[i]);
  }
}

// The simulated LiDAR against an independent ray cast on the rasterised map: within a cell
// diagonal, except where the ray grazes a wall (it then passes within a cell diagonal of a
// wall before its true hit, where the map's cells already block it).
TEST(LidarModel, RangesMatchRayCastsOnTheRasterisedMap) {
  const World maze = makeMazeWorld(1);
  const OccupancyGrid map = rasterizeWorld(maze);
  const double tolerance = map.geometry().resolution * std::sqrt(2.0);
  const PathPlanner planner(maze);
  SimRandom pick(4);
  SimRandom rng(5);
  const LidarParams p = exact();
  std::size_t beams = 0;
  std::size_t grazing = 0;
  for (int n = 0; n < 40; ++n) {
    const Point2 at = planner.randomPoint(pick);
    const Pose2D pose{at.x, at.y, pick.uniform(-std::numbers::pi, std::numbers::pi)};
    const LaserScan scan = simulateScan(maze, p, pose, 0.0, rng);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i, ++beams) {
      const double angle = pose.theta + scan.angle(i);
      const double grid = castRay(map, pose.x, pose.y, angle, p.range_max);
      const double sim = scan.ranges[i];
      ASSERT_LE(grid, sim + 1e-5) << "the map may not be more open than the world";
      if (std::abs(grid - sim) <= tolerance) continue;
      const double hit_x = pose.x + grid * std::cos(angle);
      const double hit_y = pose.y + grid * std::sin(angle);
      ASSERT_LE(maze.clearance(hit_x, hit_y), tolerance + 1e-9)
          << "beam " << i << " from (" << pose.x << ", " << pose.y << "): sim " << sim << " grid "
          << grid;
      ++grazing;
    }
  }
  EXPECT_LT(static_cast<double>(grazing), 0.03 * static_cast<double>(beams));
}

TEST(LidarModel, RangeNoiseIsGaussianWithTheConfiguredSigma) {
  const World w = room();
  LidarParams p = exact();
  p.range_noise = 0.05;
  SimRandom rng(6);
  const Pose2D pose{2.0, 1.5, 0.0};
  std::vector<double> errors;
  for (int n = 0; n < 200; ++n) {
    const LaserScan scan = simulateScan(w, p, pose, 0.0, rng);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      errors.push_back(scan.ranges[i] - w.castRay(pose.x, pose.y, scan.angle(i), 12.0));
    }
  }
  const test::Moments m = test::moments(errors);
  const double var = p.range_noise * p.range_noise;
  EXPECT_NEAR(m.mean, 0.0, test::meanTolerance(var, errors.size()));
  // float storage adds ~1e-7 m of rounding; negligible against the tolerance.
  EXPECT_NEAR(m.variance, var, test::varianceTolerance(var, errors.size()));
}

TEST(LidarModel, DropoutsReadRangeMaxAtTheConfiguredRate) {
  const World w = room();
  LidarParams p = exact();
  p.dropout = 0.2;
  SimRandom rng(7);
  std::size_t dropped = 0;
  std::size_t total = 0;
  for (int n = 0; n < 100; ++n) {
    const LaserScan scan = simulateScan(w, p, {2.0, 1.5, 0.0}, 0.0, rng);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i, ++total) {
      if (!scan.isValid(i)) {
        EXPECT_EQ(scan.ranges[i], static_cast<float>(p.range_max));
        ++dropped;
      }
    }
  }
  const double n = static_cast<double>(total);
  EXPECT_NEAR(static_cast<double>(dropped), 0.2 * n, 5.0 * std::sqrt(n * 0.2 * 0.8));
}

TEST(LidarModel, NoReturnBeyondRangeMaxIsNotAReading) {
  const World w = room();
  LidarParams p = exact();
  p.range_max = 1.7;  // not a float: the written value must still not count as a reading
  SimRandom rng(8);
  const LaserScan scan = simulateScan(w, p, {2.0, 1.5, 0.0}, 0.0, rng);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double truth = w.castRay(2.0, 1.5, scan.angle(i), 100.0);
    if (truth >= 1.7) {
      EXPECT_FALSE(scan.isValid(i)) << "beam " << i << " reads " << scan.ranges[i];
    } else {
      EXPECT_TRUE(scan.isValid(i));
      ++valid;
    }
  }
  EXPECT_GT(valid, 50u);  // the 1.4 m and 1.5 m walls are in range
  EXPECT_LT(valid, 300u);
}

TEST(LidarModel, RangesAreRoundedToTheQuantum) {
  LidarParams p;
  p.dropout = 0.0;
  SimRandom rng(9);
  const LaserScan scan = simulateScan(room(), p, {1.3, 1.1, 0.2}, 0.0, rng);
  for (const float r : scan.ranges) {
    const double mm = static_cast<double>(r) * 1000.0;
    EXPECT_NEAR(mm, std::round(mm), 1e-3);
  }
}

TEST(LidarModel, RejectsImpossibleParameters) {
  auto with = [](auto change) {
    LidarParams p;
    change(p);
    return p;
  };
  EXPECT_NO_THROW(validateLidarParams(LidarParams{}));
  EXPECT_THROW(validateLidarParams(with([](LidarParams& p) { p.beams = 0; })), ConfigError);
  EXPECT_THROW(validateLidarParams(with([](LidarParams& p) { p.fov = 7.0; })), ConfigError);
  EXPECT_THROW(validateLidarParams(with([](LidarParams& p) { p.rate = 0.0; })), ConfigError);
  EXPECT_THROW(validateLidarParams(with([](LidarParams& p) { p.range_max = 0.01; })), ConfigError);
  EXPECT_THROW(validateLidarParams(with([](LidarParams& p) { p.range_noise = -1.0; })),
               ConfigError);
  EXPECT_THROW(validateLidarParams(with([](LidarParams& p) { p.dropout = 1.5; })), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
