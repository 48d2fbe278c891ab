#include "bioloc/core/likelihood_grid_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "bioloc/core/error.hpp"
#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

const GridGeometry kGeometry{-1.7, 0.4, 0.1, 33, 27};

/// Distance from a cell centre to the nearest Occupied cell centre, by looking at all of them.
double nearestOccupied(const OccupancyGrid& map, int ix, int iy) {
  const GridGeometry& g = map.geometry();
  double best = std::numeric_limits<double>::infinity();
  for (int jy = 0; jy < g.height; ++jy) {
    for (int jx = 0; jx < g.width; ++jx) {
      if (map.at(jx, jy) != Occupancy::Occupied) {
        continue;
      }
      best = std::min(best, std::hypot((ix - jx) * g.resolution, (iy - jy) * g.resolution));
    }
  }
  return best;
}

TEST(LikelihoodFieldTest, FollowsTheGaussianOfTheClampedDistance) {
  const OccupancyGrid map = test::randomGrid(kGeometry, 0.02, 21);
  const LikelihoodFieldParams params{0.15, 0.8};
  const LikelihoodGrid field = buildLikelihoodField(map, params);
  const GridGeometry& g = field.geometry();
  EXPECT_EQ(g.width, kGeometry.width);
  EXPECT_EQ(g.height, kGeometry.height);
  EXPECT_DOUBLE_EQ(g.origin_x, kGeometry.origin_x);
  EXPECT_DOUBLE_EQ(g.origin_y, kGeometry.origin_y);
  const double far = std::exp(-0.8 * 0.8 / (2 * 0.15 * 0.15));
  EXPECT_NEAR(field.outside_value, far, 1e-7);
  int clamped = 0;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double d = std::min(nearestOccupied(map, ix, iy), 0.8);
      clamped += d == 0.8;
      EXPECT_NEAR(field.values.at(ix, iy), std::exp(-d * d / (2 * 0.15 * 0.15)), 1e-6);
      if (map.at(ix, iy) == Occupancy::Occupied) {
        EXPECT_EQ(field.values.at(ix, iy), 1.0f);
      }
    }
  }
  EXPECT_GT(clamped, 0) << "the map should have cells beyond max_distance";
  EXPECT_EQ(field.atWorld(-100.0, 0.0), field.outside_value);
}

TEST(LikelihoodFieldTest, MapWithoutObstaclesIsFarEverywhere) {
  const LikelihoodGrid field = buildLikelihoodField(OccupancyGrid(kGeometry, Occupancy::Free), {});
  const auto far = static_cast<float>(std::exp(-2.0 * 2.0 / (2 * 0.2 * 0.2)));
  for (const float v : field.values.cells) {
    EXPECT_FLOAT_EQ(v, far);
  }
  EXPECT_FLOAT_EQ(field.outside_value, far);
}

TEST(LikelihoodFieldTest, RejectsBadParameters) {
  const OccupancyGrid map(kGeometry, Occupancy::Free);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const LikelihoodFieldParams p :
       {LikelihoodFieldParams{0.0, 1.0}, LikelihoodFieldParams{-0.1, 1.0},
        LikelihoodFieldParams{nan, 1.0}, LikelihoodFieldParams{inf, 1.0},
        LikelihoodFieldParams{0.2, 0.0}, LikelihoodFieldParams{0.2, -1.0},
        LikelihoodFieldParams{0.2, nan}, LikelihoodFieldParams{0.2, inf}}) {
    EXPECT_THROW(buildLikelihoodField(map, p), ConfigError) << p.sigma << " " << p.max_distance;
  }
}

/// The paper's eq. 5 read directly: max over the cells floor(u -+ 1/2), floor(v -+ 1/2).
float directTwoByTwoMax(const OccupancyGrid& map, double x, double y) {
  const GridGeometry& g = map.geometry();
  const double u = (x - g.origin_x) / g.resolution;
  const double v = (y - g.origin_y) / g.resolution;
  float best = 0.0f;
  for (const double du : {-0.5, 0.5}) {
    for (const double dv : {-0.5, 0.5}) {
      const CellIndex c{static_cast<int>(std::floor(u + du)), static_cast<int>(std::floor(v + dv))};
      if (g.contains(c) && map.at(c.ix, c.iy) == Occupancy::Occupied) {
        best = 1.0f;
      }
    }
  }
  return best;
}

/// Whether a coordinate in cells lies within tol of a cell-centre line, where rounding may
/// legitimately pick either side.
bool nearHalfInteger(double u, double tol) { return std::abs(u - std::floor(u) - 0.5) < tol; }

TEST(OccupancyMaxGridTest, GeometryIsShiftedByHalfACell) {
  const LikelihoodGrid grid = buildOccupancyMaxGrid(OccupancyGrid(kGeometry, Occupancy::Free));
  EXPECT_DOUBLE_EQ(grid.geometry().origin_x, kGeometry.origin_x - 0.05);
  EXPECT_DOUBLE_EQ(grid.geometry().origin_y, kGeometry.origin_y - 0.05);
  EXPECT_EQ(grid.geometry().width, kGeometry.width + 1);
  EXPECT_EQ(grid.geometry().height, kGeometry.height + 1);
  EXPECT_DOUBLE_EQ(grid.geometry().resolution, kGeometry.resolution);
  EXPECT_EQ(grid.outside_value, 0.0f);
}

TEST(OccupancyMaxGridTest, MatchesTheDirectTwoByTwoMaxAtRandomPoints) {
  for (const double density : {0.01, 0.1, 0.4}) {
    const OccupancyGrid map = test::randomGrid(kGeometry, density, 17);
    const LikelihoodGrid grid = buildOccupancyMaxGrid(map);
    std::mt19937 rng(99);
    // Sample beyond the map by two cells on every side to cover its edges.
    std::uniform_real_distribution<double> ux(kGeometry.origin_x - 0.2,
                                              kGeometry.origin_x + kGeometry.sizeX() + 0.2);
    std::uniform_real_distribution<double> uy(kGeometry.origin_y - 0.2,
                                              kGeometry.origin_y + kGeometry.sizeY() + 0.2);
    int ones = 0;
    for (int i = 0; i < 20000; ++i) {
      const double x = ux(rng);
      const double y = uy(rng);
      const double u = (x - kGeometry.origin_x) / kGeometry.resolution;
      const double v = (y - kGeometry.origin_y) / kGeometry.resolution;
      if (nearHalfInteger(u, 1e-9) || nearHalfInteger(v, 1e-9)) {
        continue;
      }
      const float expected = directTwoByTwoMax(map, x, y);
      ones += expected == 1.0f;
      ASSERT_EQ(grid.atWorld(x, y), expected) << x << ", " << y << " density " << density;
    }
    EXPECT_GT(ones, 0);
  }
}

TEST(OccupancyMaxGridTest, OneWallCellLightsTheSquareOfItsFourNeighbourhoods) {
  // An endpoint sees cell c among its four nearest cells exactly when it lies within one cell
  // of c's centre along both axes: a 2x2-cell square centred on c, not shifted towards +x/+y.
  const GridGeometry g{2.0, -1.0, 0.5, 6, 5};
  OccupancyGrid map(g, Occupancy::Free);
  map.set(3, 2, Occupancy::Occupied);
  const LikelihoodGrid grid = buildOccupancyMaxGrid(map);
  const double cx = g.cellCenterX(3);
  const double cy = g.cellCenterY(2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> offset(-2.0, 2.0);
  for (int i = 0; i < 5000; ++i) {
    const double dx = offset(rng) * g.resolution;
    const double dy = offset(rng) * g.resolution;
    if (std::abs(std::abs(dx) - g.resolution) < 1e-9 ||
        std::abs(std::abs(dy) - g.resolution) < 1e-9) {
      continue;
    }
    const bool inside = std::abs(dx) < g.resolution && std::abs(dy) < g.resolution;
    ASSERT_EQ(grid.atWorld(cx + dx, cy + dy), inside ? 1.0f : 0.0f) << dx << ", " << dy;
  }
}

TEST(OccupancyMaxGridTest, UnknownCountsAsZeroAndFarPointsAreOutside) {
  const OccupancyGrid map(kGeometry, Occupancy::Unknown);
  const LikelihoodGrid grid = buildOccupancyMaxGrid(map);
  for (const float v : grid.values.cells) {
    EXPECT_EQ(v, 0.0f);
  }
  OccupancyGrid walls(kGeometry, Occupancy::Occupied);
  const LikelihoodGrid full = buildOccupancyMaxGrid(walls);
  for (const float v : full.values.cells) {
    EXPECT_EQ(v, 1.0f);
  }
  EXPECT_EQ(full.atWorld(kGeometry.origin_x - 1.0, kGeometry.origin_y), 0.0f);
}

}  // namespace
}  // namespace bioloc
