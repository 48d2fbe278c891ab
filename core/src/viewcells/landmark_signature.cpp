#include "bioloc/core/viewcells/landmark_signature.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bioloc {

namespace {

bool isFinite(const Eigen::Vector2f& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

LandmarkSignature computeSignature(const Landmark& landmark, double max_pair_distance) {
  LandmarkSignature signature;
  const std::vector<Eigen::Vector2f>& corners = landmark.corners;
  // Accumulate in double: with 40 corners a bin can receive hundreds of small increments.
  std::array<double, kSignatureBins> weight{};
  const double bin_width = max_pair_distance / static_cast<double>(kSignatureBins);
  std::size_t pairs = 0;
  std::uint32_t finite_corners = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (!isFinite(corners[i])) {
      continue;
    }
    ++finite_corners;
    for (std::size_t j = i + 1; j < corners.size(); ++j) {
      if (!isFinite(corners[j])) {
        continue;
      }
      const double distance = (corners[i] - corners[j]).cast<double>().norm();
      // Bin k's centre sits at (k + 0.5) bin widths; below the first and beyond the last
      // centre the whole weight stays in the end bin.
      const double position =
          std::clamp(distance / bin_width - 0.5, 0.0, static_cast<double>(kSignatureBins - 1));
      const auto lower = static_cast<std::size_t>(position);
      const double upper_share = position - static_cast<double>(lower);
      weight[lower] += 1.0 - upper_share;
      if (lower + 1 < kSignatureBins) {
        weight[lower + 1] += upper_share;
      }
      ++pairs;
    }
  }
  signature.corners = finite_corners;
  if (pairs > 0) {
    const double scale = 1.0 / static_cast<double>(pairs);
    for (std::size_t k = 0; k < kSignatureBins; ++k) {
      signature.histogram[k] = static_cast<float>(weight[k] * scale);
    }
  }
  return signature;
}

double signatureDistance(const LandmarkSignature& a, const LandmarkSignature& b,
                         double count_weight) {
  double l1 = 0.0;
  for (std::size_t k = 0; k < kSignatureBins; ++k) {
    l1 += std::abs(static_cast<double>(a.histogram[k]) - static_cast<double>(b.histogram[k]));
  }
  const double larger = static_cast<double>(std::max({a.corners, b.corners, 1U}));
  const double count_difference =
      std::abs(static_cast<double>(a.corners) - static_cast<double>(b.corners)) / larger;
  return 0.5 * l1 + count_weight * count_difference;
}

}  // namespace bioloc
