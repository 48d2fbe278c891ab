#include "bioloc/core/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

const GridGeometry kGeometry{-2.0, 1.5, 0.25, 7, 5};

TEST(OccupancyGridTest, DefaultIsEmpty) {
  const OccupancyGrid grid;
  EXPECT_EQ(grid.geometry().size(), 0u);
  EXPECT_TRUE(grid.cells().cells.empty());
  EXPECT_EQ(grid.atWorld(0.0, 0.0), Occupancy::Unknown);
  EXPECT_EQ(grid.count(Occupancy::Unknown), 0u);
}

TEST(OccupancyGridTest, FillsAndKeepsGeometry) {
  const OccupancyGrid grid(kGeometry, Occupancy::Free);
  EXPECT_EQ(grid.geometry().width, 7);
  EXPECT_EQ(grid.geometry().height, 5);
  EXPECT_DOUBLE_EQ(grid.geometry().origin_x, -2.0);
  EXPECT_DOUBLE_EQ(grid.geometry().origin_y, 1.5);
  EXPECT_DOUBLE_EQ(grid.geometry().resolution, 0.25);
  EXPECT_EQ(grid.count(Occupancy::Free), 35u);
  EXPECT_EQ(grid.count(Occupancy::Occupied), 0u);
  EXPECT_EQ(OccupancyGrid(kGeometry).count(Occupancy::Unknown), 35u);
}

TEST(OccupancyGridTest, SetIsRowMajorWithRowZeroAtTheBottom) {
  OccupancyGrid grid(kGeometry, Occupancy::Free);
  grid.set(3, 4, Occupancy::Occupied);
  grid.set(0, 0, Occupancy::Unknown);
  EXPECT_EQ(grid.at(3, 4), Occupancy::Occupied);
  EXPECT_EQ(grid.at(4, 3), Occupancy::Free);
  EXPECT_EQ(grid.cells().cells[4 * 7 + 3], Occupancy::Occupied);
  EXPECT_EQ(grid.cells().cells[0], Occupancy::Unknown);
  // Row 4 is the top row: its cell centres have the largest y.
  EXPECT_EQ(grid.atWorld(-2.0 + 3.5 * 0.25, 1.5 + 4.5 * 0.25), Occupancy::Occupied);
}

TEST(OccupancyGridTest, AtWorldFollowsHalfOpenCells) {
  OccupancyGrid grid(kGeometry, Occupancy::Free);
  const double right = kGeometry.origin_x + 7 * 0.25;
  const double top = kGeometry.origin_y + 5 * 0.25;
  // The lower-left corner belongs to cell (0, 0); the right and top edges are off the map.
  grid.set(0, 0, Occupancy::Occupied);
  EXPECT_EQ(grid.atWorld(-2.0, 1.5), Occupancy::Occupied);
  EXPECT_EQ(grid.atWorld(-2.0 + 0.25, 1.5), Occupancy::Free);
  EXPECT_EQ(grid.atWorld(std::nextafter(-2.0, -3.0), 1.6), Occupancy::Unknown);
  EXPECT_EQ(grid.atWorld(-1.9, std::nextafter(1.5, 0.0)), Occupancy::Unknown);
  EXPECT_EQ(grid.atWorld(right, 2.0), Occupancy::Unknown);
  EXPECT_EQ(grid.atWorld(right - 1e-12, 2.0), Occupancy::Free);
  EXPECT_EQ(grid.atWorld(-1.0, top), Occupancy::Unknown);
  EXPECT_EQ(grid.atWorld(1e300, -1e300), Occupancy::Unknown);
  EXPECT_EQ(grid.atWorld(std::numeric_limits<double>::quiet_NaN(), 2.0), Occupancy::Unknown);
}

TEST(OccupancyGridTest, AtWorldMatchesCellCentres) {
  const OccupancyGrid grid = test::randomGrid(kGeometry, 0.3, 7);
  for (int iy = 0; iy < kGeometry.height; ++iy) {
    for (int ix = 0; ix < kGeometry.width; ++ix) {
      EXPECT_EQ(grid.atWorld(kGeometry.cellCenterX(ix), kGeometry.cellCenterY(iy)),
                grid.at(ix, iy));
    }
  }
}

TEST(OccupancyGridTest, CountsAddUp) {
  const OccupancyGrid grid = test::randomGrid(kGeometry, 0.3, 11);
  std::size_t counts[3] = {0, 0, 0};
  for (int iy = 0; iy < kGeometry.height; ++iy) {
    for (int ix = 0; ix < kGeometry.width; ++ix) {
      ++counts[static_cast<int>(grid.at(ix, iy))];
    }
  }
  EXPECT_EQ(grid.count(Occupancy::Unknown), counts[0]);
  EXPECT_EQ(grid.count(Occupancy::Free), counts[1]);
  EXPECT_EQ(grid.count(Occupancy::Occupied), counts[2]);
  EXPECT_EQ(counts[0] + counts[1] + counts[2], kGeometry.size());
}

TEST(OccupancyGridTest, FreeMaskMarksExactlyTheFreeCells) {
  const OccupancyGrid grid = test::randomGrid(kGeometry, 0.3, 13);
  const Grid2D<std::uint8_t> mask = grid.freeMask();
  EXPECT_DOUBLE_EQ(mask.geometry.origin_x, kGeometry.origin_x);
  EXPECT_DOUBLE_EQ(mask.geometry.origin_y, kGeometry.origin_y);
  EXPECT_EQ(mask.geometry.width, kGeometry.width);
  EXPECT_EQ(mask.geometry.height, kGeometry.height);
  std::size_t ones = 0;
  for (int iy = 0; iy < kGeometry.height; ++iy) {
    for (int ix = 0; ix < kGeometry.width; ++ix) {
      EXPECT_EQ(mask.at(ix, iy), grid.at(ix, iy) == Occupancy::Free ? 1 : 0);
      ones += mask.at(ix, iy);
    }
  }
  EXPECT_EQ(ones, grid.count(Occupancy::Free));
}

}  // namespace
}  // namespace bioloc
