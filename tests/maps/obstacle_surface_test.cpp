// obstacleSurface and the field built from it (LikelihoodFieldParams::from_surfaces): a
// filled obstacle keeps only its face, so the field peaks on the face instead of being flat
// inside it, and nothing changes for walls one or two cells thick.

#include "bioloc/core/obstacle_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bioloc/core/likelihood_grid_builder.hpp"
#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

const GridGeometry kGeometry{0.0, 0.0, 0.1, 40, 30};

// A free map with a filled block of cells [x0, x1) x [y0, y1).
OccupancyGrid blockMap(int x0, int x1, int y0, int y1) {
  OccupancyGrid map(kGeometry, Occupancy::Free);
  for (int iy = y0; iy < y1; ++iy) {
    for (int ix = x0; ix < x1; ++ix) map.set(ix, iy, Occupancy::Occupied);
  }
  return map;
}

TEST(ObstacleSurface, AFilledBlockKeepsItsBorderCellsOnly) {
  const OccupancyGrid map = blockMap(10, 20, 5, 15);
  const OccupancyGrid surface = obstacleSurface(map);
  for (int iy = 0; iy < kGeometry.height; ++iy) {
    for (int ix = 0; ix < kGeometry.width; ++ix) {
      const bool inside = ix > 10 && ix < 19 && iy > 5 && iy < 14;
      const Occupancy expected = inside ? Occupancy::Unknown : map.at(ix, iy);
      ASSERT_EQ(surface.at(ix, iy), expected) << ix << " " << iy;
    }
  }
  EXPECT_EQ(surface.count(Occupancy::Occupied), 36u);  // the 10 x 10 block's ring
}

TEST(ObstacleSurface, ThinWallsAndTheMapsEdgeStay) {
  OccupancyGrid map = blockMap(5, 7, 0, 30);  // two cells thick, from edge to edge
  map.set(30, 10, Occupancy::Occupied);       // a lone cell
  const OccupancyGrid surface = obstacleSurface(map);
  EXPECT_EQ(surface.count(Occupancy::Occupied), map.count(Occupancy::Occupied));
  // A wholly occupied map keeps only its outermost ring: off the map is not an obstacle.
  const OccupancyGrid full(kGeometry, Occupancy::Occupied);
  EXPECT_EQ(obstacleSurface(full).count(Occupancy::Occupied),
            static_cast<std::size_t>(2 * (kGeometry.width + kGeometry.height) - 4));
}

TEST(ObstacleSurface, UnknownNeighboursDoNotEncloseACell) {
  OccupancyGrid map(kGeometry, Occupancy::Unknown);
  for (int iy = 10; iy < 13; ++iy) {
    for (int ix = 10; ix < 13; ++ix) map.set(ix, iy, Occupancy::Occupied);
  }
  const OccupancyGrid surface = obstacleSurface(map);
  EXPECT_EQ(surface.at(11, 11), Occupancy::Unknown);  // the 3 x 3 block's centre is enclosed
  map.set(12, 12, Occupancy::Unknown);                // a corner taken out opens it
  EXPECT_EQ(obstacleSurface(map).at(11, 11), Occupancy::Occupied);
}

TEST(ObstacleSurface, TheSameOnAnyThreadCount) {
  const OccupancyGrid map = test::randomGrid({0.0, 0.0, 0.05, 700, 300}, 0.6, 11);
  const auto [one, four] = test::onOneAndFourThreads([&] { return obstacleSurface(map); });
  EXPECT_EQ(one.cells().cells, four.cells().cells);
  EXPECT_LT(one.count(Occupancy::Occupied), map.count(Occupancy::Occupied));
}

TEST(SurfaceField, PeaksOnTheFaceOfAFilledObstacleInsteadOfBeingFlatInside) {
  const OccupancyGrid map = blockMap(10, 30, 5, 25);
  const LikelihoodFieldParams whole{0.1, 1.0, false};
  const LikelihoodFieldParams face{0.1, 1.0, true};
  const LikelihoodGrid flat = buildLikelihoodField(map, whole);
  const LikelihoodGrid peaked = buildLikelihoodField(map, face);
  // Along row 15, from the free side into the block: the face cell is ix = 10.
  EXPECT_EQ(flat.values.at(12, 15), 1.0f);
  EXPECT_EQ(peaked.values.at(10, 15), 1.0f);
  EXPECT_FLOAT_EQ(peaked.values.at(12, 15), static_cast<float>(std::exp(-2.0)));  // 0.2 m in
  EXPECT_LT(peaked.values.at(13, 15), peaked.values.at(12, 15));
  // Outside the obstacle both fields are the same: its face is its nearest cell.
  for (int ix = 0; ix <= 10; ++ix) EXPECT_EQ(flat.values.at(ix, 15), peaked.values.at(ix, 15));
}

}  // namespace
}  // namespace bioloc
