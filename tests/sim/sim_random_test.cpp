#include "bioloc/frontend/sim/sim_random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "bioloc/core/error.hpp"
#include "sim/sim_test_support.hpp"

namespace bioloc::sim {
namespace {

constexpr std::size_t kDraws = 200000;

TEST(SimRandom, SameSeedGivesSameSequenceAndOtherSeedsDiffer) {
  SimRandom a(42);
  SimRandom b(42);
  SimRandom c(43);
  int differences = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.gaussian();
    EXPECT_EQ(x, b.gaussian());
    differences += x != c.gaussian() ? 1 : 0;
  }
  EXPECT_GT(differences, 95);
}

TEST(SimRandom, StreamsOfOneSeedAreIndependentSequences) {
  SimRandom s1 = SimRandom::forStream(7, 1);
  SimRandom s1_again = SimRandom::forStream(7, 1);
  SimRandom s2 = SimRandom::forStream(7, 2);
  SimRandom other_seed = SimRandom::forStream(8, 1);
  int same_as_s2 = 0;
  int same_as_other = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = s1.bits();
    EXPECT_EQ(x, s1_again.bits());
    same_as_s2 += x == s2.bits() ? 1 : 0;
    same_as_other += x == other_seed.bits() ? 1 : 0;
  }
  EXPECT_EQ(same_as_s2, 0);
  EXPECT_EQ(same_as_other, 0);
}

// The documented algorithm, recomputed from the standard engine (whose output the C++
// standard fixes): uniforms from the top 53 bits, Box–Muller cosine then sine.
TEST(SimRandom, GaussianIsBoxMullerOnTheStandardEngine) {
  std::mt19937_64 engine(2024);
  SimRandom rng(2024);
  for (int pair = 0; pair < 50; ++pair) {
    const double u1 = 1.0 - static_cast<double>(engine() >> 11) / 9007199254740992.0;
    const double u2 = static_cast<double>(engine() >> 11) / 9007199254740992.0;
    const double r = std::sqrt(-2.0 * std::log(u1));
    EXPECT_EQ(rng.gaussian(), r * std::cos(2.0 * std::numbers::pi * u2));
    EXPECT_EQ(rng.gaussian(), r * std::sin(2.0 * std::numbers::pi * u2));
  }
}

TEST(SimRandom, UniformHasTheMomentsOfU01) {
  SimRandom rng(1);
  std::vector<double> draws(kDraws);
  for (double& d : draws) {
    d = rng.uniform();
    ASSERT_GE(d, 0.0);
    ASSERT_LT(d, 1.0);
  }
  const test::Moments m = test::moments(draws);
  EXPECT_NEAR(m.mean, 0.5, test::meanTolerance(1.0 / 12.0, kDraws));
  // Var of a U(0,1) sample variance is (1/80 - 1/144)/n.
  EXPECT_NEAR(m.variance, 1.0 / 12.0, 5.0 * std::sqrt((1.0 / 80 - 1.0 / 144) / kDraws));
  SimRandom ranged(2);
  for (int i = 0; i < 1000; ++i) {
    const double x = ranged.uniform(-3.0, 5.0);
    ASSERT_GE(x, -3.0);
    ASSERT_LT(x, 5.0);
  }
}

TEST(SimRandom, UniformIntCoversItsInclusiveRangeEvenly) {
  SimRandom rng(3);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const int v = rng.uniformInt(-2, 4);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 4);
    ++counts[static_cast<std::size_t>(v + 2)];
  }
  const double p = 1.0 / 7.0;
  for (const int c : counts) EXPECT_NEAR(c, n * p, 5.0 * std::sqrt(n * p * (1 - p)));
  EXPECT_EQ(rng.uniformInt(5, 5), 5);
  EXPECT_THROW((void)rng.uniformInt(3, 2), ConfigError);
}

TEST(SimRandom, GaussianHasStandardNormalMomentsAndTails) {
  SimRandom rng(4);
  std::vector<double> draws(kDraws);
  std::size_t beyond_two = 0;
  for (double& d : draws) {
    d = rng.gaussian();
    beyond_two += std::abs(d) > 2.0 ? 1 : 0;
  }
  const test::Moments m = test::moments(draws);
  EXPECT_NEAR(m.mean, 0.0, test::meanTolerance(1.0, kDraws));
  EXPECT_NEAR(m.variance, 1.0, test::varianceTolerance(1.0, kDraws));
  const double p = std::erfc(2.0 / std::numbers::sqrt2);  // P(|z| > 2)
  EXPECT_NEAR(static_cast<double>(beyond_two), kDraws * p, 5.0 * std::sqrt(kDraws * p * (1 - p)));

  SimRandom scaled(5);
  std::vector<double> shifted(kDraws);
  for (double& d : shifted) d = scaled.gaussian(3.0, 0.5);
  const test::Moments ms = test::moments(shifted);
  EXPECT_NEAR(ms.mean, 3.0, test::meanTolerance(0.25, kDraws));
  EXPECT_NEAR(ms.variance, 0.25, test::varianceTolerance(0.25, kDraws));
}

TEST(SimRandom, BernoulliHitsWithItsProbability) {
  SimRandom rng(6);
  const int n = 100000;
  int hits = 0;
  for (int i = 0; i < n; ++i) hits += rng.bernoulli(0.3) ? 1 : 0;
  EXPECT_NEAR(hits, 0.3 * n, 5.0 * std::sqrt(n * 0.3 * 0.7));
  EXPECT_FALSE(rng.bernoulli(0.0));
  EXPECT_TRUE(rng.bernoulli(1.0));
}

}  // namespace
}  // namespace bioloc::sim
