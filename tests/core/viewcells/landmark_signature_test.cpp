#include "bioloc/core/viewcells/landmark_signature.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/viewcells/synthetic_landmarks.hpp"

namespace bioloc {
namespace {

constexpr double kMaxDistance = 16.0;
constexpr double kCountWeight = 0.5;

double histogramSum(const LandmarkSignature& s) {
  return std::accumulate(s.histogram.begin(), s.histogram.end(), 0.0);
}

TEST(LandmarkSignature, InvariantUnderRotationAndTranslation) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Landmark layout = test::randomLayout(seed, 25);
    const LandmarkSignature original = computeSignature(layout, kMaxDistance);
    for (const Pose2D& motion : {Pose2D{2.0, -1.0, 2.9}, Pose2D{-3.0, 4.0, -1.2}}) {
      const LandmarkSignature moved =
          computeSignature(test::seenFrom(layout, motion), kMaxDistance);
      EXPECT_EQ(moved.corners, original.corners);
      EXPECT_LT(signatureDistance(original, moved, kCountWeight), 1e-4) << "seed " << seed;
    }
  }
}

TEST(LandmarkSignature, InvariantUnderCornerOrder) {
  const Landmark layout = test::randomLayout(3, 20);
  Landmark reversed = layout;
  std::reverse(reversed.corners.begin(), reversed.corners.end());
  EXPECT_LT(signatureDistance(computeSignature(layout, kMaxDistance),
                              computeSignature(reversed, kMaxDistance), kCountWeight),
            1e-6);
}

TEST(LandmarkSignature, DiffersBetweenLayouts) {
  // Each layout is closer to itself seen from elsewhere (with noise) than to any other.
  constexpr std::uint64_t kLayouts = 30;
  for (std::uint64_t a = 1; a <= kLayouts; ++a) {
    const Landmark layout = test::randomLayout(a, 24);
    const LandmarkSignature own = computeSignature(layout, kMaxDistance);
    const LandmarkSignature revisited = computeSignature(
        test::perturb(test::seenFrom(layout, {1.0, 0.5, 1.0}), 0.015, 0.0, 0.0, a), kMaxDistance);
    const double self = signatureDistance(own, revisited, kCountWeight);
    // Measured: self at most 0.072, other layouts at least 0.217 (30 layouts of 24 corners).
    EXPECT_LT(self, 0.12) << a;
    for (std::uint64_t b = 1; b <= kLayouts; ++b) {
      if (b == a) continue;
      const double other = signatureDistance(
          own, computeSignature(test::randomLayout(b, 24), kMaxDistance), kCountWeight);
      EXPECT_GT(other, 0.15) << a << " vs " << b;
      EXPECT_LT(self, other) << a << " vs " << b;
    }
  }
}

TEST(LandmarkSignature, HistogramIsNormalizedAndCountsCorners) {
  const LandmarkSignature s = computeSignature(test::randomLayout(5, 30), kMaxDistance);
  EXPECT_EQ(s.corners, 30U);
  EXPECT_NEAR(histogramSum(s), 1.0, 1e-5);
  EXPECT_TRUE(std::all_of(s.histogram.begin(), s.histogram.end(), [](float v) { return v >= 0; }));
}

TEST(LandmarkSignature, LongPairsFallIntoTheLastBin) {
  Landmark far;
  far.corners = {{0.0F, 0.0F}, {100.0F, 0.0F}};
  const LandmarkSignature s = computeSignature(far, kMaxDistance);
  EXPECT_FLOAT_EQ(s.histogram.back(), 1.0F);
  Landmark near;
  near.corners = {{0.0F, 0.0F}, {0.01F, 0.0F}};
  EXPECT_FLOAT_EQ(computeSignature(near, kMaxDistance).histogram.front(), 1.0F);
}

TEST(LandmarkSignature, SoftBinningSharesBetweenNeighbouringBins) {
  // Bin centres at (k + 0.5) widths: one width sits halfway between bins 0 and 1.
  const auto width = static_cast<float>(kMaxDistance / kSignatureBins);
  Landmark pair;
  pair.corners = {{0.0F, 0.0F}, {width, 0.0F}};
  const LandmarkSignature s = computeSignature(pair, kMaxDistance);
  EXPECT_NEAR(s.histogram[0], 0.5, 1e-6);
  EXPECT_NEAR(s.histogram[1], 0.5, 1e-6);
}

TEST(LandmarkSignature, IgnoresNonFiniteCornersAndHandlesTinyLandmarks) {
  Landmark layout = test::randomLayout(8, 12);
  const LandmarkSignature clean = computeSignature(layout, kMaxDistance);
  layout.corners.emplace_back(std::numeric_limits<float>::quiet_NaN(), 1.0F);
  layout.corners.emplace_back(1.0F, std::numeric_limits<float>::infinity());
  const LandmarkSignature dirty = computeSignature(layout, kMaxDistance);
  EXPECT_EQ(dirty.corners, clean.corners);
  EXPECT_EQ(signatureDistance(dirty, clean, kCountWeight), 0.0);

  Landmark single;
  single.corners = {{1.0F, 2.0F}};
  const LandmarkSignature one = computeSignature(single, kMaxDistance);
  EXPECT_EQ(one.corners, 1U);
  EXPECT_EQ(histogramSum(one), 0.0);
  EXPECT_EQ(computeSignature(Landmark{}, kMaxDistance).corners, 0U);
}

TEST(LandmarkSignature, DistanceIsSymmetricAndCountsCornerDifference) {
  const LandmarkSignature a = computeSignature(test::randomLayout(1, 20), kMaxDistance);
  const LandmarkSignature b = computeSignature(test::randomLayout(2, 30), kMaxDistance);
  EXPECT_EQ(signatureDistance(a, b, kCountWeight), signatureDistance(b, a, kCountWeight));
  EXPECT_EQ(signatureDistance(a, a, kCountWeight), 0.0);
  LandmarkSignature fewer = a;
  fewer.corners = 10;
  EXPECT_NEAR(signatureDistance(a, fewer, kCountWeight), 0.5 * kCountWeight, 1e-12);
  EXPECT_EQ(signatureDistance(a, fewer, 0.0), 0.0);
}

}  // namespace
}  // namespace bioloc
