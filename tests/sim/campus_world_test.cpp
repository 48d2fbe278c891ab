// The campus world (world_builders.hpp): its free area, its layout and a robot's path in it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/sim/case_simulator.hpp"
#include "bioloc/frontend/sim/path_planner.hpp"
#include "bioloc/frontend/sim/trajectory_generator.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"
#include "bioloc/frontend/sim/world_raster.hpp"
#include "sim/sim_test_support.hpp"
#include "sim/world_comparison.hpp"

namespace bioloc::sim {
namespace {

using test::sameWalls;

namespace fs = std::filesystem;

double freeArea(const OccupancyGrid& map) {
  std::size_t free = 0;
  for (int iy = 0; iy < map.geometry().height; ++iy) {
    for (int ix = 0; ix < map.geometry().width; ++ix)
      free += map.at(ix, iy) == Occupancy::Free ? 1 : 0;
  }
  const double res = map.geometry().resolution;
  return static_cast<double>(free) * res * res;
}

class CampusArea : public ::testing::TestWithParam<std::pair<double, std::uint64_t>> {};

// The map's free cells add up to the asked area: the field above the square takes the rest
// to the nearest 0.1 m strip, so the error is at most half a strip of the campus's width.
TEST_P(CampusArea, MapHasTheRequestedFreeArea) {
  const auto [area, seed] = GetParam();
  const World campus = makeCampusWorld(seed, area);
  EXPECT_EQ(campus.name(), "campus");
  const OccupancyGrid map = rasterizeWorld(campus, {0.1, 0.5});
  const Box2 b = campus.bounds();
  EXPECT_NEAR(freeArea(map), area, 0.05 * (b.x1 - b.x0) + 1e-6);
  EXPECT_NEAR(freeArea(map), area, 0.01 * area);
  // Obstacles take a real share of the square: it is not an empty field.
  const double inside = (b.x1 - b.x0 - 0.2) * (b.y1 - b.y0 - 0.2);
  EXPECT_GT(1.0 - area / inside, 0.08) << "covered share of the fenced area";
}

INSTANTIATE_TEST_SUITE_P(TenToTheTwoToTenToTheFive, CampusArea,
                         ::testing::Values(std::pair{1e2, 1u}, std::pair{1e2, 7u},
                                           std::pair{316.0, 2u}, std::pair{1e3, 1u},
                                           std::pair{1e3, 9u}, std::pair{3162.0, 3u},
                                           std::pair{1e4, 1u}, std::pair{2e4, 1u},
                                           std::pair{31623.0, 4u}, std::pair{1e5, 1u}));

TEST(CampusWorld, SameSeedSameLayoutOtherSeedsOtherLayouts) {
  EXPECT_TRUE(sameWalls(makeCampusWorld(5, 2e4), makeCampusWorld(5, 2e4)));
  EXPECT_TRUE(sameWalls(makeWorld("campus", 5, 2e4), makeCampusWorld(5, 2e4)));
  EXPECT_TRUE(sameWalls(makeWorld("campus", 5), makeCampusWorld(5, kDefaultCampusArea)));
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    EXPECT_FALSE(sameWalls(makeCampusWorld(seed, 2e4), makeCampusWorld(seed + 100, 2e4)));
  }
}

TEST(CampusWorld, RefusesAnAreaOutsideTheRange) {
  for (const double area : {99.9, 0.0, -5.0, 100001.0, std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW((void)makeCampusWorld(1, area), ConfigError) << area;
  }
  EXPECT_NO_THROW((void)makeCampusWorld(1, kMinCampusArea));
  EXPECT_THROW((void)makeWorld("maze", 1, 500.0), ConfigError);
  EXPECT_THROW((void)makeWorld("campus", 1, 50.0), ConfigError);
}

// Not one building copied over and over: the buildings' footprints vary, and there are
// L shapes and courtyards (more pieces than buildings).
TEST(CampusWorld, BuildingsVaryInSizeAndShape) {
  const World campus = makeCampusWorld(1, 2e4);
  std::set<std::pair<long, long>> sizes;
  std::size_t large = 0;
  for (const auto& wall : campus.walls()) {
    const double w = wall[2].x - wall[0].x;
    const double d = wall[2].y - wall[0].y;
    if (std::min(w, d) < 1.0) continue;  // fence, free-standing walls, poles
    ++large;
    sizes.insert({std::lround(w * 10), std::lround(d * 10)});
  }
  EXPECT_GE(large, 15u);
  EXPECT_GE(sizes.size(), large * 2 / 3);  // a courtyard's side wings are alike
}

// Outdoors, much of the space is open: from many places most beams of a 12 m LiDAR see
// nothing, and from others much is in view.
TEST(CampusWorld, HasOpenStretchesWhereTheLidarSeesLittle) {
  const World campus = makeCampusWorld(2, 2e4);
  const PathPlanner planner(campus);
  SimRandom rng(3);
  int open = 0;
  int busy = 0;
  constexpr int kPlaces = 200;
  constexpr int kBeams = 36;
  for (int n = 0; n < kPlaces; ++n) {
    const Point2 p = planner.randomPoint(rng);
    int misses = 0;
    for (int k = 0; k < kBeams; ++k) {
      misses += campus.castRay(p.x, p.y, 2.0 * std::numbers::pi * k / kBeams, 12.0) >= 12.0;
    }
    open += misses > kBeams * 3 / 4 ? 1 : 0;
    busy += misses < kBeams / 2 ? 1 : 0;
  }
  EXPECT_GT(open, kPlaces / 10);
  EXPECT_GT(busy, kPlaces / 10);
}

// A large campus is planned on a coarser grid (and more clearance), a small world as asked.
TEST(CampusWorld, PlannerGridStaysBoundedOnALargeCampus) {
  const PlannerParams asked;
  const PathPlanner large(makeCampusWorld(1, 1e5), asked);
  EXPECT_GT(large.geometry().resolution, asked.step);
  EXPECT_LE(static_cast<double>(large.geometry().size()), PathPlanner::kMaxPlannerNodes);
  EXPECT_GT(large.params().min_clearance, asked.min_clearance);
  const PathPlanner maze(makeMazeWorld(1), asked);
  EXPECT_EQ(maze.geometry().resolution, asked.step);
  EXPECT_EQ(maze.params().min_clearance, asked.min_clearance);
}

struct PathCase {
  double area;
  std::uint64_t seed;
  double duration;
  double max_speed;
};

class CampusPath : public ::testing::TestWithParam<PathCase> {};

// The robot drives in free space only, clear of every wall and within its limits, and it gets
// around: its positions span most of the campus's width or height. (A campus route can take
// minutes, so the maze's 200 s checks of pauses and several cruise speeds do not apply.)
TEST_P(CampusPath, StaysInFreeSpaceAndCoversTheCampus) {
  const PathCase& c = GetParam();
  const World campus = makeCampusWorld(c.seed, c.area);
  TrajectoryParams params;
  params.duration = c.duration;
  params.motion.max_cruise_speed = c.max_speed;
  params.motion.min_cruise_speed = c.max_speed / 3.0;
  SimRandom rng(c.seed);
  TrajectoryStats stats;
  const TruePath path = generateTrajectory(campus, params, rng, &stats);
  const OccupancyGrid map = rasterizeWorld(campus, {0.1});
  Box2 seen{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (double t = 0.0; t <= path.duration(); t += 0.01) {
    const Pose2D p = path.poseAt(t);
    ASSERT_TRUE(campus.isFree(p.x, p.y)) << "t = " << t;
    ASSERT_GE(campus.clearance(p.x, p.y), params.motion.safety_clearance - 0.01) << "t = " << t;
    const CellIndex cell = map.geometry().worldToCell(p.x, p.y);
    ASSERT_EQ(map.at(cell.ix, cell.iy), Occupancy::Free) << "t = " << t;
    seen = {std::min(seen.x0, p.x), std::min(seen.y0, p.y), std::max(seen.x1, p.x),
            std::max(seen.y1, p.y)};
  }
  EXPECT_EQ(stats.emergency_stops, 0u);
  EXPECT_GE(stats.goals, 2u);
  for (const PathSample& s : path.samples()) {
    ASSERT_LE(s.v, params.motion.max_cruise_speed + 1e-12);
    ASSERT_LE(std::abs(s.w), params.motion.max_turn_rate + 1e-12);
  }
  const Box2 b = campus.bounds();
  const double spread =
      std::max((seen.x1 - seen.x0) / (b.x1 - b.x0), (seen.y1 - seen.y0) / (b.y1 - b.y0));
  EXPECT_GT(spread, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Campuses, CampusPath,
                         ::testing::Values(PathCase{1e2, 1, 120.0, 0.6},
                                           PathCase{1e3, 2, 200.0, 0.6},
                                           PathCase{2e4, 1, 600.0, 1.5},
                                           PathCase{1e5, 3, 900.0, 1.5}));

// The case files: a gzipped log that reads back, and the free area in meta.json.
TEST(CampusCase, WritesAGzippedLogAndTheFreeArea) {
  test::TempDir dir;
  SimConfig c;
  c.world = "campus";
  c.free_area = 150.0;
  c.duration = 5.0;
  c.map_resolution = 0.1;
  c.gzip_log = true;
  c.lidar.beams = 36;
  simulateCase(c, dir.path());
  EXPECT_FALSE(fs::exists(dir.path() / "run.log"));
  const CaseDirectory out{dir.path()};
  ASSERT_EQ(out.runLog(), dir.path() / "run.log.gz");
  carmen::LogReader reader(out.runLog());
  while (reader.next()) {
  }
  EXPECT_EQ(reader.stats().laser, 51u);
  const CaseMeta meta = readCaseMeta(out.meta());
  EXPECT_EQ(meta.extra.at("world"), "campus");
  EXPECT_EQ(meta.extra.at("free_area"), 150.0);
  EXPECT_EQ(meta.extra.at("map_resolution"), 0.1);
}

TEST(CampusCase, RefusesBadSettingsBeforeWriting) {
  test::TempDir dir;
  SimConfig c;
  c.world = "campus";
  c.free_area = 1e6;
  EXPECT_THROW(simulateCase(c, dir.path() / "a"), ConfigError);
  c.free_area = 1e5;
  c.map_resolution = 0.01;  // 1.4e9 cells
  EXPECT_THROW(simulateCase(c, dir.path() / "b"), ConfigError);
  c.map_resolution = 0.1;
  c.motion.min_cruise_speed = 1.0;
  c.motion.max_cruise_speed = 0.5;
  EXPECT_THROW(simulateCase(c, dir.path() / "c"), ConfigError);
  c = SimConfig{};
  c.free_area = 500.0;  // the maze has one size
  EXPECT_THROW(simulateCase(c, dir.path() / "d"), ConfigError);
  EXPECT_FALSE(fs::exists(dir.path() / "a"));
  EXPECT_FALSE(fs::exists(dir.path() / "b"));
}

}  // namespace
}  // namespace bioloc::sim
