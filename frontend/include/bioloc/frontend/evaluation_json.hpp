#pragma once

#include <nlohmann/json.hpp>

#include "bioloc/core/evaluation.hpp"
#include "bioloc/core/status_evaluation.hpp"

namespace bioloc {

/// @brief The evaluation as the documented JSON (docs/EVALUATION.md), SI units.
inline nlohmann::json statisticsToJson(const ErrorStatistics& s) {
  return {{"n", s.n},
          {"mean_abs_dx", s.mean_abs_dx},
          {"mean_abs_dy", s.mean_abs_dy},
          {"mean_dist", s.mean_dist},
          {"rmse_dist", s.rmse_dist},
          {"mean_abs_dyaw_rad", s.mean_abs_dyaw},
          {"max_dist", s.max_dist},
          {"frac_below_thr", s.frac_below_thr}};
}

/// @brief The whole report: whole_run, after_convergence, convergence, kidnaps, unmatched,
/// missing_groundtruth and coverage.
inline nlohmann::json evaluationToJson(const EvaluationReport& r) {
  nlohmann::json kidnaps = nlohmann::json::array();
  for (const KidnapRecovery& k : r.kidnaps) {
    kidnaps.push_back({{"t", k.stamp},
                       {"recovered", k.recovered},
                       {"recovery_time_s", k.recovery_time ? nlohmann::json(*k.recovery_time)
                                                           : nlohmann::json(nullptr)}});
  }
  return {{"whole_run", statisticsToJson(r.whole_run)},
          {"after_convergence", statisticsToJson(r.after_convergence)},
          {"convergence",
           {{"converged", r.converged},
            {"time_to_converge_s",
             r.time_to_converge ? nlohmann::json(*r.time_to_converge) : nlohmann::json(nullptr)}}},
          {"kidnaps", kidnaps},
          {"unmatched", r.unmatched},
          {"missing_groundtruth", r.missing_groundtruth},
          {"coverage", r.coverage}};
}

/// @brief The status metrics as the documented JSON object under "status"
/// (docs/EVALUATION.md): poses, scored, confidently_wrong(_poses), share, nees,
/// nees_position, kidnap_detection, and hypotheses and cue (null when not measured).
nlohmann::json statusToJson(const StatusReport& r);

}  // namespace bioloc
