#include "bioloc/core/mcl/likelihood_climb.hpp"

#include <array>

namespace bioloc::mcl {

namespace {

constexpr double kFirstStepXy = 0.1;      // metres
constexpr double kFirstStepTheta = 0.05;  // radians
constexpr int kHalvings = 3;
constexpr int kMaxEvaluations = 40;

}  // namespace

ClimbedPose climbLikelihood(const LikelihoodFieldModel& model, const Pose2D& start,
                            double start_log_likelihood) {
  ClimbedPose best{start, start_log_likelihood};
  double step_xy = kFirstStepXy;
  double step_theta = kFirstStepTheta;
  int evaluations = 0;
  for (int level = 0; level <= kHalvings && evaluations < kMaxEvaluations; ++level) {
    bool improved = true;
    while (improved && evaluations < kMaxEvaluations) {
      improved = false;
      const std::array<Pose2D, 6> moves{{{step_xy, 0.0, 0.0},
                                         {-step_xy, 0.0, 0.0},
                                         {0.0, step_xy, 0.0},
                                         {0.0, -step_xy, 0.0},
                                         {0.0, 0.0, step_theta},
                                         {0.0, 0.0, -step_theta}}};
      for (const Pose2D& m : moves) {
        if (evaluations >= kMaxEvaluations) break;
        const Pose2D candidate{best.pose.x + m.x, best.pose.y + m.y,
                               normalizeAngle(best.pose.theta + m.theta)};
        const double ll = model.logLikelihood(candidate);
        ++evaluations;
        if (ll > best.log_likelihood) {
          best = {candidate, ll};
          improved = true;
        }
      }
    }
    step_xy *= 0.5;
    step_theta *= 0.5;
  }
  return best;
}

}  // namespace bioloc::mcl
