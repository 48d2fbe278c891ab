#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "bioloc/core/trajectory.hpp"

namespace bioloc {

/// @brief How estimates are scored against ground truth (docs/EVALUATION.md defines each term).
struct EvaluationParams {
  double association_tolerance = 0.02;  ///< s: an estimate pairs with the nearest truth within this
  double error_threshold = 0.2;         ///< m: "localized" means distance error below this
  double hold_time = 5.0;               ///< s: the error must stay below the threshold this long
};

/// @brief The paper's Table I columns plus a few more, over one set of associated poses.
struct ErrorStatistics {
  std::size_t n = 0;           ///< associated pose pairs
  std::size_t missing = 0;     ///< ground-truth poses in the span that got no estimate
  double mean_abs_dx = 0.0;    ///< m
  double mean_abs_dy = 0.0;    ///< m
  double mean_dist = 0.0;      ///< m, mean Euclidean position error
  double rmse_dist = 0.0;      ///< m, root of the mean squared position error
  double mean_abs_dyaw = 0.0;  ///< rad
  double max_dist = 0.0;       ///< m
  /// Share of the span's ground-truth poses localized: pairs with distance error <
  /// error_threshold over n + missing (a pose without an estimate is not localized).
  double frac_below_thr = 0.0;
};

/// @brief When an error series first settles: the start of the first stretch of at least
/// hold_time during which every error stays below the threshold.
struct SettleResult {
  bool settled = false;
  double settle_stamp = 0.0;  ///< stamp of the first sample of that stretch
};

/// @brief Recovery from one kidnap.
struct KidnapRecovery {
  double stamp = 0.0;  ///< when the kidnap happened
  bool recovered = false;
  std::optional<double> recovery_time;  ///< s from the kidnap to the start of the settled stretch
};

/// @brief One associated pose pair and its error.
struct PoseError {
  double stamp = 0.0;
  double dx = 0.0, dy = 0.0, dyaw = 0.0, dist = 0.0;
};

/// @brief Everything `bioloc evaluate` reports.
struct EvaluationReport {
  std::vector<PoseError> errors;  ///< per associated estimate, in time order
  std::size_t unmatched = 0;      ///< estimates with no ground truth within the tolerance
  /// Ground-truth poses with no estimate within the association tolerance.
  std::size_t missing_groundtruth = 0;
  /// Share of the ground-truth poses that got an estimate, in [0, 1] (0 without ground truth).
  double coverage = 0.0;
  ErrorStatistics whole_run;
  ErrorStatistics after_convergence;  ///< from the convergence stamp on (empty if never)
  bool converged = false;
  std::optional<double> time_to_converge;  ///< s from the first estimate
  std::vector<KidnapRecovery> kidnaps;
};

/// @brief The error of an estimated pose against the true pose: dx, dy, dist and dyaw
/// wrapped to (-pi, pi] (docs/EVALUATION.md, "Per-pose errors"), at the estimate's stamp.
PoseError poseError(const StampedPose& estimate, const Pose2D& truth);

/// @brief For each estimate, the index of the ground-truth pose nearest in time, or nothing
/// when none lies within the tolerance: the association every statistic uses. Both
/// trajectories must be sorted by stamp.
std::vector<std::optional<std::size_t>> nearestTruthIndices(const Trajectory& estimate,
                                                            const Trajectory& truth,
                                                            double tolerance);

/// @brief Pair each estimate with the ground-truth pose nearest in time (within tolerance).
/// Both trajectories must be sorted by stamp.
std::vector<PoseError> associate(const Trajectory& estimate, const Trajectory& truth,
                                 double tolerance, std::size_t* unmatched = nullptr);

/// @brief Stamps of the ground-truth poses that have no estimate within the tolerance, in
/// order. Both trajectories must be sorted by stamp.
std::vector<double> uncoveredTruthStamps(const Trajectory& estimate, const Trajectory& truth,
                                         double tolerance);

/// @brief Table-I statistics over a range of errors; `missing` ground-truth poses of the
/// same span had no estimate and count as not localized in frac_below_thr.
ErrorStatistics summarize(const std::vector<PoseError>& errors, std::size_t begin, std::size_t end,
                          double error_threshold, std::size_t missing = 0);

/// @brief The first settled stretch among errors[begin, end) (see SettleResult). A stretch
/// still running at `end` counts only if it already lasted hold_time. A stamp of `gaps`
/// (sorted: ground-truth poses without an estimate) between two errors breaks a stretch,
/// so a stretch never spans time in which nothing was estimated.
SettleResult findSettle(const std::vector<PoseError>& errors, std::size_t begin, std::size_t end,
                        double error_threshold, double hold_time,
                        const std::vector<double>& gaps = {});

/// @brief Full evaluation; `kidnap_stamps` may be empty. Every ground-truth pose counts:
/// one without an estimate is not localized (frac_below_thr, coverage), breaks a settled
/// stretch, and a kidnap whose window has no estimate is not recovered.
EvaluationReport evaluate(const Trajectory& estimate, const Trajectory& truth,
                          const std::vector<double>& kidnap_stamps, const EvaluationParams& params);

}  // namespace bioloc
