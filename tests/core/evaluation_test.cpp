#include "bioloc/core/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bioloc {
namespace {

// Truth: a straight line along x at 1 m/s, sampled at 10 Hz for `seconds`.
Trajectory line(double seconds, double t0 = 0.0) {
  Trajectory t;
  for (int i = 0; i <= static_cast<int>(seconds * 10); ++i) {
    const double s = t0 + 0.1 * i;
    t.push_back({s, {s - t0, 0.0, 0.0}});
  }
  return t;
}

Trajectory offset(const Trajectory& truth, double dx, double dy, double dyaw) {
  Trajectory e = truth;
  for (auto& p : e) {
    p.pose.x += dx;
    p.pose.y += dy;
    p.pose.theta += dyaw;
  }
  return e;
}

TEST(Evaluation, ConstantOffsetGivesHandComputedTableColumns) {
  const Trajectory truth = line(10.0);
  const EvaluationReport r = evaluate(offset(truth, 0.03, -0.04, 0.1), truth, {}, {});
  EXPECT_EQ(r.whole_run.n, truth.size());
  EXPECT_EQ(r.unmatched, 0u);
  EXPECT_NEAR(r.whole_run.mean_abs_dx, 0.03, 1e-12);
  EXPECT_NEAR(r.whole_run.mean_abs_dy, 0.04, 1e-12);
  EXPECT_NEAR(r.whole_run.mean_dist, 0.05, 1e-12);
  EXPECT_NEAR(r.whole_run.rmse_dist, 0.05, 1e-12);
  EXPECT_NEAR(r.whole_run.mean_abs_dyaw, 0.1, 1e-12);
  EXPECT_NEAR(r.whole_run.max_dist, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(r.whole_run.frac_below_thr, 1.0);
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(*r.time_to_converge, 0.0, 1e-12);
}

TEST(Evaluation, RmseDiffersFromMeanForUnequalErrors) {
  // Errors 0.1 and 0.3 alternate: mean 0.2, RMSE sqrt((0.01 + 0.09) / 2) = sqrt(0.05).
  const Trajectory truth = line(9.9);
  Trajectory est = truth;
  for (std::size_t i = 0; i < est.size(); ++i) est[i].pose.y += (i % 2 == 0) ? 0.1 : 0.3;
  const EvaluationReport r = evaluate(est, truth, {}, {});
  ASSERT_EQ(r.whole_run.n % 2, 0u);
  EXPECT_NEAR(r.whole_run.mean_dist, 0.2, 1e-12);
  EXPECT_NEAR(r.whole_run.rmse_dist, std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(r.whole_run.frac_below_thr, 0.5, 1e-12);
  EXPECT_NEAR(r.whole_run.max_dist, 0.3, 1e-12);
}

TEST(Evaluation, TimeShiftBeyondToleranceLeavesPosesUnmatched) {
  const Trajectory truth = line(5.0);
  Trajectory shifted = truth;
  for (auto& p : shifted) p.stamp += 0.05;  // halfway between two truth samples
  const EvaluationReport r = evaluate(shifted, truth, {}, {});
  EXPECT_EQ(r.whole_run.n, 0u);
  EXPECT_EQ(r.unmatched, shifted.size());
}

TEST(Evaluation, TimeShiftWithinTolerancePairsWithTheNearestSample) {
  const Trajectory truth = line(5.0);
  Trajectory shifted = truth;
  for (auto& p : shifted) p.stamp += 0.07;  // 0.03 s before the next truth sample
  EvaluationParams params;
  params.association_tolerance = 0.05;
  const EvaluationReport r = evaluate(shifted, truth, {}, params);
  // Each estimate pairs with the next sample, 0.1 m further along x; the last has none.
  EXPECT_EQ(r.whole_run.n, shifted.size() - 1);
  EXPECT_EQ(r.unmatched, 1u);
  EXPECT_NEAR(r.whole_run.mean_abs_dx, 0.1, 1e-9);
  EXPECT_NEAR(r.whole_run.mean_abs_dy, 0.0, 1e-12);
}

TEST(Evaluation, DropoutCountsOnlyPresentEstimates) {
  const Trajectory truth = line(10.0);
  Trajectory est;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i >= 20 && i < 40) continue;  // 2 s without estimates
    est.push_back(truth[i]);
  }
  const EvaluationReport r = evaluate(est, truth, {}, {});
  EXPECT_EQ(r.whole_run.n, truth.size() - 20);
  EXPECT_DOUBLE_EQ(r.whole_run.mean_dist, 0.0);
}

TEST(Evaluation, ConvergenceIsTheStartOfTheFirstHeldStretch) {
  const Trajectory truth = line(20.0);
  Trajectory est = offset(truth, 1.0, 0.0, 0.0);
  // Good from 3.0 s to 6.0 s (too short to count), bad again, then good from 8.0 s on.
  for (auto& p : est) {
    const double t = p.stamp;
    if ((t > 2.95 && t < 6.05) || t > 7.95) p.pose.x -= 1.0;
  }
  const EvaluationReport r = evaluate(est, truth, {}, {});
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(*r.time_to_converge, 8.0, 1e-9);
  EXPECT_NEAR(r.after_convergence.mean_dist, 0.0, 1e-12);
  EXPECT_EQ(r.after_convergence.n, 121u);  // 8.0 s .. 20.0 s at 10 Hz
}

TEST(Evaluation, NeverSettlingMeansNotConverged) {
  const Trajectory truth = line(10.0);
  const EvaluationReport r = evaluate(offset(truth, 0.5, 0, 0), truth, {}, {});
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.time_to_converge.has_value());
  EXPECT_EQ(r.after_convergence.n, 0u);
}

TEST(Evaluation, KidnapRecoveryTimesAndNonRecovery) {
  const Trajectory truth = line(40.0);
  Trajectory est = truth;
  // Kidnap at 10 s: wrong for 3 s, then right. Kidnap at 25 s: wrong until the end.
  for (auto& p : est) {
    if (p.stamp > 10.0 && p.stamp < 12.95) p.pose.y += 2.0;
    if (p.stamp > 25.0) p.pose.y += 6.0;
  }
  const EvaluationReport r = evaluate(est, truth, {10.0, 25.0}, {});
  ASSERT_EQ(r.kidnaps.size(), 2u);
  EXPECT_TRUE(r.kidnaps[0].recovered);
  EXPECT_NEAR(*r.kidnaps[0].recovery_time, 3.0, 1e-9);
  EXPECT_FALSE(r.kidnaps[1].recovered);
  EXPECT_FALSE(r.kidnaps[1].recovery_time.has_value());
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(*r.time_to_converge, 0.0, 1e-12);
}

TEST(Evaluation, YawErrorWrapsAroundPi) {
  Trajectory truth{{0.0, {0, 0, 3.1}}};
  Trajectory est{{0.0, {0, 0, -3.1}}};
  const EvaluationReport r = evaluate(est, truth, {}, {});
  EXPECT_NEAR(r.whole_run.mean_abs_dyaw, 2 * M_PI - 6.2, 1e-9);
}

}  // namespace
}  // namespace bioloc
