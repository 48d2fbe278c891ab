#include "bioloc/core/mcl/odometry_motion_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bioloc::mcl {

namespace {

// Below this translation (metres) the direction of travel is not trusted (AMCL's value).
constexpr double kMinTranslationForBearing = 0.01;

double noiseMagnitude(double rotation) {
  const double a = std::abs(normalizeAngle(rotation));
  return std::min(a, std::numbers::pi - a);
}

}  // namespace

OdometryIncrement decomposeOdometry(const Pose2D& motion) {
  OdometryIncrement inc;
  inc.trans = std::hypot(motion.x, motion.y);
  // The motion is already in the start pose's frame, so the bearing is relative to the
  // start heading without subtracting it.
  inc.rot1 = inc.trans < kMinTranslationForBearing ? 0.0 : std::atan2(motion.y, motion.x);
  inc.rot2 = normalizeAngle(motion.theta - inc.rot1);
  inc.rot1_noise = noiseMagnitude(inc.rot1);
  inc.rot2_noise = noiseMagnitude(inc.rot2);
  return inc;
}

OdometryNoiseStd odometryNoiseStd(const OdometryIncrement& inc, const OdometryNoise& noise) {
  const double r1 = inc.rot1_noise * inc.rot1_noise;
  const double r2 = inc.rot2_noise * inc.rot2_noise;
  const double t = inc.trans * inc.trans;
  return {std::sqrt(noise.alpha1 * r1 + noise.alpha2 * t),
          std::sqrt(noise.alpha3 * t + noise.alpha4 * (r1 + r2)),
          std::sqrt(noise.alpha1 * r2 + noise.alpha2 * t)};
}

Pose2D applyOdometrySample(const Pose2D& particle, const OdometryIncrement& inc,
                           const OdometryNoiseStd& std_dev, double n_rot1, double n_trans,
                           double n_rot2) {
  const double rot1 = wrapAngle(inc.rot1 - std_dev.rot1 * n_rot1);
  const double trans = inc.trans - std_dev.trans * n_trans;
  const double rot2 = wrapAngle(inc.rot2 - std_dev.rot2 * n_rot2);
  const double heading = particle.theta + rot1;
  return {particle.x + trans * std::cos(heading), particle.y + trans * std::sin(heading),
          wrapAngle(heading + rot2)};
}

}  // namespace bioloc::mcl
