#include "bioloc/core/evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "bioloc/core/pose2d.hpp"

namespace bioloc {

PoseError poseError(const StampedPose& estimate, const Pose2D& truth) {
  PoseError err;
  err.stamp = estimate.stamp;
  err.dx = estimate.pose.x - truth.x;
  err.dy = estimate.pose.y - truth.y;
  err.dyaw = normalizeAngle(estimate.pose.theta - truth.theta);
  err.dist = std::hypot(err.dx, err.dy);
  return err;
}

std::vector<std::optional<std::size_t>> nearestTruthIndices(const Trajectory& estimate,
                                                            const Trajectory& truth,
                                                            double tolerance) {
  std::vector<std::optional<std::size_t>> nearest;
  nearest.reserve(estimate.size());
  std::size_t j = 0;  // both series are sorted, so the nearest truth index only moves forward
  for (const StampedPose& e : estimate) {
    while (j + 1 < truth.size() &&
           std::abs(truth[j + 1].stamp - e.stamp) <= std::abs(truth[j].stamp - e.stamp)) {
      ++j;
    }
    if (truth.empty() || std::abs(truth[j].stamp - e.stamp) > tolerance) {
      nearest.emplace_back();
    } else {
      nearest.emplace_back(j);
    }
  }
  return nearest;
}

std::vector<PoseError> associate(const Trajectory& estimate, const Trajectory& truth,
                                 double tolerance, std::size_t* unmatched) {
  const std::vector<std::optional<std::size_t>> nearest =
      nearestTruthIndices(estimate, truth, tolerance);
  std::vector<PoseError> errors;
  errors.reserve(estimate.size());
  std::size_t missing = 0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    if (!nearest[i]) {
      ++missing;
      continue;
    }
    errors.push_back(poseError(estimate[i], truth[*nearest[i]].pose));
  }
  if (unmatched != nullptr) *unmatched = missing;
  return errors;
}

std::vector<double> uncoveredTruthStamps(const Trajectory& estimate, const Trajectory& truth,
                                         double tolerance) {
  std::vector<double> uncovered;
  std::size_t j = 0;  // the nearest estimate index only moves forward
  for (const StampedPose& t : truth) {
    while (j + 1 < estimate.size() &&
           std::abs(estimate[j + 1].stamp - t.stamp) <= std::abs(estimate[j].stamp - t.stamp)) {
      ++j;
    }
    if (estimate.empty() || std::abs(estimate[j].stamp - t.stamp) > tolerance) {
      uncovered.push_back(t.stamp);
    }
  }
  return uncovered;
}

ErrorStatistics summarize(const std::vector<PoseError>& errors, std::size_t begin, std::size_t end,
                          double error_threshold, std::size_t missing) {
  ErrorStatistics s;
  s.missing = missing;
  end = std::min(end, errors.size());
  if (begin >= end) return s;
  double sq = 0.0;
  std::size_t below = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const PoseError& e = errors[i];
    s.mean_abs_dx += std::abs(e.dx);
    s.mean_abs_dy += std::abs(e.dy);
    s.mean_dist += e.dist;
    s.mean_abs_dyaw += std::abs(e.dyaw);
    s.max_dist = std::max(s.max_dist, e.dist);
    sq += e.dist * e.dist;
    below += e.dist < error_threshold ? 1 : 0;
  }
  s.n = end - begin;
  const auto n = static_cast<double>(s.n);
  s.mean_abs_dx /= n;
  s.mean_abs_dy /= n;
  s.mean_dist /= n;
  s.mean_abs_dyaw /= n;
  s.rmse_dist = std::sqrt(sq / n);
  s.frac_below_thr = static_cast<double>(below) / (n + static_cast<double>(missing));
  return s;
}

namespace {

// Whether a gap stamp lies strictly between two consecutive errors' stamps.
bool gapBetween(const std::vector<double>& gaps, double from, double to) {
  const auto it = std::upper_bound(gaps.begin(), gaps.end(), from);
  return it != gaps.end() && *it < to;
}

// How many gap stamps lie at or after `stamp`.
std::size_t gapsFrom(const std::vector<double>& gaps, double stamp) {
  return static_cast<std::size_t>(gaps.end() - std::lower_bound(gaps.begin(), gaps.end(), stamp));
}

}  // namespace

SettleResult findSettle(const std::vector<PoseError>& errors, std::size_t begin, std::size_t end,
                        double error_threshold, double hold_time, const std::vector<double>& gaps) {
  end = std::min(end, errors.size());
  std::size_t run_start = end;  // first index of the current below-threshold run
  for (std::size_t i = begin; i < end; ++i) {
    if (errors[i].dist >= error_threshold) {
      run_start = end;
      continue;
    }
    if (run_start != end && gapBetween(gaps, errors[i - 1].stamp, errors[i].stamp)) {
      run_start = end;  // nothing was estimated in between: the stretch starts again here
    }
    if (run_start == end) run_start = i;
    if (errors[i].stamp - errors[run_start].stamp >= hold_time) {
      return {true, errors[run_start].stamp};
    }
  }
  return {};
}

EvaluationReport evaluate(const Trajectory& estimate, const Trajectory& truth,
                          const std::vector<double>& kidnap_stamps,
                          const EvaluationParams& params) {
  EvaluationReport r;
  r.errors = associate(estimate, truth, params.association_tolerance, &r.unmatched);
  const std::vector<double> gaps =
      uncoveredTruthStamps(estimate, truth, params.association_tolerance);
  r.missing_groundtruth = gaps.size();
  r.coverage = truth.empty() ? 0.0
                             : static_cast<double>(truth.size() - gaps.size()) /
                                   static_cast<double>(truth.size());
  const std::size_t n = r.errors.size();
  r.whole_run = summarize(r.errors, 0, n, params.error_threshold, gaps.size());

  const auto indexAfter = [&](double stamp) {
    return static_cast<std::size_t>(
        std::upper_bound(r.errors.begin(), r.errors.end(), stamp,
                         [](double s, const PoseError& e) { return s < e.stamp; }) -
        r.errors.begin());
  };

  // Convergence is judged before the first kidnap, so a later recovery is not mistaken for it.
  std::vector<double> kidnaps = kidnap_stamps;
  std::sort(kidnaps.begin(), kidnaps.end());
  const std::size_t first_kidnap = kidnaps.empty() ? n : indexAfter(kidnaps.front());
  const SettleResult settle =
      findSettle(r.errors, 0, first_kidnap, params.error_threshold, params.hold_time, gaps);
  r.converged = settle.settled;
  if (settle.settled) {
    r.time_to_converge = settle.settle_stamp - r.errors.front().stamp;
    const std::size_t from = static_cast<std::size_t>(
        std::lower_bound(r.errors.begin(), r.errors.end(), settle.settle_stamp,
                         [](const PoseError& e, double s) { return e.stamp < s; }) -
        r.errors.begin());
    r.after_convergence =
        summarize(r.errors, from, n, params.error_threshold, gapsFrom(gaps, settle.settle_stamp));
  }

  for (std::size_t k = 0; k < kidnaps.size(); ++k) {
    const std::size_t begin = indexAfter(kidnaps[k]);
    const std::size_t end = k + 1 < kidnaps.size() ? indexAfter(kidnaps[k + 1]) : n;
    // An empty window (no estimate after the kidnap) settles nowhere: not recovered.
    const SettleResult rec =
        findSettle(r.errors, begin, end, params.error_threshold, params.hold_time, gaps);
    KidnapRecovery kr;
    kr.stamp = kidnaps[k];
    kr.recovered = rec.settled;
    if (rec.settled) kr.recovery_time = rec.settle_stamp - kidnaps[k];
    r.kidnaps.push_back(kr);
  }
  return r;
}

}  // namespace bioloc
