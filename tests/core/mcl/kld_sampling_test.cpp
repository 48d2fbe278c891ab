#include "bioloc/core/mcl/kld_sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "bioloc/core/error.hpp"

namespace bioloc::mcl {
namespace {

// Fox (2003), eq. 12, written out here from the paper rather than from the implementation.
double foxBound(double k, double epsilon, double z) {
  const double a = 2.0 / (9.0 * (k - 1.0));
  return (k - 1.0) / (2.0 * epsilon) * std::pow(1.0 - a + std::sqrt(a) * z, 3.0);
}

TEST(KldSampleBound, MatchesFoxFormulaForSeveralBinCounts) {
  constexpr std::size_t kHuge = 100000000;
  for (std::size_t k : {2, 3, 7, 10, 50, 100, 1000, 20000}) {
    for (double z : {0.99, 2.3263478740408408, 3.0}) {
      const double expected = std::ceil(foxBound(static_cast<double>(k), 0.05, z));
      EXPECT_EQ(kldSampleBound(k, 0.05, z, 1, kHuge), static_cast<std::size_t>(expected))
          << "k=" << k << " z=" << z;
    }
  }
}

TEST(KldSampleBound, ApproximatesTheChiSquareQuantile) {
  // Fox: n = χ²_{k-1, 1-δ} / (2ε). Tabulated 0.99 quantiles of χ² with 10, 50, 100 dof.
  const struct {
    std::size_t dof;
    double chi2;
  } table[] = {{10, 23.209}, {50, 76.154}, {100, 135.807}};
  for (const auto& row : table) {
    const auto n = static_cast<double>(
        kldSampleBound(row.dof + 1, 0.05, kldZFromProbability(0.99), 1, 100000000));
    EXPECT_NEAR(n, row.chi2 / (2.0 * 0.05), 0.005 * n) << "dof=" << row.dof;
  }
}

TEST(KldSampleBound, ClampsToMinAndMax) {
  const std::size_t raw = kldSampleBound(100, 0.05, 2.33, 1, 100000000);
  EXPECT_EQ(kldSampleBound(100, 0.05, 2.33, raw + 10, raw + 100), raw + 10);
  EXPECT_EQ(kldSampleBound(100, 0.05, 2.33, 10, raw - 10), raw - 10);
  EXPECT_EQ(kldSampleBound(100, 0.05, 2.33, 10, raw + 10), raw);
}

TEST(KldSampleBound, OneOrNoBinGivesMaxParticlesAsAmcl) {
  EXPECT_EQ(kldSampleBound(0, 0.05, 2.33, 500, 2000), 2000u);
  EXPECT_EQ(kldSampleBound(1, 0.05, 2.33, 500, 2000), 2000u);
}

TEST(KldSampleBound, GrowsWithBinCount) {
  std::size_t previous = 0;
  for (std::size_t k = 2; k < 5000; k += 37) {
    const std::size_t n = kldSampleBound(k, 0.05, 2.33, 1, 100000000);
    EXPECT_GT(n, previous);
    previous = n;
  }
}

TEST(InverseNormalCdf, KnownQuantiles) {
  EXPECT_NEAR(kldZFromProbability(0.99), 2.3263478740408408, 1e-13);
  EXPECT_NEAR(inverseNormalCdf(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(inverseNormalCdf(0.5), 0.0, 1e-15);
  EXPECT_NEAR(inverseNormalCdf(0.8413447460685429), 1.0, 1e-12);
}

TEST(InverseNormalCdf, RoundTripsThroughTheCdfInBothTails) {
  for (double p : {1e-300, 1e-12, 1e-5, 0.001, 0.02, 0.03, 0.2, 0.5, 0.7, 0.97, 0.98, 0.999}) {
    const double x = inverseNormalCdf(p);
    const double back = 0.5 * std::erfc(-x / std::numbers::sqrt2);
    EXPECT_NEAR(back / p, 1.0, 1e-12) << "p=" << p;
    if (p >= 1e-12) {  // below that, 1 - p rounds to 1
      EXPECT_NEAR(inverseNormalCdf(1.0 - p), -x, 1e-4 * std::max(1.0, std::abs(x))) << "p=" << p;
    }
  }
}

TEST(InverseNormalCdf, RejectsNonProbabilities) {
  EXPECT_THROW((void)inverseNormalCdf(0.0), ConfigError);
  EXPECT_THROW((void)inverseNormalCdf(1.0), ConfigError);
  EXPECT_THROW((void)inverseNormalCdf(-0.5), ConfigError);
  EXPECT_THROW((void)inverseNormalCdf(std::numeric_limits<double>::quiet_NaN()), ConfigError);
}

TEST(KldBin, HalfMetreAndTenDegreeCells) {
  const double deg = std::numbers::pi / 180.0;
  EXPECT_EQ(kldBinOf({0.01, 0.01, 0.5 * deg}), kldBinOf({0.49, 0.49, 9.5 * deg}));
  EXPECT_NE(kldBinOf({0.49, 0.1, 0.0}), kldBinOf({0.51, 0.1, 0.0}));
  EXPECT_NE(kldBinOf({0.1, 0.49, 0.0}), kldBinOf({0.1, 0.51, 0.0}));
  EXPECT_NE(kldBinOf({0.1, 0.1, 9.5 * deg}), kldBinOf({0.1, 0.1, 10.5 * deg}));
  EXPECT_EQ(kldBinOf({-0.1, -0.6, 0.0}).ix, -1);
  EXPECT_EQ(kldBinOf({-0.1, -0.6, 0.0}).iy, -2);
}

TEST(KldBin, HeadingWrapsAtPi) {
  const KldBin at_pi = kldBinOf({0.0, 0.0, std::numbers::pi});
  EXPECT_EQ(at_pi, kldBinOf({0.0, 0.0, -std::numbers::pi + 1e-9}));
  EXPECT_EQ(at_pi, kldBinOf({0.0, 0.0, 3.0 * std::numbers::pi}));
  EXPECT_GE(at_pi.itheta, 0);
  EXPECT_LT(at_pi.itheta, kKldThetaBins);
  EXPECT_EQ(kldBinOf({0.0, 0.0, std::numbers::pi - 1e-9}).itheta, kKldThetaBins - 1);
}

TEST(KldBin, PackingRoundTripsAndSeparatesBins) {
  for (int ix : {-1000000, -3, 0, 5, 999999}) {
    for (int iy : {-1000000, -1, 0, 7, 999999}) {
      for (int it : {0, 17, 35}) {
        const KldBin bin{ix, iy, it};
        EXPECT_EQ(unpackKldBin(packKldBin(bin)), bin);
      }
    }
  }
  EXPECT_NE(packKldBin({1, 0, 0}), packKldBin({0, 1, 0}));
  EXPECT_NE(packKldBin({0, 1, 0}), packKldBin({0, 0, 1}));
}

}  // namespace
}  // namespace bioloc::mcl
