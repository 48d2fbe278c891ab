#include "bioloc/core/viewcells/view_cells.hpp"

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

double angleError(double a, double b) { return std::abs(normalizeAngle(a - b)); }

TEST(ViewCells, SamePlaceTwiceRegistersOneCell) {
  ViewCells cells;
  const Landmark world = test::randomLayout(1, 25);
  const Pose2D first{0.0, 0.0, 0.0};
  const Pose2D second{0.8, 0.3, 0.4};  // beyond registration_spacing, same surroundings
  ASSERT_EQ(cells.tryRegister(first, test::seenFrom(world, first)), std::optional<std::size_t>(0));
  EXPECT_FALSE(
      cells.tryRegister(second, test::perturb(test::seenFrom(world, second), 0.01, 0.1, 0.1, 2))
          .has_value());
  EXPECT_EQ(cells.size(), 1U);
  // A new place at the same distance is registered.
  const Landmark elsewhere = test::randomLayout(2, 25);
  EXPECT_EQ(cells.tryRegister(second, test::seenFrom(elsewhere, second)),
            std::optional<std::size_t>(1));
  EXPECT_EQ(cells.size(), 2U);
  EXPECT_EQ(cells.cells()[1].id, 1U);
  EXPECT_EQ(cells.cells()[1].pose.x, second.x);
}

TEST(ViewCells, RegistrationRespectsSpacingAndTurn) {
  ViewCellParams params;
  params.registration_spacing = 0.5;
  params.registration_turn = 0.5;
  ViewCells cells(params);
  ASSERT_TRUE(cells.tryRegister({0.0, 0.0, 0.0}, test::randomLayout(10, 20)).has_value());
  // Novel landmarks, but too close to the last cell in both position and heading.
  EXPECT_FALSE(cells.tryRegister({0.3, 0.2, 0.3}, test::randomLayout(11, 20)).has_value());
  // Close, but turned enough.
  EXPECT_TRUE(cells.tryRegister({0.3, 0.2, 0.6}, test::randomLayout(12, 20)).has_value());
  // The spacing counts from the last registered cell, and wraps the heading.
  EXPECT_FALSE(
      cells.tryRegister({0.3, 0.2, 0.6 + 2 * std::numbers::pi - 0.1}, test::randomLayout(13, 20))
          .has_value());
  EXPECT_TRUE(cells.tryRegister({0.9, 0.2, 0.6}, test::randomLayout(14, 20)).has_value());
  EXPECT_EQ(cells.size(), 3U);
}

TEST(ViewCells, RegistrationNeedsEnoughCorners) {
  ViewCells cells;
  EXPECT_FALSE(cells.tryRegister({}, test::randomLayout(20, 3)).has_value());
  Landmark nan_padded = test::randomLayout(20, 3);
  nan_padded.corners.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.0F);
  EXPECT_FALSE(cells.tryRegister({}, nan_padded).has_value());
  EXPECT_TRUE(cells.tryRegister({}, test::randomLayout(20, 4)).has_value());
}

TEST(ViewCells, AddStoresCleanedLandmarksAndRejectsBadPoses) {
  ViewCells cells;
  Landmark landmark = test::randomLayout(30, 12);
  landmark.corners.emplace_back(std::numeric_limits<float>::infinity(), 1.0F);
  EXPECT_EQ(cells.add({1.0, 2.0, 7.0}, landmark), 0U);
  EXPECT_EQ(cells.cells()[0].landmark.corners.size(), 12U);
  EXPECT_EQ(cells.cells()[0].signature.corners, 12U);
  EXPECT_NEAR(cells.cells()[0].pose.theta, normalizeAngle(7.0), 1e-12);
  EXPECT_THROW(cells.add({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, landmark),
               std::invalid_argument);
  EXPECT_THROW(cells.add({}, test::randomLayout(31, cells.params().max_corners + 1)),
               std::invalid_argument);
  EXPECT_EQ(cells.size(), 1U);
}

struct StoredWorld {
  std::vector<Landmark> layouts;  // in world coordinates
  std::vector<Pose2D> poses;      // where each cell was recorded
  ViewCells cells;
};

StoredWorld storeRandomWorld(std::size_t count) {
  StoredWorld w;
  test::TestRng rng(77);
  for (std::size_t i = 0; i < count; ++i) {
    const Pose2D pose{rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-3, 3)};
    // Each layout around its recording pose, so cells differ only in their corners.
    w.layouts.push_back(test::seenFrom(test::randomLayout(5000 + i, 20 + i % 11), inverse(pose)));
    w.poses.push_back(pose);
    EXPECT_EQ(w.cells.add(pose, test::seenFrom(w.layouts.back(), pose)), i);
  }
  return w;
}

TEST(ViewCells, MatchFindsTheRightCellAndWorldPoseAmong200) {
  const StoredWorld w = storeRandomWorld(200);
  test::TestRng rng(78);
  for (std::size_t k = 3; k < 200; k += 10) {
    const Pose2D current = compose(
        w.poses[k], {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-3.1, 3.1)});
    const Landmark query = test::perturb(test::seenFrom(w.layouts[k], current), 0.015, 0.2, 0.2, k);
    const std::vector<ViewCellMatch> matches = w.cells.match(query);
    ASSERT_FALSE(matches.empty()) << "cell " << k;
    EXPECT_EQ(matches.front().id, k);
    EXPECT_LT(std::hypot(matches.front().hypothesis.x - current.x,
                         matches.front().hypothesis.y - current.y),
              0.02)
        << "cell " << k;
    EXPECT_LT(angleError(matches.front().hypothesis.theta, current.theta), std::numbers::pi / 180)
        << "cell " << k;
    const Pose2D recomposed = compose(w.cells.cells()[k].pose, matches.front().relative);
    EXPECT_NEAR(recomposed.x, matches.front().hypothesis.x, 1e-12);
    EXPECT_LE(matches.size(), w.cells.params().candidates);
    for (std::size_t i = 1; i < matches.size(); ++i) {
      EXPECT_GE(matches[i - 1].score, matches[i].score);
    }
  }
}

TEST(ViewCells, UnknownPlaceMatchesNothing) {
  const StoredWorld w = storeRandomWorld(200);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    EXPECT_TRUE(w.cells.match(test::randomLayout(90000 + seed, 25)).empty()) << seed;
  }
  EXPECT_TRUE(w.cells.match(Landmark{}).empty());
  EXPECT_TRUE(ViewCells().match(test::randomLayout(1, 25)).empty());
}

TEST(ViewCells, MatchIsRepeatableAndReusesTheOutput) {
  const StoredWorld w = storeRandomWorld(50);
  const Landmark query = test::perturb(
      test::seenFrom(w.layouts[7], compose(w.poses[7], {0.4, 0.1, 2.0})), 0.02, 0.2, 0.2, 7);
  std::vector<ViewCellMatch> first;
  w.cells.match(query, first);
  ASSERT_FALSE(first.empty());
  (void)w.cells.match(test::randomLayout(3, 30));  // scratch now holds another query
  std::vector<ViewCellMatch> again;
  w.cells.match(query, again);
  ASSERT_EQ(again.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(again[i].id, first[i].id);
    EXPECT_EQ(again[i].hypothesis.x, first[i].hypothesis.x);
    EXPECT_EQ(again[i].hypothesis.theta, first[i].hypothesis.theta);
    EXPECT_EQ(again[i].score, first[i].score);
  }
}

TEST(ViewCells, ConstructionValidatesParameters) {
  ViewCellParams params;
  params.candidates = 0;
  EXPECT_THROW(ViewCells{params}, ConfigError);
}

}  // namespace
}  // namespace bioloc
