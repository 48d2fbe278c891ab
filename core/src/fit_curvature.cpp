#include "bioloc/core/fit_curvature.hpp"

#include <cmath>

#include "bioloc/core/field_interpolation.hpp"

namespace bioloc {

namespace {

// Reused by every call on this thread: no allocation once it has grown to the scan size.
FieldSampler& samplerOfThisThread() {
  thread_local FieldSampler sampler;
  return sampler;
}

}  // namespace

FitCurvature fitCurvature(const LikelihoodGrid& field, const Pose2D& pose,
                          std::span<const double> end_x, std::span<const double> end_y) {
  FitCurvature out;
  out.endpoints = end_x.size();
  if (end_x.empty()) return out;
  FieldSampler& sampler = samplerOfThisThread();
  sampler.sample(field, pose, end_x, end_y);
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  double squared_residuals = 0.0;
  for (std::size_t k = 0; k < end_x.size(); ++k) {
    const double ex = end_x[k];
    const double ey = end_y[k];
    const double gx = sampler.gradX(k);
    const double gy = sampler.gradY(k);
    const double f = sampler.value(k);
    const Eigen::Vector3d j = poseGradient(gx, gy, ex, ey, c, s);
    out.information.noalias() += j * j.transpose();
    squared_residuals += (1.0 - f) * (1.0 - f);
  }
  const auto n = static_cast<double>(end_x.size());
  out.information /= n;
  out.mean_squared_residual = squared_residuals / n;
  return out;
}

}  // namespace bioloc
