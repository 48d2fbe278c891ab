// StatusMonitor and mergeHypotheses: the rules of docs/CONFIDENCE.md, one by one, on
// hand-made beliefs (no engine involved).
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string>

#include "bioloc/core/parameter_range.hpp"
#include "bioloc/core/pose_covariance.hpp"
#include "bioloc/core/status_monitor.hpp"

namespace bioloc {
namespace {

Hypothesis at(double x, double y, double theta, double weight) {
  Hypothesis h;
  h.pose = {x, y, theta};
  h.weight = weight;
  return h;
}

// An engine estimate whose hypotheses are `raw` (heaviest first) and whose pose is the first.
HypothesisList listOf(std::initializer_list<Hypothesis> items) {
  HypothesisList list;
  for (const Hypothesis& h : items) list.push_back(h);
  return list;
}

// A well-placed pose: 5 cm and 0.05 rad standard deviations.
PoseEstimate belief(std::initializer_list<Hypothesis> raw) {
  PoseEstimate e;
  e.covariance = Eigen::Vector3d(0.0025, 0.0025, 0.0025).asDiagonal();
  e.hypotheses = listOf(raw);
  if (!e.hypotheses.empty()) e.pose = e.hypotheses.front().pose;
  return e;
}

PoseEstimate oneAt(double x) { return belief({at(x, 0.0, 0.0, 0.9)}); }

const Pose2D kStill{};

TEST(MergeHypotheses, FoldsFragmentsIntoTheHeavierPose) {
  StatusParams p;
  const HypothesisList raw = listOf({at(0.0, 0.0, 0.0, 0.5), at(3.0, 0.0, 0.0, 0.3),
                                     at(0.3, 0.2, 0.1, 0.1), at(3.2, 0.0, 0.0, 0.05)});
  const HypothesisList merged = mergeHypotheses(raw, p);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_DOUBLE_EQ(merged[0].weight, 0.6);
  EXPECT_EQ(merged[0].pose.x, 0.0);  // the heavier pose stays
  EXPECT_DOUBLE_EQ(merged[1].weight, 0.35);
  EXPECT_EQ(merged[1].pose.x, 3.0);
}

TEST(MergeHypotheses, SamePlaceOtherHeadingIsAnotherPose) {
  StatusParams p;
  const HypothesisList raw = listOf({at(1.0, 1.0, 0.0, 0.5), at(1.0, 1.0, 1.5, 0.4)});
  EXPECT_EQ(mergeHypotheses(raw, p).size(), 2u);
}

TEST(MergeHypotheses, HeadingsMergeAcrossThePiSeam) {
  StatusParams p;
  const double pi = std::numbers::pi;
  const HypothesisList raw = listOf({at(1.0, 1.0, pi - 0.1, 0.5), at(1.0, 1.0, -pi + 0.1, 0.4)});
  EXPECT_EQ(mergeHypotheses(raw, p).size(), 1u);
}

TEST(MergeHypotheses, FoldingReordersByTheSummedWeight) {
  StatusParams p;
  const HypothesisList raw =
      listOf({at(0.0, 0.0, 0.0, 0.4), at(5.0, 0.0, 0.0, 0.3), at(5.2, 0.0, 0.0, 0.2)});
  const HypothesisList merged = mergeHypotheses(raw, p);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].pose.x, 5.0);
  EXPECT_DOUBLE_EQ(merged[0].weight, 0.5);
}

TEST(StatusMonitor, AGlobalStartIsInitializingUntilOnePoseIsConfirmed) {
  StatusParams p;
  StatusMonitor monitor(p);
  monitor.restart();
  for (std::size_t i = 1; i <= p.confirm_after; ++i) {
    PoseEstimate e = oneAt(1.0);
    monitor.assess(e, kStill, 0.9);
    EXPECT_EQ(e.status,
              i < p.confirm_after ? LocalizationStatus::Initializing : LocalizationStatus::Tracking)
        << "update " << i;
    EXPECT_EQ(e.hypothesis_count, 1u);
    EXPECT_EQ(e.fit, 0.9);
  }
}

TEST(StatusMonitor, AKnownStartIsTrackedAtOnce) {
  StatusMonitor monitor{StatusParams{}};
  monitor.startTracking({1.0, 0.0, 0.0});
  PoseEstimate e = oneAt(1.0);
  monitor.assess(e, kStill, 0.9);
  EXPECT_EQ(e.status, LocalizationStatus::Tracking);
}

TEST(StatusMonitor, TwoPosesWithARealShareAreAmbiguous) {
  StatusMonitor monitor{StatusParams{}};
  monitor.startTracking({0.0, 0.0, 0.0});
  PoseEstimate e = belief({at(0.0, 0.0, 0.0, 0.5), at(4.0, 0.0, 0.0, 0.4)});
  monitor.assess(e, kStill, 0.9);
  EXPECT_EQ(e.status, LocalizationStatus::Ambiguous);
  EXPECT_EQ(e.hypothesis_count, 2u);
}

TEST(StatusMonitor, AStraySmallShareIsNoHypothesis) {
  StatusMonitor monitor{StatusParams{}};
  monitor.startTracking({0.0, 0.0, 0.0});
  PoseEstimate e = belief({at(0.0, 0.0, 0.0, 0.9), at(4.0, 0.0, 0.0, 0.05)});
  monitor.assess(e, kStill, 0.9);
  EXPECT_EQ(e.status, LocalizationStatus::Tracking);
  EXPECT_EQ(e.hypothesis_count, 1u);
  EXPECT_EQ(e.hypotheses.size(), 2u);  // listed, not counted
}

TEST(StatusMonitor, ListsAtMostTopK) {
  StatusParams p;
  p.top_k = 2;
  StatusMonitor monitor(p);
  monitor.restart();
  PoseEstimate e =
      belief({at(0, 0, 0, 0.3), at(3, 0, 0, 0.25), at(6, 0, 0, 0.2), at(9, 0, 0, 0.15)});
  monitor.assess(e, kStill, 0.9);
  EXPECT_EQ(e.hypotheses.size(), 2u);
  EXPECT_EQ(e.hypothesis_count, 4u);
}

TEST(StatusMonitor, PoorFitEndsTrackingOnlyAfterLostAfterScans) {
  StatusParams p;
  StatusMonitor monitor(p);
  monitor.startTracking({1.0, 0.0, 0.0});
  for (int i = 0; i < 5; ++i) {
    PoseEstimate e = oneAt(1.0);
    monitor.assess(e, kStill, 0.9);
  }
  EXPECT_NEAR(monitor.fitBaseline(), 0.9, 1e-12);
  for (std::size_t i = 1; i <= p.lost_after; ++i) {
    PoseEstimate e = oneAt(1.0);
    monitor.assess(e, kStill, 0.4);  // below fit_drop_ratio of the 0.9 baseline
    EXPECT_EQ(e.status, i < p.lost_after ? LocalizationStatus::Tracking : LocalizationStatus::Lost)
        << "poor scan " << i;
  }
  EXPECT_NEAR(monitor.fitBaseline(), 0.9, 1e-12) << "poor scans must not drag the baseline";
  // Lost until one pose fits again for confirm_after scans.
  for (std::size_t i = 1; i <= p.confirm_after; ++i) {
    PoseEstimate e = oneAt(1.0);
    monitor.assess(e, kStill, 0.9);
    EXPECT_EQ(e.status,
              i < p.confirm_after ? LocalizationStatus::Lost : LocalizationStatus::Tracking)
        << "good scan " << i;
  }
}

TEST(StatusMonitor, AFitBelowMinFitIsPoorWithoutABaseline) {
  StatusParams p;
  StatusMonitor monitor(p);
  monitor.restart();
  for (std::size_t i = 0; i < p.confirm_after + 2; ++i) {
    PoseEstimate e = oneAt(1.0);
    monitor.assess(e, kStill, p.min_fit / 2.0);
    EXPECT_EQ(e.status, LocalizationStatus::Initializing) << "update " << i;
  }
  EXPECT_EQ(monitor.fitBaseline(), 0.0);
}

TEST(StatusMonitor, AJumpIsAChangeOfMindUntilConfirmed) {
  StatusParams p;
  StatusMonitor monitor(p);
  monitor.startTracking({1.0, 0.0, 0.0});
  PoseEstimate before = oneAt(1.0);
  monitor.assess(before, kStill, 0.9);
  ASSERT_EQ(before.status, LocalizationStatus::Tracking);
  PoseEstimate jump = oneAt(5.0);
  monitor.assess(jump, kStill, 0.9);
  EXPECT_EQ(jump.status, LocalizationStatus::Ambiguous);
  for (std::size_t i = 1; i <= p.confirm_after; ++i) {
    PoseEstimate e = oneAt(5.0);
    monitor.assess(e, kStill, 0.9);
    EXPECT_EQ(e.status,
              i < p.confirm_after ? LocalizationStatus::Ambiguous : LocalizationStatus::Tracking);
  }
}

TEST(StatusMonitor, MotionThatTheOdometryExplainsIsNoJump) {
  StatusMonitor monitor{StatusParams{}};
  monitor.startTracking({0.0, 0.0, 0.0});
  const Pose2D motion{0.4, 0.0, 0.3};
  Pose2D pose{0.0, 0.0, 0.0};
  for (int i = 0; i < 10; ++i) {
    pose = compose(pose, motion);
    PoseEstimate e = belief({at(pose.x, pose.y, pose.theta, 0.9)});
    monitor.assess(e, motion, 0.9);
    EXPECT_EQ(e.status, LocalizationStatus::Tracking) << "step " << i;
  }
}

TEST(StatusMonitor, AScatteredBeliefIsLostOnceSomethingWasTracked) {
  StatusMonitor monitor{StatusParams{}};
  monitor.restart();
  PoseEstimate scattered = belief({at(0, 0, 0, 0.02), at(3, 0, 0, 0.02)});
  monitor.assess(scattered, kStill, 0.9);
  EXPECT_EQ(scattered.status, LocalizationStatus::Initializing);
  EXPECT_EQ(scattered.hypothesis_count, 0u);
  monitor.startTracking({0.0, 0.0, 0.0});
  PoseEstimate again = belief({at(0, 0, 0, 0.02), at(3, 0, 0, 0.02)});
  monitor.assess(again, kStill, 0.9);
  EXPECT_EQ(again.status, LocalizationStatus::Lost);
}

TEST(StatusMonitor, APoseTheScanCannotPlaceAlongAWallIsAmbiguous) {
  StatusParams p;
  StatusMonitor monitor(p);
  monitor.startTracking({0.0, 0.0, 0.0});
  PoseEstimate along_wall = oneAt(0.0);
  // 0.7 m along x (the least certain direction is diagonal here), 2 cm across.
  along_wall.covariance << 0.25, 0.24, 0.0, 0.24, 0.25, 0.0, 0.0, 0.0, 0.001;
  ASSERT_GT(largestPositionSigma(along_wall.covariance), p.max_tracking_sigma);
  monitor.assess(along_wall, kStill, 0.9);
  EXPECT_EQ(along_wall.status, LocalizationStatus::Ambiguous);
  EXPECT_EQ(along_wall.hypothesis_count, 1u);
  monitor.assess(along_wall, kStill, 0.9);
  EXPECT_EQ(along_wall.status, LocalizationStatus::Ambiguous);
  // Placed again without a jump, the tracked pose resumes at once.
  PoseEstimate placed = oneAt(0.0);
  monitor.assess(placed, kStill, 0.9);
  EXPECT_EQ(placed.status, LocalizationStatus::Tracking);
}

TEST(StatusMonitor, AnUndeterminedPoseThatJumpsMustBeConfirmedAgain) {
  StatusParams p;
  StatusMonitor monitor(p);
  monitor.startTracking({0.0, 0.0, 0.0});
  PoseEstimate along_wall = oneAt(0.0);
  along_wall.covariance(0, 0) = 1.0;
  monitor.assess(along_wall, kStill, 0.9);
  ASSERT_EQ(along_wall.status, LocalizationStatus::Ambiguous);
  // Determined again, but 2 m from where the odometry puts it: a change of mind.
  for (std::size_t i = 0; i <= p.confirm_after; ++i) {
    PoseEstimate placed = oneAt(2.0);
    monitor.assess(placed, kStill, 0.9);
    EXPECT_EQ(placed.status,
              i < p.confirm_after ? LocalizationStatus::Ambiguous : LocalizationStatus::Tracking)
        << i;
  }
}

TEST(StatusMonitor, AnUncertainPoseThatStopsFittingIsStillLost) {
  StatusParams p;
  StatusMonitor monitor(p);
  monitor.startTracking({0.0, 0.0, 0.0});
  PoseEstimate e = oneAt(0.0);
  monitor.assess(e, kStill, 0.9);
  for (std::size_t i = 0; i < p.lost_after; ++i) {
    e = oneAt(0.0);
    e.covariance = Eigen::Matrix3d::Identity() * 4.0;
    monitor.assess(e, kStill, 0.05);
  }
  EXPECT_EQ(e.status, LocalizationStatus::Lost);
}

TEST(LargestPositionSigma, IsTheSquareRootOfTheLargerEigenvalue) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c(0, 0) = 0.04;
  c(1, 1) = 0.01;
  EXPECT_DOUBLE_EQ(largestPositionSigma(c), 0.2);
  c << 0.25, 0.24, 0.0, 0.24, 0.25, 0.0, 0.0, 0.0, 9.0;  // eigenvalues 0.49, 0.01; yaw ignored
  EXPECT_NEAR(largestPositionSigma(c), 0.7, 1e-12);
}

TEST(LocalizationStatus, NamesReadBack) {
  for (const LocalizationStatus s : {LocalizationStatus::Initializing, LocalizationStatus::Tracking,
                                     LocalizationStatus::Ambiguous, LocalizationStatus::Lost}) {
    ASSERT_TRUE(parseStatus(statusName(s)).has_value());
    EXPECT_EQ(*parseStatus(statusName(s)), s);
  }
  EXPECT_FALSE(parseStatus("Tracking").has_value());
  EXPECT_FALSE(parseStatus("").has_value());
}

TEST(StatusParams, RangesAreChecked) {
  StatusParams p;
  EXPECT_NO_THROW(validate(p));
  p.min_share = 0.0;
  EXPECT_THROW(validate(p), ParameterError);
  p = StatusParams{};
  p.top_k = 0;
  EXPECT_THROW(validate(p), ParameterError);
  p = StatusParams{};
  p.fit_drop_ratio = 1.5;
  EXPECT_THROW(validate(p), ParameterError);
}

TEST(StatusParams, CovarianceParametersAreChecked) {
  const auto refused = [](void (*set)(StatusParams&), const std::string& key) {
    StatusParams p;
    set(p);
    try {
      validate(p);
      ADD_FAILURE() << key << ": accepted";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  refused([](StatusParams& p) { p.covariance_temperature = 0.0; }, "status.covariance_temperature");
  refused([](StatusParams& p) { p.covariance_temperature = std::nan(""); },
          "status.covariance_temperature");
  refused([](StatusParams& p) { p.odometry_xy_noise = -0.1; }, "status.odometry_xy_noise");
  refused([](StatusParams& p) { p.odometry_yaw_noise = 11.0; }, "status.odometry_yaw_noise");
  refused([](StatusParams& p) { p.max_tracking_sigma = 0.0; }, "status.max_tracking_sigma");
  StatusParams zero_noise;
  zero_noise.odometry_xy_noise = 0.0;
  zero_noise.odometry_yaw_noise = 0.0;
  EXPECT_NO_THROW(validate(zero_noise));
}

}  // namespace
}  // namespace bioloc
