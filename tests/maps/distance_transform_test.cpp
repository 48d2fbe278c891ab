#include "bioloc/core/distance_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <vector>

#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

/// O(cells^2) reference: distance from each cell centre to every Occupied cell centre.
Grid2D<double> bruteForceDistance(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  std::vector<CellIndex> occupied;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (map.at(ix, iy) == Occupancy::Occupied) {
        occupied.push_back({ix, iy});
      }
    }
  }
  Grid2D<double> out(g, std::numeric_limits<double>::infinity());
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      for (const CellIndex& o : occupied) {
        const double d = std::hypot(g.cellCenterX(ix) - g.cellCenterX(o.ix),
                                    g.cellCenterY(iy) - g.cellCenterY(o.iy));
        out.at(ix, iy) = std::min(out.at(ix, iy), d);
      }
    }
  }
  return out;
}

void expectMatchesBruteForce(const OccupancyGrid& map) {
  const Grid2D<float> fast = distanceToOccupied(map);
  const Grid2D<double> slow = bruteForceDistance(map);
  ASSERT_EQ(fast.geometry.width, map.geometry().width);
  ASSERT_EQ(fast.geometry.height, map.geometry().height);
  ASSERT_EQ(fast.cells.size(), slow.cells.size());
  for (std::size_t i = 0; i < slow.cells.size(); ++i) {
    if (std::isinf(slow.cells[i])) {
      ASSERT_TRUE(std::isinf(fast.cells[i]) && fast.cells[i] > 0) << "cell " << i;
    } else {
      ASSERT_NEAR(fast.cells[i], slow.cells[i], 1e-6 * (1.0 + slow.cells[i])) << "cell " << i;
    }
  }
}

struct Case {
  int width;
  int height;
  double density;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.width << "x" << c.height << " density " << c.density;
}

class DistanceTransformRandomTest : public ::testing::TestWithParam<Case> {};

TEST_P(DistanceTransformRandomTest, MatchesBruteForce) {
  const Case c = GetParam();
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const GridGeometry g{-3.0, 4.0, 0.07, c.width, c.height};
    SCOPED_TRACE(::testing::Message()
                 << c.width << "x" << c.height << " density " << c.density << " seed " << seed);
    expectMatchesBruteForce(test::randomGrid(g, c.density, seed));
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, DistanceTransformRandomTest,
                         ::testing::Values(Case{1, 1, 0.5}, Case{1, 1, 1.0}, Case{1, 40, 0.05},
                                           Case{40, 1, 0.05}, Case{1, 40, 0.3}, Case{40, 1, 0.3},
                                           Case{7, 13, 0.1}, Case{13, 7, 0.02}, Case{31, 17, 0.01},
                                           Case{64, 48, 0.003}, Case{64, 48, 0.05},
                                           Case{50, 50, 0.5}, Case{20, 30, 1.0}));

TEST(DistanceTransformTest, NoOccupiedCellGivesInfinity) {
  for (const GridGeometry& g : {GridGeometry{0, 0, 0.1, 1, 1}, GridGeometry{0, 0, 0.1, 9, 1},
                                GridGeometry{0, 0, 0.1, 1, 9}, GridGeometry{0, 0, 0.1, 12, 8}}) {
    const Grid2D<float> d = distanceToOccupied(OccupancyGrid(g, Occupancy::Unknown));
    ASSERT_EQ(d.cells.size(), g.size());
    for (const float v : d.cells) {
      EXPECT_EQ(v, std::numeric_limits<float>::infinity());
    }
  }
}

TEST(DistanceTransformTest, SingleOccupiedCellGivesEuclideanDistance) {
  const GridGeometry g{10.0, -5.0, 0.25, 21, 15};
  OccupancyGrid map(g, Occupancy::Free);
  map.set(4, 11, Occupancy::Occupied);
  const Grid2D<float> d = distanceToOccupied(map);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double expected = 0.25 * std::sqrt(double((ix - 4) * (ix - 4) + (iy - 11) * (iy - 11)));
      EXPECT_NEAR(d.at(ix, iy), expected, 1e-6) << ix << "," << iy;
    }
  }
}

TEST(DistanceTransformTest, UnknownCellsAreNotObstacles) {
  OccupancyGrid map({0, 0, 1.0, 5, 1}, Occupancy::Unknown);
  map.set(0, 0, Occupancy::Occupied);
  const Grid2D<float> d = distanceToOccupied(map);
  for (int ix = 0; ix < 5; ++ix) {
    EXPECT_FLOAT_EQ(d.at(ix, 0), static_cast<float>(ix));
  }
}

TEST(DistanceTransformTest, EmptyMapGivesEmptyResult) {
  EXPECT_TRUE(distanceToOccupied(OccupancyGrid()).cells.empty());
}

}  // namespace
}  // namespace bioloc
