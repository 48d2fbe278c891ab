#include "bioloc/core/posecell/activity_init.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "bioloc/core/posecell/packet_estimator.hpp"

namespace bioloc::posecell {
namespace {

GridGeometry mapGeometry() {
  GridGeometry map;
  map.origin_x = -2.0;
  map.origin_y = 1.0;
  map.resolution = 0.05;
  map.width = 200;
  map.height = 160;
  return map;
}

TEST(GaussianInitialization, SampleStatisticsMatchTheRequestedGaussian) {
  const PoseCellGeometry g = PoseCellGeometry::covering(mapGeometry(), 0.1, std::numbers::pi / 36);
  BrickField field(g);
  const Pose2D mean{3.0, 4.5, 3.0};  // near the +-pi seam on purpose
  const double sxy = 0.4;
  const double st = 0.2;
  initializeGaussianActivity(field, mean, sxy, st, 40000, 9);
  EXPECT_NEAR(field.sum(), 1.0, 1e-5);
  double mx = 0.0, my = 0.0, sc = 0.0, ss = 0.0;
  field.forEachActive([&](int x, int y, int t, float v) {
    mx += v * g.centerX(x);
    my += v * g.centerY(y);
    sc += v * std::cos(g.centerTheta(t));
    ss += v * std::sin(g.centerTheta(t));
  });
  const double mt = std::atan2(ss, sc);
  double vx = 0.0, vt = 0.0;
  field.forEachActive([&](int x, int, int t, float v) {
    vx += v * (g.centerX(x) - mx) * (g.centerX(x) - mx);
    vt += v * std::pow(normalizeAngle(g.centerTheta(t) - mt), 2);
  });
  // Cell centres add the quantization variance k^2 / 12; 40000 samples: ~1% error.
  // Flooring to a cell and taking its centre is unbiased for a spread much wider than k.
  EXPECT_NEAR(mx, mean.x, 0.01);
  EXPECT_NEAR(my, mean.y, 0.01);
  EXPECT_NEAR(normalizeAngle(mt - mean.theta), 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(vx), std::sqrt(sxy * sxy + 0.01 / 12.0), 0.01);
  EXPECT_NEAR(std::sqrt(vt), std::sqrt(st * st + g.cell_size_theta * g.cell_size_theta / 12.0),
              0.01);
}

TEST(GaussianInitialization, SameSeedSameActivity) {
  const PoseCellGeometry g = PoseCellGeometry::covering(mapGeometry(), 0.1, std::numbers::pi / 36);
  BrickField a(g), b(g);
  initializeGaussianActivity(a, {1.0, 3.0, 0.2}, 0.3, 0.1, 500, 4);
  initializeGaussianActivity(b, {1.0, 3.0, 0.2}, 0.3, 0.1, 500, 4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < kBrickCells; ++k) ASSERT_EQ(a.data(i)[k], b.data(i)[k]);
  }
}

TEST(UniformInitialization, FillsEveryFreeCellAtEveryHeading) {
  const GridGeometry map = mapGeometry();
  Grid2D<std::uint8_t> mask(map, 0);
  // Free: a disc and a rectangle, brute-force.
  for (int iy = 0; iy < map.height; ++iy) {
    for (int ix = 0; ix < map.width; ++ix) {
      const double x = map.cellCenterX(ix);
      const double y = map.cellCenterY(iy);
      const bool disc = std::hypot(x - 2.0, y - 4.0) < 2.5;
      const bool box = x > 5.0 && x < 7.7 && y > 1.3 && y < 2.0;
      mask.at(ix, iy) = disc || box ? 1 : 0;
    }
  }
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, std::numbers::pi / 30);
  std::size_t free_xy = 0;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const CellIndex c = map.worldToCell(g.centerX(ix), g.centerY(iy));
      if (map.contains(c) && mask.at(c.ix, c.iy) != 0) ++free_xy;
    }
  }
  ASSERT_GT(free_xy, 1000u);
  BrickField field(g);
  const std::size_t count = initializeUniformActivity(field, freeCells(g, mask));
  EXPECT_EQ(count, free_xy * static_cast<std::size_t>(g.ntheta));
  EXPECT_EQ(field.activeCellCount(), count);
  EXPECT_NEAR(field.sum(), 1.0, 1e-5);
  EXPECT_FLOAT_EQ(field.maxValue(), static_cast<float>(1.0 / static_cast<double>(count)));
}

// Each network cell is free when the mask cell under its centre is: checked cell by cell
// against worldToCell, on a mask that neither aligns with the network nor covers it, for one
// thread and for four.
TEST(FreeCells, AreTheMaskCellsUnderTheCentresOnAnyThreadCount) {
  GridGeometry map;
  map.origin_x = -3.013;
  map.origin_y = 2.071;
  map.resolution = 0.03;
  map.width = 811;
  map.height = 437;
  GridGeometry mask_geometry = map;
  mask_geometry.origin_x += 0.4;  // part of the network lies off the mask
  mask_geometry.origin_y -= 0.25;
  Grid2D<std::uint8_t> mask(mask_geometry, 0);
  std::mt19937 gen(8);
  std::bernoulli_distribution free(0.6);
  for (std::uint8_t& c : mask.cells) c = free(gen) ? 1 : 0;
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, std::numbers::pi / 36.0);
  std::vector<std::uint8_t> one;
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = freeCells(g, mask);
  }
  tbb::task_arena arena(4);
  const std::vector<std::uint8_t> four = arena.execute([&] { return freeCells(g, mask); });
  EXPECT_EQ(one, four);
  ASSERT_EQ(one.size(), static_cast<std::size_t>(g.nx) * g.ny);
  std::size_t off_mask = 0;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const CellIndex c = mask_geometry.worldToCell(g.centerX(ix), g.centerY(iy));
      const bool on = mask_geometry.contains(c);
      off_mask += on ? 0 : 1;
      const std::uint8_t expected = on && mask.cells[mask_geometry.offset(c)] != 0 ? 1 : 0;
      ASSERT_EQ(one[static_cast<std::size_t>(iy) * g.nx + ix], expected) << ix << " " << iy;
    }
  }
  EXPECT_GT(off_mask, 0U);
}

TEST(Injection, SplitsTrilinearlyAndKeepsTheCentroid) {
  const PoseCellGeometry g = PoseCellGeometry::covering(mapGeometry(), 0.1, std::numbers::pi / 36);
  BrickField field(g);
  const Pose2D pose{1.234, 3.371, -0.4};
  injectActivity(field, pose, 0.5);
  EXPECT_EQ(field.activeCellCount(), 8u);
  EXPECT_NEAR(field.sum(), 0.5, 1e-6);
  PacketEstimator estimator;
  const PacketEstimate e = estimator.estimate(field, 0.0f);
  EXPECT_NEAR(e.pose.x, pose.x, 1e-6);
  EXPECT_NEAR(e.pose.y, pose.y, 1e-6);
  EXPECT_NEAR(e.pose.theta, pose.theta, 1e-3);  // circular vs linear mean of two bins
}

}  // namespace
}  // namespace bioloc::posecell
