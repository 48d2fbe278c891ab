#pragma once

#include <cstddef>
#include <optional>

#include "bioloc/core/hypothesis.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/status_params.hpp"

namespace bioloc {

/// @brief `raw` (heaviest first) with every hypothesis that lies within merge_distance and
/// merge_angle of a heavier one folded into it (weights add, the heavier pose stays):
/// the fragments of one packet or cluster are one pose. Heaviest first again.
[[nodiscard]] HypothesisList mergeHypotheses(const HypothesisList& raw, const StatusParams& params);

/// @brief Gives every estimate of one localizer its status, by the rules of
/// docs/CONFIDENCE.md, from what any method can say: the hypotheses, the scan's fit at the
/// estimate, its covariance, and whether the estimate followed the odometry.
///
/// One monitor follows one localizer, update by update.
class StatusMonitor {
 public:
  /// @brief A monitor with `params` (checked by validate(StatusParams)).
  explicit StatusMonitor(const StatusParams& params) : params_(params) {}

  /// @brief The belief was spread over the map again (a global start or a
  /// re-initialization): nothing is tracked until a pose is confirmed.
  void restart();
  /// @brief The belief was set around a known pose: that pose is tracked from the start.
  void startTracking(const Pose2D& pose);

  /// @brief Sets `estimate`'s status, hypothesis_count and (merged, top_k) hypotheses from
  /// its raw hypotheses and covariance, given the odometry `motion` of this update and the
  /// scan's `fit` at estimate.pose.
  void assess(PoseEstimate& estimate, const Pose2D& motion, double fit);

  /// @brief The running fit of the scans seen while tracking (0 before the first).
  [[nodiscard]] double fitBaseline() const { return baseline_; }

 private:
  // The steps of assess(), in order.
  [[nodiscard]] bool poorFit(double fit) const;
  [[nodiscard]] bool jumped(const Pose2D& pose, const Pose2D& motion) const;
  [[nodiscard]] LocalizationStatus decide(std::size_t hypotheses, bool jump, bool determined) const;
  void remember(const PoseEstimate& estimate, bool poor);

  StatusParams params_;
  LocalizationStatus status_ = LocalizationStatus::Initializing;
  std::optional<Pose2D> previous_;  // the last output pose, if any
  bool tracked_since_restart_ = false;
  bool unpinned_while_tracking_ = false;  // ambiguous only for want of a determined pose
  std::size_t poor_streak_ = 0;
  std::size_t good_streak_ = 0;
  double baseline_ = 0.0;
};

}  // namespace bioloc
