#include "bioloc/core/mcl/kld_sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc::mcl {

namespace {

constexpr int kAxisBits = 21;
constexpr int kThetaBits = 6;
constexpr std::int64_t kAxisOffset = std::int64_t{1} << (kAxisBits - 1);
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << kAxisBits) - 1;
constexpr std::uint64_t kThetaMask = (std::uint64_t{1} << kThetaBits) - 1;

int axisBin(double v) {
  // Clamped so that packing stays well defined even for a particle far off any map.
  const double b = std::floor(v * (1.0 / kKldBinXy));
  return static_cast<int>(
      std::clamp(b, static_cast<double>(-kAxisOffset), static_cast<double>(kAxisOffset - 1)));
}

double polynomial(const double* c, int n, double x) {
  double r = c[0];
  for (int i = 1; i < n; ++i) {
    r = r * x + c[i];
  }
  return r;
}

// Rational approximation of Φ⁻¹ by P. J. Acklam (relative error < 1.15e-9), refined below.
double acklamInverseNormal(double p) {
  static constexpr std::array<double, 6> a = {-3.969683028665376e+01, 2.209460984245205e+02,
                                              -2.759285104469687e+02, 1.383577518672690e+02,
                                              -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr std::array<double, 6> b = {-5.447609879822406e+01, 1.615858368580409e+02,
                                              -1.556989798598866e+02, 6.680131188771972e+01,
                                              -1.328068155288572e+01, 1.0};
  static constexpr std::array<double, 6> c = {-7.784894002430293e-03, -3.223964580411365e-01,
                                              -2.400758277161838e+00, -2.549732539343734e+00,
                                              4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr std::array<double, 5> d = {7.784695709041462e-03, 3.224671290700398e-01,
                                              2.445134137142996e+00, 3.754408661907416e+00, 1.0};
  constexpr double kLow = 0.02425;
  if (p < kLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return polynomial(c.data(), 6, q) / polynomial(d.data(), 5, q);
  }
  if (p > 1.0 - kLow) {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    return -polynomial(c.data(), 6, q) / polynomial(d.data(), 5, q);
  }
  const double q = p - 0.5;
  const double r = q * q;
  return polynomial(a.data(), 6, r) * q / polynomial(b.data(), 6, r);
}

}  // namespace

KldBin kldBinOf(const Pose2D& pose) {
  constexpr double kBinsPerRadian = 1.0 / kKldBinTheta;
  const double t = std::floor((wrapAngle(pose.theta) + std::numbers::pi) * kBinsPerRadian);
  int itheta = static_cast<int>(t) % kKldThetaBins;  // θ = π lands in the bin of -π
  if (itheta < 0) {
    itheta += kKldThetaBins;
  }
  return {axisBin(pose.x), axisBin(pose.y), itheta};
}

std::uint64_t packKldBin(const KldBin& bin) {
  const auto x = static_cast<std::uint64_t>(bin.ix + kAxisOffset) & kAxisMask;
  const auto y = static_cast<std::uint64_t>(bin.iy + kAxisOffset) & kAxisMask;
  const auto t = static_cast<std::uint64_t>(bin.itheta) & kThetaMask;
  return (x << (kAxisBits + kThetaBits)) | (y << kThetaBits) | t;
}

KldBin unpackKldBin(std::uint64_t key) {
  const auto x = static_cast<std::int64_t>((key >> (kAxisBits + kThetaBits)) & kAxisMask);
  const auto y = static_cast<std::int64_t>((key >> kThetaBits) & kAxisMask);
  return {static_cast<int>(x - kAxisOffset), static_cast<int>(y - kAxisOffset),
          static_cast<int>(key & kThetaMask)};
}

std::size_t kldSampleBound(std::size_t occupied_bins, double kld_err, double kld_z,
                           std::size_t min_particles, std::size_t max_particles) {
  if (occupied_bins <= 1) {
    return max_particles;
  }
  const auto k1 = static_cast<double>(occupied_bins - 1);
  const double b = 2.0 / (9.0 * k1);
  const double x = 1.0 - b + std::sqrt(b) * kld_z;
  const double n = std::ceil(k1 / (2.0 * kld_err) * x * x * x);
  if (!(n > static_cast<double>(min_particles))) {
    return min_particles;  // also catches NaN
  }
  if (n >= static_cast<double>(max_particles)) {
    return max_particles;
  }
  return static_cast<std::size_t>(n);
}

double inverseNormalCdf(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw ConfigError("normal quantile needs a probability in (0, 1), got " + std::to_string(p));
  }
  double x = acklamInverseNormal(p);
  // Halley steps on Φ(x) - p; Φ via erfc keeps full precision in both tails.
  for (int i = 0; i < 2; ++i) {
    const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
    const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
    x -= u / (1.0 + 0.5 * x * u);
  }
  return x;
}

}  // namespace bioloc::mcl
