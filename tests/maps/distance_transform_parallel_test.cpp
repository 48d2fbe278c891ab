// The parallel distance transform and the grids built on it: the same bits on any number of
// threads, exact against a brute force on maps wide and tall enough to span many column
// strips and row tasks, and the bounded transform exact wherever it promises to be.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "bioloc/core/distance_transform.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "maps/map_test_support.hpp"

namespace bioloc {
namespace {

template <typename T>
void expectSameBits(const Grid2D<T>& a, const Grid2D<T>& b) {
  ASSERT_EQ(a.cells.size(), b.cells.size());
  EXPECT_EQ(std::memcmp(a.cells.data(), b.cells.data(), a.cells.size() * sizeof(T)), 0);
}

// Brute-force squared distances in cells to the nearest Occupied cell (+inf for none).
std::vector<double> bruteForceSquared(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  std::vector<CellIndex> occupied;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (map.at(ix, iy) == Occupancy::Occupied) occupied.push_back({ix, iy});
    }
  }
  std::vector<double> out(g.size(), std::numeric_limits<double>::infinity());
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      double best = std::numeric_limits<double>::infinity();
      for (const CellIndex& o : occupied) {
        const double dx = ix - o.ix;
        const double dy = iy - o.iy;
        best = std::min(best, dx * dx + dy * dy);
      }
      out[g.offset({ix, iy})] = best;
    }
  }
  return out;
}

struct SparseMap {
  int width;
  int height;
  double density;
};

class ParallelDistanceTransform : public ::testing::TestWithParam<SparseMap> {};

TEST_P(ParallelDistanceTransform, IsExactAndTheSameOnAnyThreadCount) {
  const SparseMap c = GetParam();
  for (std::uint32_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(::testing::Message() << c.width << "x" << c.height << " seed " << seed);
    const GridGeometry g{1.5, -2.0, 0.05, c.width, c.height};
    const OccupancyGrid map = test::randomGrid(g, c.density, seed);
    const auto [one, four] = test::onOneAndFourThreads([&] { return distanceToOccupied(map); });
    expectSameBits(one, four);
    const std::vector<double> squared = bruteForceSquared(map);
    for (std::size_t i = 0; i < squared.size(); ++i) {
      const auto expected = static_cast<float>(std::sqrt(squared[i]) * g.resolution);
      ASSERT_EQ(one.cells[i], expected) << "cell " << i;
    }
  }
}

// Wider than one column strip (256) and taller than many row tasks; densities from a few
// obstacles (long empty runs in both passes) to cluttered, and none at all.
INSTANTIATE_TEST_SUITE_P(WideMaps, ParallelDistanceTransform,
                         ::testing::Values(SparseMap{700, 90, 0.0005}, SparseMap{300, 260, 0.002},
                                           SparseMap{613, 37, 0.05}, SparseMap{1, 500, 0.01},
                                           SparseMap{520, 3, 0.0}));

TEST(BoundedDistanceTransform, IsExactBelowTheSiteLimitAndAtLeastTheLimitAbove) {
  const GridGeometry g{0.0, 0.0, 0.1, 420, 150};
  const OccupancyGrid map = test::randomGrid(g, 0.001, 7);
  const std::vector<double> exact = bruteForceSquared(map);
  for (const double limit : {1.0, 50.0, 400.0, 3000.0}) {
    std::vector<double> bounded(g.size(), -1.0);
    forEachSquaredDistanceRow(map, limit, [&](std::size_t iy, const double* squared) {
      std::copy(squared, squared + g.width,
                bounded.begin() + static_cast<std::ptrdiff_t>(iy * g.width));
    });
    std::size_t below = 0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      if (exact[i] < limit) {
        ++below;
        ASSERT_EQ(bounded[i], exact[i]) << "limit " << limit << " cell " << i;
      } else {
        ASSERT_GE(bounded[i], limit) << "limit " << limit << " cell " << i;
      }
    }
    EXPECT_GT(below, 0U) << "limit " << limit;
  }
}

// The field's fast path (a table over the squared distances, sites beyond the clamp left
// out) against the Gaussian of the clamped float distance, cell by cell, bit for bit.
TEST(LikelihoodFieldParallel, EqualsTheGaussianOfTheStoredDistanceOnAnyThreadCount) {
  const GridGeometry g{-4.0, 3.0, 0.05, 610, 230};
  const OccupancyGrid map = test::randomGrid(g, 0.003, 5);
  const Grid2D<float> distance = distanceToOccupied(map);
  // Short and long clamps, and one so long the table gives way to per-cell evaluation.
  for (const LikelihoodFieldParams params :
       {LikelihoodFieldParams{0.1, 1.0}, LikelihoodFieldParams{0.2, 2.0},
        LikelihoodFieldParams{0.3, 0.07}, LikelihoodFieldParams{5.0, 200.0}}) {
    SCOPED_TRACE(::testing::Message()
                 << "sigma " << params.sigma << " max " << params.max_distance);
    const auto [one, four] =
        test::onOneAndFourThreads([&] { return buildLikelihoodField(map, params); });
    expectSameBits(one.values, four.values);
    const double scale = -1.0 / (2.0 * params.sigma * params.sigma);
    const auto max_f = static_cast<float>(params.max_distance);
    for (std::size_t i = 0; i < distance.cells.size(); ++i) {
      const float d = distance.cells[i];
      const double di = d < max_f ? d : params.max_distance;
      ASSERT_EQ(one.values.cells[i], static_cast<float>(std::exp(scale * di * di))) << i;
    }
    EXPECT_EQ(one.outside_value,
              static_cast<float>(std::exp(scale * params.max_distance * params.max_distance)));
  }
}

TEST(OccupancyMaxGridParallel, IsTheTwoByTwoMaxOnAnyThreadCount) {
  const GridGeometry g{0.3, 0.1, 0.05, 333, 177};
  const OccupancyGrid map = test::randomGrid(g, 0.01, 9);
  const auto [one, four] = test::onOneAndFourThreads([&] { return buildOccupancyMaxGrid(map); });
  expectSameBits(one.values, four.values);
  const GridGeometry& s = one.values.geometry;
  for (int jy = 0; jy < s.height; ++jy) {
    for (int jx = 0; jx < s.width; ++jx) {
      bool any = false;
      for (int iy = jy - 1; iy <= jy; ++iy) {
        for (int ix = jx - 1; ix <= jx; ++ix) {
          any = any || (g.contains({ix, iy}) && map.at(ix, iy) == Occupancy::Occupied);
        }
      }
      ASSERT_EQ(one.values.at(jx, jy), any ? 1.0f : 0.0f) << jx << " " << jy;
    }
  }
}

}  // namespace
}  // namespace bioloc
