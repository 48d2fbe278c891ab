#include "bioloc/core/status_params.hpp"

#include <numbers>

#include "bioloc/core/hypothesis.hpp"
#include "bioloc/core/parameter_range.hpp"

namespace bioloc {
namespace {

constexpr double kPi = std::numbers::pi;

// The documented ranges (docs/PARAMETERS.md, "Valid ranges"; a test compares the two).
constexpr ParameterRange kShare{0.0, 1.0, true};
constexpr ParameterRange kMergeDistance{0.0, 100.0};
constexpr ParameterRange kAngle{0.0, kPi};
constexpr ParameterRange kTopK{1.0, static_cast<double>(HypothesisList::kCapacity)};
constexpr ParameterRange kFitDropRatio{0.0, 1.0};
constexpr ParameterRange kMinFit{0.0, 1.0};
constexpr ParameterRange kStreak{1.0, 1000.0};
constexpr ParameterRange kJumpDistance{0.0, 1000.0, true};
constexpr ParameterRange kBaselineRate{0.0, 1.0, true};
constexpr ParameterRange kFitBeams{3.0, 100000.0};
constexpr ParameterRange kInlierDistance{0.0, 10.0, true};
constexpr ParameterRange kTemperature{0.0, 1000.0, true};
constexpr ParameterRange kOdometryNoise{0.0, 10.0};

constexpr ParameterSection check{"status"};

}  // namespace

void validate(const StatusParams& p) {
  check("min_share", p.min_share, kShare);
  check("merge_distance", p.merge_distance, kMergeDistance, "m");
  check("merge_angle", p.merge_angle, kAngle, "rad");
  check("top_k", static_cast<double>(p.top_k), kTopK);
  check("fit_drop_ratio", p.fit_drop_ratio, kFitDropRatio);
  check("min_fit", p.min_fit, kMinFit);
  check("lost_after", static_cast<double>(p.lost_after), kStreak);
  check("confirm_after", static_cast<double>(p.confirm_after), kStreak);
  check("jump_distance", p.jump_distance, kJumpDistance, "m");
  check("jump_angle", p.jump_angle, kAngle, "rad");
  check("baseline_rate", p.baseline_rate, kBaselineRate);
  check("fit_beams", static_cast<double>(p.fit_beams), kFitBeams);
  check("inlier_distance", p.inlier_distance, kInlierDistance, "m");
  check("covariance_temperature", p.covariance_temperature, kTemperature);
  check("odometry_xy_noise", p.odometry_xy_noise, kOdometryNoise, "m/m");
  check("odometry_yaw_noise", p.odometry_yaw_noise, kOdometryNoise, "rad/m");
  check("max_tracking_sigma", p.max_tracking_sigma, kJumpDistance, "m");
}

}  // namespace bioloc
