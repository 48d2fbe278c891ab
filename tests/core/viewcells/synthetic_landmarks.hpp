#pragma once

// Synthetic corner layouts for the view-cell tests and benchmark: the corners of a few
// randomly placed and oriented boxes plus scattered single corners, as a LiDAR sees them
// in a cluttered room, with noise, dropped corners and spurious ones on demand.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "bioloc/core/mcl/counter_rng.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/viewcells/landmark.hpp"

namespace bioloc::test {

/// A sequential generator on SplitMix64 (the standard distributions differ between standard
/// libraries, so the tests draw their own numbers).
class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : state_(mcl::splitMix64(seed)) {}
  double uniform() {
    state_ = mcl::splitMix64(state_);
    return static_cast<double>(state_ >> 11U) * 0x1.0p-53;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform()));
    return radius * std::cos(2.0 * std::numbers::pi * uniform());
  }
  std::size_t index(std::size_t n) {
    const auto i = static_cast<std::size_t>(uniform() * static_cast<double>(n));
    return i < n ? i : n - 1;
  }

 private:
  std::uint64_t state_;
};

/// Corners closer than this are merged by a real extractor's non-maximum suppression.
inline constexpr double kMinCornerSeparation = 0.3;

inline bool farFromAll(const std::vector<Eigen::Vector2f>& corners, double x, double y) {
  for (const Eigen::Vector2f& c : corners) {
    if (std::hypot(c.x() - x, c.y() - y) < kMinCornerSeparation) return false;
  }
  return true;
}

/// About `count` corners in a 16 m × 12 m area around the robot: box corners first, then
/// scattered single corners.
inline Landmark randomLayout(std::uint64_t seed, std::size_t count) {
  TestRng rng(seed);
  Landmark landmark;
  std::vector<Eigen::Vector2f>& corners = landmark.corners;
  const std::size_t boxes = count / 6;
  for (std::size_t b = 0; b < boxes; ++b) {
    const double cx = rng.uniform(-6.5, 6.5);
    const double cy = rng.uniform(-4.5, 4.5);
    const double hx = rng.uniform(0.3, 1.5);
    const double hy = rng.uniform(0.3, 1.5);
    const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
    for (const auto& [sx, sy] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const double x = cx + std::cos(a) * sx * hx - std::sin(a) * sy * hy;
      const double y = cy + std::sin(a) * sx * hx + std::cos(a) * sy * hy;
      if (corners.size() < count && farFromAll(corners, x, y)) {
        corners.emplace_back(static_cast<float>(x), static_cast<float>(y));
      }
    }
  }
  while (corners.size() < count) {
    const double x = rng.uniform(-8.0, 8.0);
    const double y = rng.uniform(-6.0, 6.0);
    if (farFromAll(corners, x, y))
      corners.emplace_back(static_cast<float>(x), static_cast<float>(y));
  }
  return landmark;
}

/// The corners p expressed in the frame `frame`: frame⁻¹ ⊕ p.
inline Landmark seenFrom(const Landmark& landmark, const Pose2D& frame) {
  const Pose2D inv = inverse(frame);
  Landmark out;
  for (const Eigen::Vector2f& c : landmark.corners) {
    const Pose2D p = compose(inv, {c.x(), c.y(), 0.0});
    out.corners.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  }
  return out;
}

/// Adds Gaussian noise (sigma metres per axis), drops `drop_share` of the corners and adds
/// `outlier_share` (of the original count) spurious corners in the same area.
inline Landmark perturb(const Landmark& landmark, double sigma, double drop_share,
                        double outlier_share, std::uint64_t seed) {
  TestRng rng(seed);
  const std::size_t n = landmark.corners.size();
  const auto drops = static_cast<std::size_t>(std::lround(drop_share * static_cast<double>(n)));
  const auto outliers =
      static_cast<std::size_t>(std::lround(outlier_share * static_cast<double>(n)));
  std::vector<bool> dropped(n, false);
  for (std::size_t d = 0; d < drops;) {
    const std::size_t i = rng.index(n);
    if (!dropped[i]) {
      dropped[i] = true;
      ++d;
    }
  }
  Landmark out;
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& c = landmark.corners[i];
    min_x = std::min(min_x, static_cast<double>(c.x()));
    max_x = std::max(max_x, static_cast<double>(c.x()));
    min_y = std::min(min_y, static_cast<double>(c.y()));
    max_y = std::max(max_y, static_cast<double>(c.y()));
    if (!dropped[i]) {
      out.corners.emplace_back(static_cast<float>(c.x() + sigma * rng.normal()),
                               static_cast<float>(c.y() + sigma * rng.normal()));
    }
  }
  for (std::size_t o = 0; o < outliers;) {
    const double x = rng.uniform(min_x, max_x);
    const double y = rng.uniform(min_y, max_y);
    if (farFromAll(out.corners, x, y) && farFromAll(landmark.corners, x, y)) {
      out.corners.emplace_back(static_cast<float>(x), static_cast<float>(y));
      ++o;
    }
  }
  return out;
}

}  // namespace bioloc::test
