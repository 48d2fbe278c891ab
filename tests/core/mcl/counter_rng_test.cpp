#include "bioloc/core/mcl/counter_rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace bioloc::mcl {
namespace {

constexpr std::size_t kSamples = 200000;

TEST(CounterRng, SameKeyGivesSameNumber) {
  const CounterRng a(42);
  const CounterRng b(42);
  EXPECT_EQ(a.bits(3, RngStream::Motion, 17, 2), b.bits(3, RngStream::Motion, 17, 2));
}

TEST(CounterRng, EveryKeyComponentChangesTheNumber) {
  const CounterRng rng(42);
  const std::uint64_t base = rng.bits(3, RngStream::Motion, 17, 2);
  EXPECT_NE(base, CounterRng(43).bits(3, RngStream::Motion, 17, 2));
  EXPECT_NE(base, rng.bits(4, RngStream::Motion, 17, 2));
  EXPECT_NE(base, rng.bits(3, RngStream::InitPose, 17, 2));
  EXPECT_NE(base, rng.bits(3, RngStream::Motion, 18, 2));
  EXPECT_NE(base, rng.bits(3, RngStream::Motion, 17, 3));
}

TEST(CounterRng, UniformHasTheMomentsOfU01) {
  const CounterRng rng(7);
  double sum = 0.0;
  double sum_sq = 0.0;
  double lag_product = 0.0;
  double previous = 0.5;
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double u = rng.uniform(1, RngStream::Motion, i, 0);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
    lag_product += (u - 0.5) * (previous - 0.5);
    previous = u;
  }
  const auto n = static_cast<double>(kSamples);
  // Mean 1/2 (sd of the sample mean 1/sqrt(12 n)), variance 1/12, no lag-1 correlation.
  EXPECT_NEAR(sum / n, 0.5, 5.0 / std::sqrt(12.0 * n));
  EXPECT_NEAR(sum_sq / n - (sum / n) * (sum / n), 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));
  EXPECT_NEAR(lag_product / n, 0.0, 5.0 / (12.0 * std::sqrt(n)));
}

TEST(CounterRng, NormalHasTheMomentsOfN01) {
  const CounterRng rng(11);
  double m1 = 0.0;
  double m2 = 0.0;
  double m4 = 0.0;
  std::size_t beyond_two = 0;
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double z = rng.normal(5, RngStream::InitPose, i, 1);
    m1 += z;
    m2 += z * z;
    m4 += z * z * z * z;
    beyond_two += std::abs(z) > 2.0 ? 1 : 0;
  }
  const auto n = static_cast<double>(kSamples);
  EXPECT_NEAR(m1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  // P(|Z| > 2) = erfc(sqrt 2).
  const double p2 = std::erfc(std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(beyond_two) / n, p2, 5.0 * std::sqrt(p2 * (1 - p2) / n));
}

TEST(CounterRng, NormalPairHasUncorrelatedUnitComponents) {
  const StreamDraws stream = CounterRng(3).stream(9, RngStream::Motion);
  double sa = 0.0;
  double sb = 0.0;
  double sab = 0.0;
  for (std::size_t i = 0; i < kSamples; ++i) {
    const auto [a, b] = stream.at(i).normalPair(0);
    sa += a * a;
    sb += b * b;
    sab += a * b;
  }
  const double n = static_cast<double>(kSamples);
  EXPECT_NEAR(sa / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sb / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sab / n, 0.0, 5.0 / std::sqrt(n));
}

TEST(CounterRng, StreamShortcutMatchesTheFullKey) {
  const CounterRng rng(5);
  EXPECT_EQ(rng.stream(2, RngStream::RecoveryPose).at(8).bits(1),
            rng.bits(2, RngStream::RecoveryPose, 8, 1));
  EXPECT_EQ(rng.stream(2, RngStream::RecoveryPose).at(8).uniform(3),
            rng.uniform(2, RngStream::RecoveryPose, 8, 3));
}

}  // namespace
}  // namespace bioloc::mcl
