#include "bioloc/core/pose_covariance.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace bioloc {
namespace {

Eigen::Matrix3d fitCovariance(const FitCurvature& fit, double temperature) {
  Eigen::Matrix3d information = fit.information;
  information.diagonal().array() += kFitInformationFloor;
  // Positive definite by the floor: J Jᵀ sums are positive semi-definite.
  const Eigen::Matrix3d inverse = information.ldlt().solve(Eigen::Matrix3d::Identity());
  return temperature * fit.mean_squared_residual * inverse;
}

Eigen::Matrix3d hypothesisSpread(const Pose2D& pose, const HypothesisList& hypotheses) {
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  double total = 0.0;
  for (const Hypothesis& h : hypotheses) {
    const Eigen::Vector3d d(h.pose.x - pose.x, h.pose.y - pose.y,
                            wrapAngle(h.pose.theta - pose.theta));
    spread.noalias() += h.weight * d * d.transpose();
    total += h.weight;
  }
  return total > 0.0 ? Eigen::Matrix3d(spread / total) : spread;
}

}  // namespace

Eigen::Matrix3d poseCovariance(const FitCurvature& fit, double temperature, const Pose2D& pose,
                               const HypothesisList& hypotheses, double map_resolution) {
  Eigen::Matrix3d covariance = fitCovariance(fit, temperature) + hypothesisSpread(pose, hypotheses);
  const double quantization = map_resolution * map_resolution / 12.0;
  covariance(0, 0) += quantization;
  covariance(1, 1) += quantization;
  // Symmetric to the last bit, whatever the solver's rounding.
  covariance = (0.5 * (covariance + covariance.transpose())).eval();
  return covariance;
}

double largestPositionSigma(const Eigen::Matrix3d& covariance) {
  const double a = covariance(0, 0);
  const double b = covariance(0, 1);
  const double c = covariance(1, 1);
  // The larger root of the 2x2 block's characteristic polynomial.
  const double largest = 0.5 * (a + c) + std::hypot(0.5 * (a - c), b);
  return std::sqrt(std::max(largest, 0.0));
}

}  // namespace bioloc
