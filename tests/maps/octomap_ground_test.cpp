// Ground-relative OctoMap slices on terrains of known shape: the slice must equal the known
// obstacle map (octomap_terrain.hpp) on at least 99 % of the cells.
#include "bioloc/maps/octomap_ground.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bioloc/maps/octomap_slicer.hpp"
#include "maps/octomap_terrain.hpp"
#include "maps/octomap_test_trees.hpp"

namespace bioloc {
namespace {

constexpr double kBandMin = 0.3;
constexpr double kBandMax = 1.5;
constexpr double kMaxSlope = 30.0;
constexpr double kDeg = 180.0 / std::numbers::pi;

OctomapSliceParams groundBand() {
  OctomapSliceParams p{kBandMin, kBandMax, 0.0};
  p.z_reference = ZReference::Ground;
  p.ground.max_slope_deg = kMaxSlope;
  return p;
}

// Walls and posts standing on whatever ground is under them.
void addWallsAndPosts(test::Terrain& t) {
  t.boxes.push_back({1.0, 11.0, 10.0, 10.2, 0.0, 1.0});  // a 1 m wall, 0.2 m thick
  t.boxes.push_back({2.0, 2.2, 1.0, 9.0, 0.0, 2.0});     // a 2 m wall
  for (double x = 3.0; x < 11.0; x += 1.5) {
    t.boxes.push_back({x, x + 0.2, 5.0, 5.2, 0.0, 2.2});  // posts taller than the known space
  }
  t.boxes.push_back({8.0, 9.5, 1.0, 2.0, 0.0, 0.8});  // a low block (a bench, a car)
}

double sliceShare(const test::Terrain& t, const OctomapSliceParams& p, const char* name) {
  const octomap::OcTree tree = test::terrainTree(t);
  const OccupancyGrid known = test::terrainObstacles(t, kBandMin, kBandMax, kMaxSlope);
  const double share = test::matchingShare(known, sliceOctomap(tree, p));
  std::printf("[ terrain  ] %s, %s reference: %.2f %% of %zu cells match the known map\n", name,
              zReferenceName(p.z_reference).c_str(), 100.0 * share, known.geometry().size());
  return share;
}

TEST(OctomapGround, RampsWithWallsAndPosts) {
  test::Terrain t;
  // Flat, a 15 degree ramp up 1.6 m, flat again, then a 20 degree ramp down across y.
  const double k15 = std::tan(15.0 / kDeg), k20 = std::tan(20.0 / kDeg);
  t.ground = [=](double x, double y) {
    const double up = std::clamp(x - 3.0, 0.0, 6.0) * k15;
    return up - std::clamp(y - 7.0, 0.0, 2.0) * k20;
  };
  t.slope_deg = [](double x, double y) {
    const bool ramp_x = x > 3.0 && x<9.0, ramp_y = y> 7.0 && y < 9.0;
    if (ramp_x && ramp_y)
      return std::atan(std::hypot(std::tan(15.0 / kDeg), std::tan(20.0 / kDeg))) * kDeg;
    return ramp_x ? 15.0 : (ramp_y ? 20.0 : 0.0);
  };
  addWallsAndPosts(t);
  EXPECT_GE(sliceShare(t, groundBand(), "ramps"), 0.99);
  // The fixed band cuts through the raised ground: far from the known map.
  OctomapSliceParams absolute{kBandMin, kBandMax, 0.0};
  EXPECT_LT(sliceShare(t, absolute, "ramps"), 0.8);
}

TEST(OctomapGround, HillWithPosts) {
  test::Terrain t;
  // A Gaussian hill 1.5 m high, sigma 2.5 m: steepest 20 degrees at 2.5 m from the top.
  const double a = 1.5, s = 2.5, cx = 6.0, cy = 6.0;
  t.ground = [=](double x, double y) {
    const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
    return a * std::exp(-r2 / (2 * s * s));
  };
  t.slope_deg = [=](double x, double y) {
    const double r = std::hypot(x - cx, y - cy);
    return std::atan(a * r / (s * s) * std::exp(-r * r / (2 * s * s))) * kDeg;
  };
  addWallsAndPosts(t);
  EXPECT_GE(sliceShare(t, groundBand(), "hill"), 0.99);
}

TEST(OctomapGround, StepsAndASteepBank) {
  test::Terrain t;
  // Terraces 0.4 m apart (steps: obstacles), 0.1 m curbs (one voxel: drivable), and a
  // 40 degree bank (too steep).
  const double k40 = std::tan(40.0 / kDeg);
  t.ground = [=](double x, double y) {
    double z = 0.4 * std::floor(std::clamp(x, 0.0, 11.9) / 3.0);
    if (y > 3.0 && y < 4.0) z += 0.1;                // a curb strip
    if (y > 8.0) z += std::min(y - 8.0, 1.5) * k40;  // the bank, then a ledge
    return z;
  };
  t.slope_deg = [](double, double y) { return y > 8.0 && y < 9.5 ? 40.0 : 0.0; };
  t.boxes.push_back({1.0, 1.2, 1.0, 7.0, 0.0, 1.0});  // a wall on the first terrace
  t.boxes.push_back({7.0, 7.2, 1.0, 1.2, 0.0, 2.2});  // a post
  EXPECT_GE(sliceShare(t, groundBand(), "steps"), 0.99);
}

TEST(OctomapGround, BridgeAndOverhang) {
  test::Terrain t;
  t.free_above = 4.0;
  t.ground = [](double x, double) { return 0.05 * x; };  // 2.9 degrees
  t.slope_deg = [](double, double) { return std::atan(0.05) * kDeg; };
  // A bridge deck 2.5 m up (above the band: the road under it is free), a low overhang
  // 1.0 m up (in the band: an obstacle), a canopy on posts.
  t.boxes.push_back({0.0, 12.0, 4.0, 6.0, 2.5, 2.8});
  t.boxes.push_back({7.0, 11.0, 8.0, 10.0, 1.0, 1.2});
  t.boxes.push_back({1.0, 5.0, 8.0, 11.0, 2.0, 2.1});
  t.boxes.push_back({1.0, 1.2, 8.0, 8.2, 0.0, 2.0});
  t.boxes.push_back({4.8, 5.0, 10.8, 11.0, 0.0, 2.0});
  EXPECT_GE(sliceShare(t, groundBand(), "bridge"), 0.99);
  // The ground under the deck is the road, not the deck: the first ground candidate from
  // the bottom that has free space above it.
  const octomap::OcTree tree = test::terrainTree(t);
  const GroundSurface g = estimateOctomapGround(tree);
  const GridGeometry& geo = g.height.geometry;
  const auto cell = geo.worldToCell(6.05, 5.05);
  EXPECT_NEAR(g.height.at(cell.ix, cell.iy), 0.3, 0.06);
}

TEST(OctomapGround, FlatFloorMatchesTheShiftedAbsoluteBand) {
  test::Terrain t;
  t.ground = [](double, double) { return -0.1; };
  t.slope_deg = [](double, double) { return 0.0; };
  addWallsAndPosts(t);
  const octomap::OcTree tree = test::terrainTree(t);
  const OccupancyGrid absolute = sliceOctomap(tree, {0.2, 1.8, 0.0});
  OctomapSliceParams ground = groundBand();
  ground.z_min = 0.3;
  ground.z_max = 1.9;
  EXPECT_EQ(test::matchingShare(absolute, sliceOctomap(tree, ground)), 1.0);
}

TEST(OctomapGround, ColumnsWithoutGroundStayUnknown) {
  octomap::OcTree tree(0.1);
  test::setBlock(tree, 0, 0, 0, 1, true);   // ground ...
  test::setBlock(tree, 0, 0, 1, 4, false);  // ... with free space over it
  test::setBlock(tree, 40, 0, 5, 1, true);  // far away: an occupied voxel, nothing known above
  OctomapSliceParams p = groundBand();
  p.z_min = -0.5;  // the band reaches below the voxel, so only the ground decides
  p.ground.fill_radius = 0.5;
  const OccupancyGrid grid = sliceOctomap(tree, p);
  EXPECT_EQ(grid.atWorld(4.05, 0.05), Occupancy::Unknown);
  EXPECT_EQ(grid.atWorld(0.05, 0.05), Occupancy::Occupied);  // the band holds the ground
}

TEST(OctomapGround, SameTreeSameSliceAndAnAbsoluteSliceIsUnchanged) {
  test::Terrain t;
  t.ground = [](double x, double y) { return 0.3 * std::sin(x) * std::cos(0.5 * y); };
  t.slope_deg = [](double, double) { return 0.0; };
  addWallsAndPosts(t);
  const octomap::OcTree tree = test::terrainTree(t);
  EXPECT_EQ(sliceOctomap(tree, groundBand()).cells().cells,
            sliceOctomap(tree, groundBand()).cells().cells);
  OctomapSliceParams absolute{kBandMin, kBandMax, 0.0};
  OctomapSliceParams absolute_with_ground = absolute;
  absolute_with_ground.ground.max_slope_deg = 5.0;  // ignored without the ground reference
  EXPECT_EQ(sliceOctomap(tree, absolute).cells().cells,
            sliceOctomap(tree, absolute_with_ground).cells().cells);
}

TEST(OctomapGround, OtherResolutionsResampleTheColumns) {
  test::Terrain t;
  t.size_x = t.size_y = 4.0;
  t.ground = [](double x, double) { return 0.2 * x; };
  t.slope_deg = [](double, double) { return std::atan(0.2) * kDeg; };
  t.boxes.push_back({1.0, 1.1, 1.0, 1.1, 0.0, 1.0});  // one post voxel column
  const octomap::OcTree tree = test::terrainTree(t);
  OctomapSliceParams p = groundBand();
  p.resolution = 0.25;
  const OccupancyGrid coarse = sliceOctomap(tree, p);
  EXPECT_DOUBLE_EQ(coarse.geometry().resolution, 0.25);
  EXPECT_EQ(coarse.count(Occupancy::Occupied), 1u);  // the post's cell, occupied wins
  EXPECT_EQ(coarse.atWorld(1.05, 1.05), Occupancy::Occupied);
}

}  // namespace
}  // namespace bioloc
