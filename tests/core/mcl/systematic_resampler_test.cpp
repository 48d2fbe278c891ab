#include "bioloc/core/mcl/systematic_resampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace bioloc::mcl {
namespace {

struct WeightSet {
  std::vector<double> weights;
  std::vector<double> cumulative;
  double total = 0.0;
};

// Random weights with some exact zeros, unnormalised on purpose.
WeightSet randomWeights(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::exponential_distribution<double> exp_dist(1.0);
  WeightSet s;
  for (std::size_t i = 0; i < n; ++i) {
    s.weights.push_back(i % 7 == 3 ? 0.0 : exp_dist(gen));
  }
  s.weights.push_back(0.0);  // a trailing zero must never be drawn either
  s.cumulative.resize(s.weights.size());
  std::partial_sum(s.weights.begin(), s.weights.end(), s.cumulative.begin());
  s.total = s.cumulative.back();
  return s;
}

std::vector<std::size_t> countsOf(const std::vector<std::size_t>& indices, std::size_t n) {
  std::vector<std::size_t> counts(n, 0);
  for (std::size_t i : indices) {
    ++counts[i];
  }
  return counts;
}

TEST(SystematicResample, EveryCountIsWithinOneOfItsExpectation) {
  const WeightSet s = randomWeights(60, 1);
  for (std::size_t n : {1, 17, 100, 1000, 4096}) {
    for (double offset : {0.0, 0.25, 0.5, 0.999999}) {
      std::vector<std::size_t> indices(n);
      systematicResample(s.cumulative, n, offset, indices);
      const auto counts = countsOf(indices, s.weights.size());
      for (std::size_t i = 0; i < s.weights.size(); ++i) {
        const double expected = static_cast<double>(n) * s.weights[i] / s.total;
        EXPECT_LT(std::abs(static_cast<double>(counts[i]) - expected), 1.0 + 1e-9)
            << "n=" << n << " offset=" << offset << " i=" << i;
        if (s.weights[i] == 0.0) {
          EXPECT_EQ(counts[i], 0u);
        }
      }
      EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end()));
    }
  }
}

TEST(SystematicResample, AverageCountOverOffsetsIsExactlyExpected) {
  // Averaged over the uniform offset the count of i is n·wᵢ; midpoints of M strata
  // approximate that average to within 2/M (each count is a step function of the offset
  // with at most two steps).
  const WeightSet s = randomWeights(25, 2);
  constexpr std::size_t kN = 40;
  constexpr int kStrata = 2000;
  std::vector<double> mean_counts(s.weights.size(), 0.0);
  std::vector<std::size_t> indices(kN);
  for (int m = 0; m < kStrata; ++m) {
    systematicResample(s.cumulative, kN, (m + 0.5) / kStrata, indices);
    const auto counts = countsOf(indices, s.weights.size());
    for (std::size_t i = 0; i < counts.size(); ++i) {
      mean_counts[i] += static_cast<double>(counts[i]);
    }
  }
  for (std::size_t i = 0; i < s.weights.size(); ++i) {
    EXPECT_NEAR(mean_counts[i] / kStrata, kN * s.weights[i] / s.total, 2.0 / kStrata + 1e-9);
  }
}

TEST(DrawFromCumulative, FindsTheIntervalByLinearSearch) {
  const WeightSet s = randomWeights(30, 3);
  for (int k = 0; k < 997; ++k) {
    const double u = k / 997.0;
    std::size_t expected = 0;  // first i with u·total < cumulative[i]
    while (!(u * s.total < s.cumulative[expected])) {
      ++expected;
    }
    EXPECT_EQ(drawFromCumulative(s.cumulative, u), expected) << "u=" << u;
  }
  EXPECT_LT(drawFromCumulative(s.cumulative, std::nextafter(1.0, 0.0)), s.weights.size() - 1);
}

TEST(GuideTable, DrawsExactlyWhatBinarySearchDraws) {
  for (unsigned seed : {4u, 5u}) {
    for (std::size_t n : {1, 2, 9, 300}) {
      const WeightSet s = randomWeights(n, seed);
      GuideTable table;
      table.build(s.cumulative);
      std::mt19937_64 gen(seed);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (int k = 0; k < 5000; ++k) {
        const double v = k < 100 ? k / 100.0 : u(gen);
        ASSERT_EQ(table.draw(v), drawFromCumulative(s.cumulative, v)) << "n=" << n << " u=" << v;
      }
      EXPECT_EQ(table.draw(std::nextafter(1.0, 0.0)),
                drawFromCumulative(s.cumulative, std::nextafter(1.0, 0.0)));
    }
  }
}

}  // namespace
}  // namespace bioloc::mcl
