// `bioloc evaluate`: score an estimated trajectory against ground truth, in the paper's
// Table I terms plus convergence and kidnap recovery, and with --status what the localizer
// said about itself (confidently wrong, kidnap detection, NEES, hypotheses, cue).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/core/evaluation.hpp"
#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/cue_visibility.hpp"
#include "bioloc/frontend/evaluation_json.hpp"
#include "bioloc/frontend/status_log.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/io/output_file.hpp"
#include "command_files.hpp"
#include "command_registry.hpp"
#include "option_checks.hpp"

namespace bioloc::cli {
namespace {

struct EvaluateOptions {
  std::string estimate;
  std::string groundtruth;
  std::string meta;
  std::string status;
  std::string hypotheses;
  std::string json;
  EvaluationParams params;
};

// Everything evaluate reads, read and checked before any scoring.
struct EvaluateInputs {
  Trajectory estimate;
  Trajectory truth;
  std::vector<double> kidnaps;
  std::optional<StatusEvaluationInput> status;  ///< with --status
};

void printStatistics(const char* label, const ErrorStatistics& s) {
  if (s.n == 0) {
    std::printf("%-18s (no poses)\n", label);
    return;
  }
  std::printf("%-18s %6zu %9.4f %9.4f %9.4f %9.4f %9.3f %9.4f %8.1f%%\n", label, s.n, s.mean_abs_dx,
              s.mean_abs_dy, s.mean_dist, s.rmse_dist, s.mean_abs_dyaw * 180.0 / M_PI, s.max_dist,
              100.0 * s.frac_below_thr);
}

EvaluateInputs readInputs(const EvaluateOptions& o) {
  EvaluateInputs in;
  in.estimate = readTum(o.estimate);
  in.truth = readTum(o.groundtruth);
  std::optional<std::vector<TimeInterval>> cue;
  if (!o.meta.empty()) {
    CaseMeta meta = readCaseMeta(o.meta);
    cue = cueVisibility(meta, o.meta);
    in.kidnaps = std::move(meta.kidnaps);
  }
  if (o.status.empty()) return in;
  in.status = readStatusInput(in.estimate, o.estimate, o.status, o.hypotheses);
  in.status->kidnaps = in.kidnaps;
  in.status->cue_visible = std::move(cue);
  return in;
}

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * share);
  return text;
}

std::string seconds(const std::optional<double>& s) {
  if (!s) return "never";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", *s);
  return text;
}

std::string eventName(const StatusEvent& e) {
  char text[48];
  std::snprintf(text, sizeof text, e.start ? "start (%.2f s)" : "kidnap at %.2f s", e.stamp);
  return text;
}

void printConsistency(const char* label, const ConsistencyStatistics& c, double quantile) {
  if (c.n == 0) {
    std::printf("%-24s (no tracking pose)\n", label);
    return;
  }
  char mean[32] = "-";
  if (c.mean_nees) std::snprintf(mean, sizeof mean, "%.3f", *c.mean_nees);
  std::printf("%-24s mean %s, inside the 95 %% ellipse (NEES <= %.3f) %s of %zu", label, mean,
              quantile, percent(c.coverage).c_str(), c.n);
  if (c.singular > 0) std::printf(", %zu without a positive-definite covariance", c.singular);
  std::printf("\n");
}

void printStatusReport(const EvaluateOptions& o, const StatusReport& r,
                       const StatusEvaluationParams& p) {
  std::printf("status (%s): %zu poses, %zu scored\n", o.status.c_str(), r.poses, r.scored);
  std::printf("%-24s", "share of poses");
  for (const LocalizationStatus s : {LocalizationStatus::Initializing, LocalizationStatus::Tracking,
                                     LocalizationStatus::Ambiguous, LocalizationStatus::Lost}) {
    std::printf(" %s %s", std::string(statusName(s)).c_str(), percent(shareOf(r, s)).c_str());
  }
  std::printf("\n%-24s %s of the scored poses (%zu tracking with error > %.2f m)\n",
              "confidently wrong", percent(r.confidently_wrong).c_str(), r.confidently_wrong_poses,
              p.wrong_distance);
  printConsistency("NEES (x, y, yaw)", r.nees, kChiSquare3Dof95);
  printConsistency("NEES (x, y)", r.position_nees, kChiSquare2Dof95);
  for (const KidnapDetection& d : r.kidnap_detection) {
    std::printf("kidnap at %.2f s: %s\n", d.stamp,
                d.delay ? ("detected (not tracking) after " + seconds(d.delay)).c_str()
                        : "never detected (tracking until the next kidnap or the end)");
  }
  if (r.hypotheses) {
    for (const HypothesisAcquisition& h : *r.hypotheses) {
      std::printf("%s: true pose among the top %d hypotheses after %s\n",
                  eventName(h.event).c_str(), p.hypothesis_ranks, seconds(h.delay).c_str());
    }
  }
  if (r.cue) {
    for (const CueAcquisition& c : *r.cue) {
      if (!c.sighting) {
        std::printf("%s: cue never in view; %s of %zu poses confidently wrong\n",
                    eventName(c.event).c_str(), percent(c.wrong_share_before).c_str(),
                    c.scored_before);
        continue;
      }
      std::printf(
          "%s: cue first in view at %.2f s, tracking on the truth %s after; before it %s of "
          "%zu poses confidently wrong\n",
          eventName(c.event).c_str(), *c.sighting, seconds(c.delay).c_str(),
          percent(c.wrong_share_before).c_str(), c.scored_before);
    }
  }
}

}  // namespace

void registerEvaluate(CLI::App& app, CommandRegistry& registry) {
  auto opt = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand(
      "evaluate",
      "Score an estimated trajectory against ground truth (Table I, convergence, kidnaps)");
  sub->footer(
      "Score an estimated trajectory (TUM) against ground truth (TUM).\n"
      "Each estimate is paired with the ground-truth pose nearest in time (within\n"
      "--tolerance). Prints the paper's Table I columns (mean |x|, |y|, distance error, RMSE)\n"
      "plus mean |yaw| error, max error and the share of poses under --threshold; with\n"
      "--meta, the time to converge (global cases) and the recovery time after each kidnap.\n"
      "With --status (the file `localize --status` writes, one row per estimated pose):\n"
      "the share of poses per status, the share 'confidently wrong' (tracking with an\n"
      "error > 0.5 m), the delay from each kidnap to the first status that is not tracking,\n"
      "and whether the covariance fits the errors while tracking: mean NEES (3 expected for\n"
      "x, y, yaw; 2 for x, y) and the share inside the 95 % ellipse (95 % expected). With\n"
      "--hypotheses also how soon the true pose is among the top 4 after the start and each\n"
      "kidnap; with a meta.json that has \"cue_visible\" (a symmetric world) how soon after\n"
      "the first sighting of the cue the status is tracking on the true pose.\n"
      "Definitions and file formats: docs/EVALUATION.md.\n"
      "Examples:\n"
      "  bioloc evaluate --estimate est.tum --groundtruth data/sim-maze-kidnap/groundtruth.tum \\\n"
      "                  --meta data/sim-maze-kidnap/meta.json --json result.json\n"
      "  bioloc localize --case data/sim-maze-kidnap --output est.tum --status status.csv \\\n"
      "                  --hypotheses hypotheses.csv\n"
      "  bioloc evaluate --estimate est.tum --groundtruth data/sim-maze-kidnap/groundtruth.tum \\\n"
      "                  --meta data/sim-maze-kidnap/meta.json --status status.csv \\\n"
      "                  --hypotheses hypotheses.csv");
  sub->add_option("--estimate", opt->estimate, "Estimated trajectory, TUM format")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--groundtruth", opt->groundtruth, "Ground-truth trajectory, TUM format")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--meta", opt->meta,
                  "Case meta.json (gives the kidnap times, and cue_visible in a symmetric world)")
      ->check(CLI::ExistingFile);
  CLI::Option* status =
      sub->add_option("--status", opt->status,
                      "Status file of the estimate (CSV: stamp,status,confidence,"
                      "cov_xx,cov_xy,cov_yy,cov_yawyaw,hypotheses; one row per pose)")
          ->check(CLI::ExistingFile);
  sub->add_option("--hypotheses", opt->hypotheses,
                  "Hypotheses file of the estimate (CSV: stamp,rank,x,y,yaw,weight); needs "
                  "--status")
      ->check(CLI::ExistingFile)
      ->needs(status);
  sub->add_option("--json", opt->json, "Also write the results as JSON to this file");
  sub->add_option("--tolerance", opt->params.association_tolerance,
                  "Association tolerance in seconds")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  sub->add_option("--threshold", opt->params.error_threshold,
                  "Distance error (m) under which a pose counts as localized")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--hold", opt->params.hold_time,
                  "Seconds the error must stay under the threshold to count as converged")
      ->capture_default_str()
      ->check(nonNegativeNumber());

  registry.add(sub, [opt] {
    CommandFiles files;
    files.input(opt->estimate);
    files.input(opt->groundtruth);
    files.input(opt->meta);
    files.input(opt->status);
    files.input(opt->hypotheses);
    files.output(opt->json);
    const EvaluateInputs in = readInputs(*opt);
    const EvaluationReport report = evaluate(in.estimate, in.truth, in.kidnaps, opt->params);
    StatusEvaluationParams status_params;
    status_params.association_tolerance = opt->params.association_tolerance;
    std::optional<StatusReport> status_report;
    if (in.status) status_report = evaluateStatus(in.estimate, in.truth, *in.status, status_params);

    std::printf("%-18s %6s %9s %9s %9s %9s %9s %9s %9s\n", "", "n", "X [m]", "Y [m]", "Dist [m]",
                "RMSE [m]", "Yaw [deg]", "Max [m]", "<thr");
    printStatistics("whole run", report.whole_run);
    printStatistics("after convergence", report.after_convergence);
    if (report.unmatched > 0) {
      std::printf("unmatched estimates: %zu (no ground truth within %.3f s)\n", report.unmatched,
                  opt->params.association_tolerance);
    }
    if (report.converged) {
      std::printf("converged after %.2f s\n", *report.time_to_converge);
    } else {
      std::printf("never converged (error < %.2f m held for %.1f s)\n", opt->params.error_threshold,
                  opt->params.hold_time);
    }
    for (const KidnapRecovery& k : report.kidnaps) {
      if (k.recovered) {
        std::printf("kidnap at %.2f s: recovered after %.2f s\n", k.stamp, *k.recovery_time);
      } else {
        std::printf("kidnap at %.2f s: not recovered\n", k.stamp);
      }
    }
    if (status_report) printStatusReport(*opt, *status_report, status_params);
    if (!opt->json.empty()) {
      nlohmann::json json = evaluationToJson(report);
      if (status_report) json["status"] = statusToJson(*status_report);
      io::writeFileAtomically(opt->json, json.dump(2) + '\n');
    }
    return report.whole_run.n > 0 ? 0 : 1;
  });
}

}  // namespace bioloc::cli
