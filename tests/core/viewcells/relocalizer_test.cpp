#include "bioloc/core/viewcells/view_cell_relocalizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

// An irregular room: 12 corners, no two pair distances alike.
Landmark roomCorners() {
  Landmark l;
  const float xs[] = {3.1f, -2.4f, 0.7f, 4.6f, -3.9f, 1.9f, -0.8f, 2.7f, -1.6f, 5.2f, -4.4f, 0.2f};
  const float ys[] = {1.2f, 2.9f, -3.3f, -1.1f, -0.4f, 3.8f, 1.6f, -2.2f, -2.8f, 2.1f, 2.2f, 4.9f};
  for (int i = 0; i < 12; ++i) l.corners.emplace_back(xs[i], ys[i]);
  return l;
}

// The same corners seen from `offset` (a pose in the recording robot's frame).
Landmark seenFrom(const Landmark& l, const Pose2D& offset) {
  const Pose2D to_query = inverse(offset);
  Landmark out;
  for (const Eigen::Vector2f& c : l.corners) {
    const Pose2D p = compose(to_query, Pose2D{c.x(), c.y(), 0.0});
    out.corners.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  }
  return out;
}

// Returns a fixed landmark, whatever the scan, and counts the calls.
class FixedExtractor final : public LandmarkExtractor {
 public:
  explicit FixedExtractor(Landmark l) : landmark_(std::move(l)) {}
  [[nodiscard]] Landmark extract(const LaserScan& /*scan*/) const override {
    ++calls;
    return landmark_;
  }
  mutable int calls = 0;

 private:
  Landmark landmark_;
};

struct Fixture {
  Fixture(const Landmark& query, ViewCellParams p = {}) : params(p) {
    store = std::make_shared<ViewCells>(params);
    store->add(recorded, roomCorners());
    extractor = std::make_shared<FixedExtractor>(query);
    relocalizer = std::make_unique<ViewCellRelocalizer>(store, extractor, params);
  }
  ViewCellParams params;
  Pose2D recorded{10.0, -4.0, 2.5};
  std::shared_ptr<ViewCells> store;
  std::shared_ptr<FixedExtractor> extractor;
  std::unique_ptr<ViewCellRelocalizer> relocalizer;
};

PoseEstimate confidentAt(const Pose2D& pose) {
  PoseEstimate e;
  e.pose = pose;
  e.confidence = 0.99;
  return e;
}

TEST(ViewCellRelocalizer, PoorFitInjectsAtStoredPoseComposedWithTheMatch) {
  const Pose2D offset{0.8, -0.5, 0.6};
  Fixture f(seenFrom(roomCorners(), offset));
  LaserScan scan;
  scan.stamp = 12.5;
  const auto& injected = f.relocalizer->observe(scan, confidentAt({0, 0, 0}), 0.2, 7);
  ASSERT_EQ(injected.size(), 1u);
  const Pose2D truth = compose(f.recorded, offset);
  EXPECT_NEAR(injected[0].pose.x, truth.x, 0.02);
  EXPECT_NEAR(injected[0].pose.y, truth.y, 0.02);
  EXPECT_NEAR(normalizeAngle(injected[0].pose.theta - truth.theta), 0.0, 0.0175);
  EXPECT_EQ(injected[0].update, 7u);
  EXPECT_DOUBLE_EQ(injected[0].stamp, 12.5);
  EXPECT_GT(injected[0].score, 0.5);
  EXPECT_NEAR(injected[0].energy, f.params.injection_energy * injected[0].score, 1e-12);
  EXPECT_EQ(f.relocalizer->stats().recognitions, 1u);
  EXPECT_EQ(f.relocalizer->stats().injections, 1u);
}

// Injections add hypotheses; they never reinforce one the localizer already holds, whose
// weight is the scans' to set (a symmetric world: the scans fit every copy alike).
TEST(ViewCellRelocalizer, AMatchOnAHypothesisAlreadyHeldInjectsNothing) {
  const Pose2D offset{0.8, -0.5, 0.6};
  Fixture f(seenFrom(roomCorners(), offset));
  const Pose2D match = compose(f.recorded, offset);
  LaserScan scan;
  // Two places held, the match on the lighter one (0.3 m and 0.2 rad from it).
  PoseEstimate held = confidentAt({0, 0, 0});
  held.confidence = 0.5;
  held.hypotheses.push_back(Hypothesis{{0, 0, 0}, Eigen::Matrix3d::Identity(), 0.5});
  held.hypotheses.push_back(Hypothesis{{match.x + 0.3, match.y, normalizeAngle(match.theta + 0.2)},
                                       Eigen::Matrix3d::Identity(),
                                       0.5});
  EXPECT_TRUE(f.relocalizer->observe(scan, held, 0.2, 1).empty());
  EXPECT_EQ(f.relocalizer->stats().recognitions, 1u);
  EXPECT_EQ(f.relocalizer->stats().injections, 0u);
  // The same place turned by more than known_hypothesis_angle is another hypothesis.
  PoseEstimate turned = held;
  turned.hypotheses.clear();
  turned.hypotheses.push_back(Hypothesis{
      {match.x, match.y, normalizeAngle(match.theta + 0.7)}, Eigen::Matrix3d::Identity(), 1.0});
  EXPECT_EQ(f.relocalizer->observe(scan, turned, 0.2, 2).size(), 1u);
  // known_hypothesis_distance 0: every match injects, as eq. 8 is printed.
  ViewCellParams always;
  always.known_hypothesis_distance = 0.0;
  Fixture g(seenFrom(roomCorners(), offset), always);
  EXPECT_EQ(g.relocalizer->observe(scan, held, 0.2, 1).size(), 1u);
}

TEST(ViewCellRelocalizer, ConfidentAndWellFittingStaysSilentWithoutExtracting) {
  Fixture f(seenFrom(roomCorners(), {0.3, 0.1, 0.2}));
  LaserScan scan;
  EXPECT_TRUE(f.relocalizer->observe(scan, confidentAt({0, 0, 0}), 0.95, 1).empty());
  EXPECT_EQ(f.extractor->calls, 0);
  // A low packet share alone is reason enough to look.
  PoseEstimate spread = confidentAt({0, 0, 0});
  spread.confidence = 0.1;
  EXPECT_EQ(f.relocalizer->observe(scan, spread, 0.95, 2).size(), 1u);
  EXPECT_EQ(f.extractor->calls, 1);
}

TEST(ViewCellRelocalizer, UnknownPlaceInjectsNothing) {
  Landmark elsewhere;
  for (int i = 0; i < 10; ++i) {
    elsewhere.corners.emplace_back(0.37f * static_cast<float>(i * i % 7),
                                   0.61f * static_cast<float>(i));
  }
  Fixture f(elsewhere);
  LaserScan scan;
  EXPECT_TRUE(f.relocalizer->observe(scan, confidentAt({0, 0, 0}), 0.1, 1).empty());
  EXPECT_EQ(f.relocalizer->stats().extractions, 1u);
  EXPECT_EQ(f.relocalizer->stats().recognitions, 0u);
}

TEST(ViewCellRelocalizer, DisabledNeverInjects) {
  ViewCellParams p;
  p.enabled = false;
  Fixture f(seenFrom(roomCorners(), {0.2, 0.0, 0.0}), p);
  LaserScan scan;
  EXPECT_TRUE(f.relocalizer->observe(scan, confidentAt({0, 0, 0}), 0.0, 1).empty());
  EXPECT_EQ(f.extractor->calls, 0);
}

TEST(ViewCellRelocalizer, RegistersNovelPlacesWhenConfidentIfAsked) {
  ViewCellParams p;
  p.register_during_localization = true;
  // A different room, far from the stored cell.
  Landmark other;
  for (int i = 0; i < 9; ++i) {
    other.corners.emplace_back(
        std::cos(0.7f * static_cast<float>(i)) * (2.0f + 0.3f * static_cast<float>(i)),
        std::sin(0.7f * static_cast<float>(i)) * (2.0f + 0.3f * static_cast<float>(i)));
  }
  Fixture f(other, p);
  LaserScan scan;
  EXPECT_TRUE(f.relocalizer->observe(scan, confidentAt({30.0, 30.0, 0.0}), 0.95, 1).empty());
  EXPECT_EQ(f.relocalizer->stats().registrations, 1u);
  EXPECT_EQ(f.relocalizer->cells().size(), 2u);
  EXPECT_NEAR(f.relocalizer->cells().cells().back().pose.x, 30.0, 1e-12);
}

TEST(ViewCellRelocalizer, RefusesMissingParts) {
  const ViewCellParams p;
  auto store = std::make_shared<ViewCells>(p);
  EXPECT_THROW(ViewCellRelocalizer(store, nullptr, p), ConfigError);
  EXPECT_THROW(ViewCellRelocalizer(nullptr, std::make_shared<FixedExtractor>(Landmark{}), p),
               ConfigError);
}

}  // namespace
}  // namespace bioloc
