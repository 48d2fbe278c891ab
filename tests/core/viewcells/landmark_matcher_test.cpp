#include "bioloc/core/viewcells/landmark_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "bioloc/core/error.hpp"
#include "core/viewcells/synthetic_landmarks.hpp"

namespace bioloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double angleError(double a, double b) { return std::abs(normalizeAngle(a - b)); }

// The transform T with T ⊕ q = s when the query is the stored layout seen from T.
const std::vector<Pose2D>& knownTransforms() {
  static const std::vector<Pose2D> transforms = {
      {0.0, 0.0, 0.0},          {2.0, 0.0, 170.0 * kDeg},  {-2.0, 1.5, -170.0 * kDeg},
      {1.2, -2.0, 90.0 * kDeg}, {-0.5, 2.0, -45.0 * kDeg}, {0.3, 0.2, 179.0 * kDeg},
  };
  return transforms;
}

TEST(LandmarkMatcher, RecoversExactTransformWithoutNoise) {
  const LandmarkMatcher matcher{ViewCellParams{}};
  const Landmark stored = test::randomLayout(11, 25);
  for (const Pose2D& truth : knownTransforms()) {
    const auto found = matcher.match(test::seenFrom(stored, truth), stored);
    ASSERT_TRUE(found.has_value());
    EXPECT_NEAR(found->relative.x, truth.x, 1e-4);
    EXPECT_NEAR(found->relative.y, truth.y, 1e-4);
    EXPECT_LT(angleError(found->relative.theta, truth.theta), 1e-4);
    EXPECT_EQ(found->inliers, 25U);
    EXPECT_LT(found->rms, 1e-4);
    EXPECT_GT(found->score, 0.999);
    EXPECT_LE(found->score, 1.0);
  }
}

TEST(LandmarkMatcher, RecoversTransformsUnderNoiseDropsAndOutliers) {
  const LandmarkMatcher matcher{ViewCellParams{}};
  std::size_t cases = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const std::size_t count = 15 + (seed * 7) % 16;  // 15..30 corners
    const Landmark stored = test::randomLayout(seed, count);
    for (std::size_t t = 0; t < knownTransforms().size(); ++t) {
      const Pose2D& truth = knownTransforms()[t];
      const double sigma = 0.01 + 0.01 * static_cast<double>(t % 2);  // 1 or 2 cm
      const Landmark query =
          test::perturb(test::seenFrom(stored, truth), sigma, 0.2, 0.2, 100 * seed + t);
      const auto found = matcher.match(query, stored);
      ASSERT_TRUE(found.has_value()) << "seed " << seed << " transform " << t;
      EXPECT_LT(std::hypot(found->relative.x - truth.x, found->relative.y - truth.y), 0.02)
          << "seed " << seed << " transform " << t;
      EXPECT_LT(angleError(found->relative.theta, truth.theta), 1.0 * kDeg)
          << "seed " << seed << " transform " << t;
      // 80 % of the corners survive; outliers must not be counted.
      EXPECT_GE(found->inliers, count * 7 / 10);
      EXPECT_LE(found->inliers, count - count / 5 + 1);
      EXPECT_GT(found->score, 0.5);
      EXPECT_LE(found->score, 1.0);
      ++cases;
    }
  }
  EXPECT_EQ(cases, 72U);
}

TEST(LandmarkMatcher, ComposingTheStoredPoseGivesTheCurrentPose) {
  // Corners in the world; the stored landmark was seen from P, the query from C.
  const Landmark world = test::randomLayout(21, 24);
  const Pose2D recorded{5.0, -3.0, 0.7};
  const Pose2D current{6.1, -2.2, -2.5};
  const LandmarkMatcher matcher{ViewCellParams{}};
  const auto found = matcher.match(test::seenFrom(world, current), test::seenFrom(world, recorded));
  ASSERT_TRUE(found.has_value());
  const Pose2D estimate = compose(recorded, found->relative);
  EXPECT_NEAR(estimate.x, current.x, 1e-3);
  EXPECT_NEAR(estimate.y, current.y, 1e-3);
  EXPECT_LT(angleError(estimate.theta, current.theta), 1e-3);
}

TEST(LandmarkMatcher, DoesNotMatchUnrelatedLayouts) {
  const LandmarkMatcher matcher{ViewCellParams{}};
  std::size_t false_matches = 0;
  for (std::uint64_t a = 1; a <= 40; ++a) {
    const Landmark query = test::perturb(test::randomLayout(1000 + a, 25), 0.015, 0.2, 0.2, a);
    const Landmark stored = test::randomLayout(2000 + a, 25);
    false_matches += matcher.match(query, stored).has_value() ? 1 : 0;
  }
  EXPECT_EQ(false_matches, 0U);
}

TEST(LandmarkMatcher, RejectsTooFewCorners) {
  ViewCellParams params;
  params.min_corners = 5;
  params.min_inliers = 3;
  const LandmarkMatcher matcher(params);
  const Landmark four = test::randomLayout(4, 4);
  EXPECT_FALSE(matcher.match(four, four).has_value());
  const Landmark five = test::randomLayout(4, 5);
  EXPECT_TRUE(matcher.match(five, five).has_value());
  // Either side too small is enough to reject.
  EXPECT_FALSE(matcher.match(four, test::randomLayout(4, 20)).has_value());
  EXPECT_FALSE(matcher.match(Landmark{}, five).has_value());
}

TEST(LandmarkMatcher, RejectsMatchesBelowTheInlierRatio) {
  // Half of the query is the stored layout, half is unrelated: 50 % inliers.
  const Landmark stored = test::randomLayout(31, 20);
  const Landmark query = test::perturb(test::seenFrom(stored, {1.0, 1.0, 0.5}), 0.0, 0.5, 0.5, 31);
  ASSERT_EQ(query.corners.size(), 20U);
  ViewCellParams params;
  params.min_inlier_ratio = 0.45;
  ASSERT_TRUE(LandmarkMatcher(params).match(query, stored).has_value());
  params.min_inlier_ratio = 0.9;
  EXPECT_FALSE(LandmarkMatcher(params).match(query, stored).has_value());
  params.min_inlier_ratio = 0.45;
  params.min_inliers = 11;
  EXPECT_FALSE(LandmarkMatcher(params).match(query, stored).has_value());
}

TEST(LandmarkMatcher, IsDeterministicForASeed) {
  const Landmark stored = test::randomLayout(41, 28);
  const Landmark query =
      test::perturb(test::seenFrom(stored, {1.5, -0.7, 2.0}), 0.02, 0.2, 0.2, 41);
  const LandmarkMatcher matcher{ViewCellParams{}};
  const PreparedLandmark q(query, matcher.params());
  const PreparedLandmark s(stored, matcher.params());
  MatcherWorkspace workspace;
  const auto first = matcher.match(q, s, 7, workspace);
  ASSERT_TRUE(first.has_value());
  for (int repeat = 0; repeat < 3; ++repeat) {
    MatcherWorkspace fresh;
    const auto again = matcher.match(q, s, 7, repeat == 0 ? workspace : fresh);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->relative.x, first->relative.x);
    EXPECT_EQ(again->relative.y, first->relative.y);
    EXPECT_EQ(again->relative.theta, first->relative.theta);
    EXPECT_EQ(again->score, first->score);
    EXPECT_EQ(again->inliers, first->inliers);
  }
  // Another seed draws other hypotheses but finds the same match.
  ViewCellParams other;
  other.seed = 99;
  const auto reseeded = LandmarkMatcher(other).match(q, s, 7, workspace);
  ASSERT_TRUE(reseeded.has_value());
  EXPECT_NEAR(reseeded->relative.x, first->relative.x, 1e-3);
  EXPECT_NEAR(reseeded->relative.theta, first->relative.theta, 1e-3);
}

TEST(LandmarkMatcher, PreparationDropsNonFiniteCornersAndBoundsTheCornerCount) {
  const ViewCellParams params;
  Landmark landmark = test::randomLayout(51, 10);
  landmark.corners.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.0F);
  const PreparedLandmark prepared(landmark, params);
  EXPECT_EQ(prepared.size(), 10U);
  EXPECT_EQ(prepared.pairs().size(), 45U);  // all corners are >= 0.3 m apart
  for (std::size_t i = 1; i < prepared.pairs().size(); ++i) {
    EXPECT_LE(prepared.pairs()[i - 1].distance, prepared.pairs()[i].distance);
  }
  const Landmark crowded = test::randomLayout(52, params.max_corners + 1);
  EXPECT_THROW(PreparedLandmark(crowded, params), std::invalid_argument);
}

TEST(LandmarkMatcher, ShortPairsFormNoHypothesis) {
  ViewCellParams params;
  params.min_pair_distance = 1.0;
  Landmark landmark;
  landmark.corners = {{0.0F, 0.0F}, {0.5F, 0.0F}, {0.0F, 2.0F}};
  EXPECT_EQ(PreparedLandmark(landmark, params).pairs().size(), 2U);
}

TEST(LandmarkMatcher, ConstructionValidatesParameters) {
  ViewCellParams params;
  params.inlier_distance = -1.0;
  EXPECT_THROW(LandmarkMatcher{params}, ConfigError);
}

}  // namespace
}  // namespace bioloc
