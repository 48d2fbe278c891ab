#include "bioloc/maps/log_odds_mapper.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/ray_caster.hpp"

namespace bioloc {
namespace {

// A square room 6 m wide with walls one cell thick, and an occupied pillar in it.
OccupancyGrid world() {
  GridGeometry g;
  g.resolution = 0.05;
  g.width = 120;
  g.height = 120;
  OccupancyGrid map(g, Occupancy::Free);
  for (int i = 0; i < 120; ++i) {
    map.set(i, 0, Occupancy::Occupied);
    map.set(i, 119, Occupancy::Occupied);
    map.set(0, i, Occupancy::Occupied);
    map.set(119, i, Occupancy::Occupied);
  }
  for (int iy = 70; iy < 80; ++iy) {
    for (int ix = 70; ix < 80; ++ix) map.set(ix, iy, Occupancy::Occupied);
  }
  return map;
}

PosedScan scanFrom(const OccupancyGrid& w, const Pose2D& pose, std::size_t beams) {
  PosedScan s;
  s.robot_pose = pose;
  s.scan.angle_min = -M_PI;
  s.scan.angle_increment = 2 * M_PI / static_cast<double>(beams);
  s.scan.range_max = 20.0;
  for (std::size_t i = 0; i < beams; ++i) {
    s.scan.ranges.push_back(
        static_cast<float>(castRay(w, pose.x, pose.y, pose.theta + s.scan.angle(i), 20.0)));
  }
  return s;
}

TEST(LogOddsMapper, RebuildsTheWallsSeenFromKnownPoses) {
  const OccupancyGrid w = world();
  std::vector<PosedScan> scans;
  // All poses lie to the lower left of the pillar, so the corner behind it stays hidden.
  for (const Pose2D& p : {Pose2D{1.5, 1.5, 0.0}, Pose2D{1.0, 2.0, 1.0}, Pose2D{2.0, 1.0, -2.0},
                          Pose2D{2.0, 2.5, 0.3}}) {
    scans.push_back(scanFrom(w, p, 1440));
  }
  const OccupancyGrid map = buildOccupancyMap(scans, LogOddsMapperParams{});
  const GridGeometry& g = map.geometry();
  EXPECT_DOUBLE_EQ(g.resolution, 0.05);
  // Cell centres of the world, looked up in the map built (which has its own origin).
  const auto mapped = [&](int ix, int iy) {
    return map.atWorld(w.geometry().cellCenterX(ix), w.geometry().cellCenterY(iy));
  };
  int wall_hits = 0, wall_cells = 0;
  for (int i = 10; i < 110; ++i) {
    wall_cells += 2;
    wall_hits += mapped(i, 0) == Occupancy::Occupied ? 1 : 0;
    wall_hits += mapped(0, i) == Occupancy::Occupied ? 1 : 0;
  }
  EXPECT_GE(wall_hits, wall_cells * 95 / 100);
  EXPECT_EQ(mapped(70, 70), Occupancy::Occupied);  // the pillar's corner facing the poses
  EXPECT_EQ(mapped(40, 40), Occupancy::Free);
  EXPECT_EQ(mapped(30, 60), Occupancy::Free);
  // Behind the pillar, seen by no beam.
  EXPECT_EQ(mapped(92, 92), Occupancy::Unknown);
  // Nothing is marked occupied where the world is free.
  std::size_t false_walls = 0;
  for (int iy = 2; iy < 118; ++iy) {
    for (int ix = 2; ix < 118; ++ix) {
      const bool near_pillar = ix >= 69 && ix <= 80 && iy >= 69 && iy <= 80;
      if (!near_pillar && mapped(ix, iy) == Occupancy::Occupied) ++false_walls;
    }
  }
  EXPECT_EQ(false_walls, 0u);
}

TEST(LogOddsMapper, IgnoresInvalidAndOverlongBeams) {
  const OccupancyGrid w = world();
  PosedScan s = scanFrom(w, {3.0, 1.0, 0.0}, 360);
  for (std::size_t i = 0; i < s.scan.ranges.size(); i += 2) s.scan.ranges[i] = NAN;
  LogOddsMapperParams params;
  params.max_range = 2.5;
  const OccupancyGrid map = buildOccupancyMap({s}, params);
  // Only the bottom wall (1 m away) is within range; the far walls are never marked.
  EXPECT_EQ(map.atWorld(3.0, 0.02), Occupancy::Occupied);
  EXPECT_NE(map.atWorld(5.98, 1.0), Occupancy::Occupied);
  EXPECT_LT(map.geometry().sizeX(), 2 * 2.5 + 2 * params.margin + 0.2);
}

TEST(LogOddsMapper, RejectsBadParametersAndEmptyInput) {
  const OccupancyGrid w = world();
  const std::vector<PosedScan> scans{scanFrom(w, {3.0, 3.0, 0.0}, 90)};
  LogOddsMapperParams bad;
  bad.resolution = 0.0;
  EXPECT_THROW(buildOccupancyMap(scans, bad), ConfigError);
  bad = {};
  bad.hit_log_odds = -1.0;
  EXPECT_THROW(buildOccupancyMap(scans, bad), ConfigError);
  PosedScan empty = scans[0];
  for (float& r : empty.scan.ranges) r = NAN;
  EXPECT_THROW(buildOccupancyMap({empty}, {}), InputError);
}

}  // namespace
}  // namespace bioloc
