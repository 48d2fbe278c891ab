#include "bioloc/core/fit_curvature.hpp"

#include <cmath>

#include "bioloc/core/field_interpolation.hpp"

namespace bioloc {

namespace {

// Cloned for AVX2 where the CPU has it (std::floor in one instruction); no FMA, so both
// clones round alike.
__attribute__((target_clones("avx2", "default"))) void accumulateCurvature(
    const LikelihoodGrid& field, const Pose2D& pose, std::span<const double> end_x,
    std::span<const double> end_y, Eigen::Matrix3d& information, double& squared_residuals) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  for (std::size_t k = 0; k < end_x.size(); ++k) {
    const double ex = end_x[k];
    const double ey = end_y[k];
    double gx = 0.0;
    double gy = 0.0;
    const double f =
        interpolateField(field, pose.x + c * ex - s * ey, pose.y + s * ex + c * ey, gx, gy);
    // d(endpoint)/d(yaw) is the endpoint's lever arm turned by 90 degrees.
    const Eigen::Vector3d j(gx, gy, gx * (-s * ex - c * ey) + gy * (c * ex - s * ey));
    information.noalias() += j * j.transpose();
    squared_residuals += (1.0 - f) * (1.0 - f);
  }
}

}  // namespace

FitCurvature fitCurvature(const LikelihoodGrid& field, const Pose2D& pose,
                          std::span<const double> end_x, std::span<const double> end_y) {
  FitCurvature out;
  out.endpoints = end_x.size();
  if (end_x.empty()) return out;
  double squared_residuals = 0.0;
  accumulateCurvature(field, pose, end_x, end_y, out.information, squared_residuals);
  const auto n = static_cast<double>(end_x.size());
  out.information /= n;
  out.mean_squared_residual = squared_residuals / n;
  return out;
}

}  // namespace bioloc
