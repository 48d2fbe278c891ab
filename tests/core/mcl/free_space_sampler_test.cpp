#include "bioloc/core/mcl/free_space_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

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

TEST(FreeSpaceSampler, MaskWithoutFreeCellsIsAConfigError) {
  EXPECT_THROW(FreeSpaceSampler{maskWithFreeCells({})}, ConfigError);
}

}  // namespace
}  // namespace bioloc::mcl
