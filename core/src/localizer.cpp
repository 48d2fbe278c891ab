#include "bioloc/core/localizer.hpp"

#include <cmath>

#include "bioloc/core/error.hpp"
#include "bioloc/core/parameter_range.hpp"

namespace bioloc {
namespace {

void requireSigma(const char* name, double sigma, const char* unit) {
  if (std::isfinite(sigma) && sigma >= 0.0) return;
  throw ConfigError(std::string("initial ") + name + " = " + formatParameterValue(sigma) + " " +
                    unit + ": a standard deviation must be finite and >= 0");
}

}  // namespace

void checkGaussianPrior(const Pose2D& mean, double sigma_xy, double sigma_theta) {
  if (!std::isfinite(mean.x) || !std::isfinite(mean.y) || !std::isfinite(mean.theta)) {
    throw ConfigError("initial pose (" + formatParameterValue(mean.x) + ", " +
                      formatParameterValue(mean.y) + ", " + formatParameterValue(mean.theta) +
                      "): every component must be finite");
  }
  requireSigma("sigma_xy", sigma_xy, "m");
  requireSigma("sigma_theta", sigma_theta, "rad");
}

}  // namespace bioloc
