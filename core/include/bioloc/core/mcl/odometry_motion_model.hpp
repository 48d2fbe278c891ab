#pragma once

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
