// CornerExtractor on simulated scans (exact ray casting, 1 cm range noise, 1 % dropouts):
// corners at the true corners of a room with an inner box, none on straight walls, the same
// corners from nearby poses and for other beam counts, and repeatability in the sim maze.

#include "bioloc/frontend/landmarks/corner_extractor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "bioloc/frontend/sim/lidar_model.hpp"
#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/world.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc {
namespace {

using sim::Point2;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr float kTolerance = 0.05f;  // metres: the brief's repeatability requirement

// A true corner, the directions of its two walls away from it, and their lengths.
struct TrueCorner {
  Point2 at;
  Point2 arm1;
  Point2 arm2;
  double length1;
  double length2;
};

// An 8 m × 6 m room (inner faces at x = 0, 8 and y = 0, 6) with a 1.4 m × 1.2 m box inside.
struct BoxRoom {
  sim::World world{"box-room", {{0, 0}, {8, 0}, {8, 6}, {0, 6}}};
  std::vector<TrueCorner> corners;

  BoxRoom() {
    world.addBox({-0.2, -0.2, 8.2, 0});
    world.addBox({-0.2, 6, 8.2, 6.2});
    world.addBox({-0.2, -0.2, 0, 6.2});
    world.addBox({8, -0.2, 8.2, 6.2});
    world.addBox({3.5, 4, 4.9, 5.2});
    corners = {{{0, 0}, {1, 0}, {0, 1}, 8, 6},           {{8, 0}, {-1, 0}, {0, 1}, 8, 6},
               {{8, 6}, {-1, 0}, {0, -1}, 8, 6},         {{0, 6}, {1, 0}, {0, -1}, 8, 6},
               {{3.5, 4}, {1, 0}, {0, 1}, 1.4, 1.2},     {{4.9, 4}, {-1, 0}, {0, 1}, 1.4, 1.2},
               {{4.9, 5.2}, {-1, 0}, {0, -1}, 1.4, 1.2}, {{3.5, 5.2}, {1, 0}, {0, -1}, 1.4, 1.2}};
  }
};

// Whether the sensor sees the wall point p (its ray is not stopped short of it).
bool sees(const sim::World& world, const Pose2D& sensor, const Point2& p) {
  const double dx = p.x - sensor.x;
  const double dy = p.y - sensor.y;
  const double distance = std::hypot(dx, dy);
  return world.castRay(sensor.x, sensor.y, std::atan2(dy, dx), distance + 1.0) > distance - 0.02;
}

// The angle between the sensor's ray to p and a wall through p along `direction`.
double incidence(const Pose2D& sensor, const Point2& p, const Point2& direction) {
  const double rx = p.x - sensor.x;
  const double ry = p.y - sensor.y;
  return std::asin(std::abs(rx * direction.y - ry * direction.x) / std::hypot(rx, ry));
}

// Whether the sensor sees the corner's vertex and both its walls for `arm` metres (or their
// whole length if shorter).
bool seesCorner(const sim::World& world, const Pose2D& sensor, const TrueCorner& c, double arm) {
  if (!sees(world, sensor, c.at)) return false;
  const auto seesArm = [&](const Point2& direction, double length) {
    for (double t = 0.05; t <= std::min(arm, length) - 0.05 + 1e-9; t += 0.05) {
      if (!sees(world, sensor, {c.at.x + t * direction.x, c.at.y + t * direction.y})) return false;
    }
    return true;
  };
  return seesArm(c.arm1, c.length1) && seesArm(c.arm2, c.length2);
}

// The corners an extractor must find: vertex and both walls in view for 1.2 m (room for 5
// samples per side at up to 0.24 m), neither wall seen at a grazing angle under 20°, where
// the samples spread too far apart to count as one surface.
std::vector<Eigen::Vector2f> mustFind(const BoxRoom& room, const Pose2D& sensor) {
  std::vector<Eigen::Vector2f> out;
  for (const TrueCorner& c : room.corners) {
    if (seesCorner(room.world, sensor, c, 1.2) && incidence(sensor, c.at, c.arm1) > 20 * kDeg &&
        incidence(sensor, c.at, c.arm2) > 20 * kDeg) {
      out.emplace_back(static_cast<float>(c.at.x), static_cast<float>(c.at.y));
    }
  }
  return out;
}

// The corners an extractor may find: vertex and both walls in view for 0.3 m. A silhouette
// corner, showing one wall only, is not one.
std::vector<Eigen::Vector2f> mayFind(const BoxRoom& room, const Pose2D& sensor) {
  std::vector<Eigen::Vector2f> out;
  for (const TrueCorner& c : room.corners) {
    if (seesCorner(room.world, sensor, c, 0.3)) {
      out.emplace_back(static_cast<float>(c.at.x), static_cast<float>(c.at.y));
    }
  }
  return out;
}

sim::LidarParams lidar(int beams, const Pose2D& offset = {}) {
  sim::LidarParams params;
  params.beams = beams;
  params.sensor_offset = offset;
  return params;
}

// The extracted corners of a scan from robot_pose, in the world frame.
std::vector<Eigen::Vector2f> worldCorners(const sim::World& world, const sim::LidarParams& lidar,
                                          const Pose2D& robot_pose, std::uint64_t seed,
                                          bool occluding_edges = false) {
  sim::SimRandom rng(seed);
  const LaserScan scan = sim::simulateScan(world, lidar, robot_pose, 0.0, rng);
  // Curvature corners only: occluding edges sit up to a beam spacing from the true wall end
  // (OccludingEdgesMarkWallEnds checks them).
  const Landmark landmark =
      CornerExtractor(ViewCellParams{.occluding_edges = occluding_edges}).extract(scan);
  std::vector<Eigen::Vector2f> out;
  for (const Eigen::Vector2f& c : landmark.corners) {
    const Pose2D w = compose(robot_pose, {c.x(), c.y(), 0.0});
    out.emplace_back(static_cast<float>(w.x), static_cast<float>(w.y));
  }
  return out;
}

float nearestDistance(const Eigen::Vector2f& p, const std::vector<Eigen::Vector2f>& set) {
  float best = INFINITY;
  for (const Eigen::Vector2f& q : set) best = std::min(best, (p - q).norm());
  return best;
}

// Every corner fully in view found within 5 cm, every extracted corner within 5 cm of a
// corner in view.
void expectTrueCorners(const BoxRoom& room, const sim::LidarParams& lidar, const Pose2D& pose,
                       std::uint64_t seed) {
  const Pose2D sensor = compose(pose, lidar.sensor_offset);
  const std::vector<Eigen::Vector2f> must = mustFind(room, sensor);
  const std::vector<Eigen::Vector2f> may = mayFind(room, sensor);
  const std::vector<Eigen::Vector2f> found = worldCorners(room.world, lidar, pose, seed);
  ASSERT_GE(must.size(), 2u) << "the test pose should see most corners";
  for (const Eigen::Vector2f& t : must) {
    EXPECT_LT(nearestDistance(t, found), kTolerance) << "missed the corner at " << t.transpose();
  }
  for (const Eigen::Vector2f& f : found) {
    EXPECT_LT(nearestDistance(f, may), kTolerance)
        << "a corner off the true ones at " << f.transpose();
  }
}

// Corners of `a` near a corner that both views see fully must be in `b`, and vice versa.
void expectSameFullyVisibleCorners(const std::vector<Eigen::Vector2f>& a,
                                   const std::vector<Eigen::Vector2f>& b,
                                   const std::vector<Eigen::Vector2f>& seen_by_both) {
  ASSERT_FALSE(seen_by_both.empty());
  for (const Eigen::Vector2f& t : seen_by_both) {
    EXPECT_LT(nearestDistance(t, a), kTolerance) << t.transpose();
    EXPECT_LT(nearestDistance(t, b), kTolerance) << t.transpose();
  }
  for (const Eigen::Vector2f& c : a) {
    if (nearestDistance(c, seen_by_both) < kTolerance) {
      EXPECT_LT(nearestDistance(c, b), kTolerance) << c.transpose();
    }
  }
}

std::vector<Eigen::Vector2f> intersection(const std::vector<Eigen::Vector2f>& a,
                                          const std::vector<Eigen::Vector2f>& b) {
  std::vector<Eigen::Vector2f> out;
  for (const Eigen::Vector2f& c : a) {
    if (nearestDistance(c, b) < 1e-6f) out.push_back(c);
  }
  return out;
}

TEST(CornerExtractorSim, FindsTheTrueCornersAndNoneOnStraightWalls) {
  const BoxRoom room;
  expectTrueCorners(room, lidar(360), {2.0, 2.0, 0.3}, 1);
  expectTrueCorners(room, lidar(360), {2.3, 2.0, 0.3 + 10 * kDeg}, 2);
  expectTrueCorners(room, lidar(360), {6.5, 1.5, -2.0}, 3);
  expectTrueCorners(room, lidar(360), {4.0, 2.0, 1.0}, 5);
  expectTrueCorners(room, lidar(720), {2.0, 2.0, 0.3}, 6);
}

TEST(CornerExtractorSim, AppliesTheSensorOffset) {
  const BoxRoom room;
  expectTrueCorners(room, lidar(360, {0.25, -0.1, 0.4}), {2.0, 2.0, 0.3}, 4);
}

TEST(CornerExtractorSim, SameCornersInTheWorldFromPosesNearby) {
  const BoxRoom room;
  for (const Pose2D& a : {Pose2D{2.0, 2.0, 0.3}, Pose2D{6.5, 1.5, -2.0}, Pose2D{4.0, 2.0, 1.0}}) {
    for (const Pose2D& step : {Pose2D{0.3, 0.0, 10 * kDeg}, Pose2D{0.0, -0.3, -10 * kDeg}}) {
      const Pose2D b = compose(a, step);
      const auto both = intersection(mustFind(room, a), mustFind(room, b));
      expectSameFullyVisibleCorners(worldCorners(room.world, lidar(360), a, 11),
                                    worldCorners(room.world, lidar(360), b, 12), both);
    }
  }
}

TEST(CornerExtractorSim, SameCornersFor360And720Beams) {
  const BoxRoom room;
  for (const Pose2D& pose : {Pose2D{2.0, 2.0, 0.3}, Pose2D{6.5, 1.5, -2.0}}) {
    expectSameFullyVisibleCorners(worldCorners(room.world, lidar(360), pose, 21),
                                  worldCorners(room.world, lidar(720), pose, 22),
                                  mustFind(room, pose));
  }
}

TEST(CornerExtractorSim, PointOrderDoesNotMatterAndRunsRepeatBitForBit) {
  // VoxelGrid reorders the points and the bearing sort restores the scan order, so shuffled
  // input gives the same corners (up to float rounding of the voxel centroids' sums).
  const BoxRoom room;
  sim::SimRandom rng(31);
  const LaserScan scan = sim::simulateScan(room.world, lidar(360), {2.0, 2.0, 0.3}, 0.0, rng);
  const CornerExtractor extractor{ViewCellParams{}};
  std::vector<Eigen::Vector2f> points = scanPointsInRobotFrame(scan);
  const auto ordered = extractor.cornersOf(points, Eigen::Vector2f::Zero(), true);
  std::mt19937 shuffle_rng(5);
  std::shuffle(points.begin(), points.end(), shuffle_rng);
  const auto shuffled = extractor.cornersOf(points, Eigen::Vector2f::Zero(), true);
  ASSERT_FALSE(ordered.empty());
  ASSERT_EQ(ordered.size(), shuffled.size());
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    EXPECT_LT((ordered[i].position - shuffled[i].position).norm(), 1e-4f) << i;
  }
  const Landmark first = extractor.extract(scan);
  const Landmark again = extractor.extract(scan);
  ASSERT_EQ(first.corners.size(), again.corners.size());
  for (std::size_t i = 0; i < first.corners.size(); ++i) {
    EXPECT_EQ(first.corners[i], again.corners[i]);
  }
}

TEST(CornerExtractorSim, EmptyAndAllInvalidScansGiveNoCorners) {
  const CornerExtractor extractor{ViewCellParams{}};
  LaserScan scan;
  EXPECT_TRUE(extractor.extract(scan).corners.empty());
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = std::numbers::pi / 180;
  scan.range_max = 10.0;
  scan.ranges.assign(360, NAN);
  for (std::size_t i = 0; i < 360; i += 3) scan.ranges[i] = 10.0f;  // "no return"
  for (std::size_t i = 1; i < 360; i += 3) scan.ranges[i] = INFINITY;
  EXPECT_TRUE(extractor.extract(scan).corners.empty());
}

TEST(CornerExtractorSim, OccludingEdgesMarkWallEnds) {
  // From (2, 2) the inner box hides part of the far wall: its silhouette corners are wall
  // ends seen as range jumps. Each added landmark lies on a true corner of the room or the
  // box, within two beam spacings at its range (the silhouette is sampled, not found
  // between samples, and a face seen obliquely spreads its samples) plus noise.
  const BoxRoom room;
  for (const Pose2D& pose :
       {Pose2D{2.0, 2.0, 0.3}, Pose2D{6.5, 1.5, -2.0}, Pose2D{4.0, 2.0, 1.0}}) {
    const auto corners = worldCorners(room.world, lidar(360), pose, 7);
    const auto with_edges = worldCorners(room.world, lidar(360), pose, 7, true);
    std::vector<Eigen::Vector2f> all;
    for (const TrueCorner& c : room.corners) {
      all.emplace_back(static_cast<float>(c.at.x), static_cast<float>(c.at.y));
    }
    EXPECT_GT(with_edges.size(), corners.size()) << "no edge seen from " << pose.x << " " << pose.y;
    for (const Eigen::Vector2f& f : with_edges) {
      const double range = std::hypot(f.x() - pose.x, f.y() - pose.y);
      const double spacing = range * 2.0 * std::numbers::pi / 360.0;
      EXPECT_LT(nearestDistance(f, all), 2.0 * spacing + 0.03)
          << "an edge off the walls' ends at " << f.transpose();
    }
  }
}

TEST(CornerExtractorSim, RepeatableBetweenNearbyPosesInTheMaze) {
  // Random pose pairs 0.3 m / 10° apart in the maze: the share of the first scan's corners
  // that the second scan reproduces within 5 cm (a corner can also leave the view).
  const sim::World maze = sim::makeMazeWorld(7);
  sim::SimRandom rng(99);
  const sim::Box2 bounds = maze.bounds();
  std::size_t pairs = 0;
  std::size_t corners = 0;
  std::size_t reproduced = 0;
  std::size_t total_b = 0;
  while (pairs < 40) {
    const Pose2D a{rng.uniform(bounds.x0, bounds.x1), rng.uniform(bounds.y0, bounds.y1),
                   rng.uniform(-std::numbers::pi, std::numbers::pi)};
    const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const double turn = rng.bernoulli(0.5) ? 10 * kDeg : -10 * kDeg;
    const Pose2D b{a.x + 0.3 * std::cos(heading), a.y + 0.3 * std::sin(heading),
                   normalizeAngle(a.theta + turn)};
    if (!maze.isFree(a.x, a.y) || !maze.isFree(b.x, b.y) || maze.clearance(a.x, a.y) < 0.3 ||
        maze.clearance(b.x, b.y) < 0.3) {
      continue;
    }
    const auto from_a = worldCorners(maze, lidar(360), a, 100 + pairs);
    const auto from_b = worldCorners(maze, lidar(360), b, 200 + pairs);
    for (const Eigen::Vector2f& c : from_a) {
      reproduced += nearestDistance(c, from_b) < kTolerance ? 1 : 0;
    }
    corners += from_a.size();
    total_b += from_b.size();
    ++pairs;
  }
  const double share = static_cast<double>(reproduced) / static_cast<double>(corners);
  std::printf("maze: %zu pairs, %.1f corners per scan, %.1f %% reproduced within 5 cm\n", pairs,
              static_cast<double>(corners + total_b) / (2.0 * static_cast<double>(pairs)),
              100.0 * share);
  EXPECT_GT(corners, 2 * pairs);
  EXPECT_GT(share, 0.7);
}

}  // namespace
}  // namespace bioloc
