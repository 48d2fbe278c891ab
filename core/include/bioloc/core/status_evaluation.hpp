#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "bioloc/core/evaluation.hpp"
#include "bioloc/core/status_record.hpp"
#include "bioloc/core/trajectory.hpp"

namespace bioloc {

/// @brief The 95 % quantile of chi² with 3 degrees of freedom: a pose (x, y, yaw) lies
/// inside its 95 % ellipsoid when its NEES is at most this.
inline constexpr double kChiSquare3Dof95 = 7.814727903251178;
/// @brief The 95 % quantile of chi² with 2 degrees of freedom (-2 ln 0.05), for the
/// position-only NEES.
inline constexpr double kChiSquare2Dof95 = 5.991464547107979;
/// @brief s: how far a status row's stamp may be from its estimate pose's stamp (TUM files
/// keep 6 decimals, status files every digit).
inline constexpr double kStatusStampTolerance = 1e-6;

/// @brief A closed stretch of time [begin, end] in s, begin <= end.
struct TimeInterval {
  double begin = 0.0;
  double end = 0.0;
};

/// @brief The thresholds of the status metrics (docs/EVALUATION.md, "Status").
struct StatusEvaluationParams {
  double association_tolerance = 0.02;  ///< s, as EvaluationParams::association_tolerance
  /// m: a `tracking` pose with a larger error is confidently wrong; one within it is on the
  /// true pose (after a cue sighting).
  double wrong_distance = 0.5;
  double hypothesis_distance = 0.5;  ///< m: a hypothesis this close to the truth holds it...
  double hypothesis_angle = 0.5;     ///< rad: ...if its heading is this close too
  int hypothesis_ranks = 4;          ///< only ranks 1..this count ("the top 4")
};

/// @brief What the status metrics score, besides the estimate and the ground truth.
struct StatusEvaluationInput {
  /// One per estimate pose, in the same order, stamps within kStatusStampTolerance.
  std::vector<StatusRecord> statuses;
  /// The top hypotheses per pose, by stamp then rank; nothing when none were written.
  std::optional<std::vector<HypothesisRecord>> hypotheses;
  std::vector<double> kidnaps;  ///< s, non-decreasing (meta.json's "kidnaps")
  /// When the one asymmetric cue of a symmetric world is in view, sorted and disjoint
  /// (meta.json's "cue_visible"); nothing for a world without one.
  std::optional<std::vector<TimeInterval>> cue_visible;
};

/// @brief Whether the reported covariance matches the errors, over the `tracking` poses.
struct ConsistencyStatistics {
  std::size_t n = 0;  ///< scored `tracking` poses
  /// Of those, how many carry a covariance that is not positive definite: a claim of
  /// certainty, counted outside the ellipse and left out of the mean.
  std::size_t singular = 0;
  std::optional<double> mean_nees;  ///< over the n - singular others; nothing when none
  double coverage = 0.0;  ///< share of the n with NEES at most the 95 % quantile (0 if n = 0)
};

/// @brief How soon the status left `tracking` after a kidnap.
struct KidnapDetection {
  double stamp = 0.0;  ///< the kidnap
  /// s from the kidnap to the first status after it that is not `tracking`, before the next
  /// kidnap; nothing when there is none.
  std::optional<double> delay;
};

/// @brief A moment after which the localizer has to find the pose again: the first pose
/// (a global start) or a kidnap.
struct StatusEvent {
  double stamp = 0.0;
  bool start = false;  ///< the first pose, not a kidnap
};

/// @brief How soon the true pose was among the top hypotheses after an event.
struct HypothesisAcquisition {
  StatusEvent event;
  /// s from the event to the first stamp, before the next kidnap, at which one of the top
  /// hypotheses is within hypothesis_distance and hypothesis_angle of the truth.
  std::optional<double> delay;
};

/// @brief What the status did around the first sighting of the asymmetric cue after an event.
struct CueAcquisition {
  StatusEvent event;
  std::optional<double> sighting;  ///< s: the first moment after the event the cue was in view
  /// s from the sighting to the first `tracking` pose within wrong_distance of the truth.
  std::optional<double> delay;
  std::size_t scored_before = 0;    ///< scored poses between the event and the sighting
  std::size_t wrong_before = 0;     ///< of them, `tracking` with error > wrong_distance
  double wrong_share_before = 0.0;  ///< wrong_before / scored_before (0 when none)
};

/// @brief Everything `bioloc evaluate --status` adds (docs/EVALUATION.md, "Status").
struct StatusReport {
  std::size_t poses = 0;   ///< status rows
  std::size_t scored = 0;  ///< of them, with a ground-truth pose within the tolerance
  std::size_t confidently_wrong_poses = 0;  ///< scored, `tracking`, error > wrong_distance
  double confidently_wrong = 0.0;           ///< confidently_wrong_poses / scored
  /// Share of the status rows per status, indexed by LocalizationStatus.
  std::array<double, 4> status_share{};
  ConsistencyStatistics nees;                     ///< (x, y, yaw), against kChiSquare3Dof95
  ConsistencyStatistics position_nees;            ///< (x, y) alone, against kChiSquare2Dof95
  std::vector<KidnapDetection> kidnap_detection;  ///< one per kidnap, in time order
  /// One per event (the start, then each kidnap); nothing without hypotheses.
  std::optional<std::vector<HypothesisAcquisition>> hypotheses;
  /// One per event; nothing without cue_visible.
  std::optional<std::vector<CueAcquisition>> cue;
};

/// @brief The share of status_share for one status.
[[nodiscard]] inline double shareOf(const StatusReport& report, LocalizationStatus status) {
  return report.status_share[static_cast<std::size_t>(status)];
}

/// @brief eᵀP⁻¹e for e = (dx, dy, dyaw) and P = [[xx, xy, 0], [xy, yy, 0], [0, 0, yawyaw]]
/// taken from the covariance; nothing when that P is not positive definite.
[[nodiscard]] std::optional<double> poseNees(const PoseError& error,
                                             const Eigen::Matrix3d& covariance);

/// @brief The same for (dx, dy) and the 2×2 position block alone.
[[nodiscard]] std::optional<double> positionNees(const PoseError& error,
                                                 const Eigen::Matrix3d& covariance);

/// @brief The index of the first status row whose stamp is more than kStatusStampTolerance
/// from the estimate pose at the same index, or the shorter length when one sequence has
/// rows beyond the other's end; nothing when they pair one to one.
[[nodiscard]] std::optional<std::size_t> firstStatusMismatch(
    const Trajectory& estimate, const std::vector<StatusRecord>& statuses);

/// @brief Scores the status, covariance and hypotheses a localizer reported against the
/// ground truth, with the association of evaluate(). Both trajectories sorted by stamp.
/// Throws std::invalid_argument when firstStatusMismatch finds a mismatch, kidnaps are
/// not sorted, hypotheses are not in stamp order or cue intervals are not sorted and
/// disjoint (the readers reject all of these with a file and line first).
StatusReport evaluateStatus(const Trajectory& estimate, const Trajectory& truth,
                            const StatusEvaluationInput& input,
                            const StatusEvaluationParams& params = {});

}  // namespace bioloc
