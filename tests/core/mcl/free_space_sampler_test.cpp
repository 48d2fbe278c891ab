#include "bioloc/core/mcl/free_space_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "bioloc/core/error.hpp"

namespace bioloc::mcl {
namespace {

Grid2D<std::uint8_t> maskWithFreeCells(const std::vector<CellIndex>& free) {
  GridGeometry g;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  g.resolution = 0.25;
  g.width = 8;
  g.height = 6;
  Grid2D<std::uint8_t> mask(g, 0);
  for (const CellIndex& c : free) {
    mask.at(c.ix, c.iy) = 1;
  }
  return mask;
}

TEST(FreeSpaceSampler, SamplesOnlyFreeCellsAndAllOfThemEvenly) {
  const std::vector<CellIndex> free = {{0, 0}, {7, 5}, {3, 2}, {4, 2}};
  const auto mask = maskWithFreeCells(free);
  const FreeSpaceSampler sampler(mask);
  ASSERT_EQ(sampler.freeCellCount(), 4u);

  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kDraws = 40000;
  std::map<std::pair<int, int>, int> hits;
  double theta_sum_cos = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const Pose2D p = sampler.sample(u(gen), u(gen), u(gen), u(gen));
    const CellIndex c = mask.geometry.worldToCell(p.x, p.y);
    ASSERT_TRUE(mask.geometry.contains(c));
    ASSERT_EQ(mask.at(c.ix, c.iy), 1) << p.x << " " << p.y;
    ASSERT_GT(p.theta, -std::numbers::pi);
    ASSERT_LE(p.theta, std::numbers::pi);
    ++hits[{c.ix, c.iy}];
    theta_sum_cos += std::cos(p.theta);
  }
  ASSERT_EQ(hits.size(), 4u);
  const double expected = kDraws / 4.0;
  for (const auto& [cell, count] : hits) {
    EXPECT_NEAR(count, expected, 5.0 * std::sqrt(expected * 0.75));
  }
  EXPECT_NEAR(theta_sum_cos / kDraws, 0.0, 5.0 * std::sqrt(0.5 / kDraws));
}

TEST(FreeSpaceSampler, ExtremeUniformsStayInsideTheCell) {
  const auto mask = maskWithFreeCells({{2, 3}});
  const FreeSpaceSampler sampler(mask);
  const double just_below_one = std::nextafter(1.0, 0.0);
  for (double ux : {0.0, just_below_one}) {
    const Pose2D p = sampler.sample(just_below_one, ux, ux, ux);
    const CellIndex c = mask.geometry.worldToCell(p.x, p.y);
    EXPECT_EQ(c, (CellIndex{2, 3}));
  }
}

// The runs of free cells enumerate exactly the free cells in row-major order (the order the
// samples index), on masks wide and tall enough to split over threads, for any thread count.
TEST(FreeSpaceSampler, FreeCellsAreTheMaskCellsInRowMajorOrderOnAnyThreadCount) {
  GridGeometry g;
  g.resolution = 0.05;
  g.width = 517;
  g.height = 301;
  std::mt19937 gen(3);
  for (const double density : {0.02, 0.5, 0.97}) {
    Grid2D<std::uint8_t> mask(g, 0);
    std::bernoulli_distribution free(density);
    std::vector<CellIndex> expected;
    for (int iy = 0; iy < g.height; ++iy) {
      for (int ix = 0; ix < g.width; ++ix) {
        mask.at(ix, iy) = free(gen) ? 1 : 0;
        if (mask.at(ix, iy) != 0) expected.push_back({ix, iy});
      }
    }
    std::unique_ptr<FreeSpaceSampler> one;
    {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = std::make_unique<FreeSpaceSampler>(mask);
    }
    tbb::task_arena arena(4);
    const auto four = arena.execute([&] { return std::make_unique<FreeSpaceSampler>(mask); });
    ASSERT_EQ(one->freeCellCount(), expected.size());
    ASSERT_EQ(four->freeCellCount(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      ASSERT_EQ(one->freeCell(k), expected[k]) << "density " << density << " k " << k;
      ASSERT_EQ(four->freeCell(k), expected[k]) << "density " << density << " k " << k;
    }
  }
}

TEST(FreeSpaceSampler, MaskWithoutFreeCellsIsAConfigError) {
  EXPECT_THROW(FreeSpaceSampler{maskWithFreeCells({})}, ConfigError);
}

}  // namespace
}  // namespace bioloc::mcl
