#pragma once

#include <cmath>
#include <numbers>

namespace bioloc {

/// @brief Wraps an angle to (-pi, pi].
inline double normalizeAngle(double angle) {
  angle = std::remainder(angle, 2.0 * std::numbers::pi);
  if (angle <= -std::numbers::pi) angle += 2.0 * std::numbers::pi;
  return angle;
}

/// @brief normalizeAngle for the hot loops, where angles are sums or differences of a
/// couple of wrapped angles: one conditional ±2π almost always suffices and avoids
/// std::remainder (which dominated MCL's motion step); anything else falls back to it.
inline double wrapAngle(double a) {
  constexpr double kPi = std::numbers::pi;
  if (a > kPi) {
    a -= 2.0 * kPi;
  } else if (a <= -kPi) {
    a += 2.0 * kPi;
  }
  return a > -kPi && a <= kPi ? a : normalizeAngle(a);
}

/// @brief A planar pose: position in metres, heading in radians (counter-clockwise from +x).
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// @brief a ⊕ b: the pose b, given in a's frame, expressed in a's parent frame.
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.theta + b.theta)};
}

/// @brief Whether two poses are within `distance` metres and `angle` radians of each other
/// (one place, for merging hypotheses or telling a known one from a new one).
inline bool samePlace(const Pose2D& a, const Pose2D& b, double distance, double angle) {
  return std::hypot(a.x - b.x, a.y - b.y) <= distance &&
         std::abs(wrapAngle(a.theta - b.theta)) <= angle;
}

/// @brief The inverse transform: compose(p, inverse(p)) is the identity.
inline Pose2D inverse(const Pose2D& p) {
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, normalizeAngle(-p.theta)};
}

/// @brief a⁻¹ ⊕ b: the pose b seen from a. For two odometry poses this is the motion
/// between them in the robot frame of a.
inline Pose2D between(const Pose2D& a, const Pose2D& b) { return compose(inverse(a), b); }

}  // namespace bioloc
