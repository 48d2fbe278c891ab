#pragma once

#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/sim/sim_random.hpp"

namespace bioloc::sim {

/// @brief Noise of the odometry motion model (Thrun, Burgard, Fox, Probabilistic Robotics,
/// sample_motion_model_odometry), with the alphas read as variance factors as ROS AMCL does:
///
///   var(rot1)  = alpha1·rot1² + alpha2·trans²
///   var(trans) = alpha3·trans² + alpha4·(rot1² + rot2²)
///   var(rot2)  = alpha1·rot2² + alpha2·trans²
///
/// (rad² per rad², rad² per m², m² per m², m² per rad²). The noise is drawn per odometry
/// sample, so the drift over a run also depends on the odometry rate.
struct OdometryNoise {
  double alpha1 = 0.05;  ///< rotation noise from rotation
  double alpha2 = 0.01;  ///< rotation noise from translation
  double alpha3 = 0.05;  ///< translation noise from translation
  double alpha4 = 0.01;  ///< translation noise from rotation
};

/// @brief A planar motion as "turn rot1, drive trans straight, turn rot2".
struct OdometryDelta {
  double rot1 = 0.0;   ///< rad
  double trans = 0.0;  ///< m (>= 0 from decomposeMotion; noise may make it negative)
  double rot2 = 0.0;   ///< rad
};

/// @brief Variances of the three parts of an OdometryDelta under the model.
struct OdometryVariances {
  double rot1 = 0.0;   ///< rad²
  double trans = 0.0;  ///< m²
  double rot2 = 0.0;   ///< rad²
};

/// @brief Throws ConfigError unless every alpha is finite and >= 0.
void validateOdometryNoise(const OdometryNoise& noise);

/// @brief The motion `increment` (a pose in the frame of the previous one, see between())
/// as rot1/trans/rot2. A translation below 1e-9 m counts as none (rot1 = 0, rot2 = the turn),
/// so rounding residue of a turn on the spot does not pick a random rot1.
OdometryDelta decomposeMotion(const Pose2D& increment);

/// @brief The inverse of decomposeMotion: the pose reached by turning rot1, driving trans and
/// turning rot2.
Pose2D composeMotion(const OdometryDelta& delta);

/// @brief The model's variances for a motion. As in AMCL, a rot1 near ±π (driving
/// backwards) counts by its distance from π, so reversing is not mistaken for a half turn.
OdometryVariances odometryVariances(const OdometryDelta& delta, const OdometryNoise& noise);

/// @brief The motion plus zero-mean Gaussian noise of odometryVariances() on each part
/// (three Gaussian draws, always, in the order rot1, trans, rot2).
OdometryDelta sampleNoisyMotion(const OdometryDelta& delta, const OdometryNoise& noise,
                                SimRandom& rng);

/// @brief Simulated wheel odometry: accumulates noisy copies of true motion increments.
class OdometrySimulator {
 public:
  /// @brief Odometry that starts reading `start`.
  explicit OdometrySimulator(const OdometryNoise& noise, const Pose2D& start = {})
      : noise_(noise), pose_(start) {}

  /// @brief Adds one sample's true motion (robot frame of the previous sample) with noise and
  /// returns the new odometry reading.
  const Pose2D& step(const Pose2D& true_increment, SimRandom& rng);
  /// @brief The current odometry reading.
  [[nodiscard]] const Pose2D& pose() const { return pose_; }

 private:
  OdometryNoise noise_;
  Pose2D pose_;
};

}  // namespace bioloc::sim
