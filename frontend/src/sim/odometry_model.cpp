#include "bioloc/frontend/sim/odometry_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

constexpr double kNoTranslation = 1e-9;  // m

}  // namespace

void validateOdometryNoise(const OdometryNoise& n) {
  for (const double a : {n.alpha1, n.alpha2, n.alpha3, n.alpha4}) {
    if (!(a >= 0.0) || !std::isfinite(a)) {
      throw ConfigError("odometry noise alphas must be finite and >= 0");
    }
  }
}

OdometryDelta decomposeMotion(const Pose2D& increment) {
  OdometryDelta d;
  d.trans = std::hypot(increment.x, increment.y);
  d.rot1 = d.trans < kNoTranslation ? 0.0 : std::atan2(increment.y, increment.x);
  d.rot2 = normalizeAngle(increment.theta - d.rot1);
  return d;
}

Pose2D composeMotion(const OdometryDelta& d) {
  return {d.trans * std::cos(d.rot1), d.trans * std::sin(d.rot1), normalizeAngle(d.rot1 + d.rot2)};
}

OdometryVariances odometryVariances(const OdometryDelta& d, const OdometryNoise& n) {
  auto reverseAware = [](double rot) {
    return std::min(std::abs(rot), std::abs(normalizeAngle(rot - std::numbers::pi)));
  };
  const double r1 = reverseAware(d.rot1);
  const double r2 = reverseAware(d.rot2);
  const double t2 = d.trans * d.trans;
  return {n.alpha1 * r1 * r1 + n.alpha2 * t2, n.alpha3 * t2 + n.alpha4 * (r1 * r1 + r2 * r2),
          n.alpha1 * r2 * r2 + n.alpha2 * t2};
}

OdometryDelta sampleNoisyMotion(const OdometryDelta& d, const OdometryNoise& n, SimRandom& rng) {
  const OdometryVariances var = odometryVariances(d, n);
  OdometryDelta noisy;
  noisy.rot1 = d.rot1 + std::sqrt(var.rot1) * rng.gaussian();
  noisy.trans = d.trans + std::sqrt(var.trans) * rng.gaussian();
  noisy.rot2 = d.rot2 + std::sqrt(var.rot2) * rng.gaussian();
  return noisy;
}

const Pose2D& OdometrySimulator::step(const Pose2D& true_increment, SimRandom& rng) {
  const OdometryDelta noisy = sampleNoisyMotion(decomposeMotion(true_increment), noise_, rng);
  pose_ = compose(pose_, composeMotion(noisy));
  return pose_;
}

}  // namespace bioloc::sim
