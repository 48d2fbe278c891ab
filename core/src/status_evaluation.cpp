#include "bioloc/core/status_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bioloc {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The error of every status row's pose, or nothing where no ground truth is near enough.
using PoseErrors = std::vector<std::optional<PoseError>>;

bool isTracking(const StatusRecord& r) { return r.status == LocalizationStatus::Tracking; }

// The stretch of poses in which one event's recovery is looked for: from the event to the
// next kidnap. A kidnap's window holds the stamps after it, as evaluate()'s recovery
// windows do; the start's holds the first pose too.
struct EventWindow {
  StatusEvent event;
  double end = kInfinity;  ///< the next kidnap: stamps up to and including it

  [[nodiscard]] bool contains(double stamp) const {
    const bool after = event.start ? stamp >= event.stamp : stamp > event.stamp;
    return after && stamp <= end;
  }
};

void checkInput(const Trajectory& estimate, const StatusEvaluationInput& input) {
  if (const auto mismatch = firstStatusMismatch(estimate, input.statuses)) {
    throw std::invalid_argument("evaluateStatus: status row " + std::to_string(*mismatch) +
                                " does not pair with the estimate pose of the same index");
  }
  if (!std::is_sorted(input.kidnaps.begin(), input.kidnaps.end())) {
    throw std::invalid_argument("evaluateStatus: kidnaps are not in time order");
  }
  if (input.hypotheses && !std::is_sorted(input.hypotheses->begin(), input.hypotheses->end(),
                                          [](const HypothesisRecord& a, const HypothesisRecord& b) {
                                            return a.stamp < b.stamp;
                                          })) {
    throw std::invalid_argument("evaluateStatus: hypotheses are not in stamp order");
  }
  if (input.cue_visible) {
    const std::vector<TimeInterval>& cue = *input.cue_visible;
    for (std::size_t i = 0; i < cue.size(); ++i) {
      if (!(cue[i].begin <= cue[i].end) || (i > 0 && cue[i].begin < cue[i - 1].end)) {
        throw std::invalid_argument("evaluateStatus: cue interval " + std::to_string(i) +
                                    " ends before it starts or overlaps the previous one");
      }
    }
  }
}

PoseErrors poseErrors(const Trajectory& estimate, const Trajectory& truth, double tolerance) {
  const auto nearest = nearestTruthIndices(estimate, truth, tolerance);
  PoseErrors errors(estimate.size());
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    if (nearest[i]) errors[i] = poseError(estimate[i], truth[*nearest[i]].pose);
  }
  return errors;
}

void countStatuses(const StatusEvaluationInput& input, const PoseErrors& errors,
                   double wrong_distance, StatusReport& report) {
  const std::vector<StatusRecord>& statuses = input.statuses;
  report.poses = statuses.size();
  std::array<std::size_t, 4> counts{};
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    ++counts[static_cast<std::size_t>(statuses[i].status)];
    if (!errors[i]) continue;
    ++report.scored;
    if (isTracking(statuses[i]) && errors[i]->dist > wrong_distance) {
      ++report.confidently_wrong_poses;
    }
  }
  for (std::size_t s = 0; s < counts.size(); ++s) {
    report.status_share[s] =
        report.poses == 0 ? 0.0
                          : static_cast<double>(counts[s]) / static_cast<double>(report.poses);
  }
  report.confidently_wrong = report.scored == 0
                                 ? 0.0
                                 : static_cast<double>(report.confidently_wrong_poses) /
                                       static_cast<double>(report.scored);
}

template <typename Nees>
ConsistencyStatistics consistency(const std::vector<StatusRecord>& statuses,
                                  const PoseErrors& errors, double quantile, Nees nees) {
  ConsistencyStatistics c;
  double sum = 0.0;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    if (!errors[i] || !isTracking(statuses[i])) continue;
    ++c.n;
    const std::optional<double> value = nees(*errors[i], statuses[i].covariance);
    if (!value) {
      ++c.singular;
      continue;
    }
    sum += *value;
    inside += *value <= quantile ? 1 : 0;
  }
  if (c.n > c.singular) c.mean_nees = sum / static_cast<double>(c.n - c.singular);
  if (c.n > 0) c.coverage = static_cast<double>(inside) / static_cast<double>(c.n);
  return c;
}

std::vector<EventWindow> eventWindows(const StatusEvaluationInput& input) {
  std::vector<EventWindow> windows;
  if (!input.statuses.empty()) windows.push_back({{input.statuses.front().stamp, true}});
  for (const double k : input.kidnaps) {
    if (!windows.empty()) windows.back().end = k;
    windows.push_back({{k, false}});
  }
  return windows;
}

std::vector<KidnapDetection> detectKidnaps(const std::vector<StatusRecord>& statuses,
                                           const std::vector<EventWindow>& windows) {
  std::vector<KidnapDetection> detections;
  for (const EventWindow& w : windows) {
    if (w.event.start) continue;
    KidnapDetection d;
    d.stamp = w.event.stamp;
    for (const StatusRecord& r : statuses) {
      if (w.contains(r.stamp) && !isTracking(r)) {
        d.delay = r.stamp - w.event.stamp;
        break;
      }
    }
    detections.push_back(d);
  }
  return detections;
}

// For each hypothesis, whether it holds the true pose (false where no truth is near enough).
std::vector<bool> hypothesesOnTruth(const std::vector<HypothesisRecord>& hypotheses,
                                    const Trajectory& truth, const StatusEvaluationParams& p) {
  Trajectory poses;
  poses.reserve(hypotheses.size());
  for (const HypothesisRecord& h : hypotheses) poses.push_back({h.stamp, h.pose});
  const auto nearest = nearestTruthIndices(poses, truth, p.association_tolerance);
  std::vector<bool> on_truth(hypotheses.size(), false);
  for (std::size_t i = 0; i < hypotheses.size(); ++i) {
    if (!nearest[i] || hypotheses[i].rank > p.hypothesis_ranks) continue;
    const PoseError e = poseError(poses[i], truth[*nearest[i]].pose);
    on_truth[i] = e.dist <= p.hypothesis_distance && std::abs(e.dyaw) <= p.hypothesis_angle;
  }
  return on_truth;
}

std::vector<HypothesisAcquisition> acquireHypotheses(
    const std::vector<HypothesisRecord>& hypotheses, const Trajectory& truth,
    const std::vector<EventWindow>& windows, const StatusEvaluationParams& params) {
  const std::vector<bool> on_truth = hypothesesOnTruth(hypotheses, truth, params);
  std::vector<HypothesisAcquisition> acquisitions;
  for (const EventWindow& w : windows) {
    HypothesisAcquisition a;
    a.event = w.event;
    for (std::size_t i = 0; i < hypotheses.size(); ++i) {
      if (on_truth[i] && w.contains(hypotheses[i].stamp)) {
        a.delay = hypotheses[i].stamp - w.event.stamp;
        break;
      }
    }
    acquisitions.push_back(a);
  }
  return acquisitions;
}

// The first moment in the window at which the cue is in view.
std::optional<double> firstSighting(const std::vector<TimeInterval>& cue, const EventWindow& w) {
  for (const TimeInterval& interval : cue) {
    const double t = std::max(interval.begin, w.event.stamp);
    if (t > interval.end) continue;
    if (t > w.end) break;
    return t;
  }
  return std::nullopt;
}

std::vector<CueAcquisition> acquireCue(const std::vector<TimeInterval>& cue,
                                       const std::vector<StatusRecord>& statuses,
                                       const PoseErrors& errors,
                                       const std::vector<EventWindow>& windows,
                                       double wrong_distance) {
  std::vector<CueAcquisition> acquisitions;
  for (const EventWindow& w : windows) {
    CueAcquisition a;
    a.event = w.event;
    a.sighting = firstSighting(cue, w);
    const double sighting = a.sighting.value_or(kInfinity);
    for (std::size_t i = 0; i < statuses.size(); ++i) {
      const StatusRecord& r = statuses[i];
      if (!errors[i] || !w.contains(r.stamp)) continue;
      const bool tracking = isTracking(r);
      if (r.stamp < sighting) {
        ++a.scored_before;
        a.wrong_before += tracking && errors[i]->dist > wrong_distance ? 1 : 0;
      } else if (!a.delay && tracking && errors[i]->dist <= wrong_distance) {
        a.delay = r.stamp - sighting;
      }
    }
    if (a.scored_before > 0) {
      a.wrong_share_before =
          static_cast<double>(a.wrong_before) / static_cast<double>(a.scored_before);
    }
    acquisitions.push_back(a);
  }
  return acquisitions;
}

}  // namespace

std::optional<double> positionNees(const PoseError& error, const Eigen::Matrix3d& covariance) {
  const double xx = covariance(0, 0);
  const double xy = covariance(0, 1);
  const double yy = covariance(1, 1);
  const double det = xx * yy - xy * xy;
  if (!(xx > 0.0) || !(det > 0.0)) return std::nullopt;
  // The inverse of [[xx, xy], [xy, yy]] is [[yy, -xy], [-xy, xx]] / det.
  return (yy * error.dx * error.dx - 2.0 * xy * error.dx * error.dy + xx * error.dy * error.dy) /
         det;
}

std::optional<double> poseNees(const PoseError& error, const Eigen::Matrix3d& covariance) {
  const std::optional<double> position = positionNees(error, covariance);
  const double yawyaw = covariance(2, 2);
  if (!position || !(yawyaw > 0.0)) return std::nullopt;
  return *position + error.dyaw * error.dyaw / yawyaw;
}

std::optional<std::size_t> firstStatusMismatch(const Trajectory& estimate,
                                               const std::vector<StatusRecord>& statuses) {
  const std::size_t common = std::min(estimate.size(), statuses.size());
  for (std::size_t i = 0; i < common; ++i) {
    if (!(std::abs(statuses[i].stamp - estimate[i].stamp) <= kStatusStampTolerance)) return i;
  }
  if (estimate.size() != statuses.size()) return common;
  return std::nullopt;
}

StatusReport evaluateStatus(const Trajectory& estimate, const Trajectory& truth,
                            const StatusEvaluationInput& input,
                            const StatusEvaluationParams& params) {
  checkInput(estimate, input);
  const PoseErrors errors = poseErrors(estimate, truth, params.association_tolerance);
  StatusReport report;
  countStatuses(input, errors, params.wrong_distance, report);
  report.nees = consistency(input.statuses, errors, kChiSquare3Dof95, poseNees);
  report.position_nees = consistency(input.statuses, errors, kChiSquare2Dof95, positionNees);
  const std::vector<EventWindow> windows = eventWindows(input);
  report.kidnap_detection = detectKidnaps(input.statuses, windows);
  if (input.hypotheses) {
    report.hypotheses = acquireHypotheses(*input.hypotheses, truth, windows, params);
  }
  if (input.cue_visible) {
    report.cue =
        acquireCue(*input.cue_visible, input.statuses, errors, windows, params.wrong_distance);
  }
  return report;
}

}  // namespace bioloc
