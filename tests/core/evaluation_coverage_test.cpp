// Ground-truth poses without an estimate count: an estimate that covers only the first
// 40 s of a 200 s run used to score 100 % under 0.2 m.
#include <gtest/gtest.h>

#include "bioloc/core/evaluation.hpp"

namespace bioloc {
namespace {

// Truth along x at 1 m/s, 10 Hz, from t0 for `seconds`.
Trajectory line(double seconds, double t0 = 0.0) {
  Trajectory t;
  for (int i = 0; i <= static_cast<int>(seconds * 10 + 0.5); ++i) {
    const double s = t0 + 0.1 * i;
    t.push_back({s, {s, 0.0, 0.0}});
  }
  return t;
}

// The truth poses with stamps in [from, to), as a perfect estimate.
Trajectory perfectBetween(const Trajectory& truth, double from, double to) {
  Trajectory e;
  for (const StampedPose& p : truth) {
    if (p.stamp >= from - 1e-9 && p.stamp < to - 1e-9) e.push_back(p);
  }
  return e;
}

TEST(EvaluationCoverage, AnEstimateOfTheFirstFifthScoresOneFifth) {
  const Trajectory truth = line(200.0);                          // 2001 poses
  const Trajectory estimate = perfectBetween(truth, 0.0, 40.0);  // 400 poses
  const EvaluationReport r = evaluate(estimate, truth, {}, {});
  EXPECT_EQ(r.whole_run.n, 400u);
  EXPECT_EQ(r.missing_groundtruth, 1601u);
  EXPECT_EQ(r.whole_run.missing, 1601u);
  EXPECT_NEAR(r.coverage, 400.0 / 2001.0, 1e-12);
  EXPECT_NEAR(r.whole_run.frac_below_thr, 400.0 / 2001.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.whole_run.mean_dist, 0.0);  // the pairs themselves are perfect
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.after_convergence.frac_below_thr, 400.0 / 2001.0, 1e-12);
}

TEST(EvaluationCoverage, FullCoverageScoresAsBefore) {
  const Trajectory truth = line(20.0);
  const EvaluationReport r = evaluate(truth, truth, {}, {});
  EXPECT_EQ(r.missing_groundtruth, 0u);
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
  EXPECT_DOUBLE_EQ(r.whole_run.frac_below_thr, 1.0);
}

TEST(EvaluationCoverage, AKidnapWithoutAnyEstimateAfterItIsNotRecovered) {
  const Trajectory truth = line(200.0);
  const EvaluationReport r = evaluate(perfectBetween(truth, 0.0, 40.0), truth, {50.0, 150.0}, {});
  ASSERT_EQ(r.kidnaps.size(), 2u);
  EXPECT_FALSE(r.kidnaps[0].recovered);
  EXPECT_FALSE(r.kidnaps[1].recovered);
}

TEST(EvaluationCoverage, NoEstimateAtAllStillListsTheKidnapsAsNotRecovered) {
  const Trajectory truth = line(20.0);
  const EvaluationReport r = evaluate({}, truth, {5.0}, {});
  EXPECT_EQ(r.whole_run.n, 0u);
  EXPECT_EQ(r.missing_groundtruth, truth.size());
  EXPECT_DOUBLE_EQ(r.coverage, 0.0);
  ASSERT_EQ(r.kidnaps.size(), 1u);
  EXPECT_FALSE(r.kidnaps[0].recovered);
}

TEST(EvaluationCoverage, ASettledStretchDoesNotSpanTimeWithoutEstimates) {
  // After the kidnap at 50 s: good estimates at 50.1-51.0 s, nothing until 60 s, good
  // again from 60 s. Two good samples 9 s apart are no held stretch: recovery at 60 s.
  const Trajectory truth = line(100.0);
  Trajectory estimate = perfectBetween(truth, 0.0, 50.05);
  for (auto& p : estimate) {
    if (p.stamp > 49.0) p.pose.y += 3.0;  // lost just before the kidnap window
  }
  for (const StampedPose& p : perfectBetween(truth, 50.1, 51.05)) estimate.push_back(p);
  for (const StampedPose& p : perfectBetween(truth, 60.0, 100.05)) estimate.push_back(p);
  const EvaluationReport r = evaluate(estimate, truth, {50.0}, {});
  ASSERT_EQ(r.kidnaps.size(), 1u);
  ASSERT_TRUE(r.kidnaps[0].recovered);
  EXPECT_NEAR(*r.kidnaps[0].recovery_time, 10.0, 1e-9);
}

TEST(EvaluationCoverage, ConvergenceDoesNotSpanAGapEither) {
  // Good at 0-1 s and from 10 s on; truth everywhere: converged at 10 s, not at 0 s.
  const Trajectory truth = line(30.0);
  Trajectory estimate = perfectBetween(truth, 0.0, 1.05);
  for (const StampedPose& p : perfectBetween(truth, 10.0, 30.05)) estimate.push_back(p);
  const EvaluationReport r = evaluate(estimate, truth, {}, {});
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(*r.time_to_converge, 10.0, 1e-9);
  EXPECT_EQ(r.after_convergence.missing, 0u);
}

TEST(EvaluationCoverage, UncoveredStampsAreTheTruthPosesWithoutAnEstimate) {
  const Trajectory truth = line(1.0);  // 0.0 .. 1.0
  const Trajectory estimate = perfectBetween(truth, 0.0, 0.55);
  const std::vector<double> gaps = uncoveredTruthStamps(estimate, truth, 0.02);
  ASSERT_EQ(gaps.size(), 5u);
  EXPECT_NEAR(gaps.front(), 0.6, 1e-9);
  EXPECT_NEAR(gaps.back(), 1.0, 1e-9);
}

}  // namespace
}  // namespace bioloc
