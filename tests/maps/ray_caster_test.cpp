#include "bioloc/maps/ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "bioloc/core/error.hpp"
#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// 20 x 10 cells of 0.1 m with the origin at (1, -0.5): x in [1, 3), y in [-0.5, 0.5).
const GridGeometry kGeometry{1.0, -0.5, 0.1, 20, 10};

/// A free map with a wall filling column ix.
OccupancyGrid wallColumn(int ix) {
  OccupancyGrid map(kGeometry, Occupancy::Free);
  for (int iy = 0; iy < kGeometry.height; ++iy) {
    map.set(ix, iy, Occupancy::Occupied);
  }
  return map;
}

/// A free map with a wall filling row iy.
OccupancyGrid wallRow(int iy) {
  OccupancyGrid map(kGeometry, Occupancy::Free);
  for (int ix = 0; ix < kGeometry.width; ++ix) {
    map.set(ix, iy, Occupancy::Occupied);
  }
  return map;
}

TEST(RayCasterTest, AxisAlignedWalls) {
  const OccupancyGrid column = wallColumn(15);  // its left face is at x = 2.5, right at 2.6
  EXPECT_NEAR(castRay(column, 1.23, 0.04, 0.0, 5.0), 2.5 - 1.23, 1e-12);
  EXPECT_NEAR(castRay(column, 2.87, 0.04, kPi, 5.0), 2.87 - 2.6, 1e-12);
  const OccupancyGrid row = wallRow(7);  // bottom face at y = 0.2, top at 0.3
  EXPECT_NEAR(castRay(row, 2.0, -0.45, kPi / 2, 5.0), 0.2 + 0.45, 1e-12);
  EXPECT_NEAR(castRay(row, 2.0, 0.41, -kPi / 2, 5.0), 0.41 - 0.3, 1e-12);
}

TEST(RayCasterTest, DiagonalRays) {
  const OccupancyGrid column = wallColumn(15);
  const struct {
    double x0;
    double angle;
  } rays[] = {{2.2, kPi / 4}, {2.2, -kPi / 4}, {1.2, 0.3}, {1.2, -0.2}, {2.45, 1.4}};
  for (const auto& ray : rays) {
    // The ray meets the plane x = 2.5 at y = y0 + (2.5 - x0) tan(angle), inside the grid here.
    ASSERT_LT(std::abs(-0.05 + (2.5 - ray.x0) * std::tan(ray.angle)), 0.5);
    EXPECT_NEAR(castRay(column, ray.x0, -0.05, ray.angle, 5.0),
                (2.5 - ray.x0) / std::cos(ray.angle), 1e-9)
        << ray.x0 << " " << ray.angle;
  }
  // Steep rays leave through the top or bottom before reaching the wall.
  EXPECT_EQ(castRay(column, 1.2, -0.05, 1.3, 5.0), 5.0);
  // Through the corner of a lone occupied cell: enters it at its lower-left corner.
  OccupancyGrid lone(kGeometry, Occupancy::Free);
  lone.set(8, 6, Occupancy::Occupied);  // lower-left corner (1.8, 0.1)
  EXPECT_NEAR(castRay(lone, 1.45, -0.25, kPi / 4, 5.0), std::hypot(0.35, 0.35), 1e-9);
}

TEST(RayCasterTest, RespectsMaxRange) {
  const OccupancyGrid column = wallColumn(15);
  EXPECT_EQ(castRay(column, 1.23, 0.0, 0.0, 1.0), 1.0);
  EXPECT_NEAR(castRay(column, 1.23, 0.0, 0.0, 1.28), 1.27, 1e-12);
  EXPECT_NEAR(castRay(column, 1.23, 0.0, 0.0, kInf), 1.27, 1e-12);
  EXPECT_EQ(castRay(OccupancyGrid(kGeometry, Occupancy::Free), 1.23, 0.0, 0.0, kInf), kInf);
}

TEST(RayCasterTest, StartsInsideOrOnTheBoundaryOfAnObstacle) {
  const OccupancyGrid column = wallColumn(15);
  EXPECT_EQ(castRay(column, 2.55, 0.0, 0.0, 5.0), 0.0);
  EXPECT_EQ(castRay(column, 2.55, 0.0, kPi, 5.0), 0.0);
  // Left face x = 2.5 belongs to the wall cell; the right face x = 2.6 to the free cell after.
  EXPECT_EQ(castRay(column, 2.5, 0.0, kPi, 5.0), 0.0);
  EXPECT_NEAR(castRay(column, 2.6, 0.0, kPi, 5.0), 0.0, 1e-12);
  EXPECT_EQ(castRay(column, 2.6, 0.0, 0.0, 5.0), 5.0);
  // A ray that starts on a cell boundary in free space.
  EXPECT_NEAR(castRay(column, 2.0, 0.0, 0.0, 5.0), 0.5, 1e-12);
}

TEST(RayCasterTest, RaysLeavingOrEnteringTheGrid) {
  const OccupancyGrid free_map(kGeometry, Occupancy::Free);
  EXPECT_EQ(castRay(free_map, 2.0, 0.0, 0.7, 10.0), 10.0);
  EXPECT_EQ(castRay(free_map, -5.0, 0.0, kPi, 10.0), 10.0);
  const OccupancyGrid border = wallColumn(0);  // x in [1.0, 1.1)
  EXPECT_NEAR(castRay(border, -2.0, 0.1, 0.0, 10.0), 3.0, 1e-12);
  EXPECT_EQ(castRay(border, -2.0, 0.1, kPi / 2, 10.0), 10.0);
  EXPECT_EQ(castRay(border, -2.0, 0.1, 0.0, 2.9), 2.9);
  // Unknown cells do not stop a ray.
  EXPECT_EQ(castRay(OccupancyGrid(kGeometry, Occupancy::Unknown), 2.0, 0.0, 0.0, 3.0), 3.0);
}

TEST(RayCasterTest, ZeroLengthRay) {
  const OccupancyGrid column = wallColumn(15);
  EXPECT_EQ(castRay(column, 1.5, 0.0, 0.0, 0.0), 0.0);
  EXPECT_EQ(castRay(column, 2.55, 0.0, 0.0, 0.0), 0.0);
}

TEST(RayCasterTest, RejectsBadArguments) {
  const OccupancyGrid map(kGeometry, Occupancy::Free);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(castRay(map, nan, 0.0, 0.0, 1.0), ConfigError);
  EXPECT_THROW(castRay(map, 1.5, kInf, 0.0, 1.0), ConfigError);
  EXPECT_THROW(castRay(map, 1.5, 0.0, nan, 1.0), ConfigError);
  EXPECT_THROW(castRay(map, 1.5, 0.0, 0.0, -1.0), ConfigError);
  EXPECT_THROW(castRay(map, 1.5, 0.0, 0.0, nan), ConfigError);
  EXPECT_EQ(castRay(OccupancyGrid(), 0.0, 0.0, 0.0, 4.0), 4.0);
}

TEST(RayCasterTest, AgreesWithFineMarchingOnRandomMaps) {
  const OccupancyGrid map = test::randomGrid(kGeometry, 0.08, 31);
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> px(0.8, 3.2);
  std::uniform_real_distribution<double> py(-0.7, 0.7);
  std::uniform_real_distribution<double> pa(-kPi, kPi);
  constexpr double kMaxRange = 1.5;
  constexpr double kStep = 1e-4;  // metres, a thousandth of a cell
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double x = px(rng), y = py(rng), a = pa(rng);
    const double c = std::cos(a), s = std::sin(a);
    const double r = castRay(map, x, y, a, kMaxRange);
    SCOPED_TRACE(::testing::Message() << "ray from (" << x << ", " << y << ") at " << a);
    ASSERT_GE(r, 0.0);
    ASSERT_LE(r, kMaxRange);
    // Nothing occupied before r...
    for (double d = 0.0; d < r - 1e-9; d += kStep) {
      ASSERT_NE(map.atWorld(x + d * c, y + d * s), Occupancy::Occupied) << "at " << d;
    }
    // ...and, for a hit, occupied right after it.
    if (r < kMaxRange) {
      ++hits;
      ASSERT_EQ(map.atWorld(x + (r + 1e-9) * c, y + (r + 1e-9) * s), Occupancy::Occupied);
    }
  }
  EXPECT_GT(hits, 50);
}

}  // namespace
}  // namespace bioloc
