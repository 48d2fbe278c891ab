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

// The SE(2) exponential of a twist (u, turn) maps u through V(turn) = [[a, -b], [b, a]]
// with a = sin(turn)/turn and b = (1 - cos(turn))/turn; the series near zero avoids 0/0.
struct ArcCoefficients {
  double a;
  double b;
};

ArcCoefficients arcCoefficients(double turn) {
  if (std::abs(turn) < 1e-6) {
    return {1.0 - turn * turn / 6.0, 0.5 * turn};
  }
  return {std::sin(turn) / turn, (1.0 - std::cos(turn)) / turn};
}

// The twist of a motion: translation u along the arc (u = V⁻¹ t) and its turn.
struct Twist {
  double ux;
  double uy;
  double turn;
};

Twist logarithm(const Pose2D& motion) {
  const double turn = normalizeAngle(motion.theta);
  const auto [a, b] = arcCoefficients(turn);
  // det V = a² + b² = 2(1 - cos turn)/turn² > 0 on [-π, π].
  const double det = a * a + b * b;
  return {(a * motion.x + b * motion.y) / det, (-b * motion.x + a * motion.y) / det, turn};
}

std::size_t stepsFor(double amount, double limit) {
  if (!(limit > 0.0)) {
    return 1;
  }
  const double k = std::ceil(amount / limit);
  // Also catches NaN: the caller has checked the motion is finite, but never loop on it.
  return k < static_cast<double>(kMaxMotionSubsteps)
             ? std::max<std::size_t>(1, static_cast<std::size_t>(k))
             : kMaxMotionSubsteps;
}

}  // namespace

std::size_t motionSubsteps(const Pose2D& motion, const MotionStepLimit& limit) {
  const Twist t = logarithm(motion);
  return std::max(stepsFor(std::hypot(t.ux, t.uy), limit.max_distance),
                  stepsFor(std::abs(t.turn), limit.max_turn));
}

Pose2D motionFraction(const Pose2D& motion, std::size_t k) {
  if (k <= 1) {
    return motion;
  }
  const Twist t = logarithm(motion);
  const double inv_k = 1.0 / static_cast<double>(k);
  const double ux = t.ux * inv_k;
  const double uy = t.uy * inv_k;
  const double turn = t.turn * inv_k;
  const auto [a, b] = arcCoefficients(turn);
  return {a * ux - b * uy, b * ux + a * uy, turn};
}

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
