#pragma once

#include <cstddef>

#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl {

/// @brief The four noise factors of the odometry motion model (nav2 alpha1..alpha4).
///
/// They scale *variances* (AMCL's "corrected" reading of Probabilistic Robotics), so
/// alpha1 is rad²/rad², alpha2 rad²/m², alpha3 m²/m², alpha4 m²/rad².
struct OdometryNoise {
  double alpha1 = 0.2;  ///< rotation from rotation
  double alpha2 = 0.2;  ///< rotation from translation
  double alpha3 = 0.2;  ///< translation from translation
  double alpha4 = 0.2;  ///< translation from rotation
};

/// @brief An odometry motion as rotate–translate–rotate (Probabilistic Robotics §5.4).
struct OdometryIncrement {
  double rot1 = 0.0;   ///< radians, turn towards the direction of travel
  double trans = 0.0;  ///< metres travelled
  double rot2 = 0.0;   ///< radians, final turn
  /// Radians of rot1 that count for noise: its distance to 0 or π, whichever is nearer,
  /// so that driving backwards is as noisy as driving forwards (AMCL's "diff" model).
  double rot1_noise = 0.0;
  double rot2_noise = 0.0;  ///< the same for rot2
};

/// @brief Standard deviations of the sampled rot1, trans and rot2.
struct OdometryNoiseStd {
  double rot1 = 0.0;   ///< radians
  double trans = 0.0;  ///< metres
  double rot2 = 0.0;   ///< radians
};

/// @brief The longest motion the model samples in one step; 0 leaves that axis unlimited.
///
/// AMCL's noise grows with the step (standard deviations proportional to it), which fits
/// the short steps between gated updates but makes one long step (sparse scans) far
/// noisier than the same path driven in short ones. A motion beyond either limit is
/// sampled as a chain of equal arcs within both (see motionSubsteps).
struct MotionStepLimit {
  double max_distance = 0.0;  ///< metres of arc length per step
  double max_turn = 0.0;      ///< radians of heading change per step
};

/// @brief Upper bound of motionSubsteps: a longer motion is sampled in this many (longer)
/// steps, so that an odometry jump cannot make the motion step arbitrarily slow.
inline constexpr std::size_t kMaxMotionSubsteps = 100;

/// @brief Number k of equal arcs the motion is sampled as: the smallest k whose arcs keep
/// within both limits, at least 1 and at most kMaxMotionSubsteps. The arc is the motion's
/// constant-curvature path (its SE(2) logarithm): its length and turn are what a robot
/// driving it covers, and a reversing motion counts by its distance, not as a half turn.
[[nodiscard]] std::size_t motionSubsteps(const Pose2D& motion, const MotionStepLimit& limit);

/// @brief One of k equal arcs whose chain is the motion: exp(log(motion) / k) in SE(2).
/// Composing k of them gives the motion back (up to rounding); k ≤ 1 returns the motion
/// itself, bit for bit.
[[nodiscard]] Pose2D motionFraction(const Pose2D& motion, std::size_t k);

/// @brief Splits a motion given in the robot frame of its start (between(odom_prev,
/// odom_now)) into rot1, trans, rot2. Below 1 cm of travel rot1 is 0, as in AMCL, because
/// the bearing of a tiny translation is noise.
[[nodiscard]] OdometryIncrement decomposeOdometry(const Pose2D& motion);

/// @brief The model's standard deviations: sqrt(alpha1·rot1² + alpha2·trans²),
/// sqrt(alpha3·trans² + alpha4·(rot1² + rot2²)), sqrt(alpha1·rot2² + alpha2·trans²),
/// with the rotations taken as their noise magnitudes.
[[nodiscard]] OdometryNoiseStd odometryNoiseStd(const OdometryIncrement& increment,
                                                const OdometryNoise& noise);

/// @brief Moves one particle by one sample of the motion (sample_motion_model_odometry,
/// Probabilistic Robotics Table 5.6). n_rot1, n_trans, n_rot2 are standard normal draws.
[[nodiscard]] Pose2D applyOdometrySample(const Pose2D& particle, const OdometryIncrement& increment,
                                         const OdometryNoiseStd& std_dev, double n_rot1,
                                         double n_trans, double n_rot2);

}  // namespace bioloc::mcl
