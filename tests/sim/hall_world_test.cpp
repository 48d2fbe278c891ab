// The symmetric hall: four rotated copies that a LiDAR cannot tell apart, one cue that can,
// and the cue's sightings in meta.json.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/sim/case_simulator.hpp"
#include "bioloc/frontend/sim/cue_visibility.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"
#include "bioloc/frontend/sim/world_raster.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "sim/sim_test_support.hpp"

namespace bioloc::sim {
namespace {

constexpr double kSide = 14.0;
constexpr int kBeams = 360;

// A quarter turn counter-clockwise about the hall's centre.
Pose2D quarterTurn(const Pose2D& p, int turns) {
  Pose2D q = p;
  for (int k = 0; k < turns; ++k) q = {kSide - q.y, q.x, q.theta + 0.5 * std::numbers::pi};
  return q;
}

double beamAngle(int k) { return -std::numbers::pi + k * 2.0 * std::numbers::pi / kBeams; }

// The cue's only wall and its centre.
std::size_t cueWall(const World& world) {
  for (std::size_t i = 0; i < world.walls().size(); ++i) {
    if (world.isCue(i)) return i;
  }
  ADD_FAILURE() << "the hall has no cue";
  return 0;
}

Point2 centreOf(const std::vector<Point2>& polygon) {
  Point2 c;
  for (const Point2& p : polygon) {
    c.x += p.x / static_cast<double>(polygon.size());
    c.y += p.y / static_cast<double>(polygon.size());
  }
  return c;
}

// Places on a 0.5 m grid where the robot could stand.
std::vector<Pose2D> standingPlaces(const World& world) {
  std::vector<Pose2D> places;
  for (double x = 0.5; x < kSide; x += 0.5) {
    for (double y = 0.5; y < kSide; y += 0.5) {
      if (world.isFree(x, y) && world.clearance(x, y) > 0.25) places.push_back({x, y, 0.3});
    }
  }
  return places;
}

TEST(HallWorld, IsAFourteenMetreSquareWithOneCue) {
  const World hall = makeHallWorld(1);
  EXPECT_EQ(hall.name(), "hall");
  const Box2 b = hall.bounds();
  EXPECT_DOUBLE_EQ(b.x0, -0.05);
  EXPECT_DOUBLE_EQ(b.y0, -0.05);
  EXPECT_DOUBLE_EQ(b.x1, 14.05);
  EXPECT_DOUBLE_EQ(b.y1, 14.05);
  EXPECT_TRUE(hall.hasCue());
  std::size_t cues = 0;
  for (std::size_t i = 0; i < hall.walls().size(); ++i) cues += hall.isCue(i) ? 1 : 0;
  EXPECT_EQ(cues, 1u);
  // Four copies of 7 boxes (side wall, two room walls with a door between, desk, stub wall,
  // pillar) and the cue.
  EXPECT_EQ(hall.walls().size(), 4u * 7u + 1u);
  EXPECT_FALSE(makeMazeWorld(1).hasCue());
  EXPECT_FALSE(makeOfficeWorld(1).hasCue());
}

// Every wall but the cue turns into a wall of the hall under a quarter turn; every corner
// lies exactly on a multiple of 0.05 m (k / 20, bit for bit), so the copies are bit-identical.
// The cue turns into free space.
TEST(HallWorld, WallsOtherThanTheCueComeInFourRotatedCopies) {
  constexpr long kSideUnits = 280;
  for (const std::uint64_t seed : {1u, 2u, 7u}) {
    const World hall = makeHallWorld(seed);
    std::set<std::array<long, 4>> boxes;
    for (std::size_t i = 0; i < hall.walls().size(); ++i) {
      if (hall.isCue(i)) continue;
      const std::vector<Point2>& w = hall.walls()[i];
      ASSERT_EQ(w.size(), 4u);
      std::array<long, 4> b{std::lround(w[0].x * 20), std::lround(w[0].y * 20),
                            std::lround(w[0].x * 20), std::lround(w[0].y * 20)};
      for (const Point2& p : w) {
        const long ux = std::lround(p.x * 20);
        const long uy = std::lround(p.y * 20);
        ASSERT_EQ(p.x, static_cast<double>(ux) / 20.0) << "seed " << seed;
        ASSERT_EQ(p.y, static_cast<double>(uy) / 20.0) << "seed " << seed;
        b = {std::min(b[0], ux), std::min(b[1], uy), std::max(b[2], ux), std::max(b[3], uy)};
      }
      boxes.insert(b);
    }
    for (const auto& b : boxes) {
      const std::array<long, 4> turned{kSideUnits - b[3], b[0], kSideUnits - b[1], b[2]};
      EXPECT_EQ(boxes.count(turned), 1u) << "seed " << seed;
    }
    const Point2 cue = centreOf(hall.walls()[cueWall(hall)]);
    const Pose2D turned_cue = quarterTurn({cue.x, cue.y, 0.0}, 1);
    EXPECT_TRUE(hall.isFree(turned_cue.x, turned_cue.y)) << "seed " << seed;
  }
}

// From corresponding places of the four quarters every beam reads the same, except the
// beams that meet the cue in one of them (follows the maze's twin-room test).
TEST(HallWorld, RotatedPosesReadTheSameExceptOnTheCue) {
  for (const std::uint64_t seed : {1u, 4u}) {
    const World hall = makeHallWorld(seed);
    std::size_t same = 0;
    std::size_t on_cue = 0;
    std::size_t cue_beams_differ = 0;
    for (const Pose2D& place : standingPlaces(hall)) {
      for (int k = 0; k < kBeams; k += 3) {
        const RayHit a = hall.castRayHit(place.x, place.y, place.theta + beamAngle(k), 12.0);
        for (int turn = 1; turn < 4; ++turn) {
          const Pose2D q = quarterTurn(place, turn);
          const RayHit b = hall.castRayHit(q.x, q.y, q.theta + beamAngle(k), 12.0);
          const bool cue = (a.wall && hall.isCue(*a.wall)) || (b.wall && hall.isCue(*b.wall));
          if (cue) {
            ++on_cue;
            cue_beams_differ += std::abs(a.range - b.range) > 1e-6 ? 1 : 0;
          } else {
            ASSERT_NEAR(a.range, b.range, 1e-9) << "seed " << seed << " at " << place.x << ", "
                                                << place.y << " turn " << turn << " beam " << k;
            ++same;
          }
        }
      }
    }
    EXPECT_GT(same, 100000u) << "seed " << seed;
    // The cue breaks the symmetry: beams that meet it read otherwise in the other quarters.
    EXPECT_GT(on_cue, 100u) << "seed " << seed;
    EXPECT_EQ(cue_beams_differ, on_cue) << "seed " << seed;
  }
}

// The cue is seen from part of the hall only: from its own room and through its door.
TEST(HallWorld, TheCueIsSeenFromPartOfTheHallOnly) {
  const World hall = makeHallWorld(1);
  const std::vector<Pose2D> places = standingPlaces(hall);
  LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = 2.0 * std::numbers::pi / kBeams;
  scan.range_max = 12.0;
  scan.ranges.assign(kBeams, 0.0F);
  std::size_t seeing = 0;
  for (const Pose2D& place : places) seeing += cueBeams(hall, scan, place) > 0 ? 1 : 0;
  EXPECT_GT(seeing, places.size() / 20);
  EXPECT_LT(seeing, places.size() / 3);
  EXPECT_EQ(cueBeams(makeMazeWorld(1), scan, {3.8, 9.8, 0.0}), 0u);
}

TEST(HallWorld, SeedsMoveTheDetailsAndTheCue) {
  std::set<std::array<long, 2>> cue_places;
  std::set<std::size_t> rooms;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const World hall = makeHallWorld(seed);
    const Point2 c = centreOf(hall.walls()[cueWall(hall)]);
    cue_places.insert({std::lround(c.x * 20), std::lround(c.y * 20)});
    rooms.insert(static_cast<std::size_t>(c.x > 7.0) * 2 + static_cast<std::size_t>(c.y > 7.0));
    const World again = makeHallWorld(seed);
    ASSERT_EQ(again.walls().size(), hall.walls().size());
    for (std::size_t i = 0; i < hall.walls().size(); ++i) {
      for (std::size_t k = 0; k < hall.walls()[i].size(); ++k) {
        EXPECT_EQ(hall.walls()[i][k].x, again.walls()[i][k].x);
        EXPECT_EQ(hall.walls()[i][k].y, again.walls()[i][k].y);
      }
    }
  }
  EXPECT_GE(cue_places.size(), 15u);
  EXPECT_EQ(rooms.size(), 4u);
}

// Every cell of the map against the geometry (faces on 0.05 m borders: a cell is Occupied
// iff its centre is inside a wall), and the map is symmetric but for the cue's cells.
TEST(HallWorld, MapAgreesWithTheGeometryAndIsSymmetricButForTheCue) {
  const World hall = makeHallWorld(3);
  const OccupancyGrid map = rasterizeWorld(hall);
  const GridGeometry& g = map.geometry();
  ASSERT_EQ(g.width, g.height);
  const std::vector<Point2>& cue = hall.walls()[cueWall(hall)];
  std::size_t asymmetric = 0;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.cellCenterX(ix);
      const double y = g.cellCenterY(iy);
      const Occupancy expected = hall.isInsideWall(x, y) ? Occupancy::Occupied
                                 : hall.isInterior(x, y) ? Occupancy::Free
                                                         : Occupancy::Unknown;
      ASSERT_EQ(map.at(ix, iy), expected) << ix << ", " << iy;
      // (x, y) -> (14 - y, x) takes cell (ix, iy) to (width - 1 - iy, ix).
      const Occupancy turned = map.at(g.width - 1 - iy, ix);
      if (turned != map.at(ix, iy)) {
        ++asymmetric;
        const Point2 turned_centre{kSide - y, x};
        EXPECT_TRUE(pointInConvexPolygon({x, y}, cue) || pointInConvexPolygon(turned_centre, cue))
            << ix << ", " << iy;
      }
    }
  }
  EXPECT_EQ(asymmetric, 2u * 8u * 8u);  // the cue's 8 × 8 cells, and the cells turning onto it
}

// A hand-checked scan: 1 m in front of the cue's face, 1° beams. The 0.4 m face spans
// ±atan(0.2) = ±11.3°, so the beams at -11°..11° meet it: 23 beams.
TEST(CueBeams, CountsTheBeamsThatMeetTheCueFirst) {
  World room("room", {{0, 0}, {6, 0}, {6, 6}, {0, 6}});
  room.addBox({-0.05, -0.05, 6.05, 0.05});
  room.addBox({-0.05, 5.95, 6.05, 6.05});
  room.addBox({-0.05, -0.05, 0.05, 6.05});
  room.addBox({5.95, -0.05, 6.05, 6.05});
  room.addCue({{2.8, 0.05}, {3.2, 0.05}, {3.2, 0.45}, {2.8, 0.45}});
  LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = std::numbers::pi / 180.0;
  scan.range_max = 12.0;
  scan.ranges.assign(360, 0.0F);
  const Pose2D facing_cue{3.0, 1.45, -0.5 * std::numbers::pi};
  EXPECT_EQ(cueBeams(room, scan, facing_cue), 23u);
  // A range_max short of the cue sees nothing; so does a scan from behind a wall.
  scan.range_max = 0.9;
  EXPECT_EQ(cueBeams(room, scan, facing_cue), 0u);
  scan.range_max = 12.0;
  room.addBox({2.0, 0.9, 4.0, 1.0});
  EXPECT_EQ(cueBeams(room, scan, facing_cue), 0u);
  // The sensor offset counts: mounted 0.5 m behind the robot, the sensor sees the face at
  // 1.5 m, where it spans ±atan(0.2 / 1.5) = ±7.6°: 15 beams (a world without the blocking
  // wall).
  World open("open", {{0, 0}, {6, 0}, {6, 6}, {0, 6}});
  open.addCue({{2.8, 0.05}, {3.2, 0.05}, {3.2, 0.45}, {2.8, 0.45}});
  scan.sensor_offset = {-0.5, 0.0, 0.0};
  EXPECT_EQ(cueBeams(open, scan, facing_cue), 15u);
}

TEST(StampIntervals, MergesRunsOfMarkedScans) {
  StampIntervals s;
  const bool marks[] = {false, true, true, false, true, false, false, true, true, true};
  for (int i = 0; i < 10; ++i) s.add(0.1 * i, marks[i]);
  ASSERT_EQ(s.intervals().size(), 3u);
  EXPECT_DOUBLE_EQ(s.intervals()[0][0], 0.1);
  EXPECT_DOUBLE_EQ(s.intervals()[0][1], 0.2);
  EXPECT_DOUBLE_EQ(s.intervals()[1][0], 0.4);
  EXPECT_DOUBLE_EQ(s.intervals()[1][1], 0.4);
  EXPECT_DOUBLE_EQ(s.intervals()[2][0], 0.7);
  EXPECT_DOUBLE_EQ(s.intervals()[2][1], 0.9);
  EXPECT_TRUE(StampIntervals{}.intervals().empty());
}

// The hall of the bundled cases, whose route reaches the cue's room after 42.6 s.
SimConfig hallConfig(double duration) {
  SimConfig c;
  c.world = "hall";
  c.seed = 18;
  c.duration = duration;
  c.lidar.beams = 90;
  return c;
}

// meta.json's cue_visible against the cue sightings recomputed from the written true poses.
// Those are rounded to 1 µm, so a beam that grazes the cue's corner may flip: scans where the
// count is one beam either way are not judged.
TEST(HallCase, CueVisibleListsTheScansThatSeeTheCue) {
  test::TempDir dir;
  const SimConfig c = hallConfig(60.0);
  simulateCase(c, dir.path());
  const CaseDirectory out{dir.path()};
  const CaseMeta meta = readCaseMeta(out.meta());
  ASSERT_TRUE(meta.extra.contains("cue_visible"));
  const auto intervals = meta.extra["cue_visible"].get<std::vector<std::array<double, 2>>>();
  ASSERT_FALSE(intervals.empty()) << "pick a run that passes the cue";
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    EXPECT_LE(intervals[i][0], intervals[i][1]);
    if (i > 0) {
      EXPECT_GT(intervals[i][0], intervals[i - 1][1] + 0.05);
    }
  }
  auto listed = [&intervals](double t) {
    for (const auto& iv : intervals) {
      if (t >= iv[0] - 1e-9 && t <= iv[1] + 1e-9) return true;
    }
    return false;
  };
  const World hall = makeWorld("hall", c.seed);
  LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = 2.0 * std::numbers::pi / c.lidar.beams;
  scan.range_max = c.lidar.range_max;
  scan.ranges.assign(static_cast<std::size_t>(c.lidar.beams), 0.0F);
  std::size_t judged = 0;
  std::size_t seen = 0;
  for (const StampedPose& p : readTum(out.groundTruth())) {
    const std::size_t beams = cueBeams(hall, scan, p.pose);
    if (beams == 1) continue;
    ++judged;
    seen += beams > 1 ? 1 : 0;
    EXPECT_EQ(listed(p.stamp), beams > 1) << "scan at " << p.stamp << " s";
  }
  EXPECT_GT(judged, 500u);  // of 601 scans
  EXPECT_GT(seen, 100u);
}

TEST(HallCase, SameSeedGivesByteIdenticalFilesAndOtherWorldsHaveNoCueKey) {
  test::TempDir a("_a");
  test::TempDir b("_b");
  test::TempDir maze("_maze");
  const SimConfig c = hallConfig(20.0);
  simulateCase(c, a.path());
  simulateCase(c, b.path());
  for (const char* name : {"map.yaml", "map.pgm", "run.log", "groundtruth.tum", "meta.json"}) {
    const std::string bytes = test::readBytes(a.path() / name);
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(bytes, test::readBytes(b.path() / name)) << name;
  }
  EXPECT_TRUE(readCaseMeta(CaseDirectory{a.path()}.meta()).extra.contains("cue_visible"));
  SimConfig m = c;
  m.world = "maze";
  simulateCase(m, maze.path());
  EXPECT_FALSE(readCaseMeta(CaseDirectory{maze.path()}.meta()).extra.contains("cue_visible"));
}

}  // namespace
}  // namespace bioloc::sim
