#include "bioloc/frontend/sim/true_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {

Pose2D integrateUnicycle(const Pose2D& pose, double v, double w, double dt) {
  const double turn = w * dt;
  if (turn == 0.0) return compose(pose, {v * dt, 0.0, 0.0});
  // 1 - cos(turn) written as 2·sin²(turn/2): no cancellation for small turns.
  const double half = std::sin(0.5 * turn);
  return compose(pose, {v / w * std::sin(turn), v / w * 2.0 * half * half, turn});
}

TruePath::TruePath(double control_rate, std::vector<PathSample> samples,
                   std::vector<Teleport> teleports)
    : control_rate_(control_rate), samples_(std::move(samples)), teleports_(std::move(teleports)) {
  if (!(control_rate_ > 0.0) || samples_.empty()) {
    throw ConfigError("TruePath needs a positive control rate and at least one sample");
  }
}

const PathSample& TruePath::sampleAt(double t) const {
  const double ticks = std::floor(t * control_rate_ + 1e-6);
  const double last = static_cast<double>(samples_.size() - 1);
  return samples_[static_cast<std::size_t>(std::clamp(ticks, 0.0, last))];
}

Pose2D TruePath::poseAt(double t) const {
  const PathSample& s = sampleAt(t);
  return integrateUnicycle(s.pose, s.v, s.w, std::clamp(t - s.stamp, 0.0, 1.0 / control_rate_));
}

Pose2D TruePath::wheelPoseAt(double t) const {
  const PathSample& s = sampleAt(t);
  return integrateUnicycle(s.wheel_pose, s.v, s.w,
                           std::clamp(t - s.stamp, 0.0, 1.0 / control_rate_));
}

double TruePath::duration() const { return samples_.back().stamp - samples_.front().stamp; }

double TruePath::distanceTravelled() const {
  double metres = 0.0;
  const double dt = 1.0 / control_rate_;
  for (std::size_t k = 0; k + 1 < samples_.size(); ++k) metres += std::abs(samples_[k].v) * dt;
  return metres;
}

}  // namespace bioloc::sim
