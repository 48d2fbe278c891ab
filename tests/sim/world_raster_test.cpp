#include "bioloc/frontend/sim/world_raster.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc::sim {
namespace {

// A 2 m × 1 m room with 0.1 m walls on the outline: wall faces on 0.05 m cell borders.
World smallRoom() {
  World w("room", {{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  w.addThickSegment({0, 0}, {2, 0}, 0.1);
  w.addThickSegment({2, 0}, {2, 1}, 0.1);
  w.addThickSegment({2, 1}, {0, 1}, 0.1);
  w.addThickSegment({0, 1}, {0, 0}, 0.1);
  return w;
}

TEST(RasterizeWorld, CountsOfARoomMatchItsAreas) {
  const OccupancyGrid map = rasterizeWorld(smallRoom(), {0.05, 0.25});
  const GridGeometry& g = map.geometry();
  // Bounds [-0.05, 2.05] × [-0.05, 1.05] plus 0.25 m: 2.6 m × 1.6 m.
  EXPECT_EQ(g.width, 52);
  EXPECT_EQ(g.height, 32);
  EXPECT_DOUBLE_EQ(g.origin_x, -0.3);
  EXPECT_DOUBLE_EQ(g.origin_y, -0.3);
  const double cell = 0.05 * 0.05;
  EXPECT_EQ(map.count(Occupancy::Occupied),
            static_cast<std::size_t>(std::lround((2.1 * 1.1 - 1.9 * 0.9) / cell)));
  EXPECT_EQ(map.count(Occupancy::Free), static_cast<std::size_t>(std::lround(1.9 * 0.9 / cell)));
  EXPECT_EQ(map.count(Occupancy::Unknown),
            g.size() - map.count(Occupancy::Occupied) - map.count(Occupancy::Free));
  EXPECT_EQ(map.atWorld(1.0, 0.5), Occupancy::Free);
  EXPECT_EQ(map.atWorld(1.0, 0.02), Occupancy::Occupied);
  EXPECT_EQ(map.atWorld(1.0, 0.07), Occupancy::Free);  // the row beside the wall face
  EXPECT_EQ(map.atWorld(1.0, -0.2), Occupancy::Unknown);
}

TEST(RasterizeWorld, ADiagonalWallCoversTheCellsItCrosses) {
  World w("diag", {{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  w.addThickSegment({0.5, 0.5}, {2.5, 2.5}, 0.1);
  const OccupancyGrid map = rasterizeWorld(w, {0.05, 0.0});
  const GridGeometry& g = map.geometry();
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      // A cell overlaps the wall iff it comes closer to the centre line than 0.05 m (within
      // the wall's length): test the cell centre against bounds of half a diagonal.
      const double x = g.cellCenterX(ix);
      const double y = g.cellCenterY(iy);
      const double across = std::abs(x - y) / std::sqrt(2.0);
      const double along = (x + y) / std::sqrt(2.0);
      const bool within_length = along > std::sqrt(2.0) * 0.5 && along < std::sqrt(2.0) * 2.5;
      if (!within_length) continue;
      if (across < 0.05 - 1e-9) {
        EXPECT_EQ(map.at(ix, iy), Occupancy::Occupied) << ix << "," << iy;
      }
      if (across > 0.05 + 0.05 * std::sqrt(2.0) / 2 + 1e-9) {
        EXPECT_NE(map.at(ix, iy), Occupancy::Occupied) << ix << "," << iy;
      }
    }
  }
}

// Every cell of the maze map against the world: Occupied cells come within half a cell
// diagonal of a wall, and no sample point inside a non-Occupied cell lies in a wall.
TEST(RasterizeWorld, MazeCellsAgreeWithTheWorldGeometry) {
  const World maze = makeMazeWorld(1);
  const OccupancyGrid map = rasterizeWorld(maze);
  const GridGeometry& g = map.geometry();
  const double half_diagonal = g.resolution * std::sqrt(2.0) / 2.0;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.cellCenterX(ix);
      const double y = g.cellCenterY(iy);
      const Occupancy o = map.at(ix, iy);
      if (o == Occupancy::Occupied) {
        ASSERT_LE(maze.clearance(x, y), half_diagonal + 1e-9) << ix << "," << iy;
        continue;
      }
      for (int sy = -2; sy <= 2; ++sy) {
        for (int sx = -2; sx <= 2; ++sx) {
          const double px = x + sx * 0.2 * g.resolution;
          const double py = y + sy * 0.2 * g.resolution;
          ASSERT_FALSE(maze.isInsideWall(px, py)) << ix << "," << iy;
        }
      }
      ASSERT_EQ(o == Occupancy::Free, maze.isInterior(x, y)) << ix << "," << iy;
    }
  }
}

TEST(RasterizeWorld, RejectsBadParameters) {
  EXPECT_THROW((void)rasterizeWorld(smallRoom(), {0.0, 0.25}), ConfigError);
  EXPECT_THROW((void)rasterizeWorld(smallRoom(), {0.05, -1.0}), ConfigError);
  EXPECT_THROW((void)rasterizeWorld(smallRoom(), {std::nan(""), 0.25}), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
