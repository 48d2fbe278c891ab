// evaluateStatus: confidently wrong, kidnap detection, NEES and coverage, status shares,
// hypothesis and cue acquisition, each against values worked out by hand.
#include "bioloc/core/status_evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bioloc {
namespace {

using S = LocalizationStatus;

// Truth: a straight line along x at 1 m/s at 10 Hz, stamps i / 10 exactly, i = 0..n-1.
Trajectory line(int n) {
  Trajectory t;
  for (int i = 0; i < n; ++i) {
    const double s = i / 10.0;
    t.push_back({s, {s, 0.0, 0.0}});
  }
  return t;
}

Eigen::Matrix3d diagonal(double xx, double yy, double yawyaw) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c(0, 0) = xx;
  c(1, 1) = yy;
  c(2, 2) = yawyaw;
  return c;
}

// One tracking record per pose of the estimate, with a small round covariance.
std::vector<StatusRecord> tracking(const Trajectory& estimate) {
  std::vector<StatusRecord> records;
  for (const StampedPose& p : estimate) {
    records.push_back({p.stamp, S::Tracking, 0.9, diagonal(0.01, 0.01, 0.01), 1});
  }
  return records;
}

PoseError errorOf(double dx, double dy, double dyaw) { return {0.0, dx, dy, dyaw, 0.0}; }

TEST(StatusEvaluation, NeesOfACorrelatedCovarianceMatchesTheHandInverse) {
  // P2 = [[2, 0.5], [0.5, 1]], det 1.75, inverse [[1, -0.5], [-0.5, 2]] / 1.75;
  // e2 = (1, 2): (1 - 2 + 8) / 1.75 = 4; yaw: 0.3² / 0.09 = 1.
  Eigen::Matrix3d p = diagonal(2.0, 1.0, 0.09);
  p(0, 1) = p(1, 0) = 0.5;
  p(0, 2) = p(2, 0) = 7.0;  // ignored: heading and position are taken as uncorrelated
  const PoseError e = errorOf(1.0, 2.0, 0.3);
  ASSERT_TRUE(positionNees(e, p));
  EXPECT_NEAR(*positionNees(e, p), 4.0, 1e-12);
  ASSERT_TRUE(poseNees(e, p));
  EXPECT_NEAR(*poseNees(e, p), 5.0, 1e-12);
}

TEST(StatusEvaluation, NeesIsUndefinedForACovarianceThatIsNotPositiveDefinite) {
  const PoseError e = errorOf(0.1, 0.1, 0.1);
  EXPECT_FALSE(positionNees(e, diagonal(0.0, 1.0, 1.0)));
  Eigen::Matrix3d degenerate = diagonal(1.0, 1.0, 1.0);
  degenerate(0, 1) = degenerate(1, 0) = 1.0;  // det 0: a line, not an ellipse
  EXPECT_FALSE(positionNees(e, degenerate));
  EXPECT_FALSE(poseNees(e, degenerate));
  // A zero heading variance leaves the position NEES defined, the pose NEES not.
  EXPECT_TRUE(positionNees(e, diagonal(1.0, 1.0, 0.0)));
  EXPECT_FALSE(poseNees(e, diagonal(1.0, 1.0, 0.0)));
}

TEST(StatusEvaluation, ConfidentlyWrongAndSharesCountTheHandPickedPoses) {
  const Trajectory truth = line(10);
  Trajectory estimate = truth;
  std::vector<StatusRecord> statuses = tracking(estimate);
  const auto set = [&](std::size_t i, S status, double dy) {
    estimate[i].pose.y = dy;
    statuses[i].status = status;
  };
  set(0, S::Initializing, 1.0);
  set(1, S::Initializing, 1.0);
  set(2, S::Tracking, 0.6);   // confidently wrong
  set(3, S::Tracking, 0.5);   // exactly at the threshold: not wrong
  set(4, S::Ambiguous, 0.7);  // wrong, but says so
  for (std::size_t i = 5; i < 9; ++i) set(i, S::Tracking, 0.1);
  set(9, S::Lost, 2.0);
  // A tracking pose far off with no ground truth near it in time is not scored.
  estimate.push_back({2.0, {50.0, 50.0, 0.0}});
  statuses.push_back({2.0, S::Tracking, 1.0, diagonal(0.01, 0.01, 0.01), 1});

  const StatusReport r = evaluateStatus(estimate, truth, {statuses, {}, {}, {}});
  EXPECT_EQ(r.poses, 11u);
  EXPECT_EQ(r.scored, 10u);
  EXPECT_EQ(r.confidently_wrong_poses, 1u);
  EXPECT_DOUBLE_EQ(r.confidently_wrong, 0.1);
  EXPECT_DOUBLE_EQ(shareOf(r, S::Initializing), 2.0 / 11.0);
  EXPECT_DOUBLE_EQ(shareOf(r, S::Tracking), 7.0 / 11.0);
  EXPECT_DOUBLE_EQ(shareOf(r, S::Ambiguous), 1.0 / 11.0);
  EXPECT_DOUBLE_EQ(shareOf(r, S::Lost), 1.0 / 11.0);
  EXPECT_TRUE(r.kidnap_detection.empty());
  EXPECT_FALSE(r.hypotheses);
  EXPECT_FALSE(r.cue);
}

TEST(StatusEvaluation, NeesMeanAndCoverageOverTrackingPosesOnly) {
  const Trajectory truth = line(8);
  Trajectory estimate = truth;
  std::vector<StatusRecord> statuses = tracking(estimate);  // covariance diag(0.01) each
  // NEES by hand (position; pose = position + dyaw² / 0.01):
  estimate[0].pose.y = 0.1;  // 1; 1           inside both
  estimate[1].pose.y = 0.3;  // 9; 9 + 1 = 10  outside both
  estimate[1].pose.theta = 0.1;
  estimate[2].pose.y = 0.2;  // 4; 4 + 4 = 8   inside 2D (5.991), outside 3D (7.815)
  estimate[2].pose.theta = 0.2;
  statuses[3].covariance = Eigen::Matrix3d::Zero();  // singular: counted outside
  // Heading errors wrap: truth pi - 0.05, estimate -pi + 0.05 differ by 0.1 (NEES 1 + 1).
  estimate[4].pose.y = 0.1;
  estimate[4].pose.theta = -std::numbers::pi + 0.05;
  Trajectory shifted_truth = truth;
  shifted_truth[4].pose.theta = std::numbers::pi - 0.05;
  // Not tracking: left out whatever its NEES.
  for (std::size_t i = 5; i < 8; ++i) {
    statuses[i].status = i == 5 ? S::Ambiguous : (i == 6 ? S::Lost : S::Initializing);
    estimate[i].pose.y = 3.0;
  }
  const StatusReport r = evaluateStatus(estimate, shifted_truth, {statuses, {}, {}, {}});
  EXPECT_EQ(r.nees.n, 5u);
  EXPECT_EQ(r.nees.singular, 1u);
  ASSERT_TRUE(r.nees.mean_nees);
  EXPECT_NEAR(*r.nees.mean_nees, (1.0 + 10.0 + 8.0 + 2.0) / 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.nees.coverage, 2.0 / 5.0);  // poses 0 and 4
  EXPECT_EQ(r.position_nees.n, 5u);
  EXPECT_EQ(r.position_nees.singular, 1u);
  ASSERT_TRUE(r.position_nees.mean_nees);
  EXPECT_NEAR(*r.position_nees.mean_nees, (1.0 + 9.0 + 4.0 + 1.0) / 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.position_nees.coverage, 3.0 / 5.0);  // poses 0, 2 and 4
}

TEST(StatusEvaluation, NoTrackingPoseLeavesTheNeesUndefined) {
  const Trajectory truth = line(5);
  std::vector<StatusRecord> statuses = tracking(truth);
  for (StatusRecord& s : statuses) s.status = S::Lost;
  const StatusReport r = evaluateStatus(truth, truth, {statuses, {}, {}, {}});
  EXPECT_EQ(r.nees.n, 0u);
  EXPECT_FALSE(r.nees.mean_nees);
  EXPECT_EQ(r.nees.coverage, 0.0);
}

TEST(StatusEvaluation, KidnapDetectionIsTheFirstNonTrackingStatusAfterEachKidnap) {
  const Trajectory truth = line(100);
  std::vector<StatusRecord> statuses = tracking(truth);
  statuses[30].status = S::Ambiguous;  // at 3.0, the kidnap's own stamp: not after it
  for (std::size_t i = 35; i <= 40; ++i) statuses[i].status = S::Lost;
  // Kidnap 2 at 6.0 is never noticed; kidnap 3 at 8.0 at once, at 8.1.
  statuses[81].status = S::Ambiguous;
  const StatusReport r = evaluateStatus(truth, truth, {statuses, {}, {3.0, 6.0, 8.0}, {}});
  ASSERT_EQ(r.kidnap_detection.size(), 3u);
  EXPECT_EQ(r.kidnap_detection[0].stamp, 3.0);
  ASSERT_TRUE(r.kidnap_detection[0].delay);
  EXPECT_NEAR(*r.kidnap_detection[0].delay, 0.5, 1e-12);
  EXPECT_FALSE(r.kidnap_detection[1].delay);
  ASSERT_TRUE(r.kidnap_detection[2].delay);
  EXPECT_NEAR(*r.kidnap_detection[2].delay, 0.1, 1e-12);
}

TEST(StatusEvaluation, HypothesisAcquisitionNeedsATopRankCloseInPositionAndHeading) {
  const Trajectory truth = line(100);
  const std::vector<StatusRecord> statuses = tracking(truth);
  std::vector<HypothesisRecord> hypotheses;
  // At every stamp rank 1 is far off; a few stamps add a candidate near the truth.
  const auto add = [&](std::size_t i, int rank, double dy, double dyaw) {
    const Pose2D& t = truth[i].pose;
    hypotheses.push_back({truth[i].stamp, rank, {t.x, t.y + dy, t.theta + dyaw}, 0.1});
  };
  for (std::size_t i = 0; i < truth.size(); ++i) {
    add(i, 1, 5.0, 0.0);
    if (i == 10) add(i, 5, 0.0, 0.0);     // 1.0: right, but rank 5 is not in the top 4
    if (i == 15) add(i, 2, 0.45, 0.6);    // 1.5: heading 0.6 rad off
    if (i == 17) add(i, 2, 0.6, 0.0);     // 1.7: 0.6 m off
    if (i == 20) add(i, 4, 0.45, -0.45);  // 2.0: holds the truth
    if (i == 50) add(i, 2, 0.0, 0.0);     // at the kidnap's stamp: not after it
    if (i == 63) add(i, 2, 0.1, 0.1);     // 6.3: 1.3 s after the kidnap at 5.0
  }
  const StatusReport r = evaluateStatus(truth, truth, {statuses, hypotheses, {5.0, 8.0}, {}});
  ASSERT_TRUE(r.hypotheses);
  ASSERT_EQ(r.hypotheses->size(), 3u);
  const auto& h = *r.hypotheses;
  EXPECT_TRUE(h[0].event.start);
  EXPECT_EQ(h[0].event.stamp, 0.0);
  ASSERT_TRUE(h[0].delay);
  EXPECT_NEAR(*h[0].delay, 2.0, 1e-12);
  EXPECT_FALSE(h[1].event.start);
  EXPECT_EQ(h[1].event.stamp, 5.0);
  ASSERT_TRUE(h[1].delay);
  EXPECT_NEAR(*h[1].delay, 1.3, 1e-12);
  EXPECT_EQ(h[2].event.stamp, 8.0);
  EXPECT_FALSE(h[2].delay);
}

TEST(StatusEvaluation, HypothesisAcquisitionBeforeTheNextKidnapOnly) {
  // The only candidate on the truth comes after the second kidnap: the first never
  // acquires, the second does at once.
  const Trajectory truth = line(40);
  std::vector<HypothesisRecord> hypotheses;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool right = i >= 31;
    hypotheses.push_back({truth[i].stamp, 1, {truth[i].pose.x, right ? 0.0 : 3.0, 0.0}, 1.0});
  }
  const StatusReport r =
      evaluateStatus(truth, truth, {tracking(truth), hypotheses, {1.0, 3.0}, {}});
  ASSERT_EQ(r.hypotheses->size(), 3u);
  EXPECT_FALSE((*r.hypotheses)[0].delay);
  EXPECT_FALSE((*r.hypotheses)[1].delay);
  ASSERT_TRUE((*r.hypotheses)[2].delay);
  EXPECT_NEAR(*(*r.hypotheses)[2].delay, 0.1, 1e-12);
}

TEST(StatusEvaluation, CueAcquisitionFromTheFirstSightingAfterEachEvent) {
  const Trajectory truth = line(100);
  Trajectory estimate = truth;
  std::vector<StatusRecord> statuses = tracking(estimate);
  const auto span = [&](std::size_t from, std::size_t to, S status, double dy) {
    for (std::size_t i = from; i <= to; ++i) {
      statuses[i].status = status;
      estimate[i].pose.y = dy;
    }
  };
  // Start: initializing, then 10 confidently wrong poses, ambiguous when the cue shows at
  // 2.0, tracking on the truth from 3.0.
  span(0, 9, S::Initializing, 3.0);
  span(10, 19, S::Tracking, 1.0);
  span(20, 29, S::Ambiguous, 1.0);
  span(30, 50, S::Tracking, 0.1);
  // Kidnap at 5.0: wrong and sure until the cue shows at 7.05, lost, back on the truth at 7.5.
  span(51, 70, S::Tracking, 2.0);
  span(71, 74, S::Lost, 2.0);
  span(75, 99, S::Tracking, 0.1);
  const std::vector<TimeInterval> cue = {{2.0, 2.5}, {4.0, 4.2}, {7.05, 9.0}};
  const StatusReport r = evaluateStatus(estimate, truth, {statuses, {}, {5.0}, cue});
  ASSERT_TRUE(r.cue);
  ASSERT_EQ(r.cue->size(), 2u);
  const CueAcquisition& start = (*r.cue)[0];
  EXPECT_TRUE(start.event.start);
  ASSERT_TRUE(start.sighting);
  EXPECT_EQ(*start.sighting, 2.0);
  ASSERT_TRUE(start.delay);
  EXPECT_NEAR(*start.delay, 1.0, 1e-12);
  EXPECT_EQ(start.scored_before, 20u);
  EXPECT_EQ(start.wrong_before, 10u);
  EXPECT_DOUBLE_EQ(start.wrong_share_before, 0.5);
  const CueAcquisition& kidnap = (*r.cue)[1];
  EXPECT_EQ(kidnap.event.stamp, 5.0);
  ASSERT_TRUE(kidnap.sighting);
  EXPECT_EQ(*kidnap.sighting, 7.05);
  ASSERT_TRUE(kidnap.delay);
  EXPECT_NEAR(*kidnap.delay, 0.45, 1e-12);
  EXPECT_EQ(kidnap.scored_before, 20u);  // 5.1 .. 7.0
  EXPECT_EQ(kidnap.wrong_before, 20u);
  EXPECT_DOUBLE_EQ(kidnap.wrong_share_before, 1.0);
  // The kidnap confidently wrong for 2 s, plus the start's 10 poses.
  EXPECT_EQ(r.confidently_wrong_poses, 30u);
}

TEST(StatusEvaluation, CueInViewAtTheEventIsSeenAtOnceAndNoSightingCountsTheWholeWindow) {
  const Trajectory truth = line(60);
  std::vector<StatusRecord> statuses = tracking(truth);
  for (std::size_t i = 31; i < 60; ++i) statuses[i].status = S::Ambiguous;
  // In view from 0.5 to 3.5: seen at the kidnap at 2.0 itself; nothing after the one at 4.0.
  const std::vector<TimeInterval> cue = {{0.5, 3.5}};
  const StatusReport r = evaluateStatus(truth, truth, {statuses, {}, {2.0, 4.0}, cue});
  ASSERT_EQ(r.cue->size(), 3u);
  EXPECT_EQ(*(*r.cue)[0].sighting, 0.5);
  ASSERT_TRUE((*r.cue)[0].delay);
  EXPECT_EQ(*(*r.cue)[0].delay, 0.0);        // the pose at 0.5 is tracking on the truth
  EXPECT_EQ((*r.cue)[0].scored_before, 5u);  // 0.0 .. 0.4
  EXPECT_EQ(*(*r.cue)[1].sighting, 2.0);
  ASSERT_TRUE((*r.cue)[1].delay);
  EXPECT_NEAR(*(*r.cue)[1].delay, 0.1, 1e-12);  // 2.1: the first pose after the kidnap
  EXPECT_EQ((*r.cue)[1].scored_before, 0u);
  EXPECT_FALSE((*r.cue)[2].sighting);
  EXPECT_FALSE((*r.cue)[2].delay);
  EXPECT_EQ((*r.cue)[2].scored_before, 19u);  // 4.1 .. 5.9, all ambiguous
  EXPECT_EQ((*r.cue)[2].wrong_before, 0u);
}

TEST(StatusEvaluation, StatusRowsMustPairWithTheEstimatePoses) {
  const Trajectory truth = line(5);
  std::vector<StatusRecord> statuses = tracking(truth);
  EXPECT_FALSE(firstStatusMismatch(truth, statuses));
  statuses[2].stamp += 5e-7;  // within what a TUM file's 6 decimals keep
  EXPECT_FALSE(firstStatusMismatch(truth, statuses));
  statuses[3].stamp += 2e-6;
  ASSERT_TRUE(firstStatusMismatch(truth, statuses));
  EXPECT_EQ(*firstStatusMismatch(truth, statuses), 3u);
  EXPECT_THROW((void)evaluateStatus(truth, truth, {statuses, {}, {}, {}}), std::invalid_argument);
  statuses = tracking(truth);
  statuses.pop_back();
  EXPECT_EQ(*firstStatusMismatch(truth, statuses), 4u);
  EXPECT_THROW((void)evaluateStatus(truth, truth, {statuses, {}, {}, {}}), std::invalid_argument);
}

TEST(StatusEvaluation, RejectsUnsortedEventsAndOverlappingCueIntervals) {
  const Trajectory truth = line(5);
  const std::vector<StatusRecord> statuses = tracking(truth);
  EXPECT_THROW((void)evaluateStatus(truth, truth, {statuses, {}, {2.0, 1.0}, {}}),
               std::invalid_argument);
  const std::vector<TimeInterval> overlapping = {{0.0, 1.0}, {0.5, 2.0}};
  EXPECT_THROW((void)evaluateStatus(truth, truth, {statuses, {}, {}, overlapping}),
               std::invalid_argument);
  const std::vector<TimeInterval> reversed = {{1.0, 0.5}};
  EXPECT_THROW((void)evaluateStatus(truth, truth, {statuses, {}, {}, reversed}),
               std::invalid_argument);
  const std::vector<HypothesisRecord> unsorted = {{0.2, 1, {}, 1.0}, {0.1, 1, {}, 1.0}};
  EXPECT_THROW((void)evaluateStatus(truth, truth, {statuses, unsorted, {}, {}}),
               std::invalid_argument);
}

TEST(StatusEvaluation, EmptyInputGivesAnEmptyReport) {
  const StatusReport r = evaluateStatus({}, line(5), {{}, std::vector<HypothesisRecord>{}, {}, {}});
  EXPECT_EQ(r.poses, 0u);
  EXPECT_EQ(r.scored, 0u);
  EXPECT_EQ(r.confidently_wrong, 0.0);
  EXPECT_EQ(shareOf(r, S::Tracking), 0.0);
  ASSERT_TRUE(r.hypotheses);
  EXPECT_TRUE(r.hypotheses->empty());  // no first pose, no kidnap: no event
}

}  // namespace
}  // namespace bioloc
