#pragma once

#include <Eigen/Core>

#include "bioloc/core/fit_curvature.hpp"
#include "bioloc/core/hypothesis.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief The information (1/m², 1/rad²) that every direction gets on top of the fit's:
/// a direction the scan does not constrain at all (no endpoint near a wall) keeps a
/// finite, very wide variance, temperature · residual · 1e6, instead of a singular matrix.
inline constexpr double kFitInformationFloor = 1e-6;

/// @brief The covariance of a reported pose, the same rule for both methods
/// (docs/CONFIDENCE.md, "The covariance"):
///
///   C = temperature · r² · (I + floor)⁻¹ + S + Q
///
/// - I and r² are the scan fit's curvature and mean squared residual at `pose`
///   (fitCurvature): a Laplace approximation of the tempered fit likelihood
///   exp(-mean (1 - F)² / (2 · temperature · r²)), wide along a corridor, tight in a corner;
/// - S is the spread of the belief's hypotheses about `pose`, Σ wᵢ dᵢ dᵢᵀ / Σ wᵢ with
///   dᵢ the hypothesis mean minus the pose (heading wrapped): zero for one sharp packet
///   or cluster at the pose, the distance between the places for a belief split between
///   them. Empty or weightless hypotheses add nothing;
/// - Q is the map's quantization, `map_resolution`² / 12 on each position axis: a grid map
///   places every wall somewhere within its cell, uniformly, and a scan fitting that map
///   perfectly still carries the wall's offset (0 leaves it out).
///
/// `temperature` (> 0) is StatusParams::covariance_temperature, the same for both methods.
/// A scan fitting with r² = 0 (every endpoint exactly on a wall cell's centre, which no
/// measured scan does) would leave only S + Q. Allocates nothing.
[[nodiscard]] Eigen::Matrix3d poseCovariance(const FitCurvature& fit, double temperature,
                                             const Pose2D& pose, const HypothesisList& hypotheses,
                                             double map_resolution);

/// @brief The standard deviation (m) of the position along its least certain direction:
/// the square root of the largest eigenvalue of the covariance's x-y block (0 for a
/// block that is not positive, which no poseCovariance gives).
[[nodiscard]] double largestPositionSigma(const Eigen::Matrix3d& covariance);

}  // namespace bioloc
