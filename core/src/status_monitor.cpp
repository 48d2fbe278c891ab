#include "bioloc/core/status_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "bioloc/core/pose_covariance.hpp"

namespace bioloc {

HypothesisList mergeHypotheses(const HypothesisList& raw, const StatusParams& params) {
  HypothesisList merged;
  for (const Hypothesis& h : raw) {
    const auto home = std::find_if(merged.begin(), merged.end(), [&](const Hypothesis& kept) {
      return samePlace(kept.pose, h.pose, params.merge_distance, params.merge_angle);
    });
    if (home == merged.end()) {
      merged.push_back(h);
    } else {
      home->weight = std::min(1.0, home->weight + h.weight);  // shares summed in floating point
    }
  }
  // Folding can lift a lighter pose above one kept before it. Insertion sort: stable (ties
  // keep their order) and, on at most HypothesisList::kCapacity items, no heap buffer.
  for (std::size_t i = 1; i < merged.size(); ++i) {
    for (std::size_t j = i; j > 0 && merged[j].weight > merged[j - 1].weight; --j) {
      std::swap(merged[j], merged[j - 1]);
    }
  }
  return merged;
}

void StatusMonitor::restart() {
  status_ = LocalizationStatus::Initializing;
  previous_.reset();
  tracked_since_restart_ = false;
  poor_streak_ = 0;
  good_streak_ = 0;
  unpinned_while_tracking_ = false;
}

void StatusMonitor::startTracking(const Pose2D& pose) {
  restart();
  status_ = LocalizationStatus::Tracking;
  previous_ = pose;
  tracked_since_restart_ = true;
}

void StatusMonitor::assess(PoseEstimate& estimate, const Pose2D& motion, double fit) {
  HypothesisList merged = mergeHypotheses(estimate.hypotheses, params_);
  const auto count = static_cast<std::size_t>(
      std::count_if(merged.begin(), merged.end(),
                    [&](const Hypothesis& h) { return h.weight >= params_.min_share; }));
  const bool poor = poorFit(fit);
  const bool jump = jumped(estimate.pose, motion);
  const bool determined = largestPositionSigma(estimate.covariance) <= params_.max_tracking_sigma;
  poor_streak_ = poor ? poor_streak_ + 1 : 0;
  good_streak_ = (!poor && !jump && count == 1 && determined) ? good_streak_ + 1 : 0;
  const LocalizationStatus before = status_;
  status_ = decide(count, jump, determined);
  // Tracking that went ambiguous only because the pose stopped being determined resumes
  // as soon as it is determined again: the belief did not change its mind.
  unpinned_while_tracking_ = status_ == LocalizationStatus::Ambiguous && !determined &&
                             count == 1 && !jump &&
                             (before == LocalizationStatus::Tracking || unpinned_while_tracking_);
  merged.truncate(params_.top_k);
  estimate.hypotheses = merged;
  estimate.hypothesis_count = count;
  estimate.fit = fit;
  estimate.status = status_;
  remember(estimate, poor);
}

bool StatusMonitor::poorFit(double fit) const {
  return !(fit >= params_.min_fit) || (baseline_ > 0.0 && fit < params_.fit_drop_ratio * baseline_);
}

bool StatusMonitor::jumped(const Pose2D& pose, const Pose2D& motion) const {
  if (!previous_) return false;
  return !samePlace(compose(*previous_, motion), pose, params_.jump_distance, params_.jump_angle);
}

LocalizationStatus StatusMonitor::decide(std::size_t hypotheses, bool jump, bool determined) const {
  const LocalizationStatus unsettled =
      tracked_since_restart_ ? LocalizationStatus::Lost : LocalizationStatus::Initializing;
  if (hypotheses == 0 || poor_streak_ >= params_.lost_after) return unsettled;
  // Along a wall that the scan cannot place the robot on, a line of poses fits: a
  // continuum of hypotheses rather than several.
  if (hypotheses >= 2 || !determined) return LocalizationStatus::Ambiguous;
  const bool tracking = status_ == LocalizationStatus::Tracking || unpinned_while_tracking_;
  // A scan or two that fit poorly do not end tracking; a jump does (the belief moved).
  if ((tracking && !jump) || good_streak_ >= params_.confirm_after) {
    return LocalizationStatus::Tracking;
  }
  if (!tracked_since_restart_) return LocalizationStatus::Initializing;
  return status_ == LocalizationStatus::Lost ? LocalizationStatus::Lost
                                             : LocalizationStatus::Ambiguous;
}

void StatusMonitor::remember(const PoseEstimate& estimate, bool poor) {
  previous_ = estimate.pose;
  if (status_ != LocalizationStatus::Tracking) return;
  tracked_since_restart_ = true;
  if (poor) return;
  baseline_ = baseline_ > 0.0
                  ? (1.0 - params_.baseline_rate) * baseline_ + params_.baseline_rate * estimate.fit
                  : estimate.fit;
}

}  // namespace bioloc
