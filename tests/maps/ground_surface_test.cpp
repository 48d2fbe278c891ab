// estimateGroundSurface on small hand-made height grids: each step of its recipe.
#include "bioloc/maps/ground_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

Grid2D<float> flat(int n, float z) {
  GridGeometry g;
  g.resolution = 0.1;
  g.width = g.height = n;
  return Grid2D<float>(g, z);
}

GroundSurfaceParams params() {
  GroundSurfaceParams p;
  p.tolerance = 0.1;  // one 0.1 m voxel
  return p;
}

TEST(GroundSurface, APostTopIsNoGround) {
  Grid2D<float> z = flat(21, 0.0f);
  z.at(10, 10) = 2.0f;  // the top of a post, seen from above
  const GroundSurface g = estimateGroundSurface(z, params());
  EXPECT_EQ(g.rejected, 1u);
  EXPECT_FLOAT_EQ(g.height.at(10, 10), 0.0f);
  EXPECT_EQ(g.steep_cells, 0u);  // the post is an object in the band, not a ground step
}

TEST(GroundSurface, ATerraceIsGroundAndItsEdgeIsSteep) {
  Grid2D<float> z = flat(30, 0.0f);
  for (int y = 0; y < 30; ++y) {
    for (int x = 15; x < 30; ++x) z.at(x, y) = 0.5f;
  }
  const GroundSurface g = estimateGroundSurface(z, params());
  EXPECT_EQ(g.rejected, 0u);  // the terrace's edge comes back by growing from its far side
  for (int y = 0; y < 30; ++y) {
    EXPECT_FLOAT_EQ(g.height.at(14, y), 0.0f);
    EXPECT_FLOAT_EQ(g.height.at(15, y), 0.5f);
    EXPECT_EQ(g.steep.at(14, y), 0) << y;  // below the step: drivable
    EXPECT_EQ(g.steep.at(15, y), 1) << y;  // the top of the step
    EXPECT_EQ(g.steep.at(16, y), 0) << y;
  }
}

TEST(GroundSurface, HolesAreFilledUpToTheFillRadius) {
  Grid2D<float> z = flat(40, kNaN);
  for (int y = 0; y < 40; ++y) z.at(0, y) = 1.0f;  // ground seen along one edge only
  GroundSurfaceParams p = params();
  p.smoothing_radius = 0.0;
  p.fill_radius = 0.5;
  const GroundSurface g = estimateGroundSurface(z, p);
  EXPECT_FLOAT_EQ(g.height.at(5, 20), 1.0f);  // 5 cells = 0.5 m away
  EXPECT_TRUE(std::isnan(g.height.at(6, 20)));
  EXPECT_EQ(g.filled, 5u * 40u);
}

TEST(GroundSurface, SteepSlopesAreMarkedGentleOnesAreNot) {
  for (const double degrees : {20.0, 40.0}) {
    Grid2D<float> z = flat(30, 0.0f);
    const double rise = std::tan(degrees * std::acos(-1.0) / 180.0) * 0.1;  // per cell
    for (int y = 0; y < 30; ++y) {
      for (int x = 0; x < 30; ++x) {
        z.at(x, y) = static_cast<float>(0.1 * std::round(x * rise / 0.1));  // voxel steps
      }
    }
    const GroundSurface g = estimateGroundSurface(z, params());
    EXPECT_EQ(g.steep.at(15, 15), degrees > 30.0 ? 1 : 0) << degrees;
  }
}

TEST(GroundSurface, SameInputSameOutputAndBadParametersAreRefused) {
  Grid2D<float> z = flat(25, 0.0f);
  for (int i = 0; i < 25; ++i) z.at(i, (i * 7) % 25) = static_cast<float>(0.1 * (i % 4));
  const GroundSurface a = estimateGroundSurface(z, params());
  const GroundSurface b = estimateGroundSurface(z, params());
  EXPECT_EQ(0, std::memcmp(a.height.cells.data(), b.height.cells.data(),
                           a.height.cells.size() * sizeof(float)));
  EXPECT_EQ(a.steep.cells, b.steep.cells);
  GroundSurfaceParams p = params();
  p.max_slope_deg = 90.0;
  EXPECT_THROW(estimateGroundSurface(z, p), ConfigError);
  p = params();
  p.fill_radius = -1.0;
  EXPECT_THROW(estimateGroundSurface(z, p), ConfigError);
  Grid2D<float> other = flat(3, 0.0f);
  EXPECT_THROW(estimateGroundSurface(z, params(), &other), ConfigError);
}

}  // namespace
}  // namespace bioloc
