// `bioloc evaluate`: score an estimated trajectory against ground truth, in the paper's
// Table I terms plus convergence and kidnap recovery.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/evaluation.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/evaluation_json.hpp"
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
  std::string json;
  EvaluationParams params;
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
      "Definitions: docs/EVALUATION.md.\n"
      "Example:\n"
      "  bioloc evaluate --estimate est.tum --groundtruth data/sim-maze-kidnap/groundtruth.tum \\\n"
      "                  --meta data/sim-maze-kidnap/meta.json --json result.json");
  sub->add_option("--estimate", opt->estimate, "Estimated trajectory, TUM format")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--groundtruth", opt->groundtruth, "Ground-truth trajectory, TUM format")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--meta", opt->meta, "Case meta.json (gives the kidnap times)")
      ->check(CLI::ExistingFile);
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
    files.output(opt->json);
    const Trajectory estimate = readTum(opt->estimate);
    const Trajectory truth = readTum(opt->groundtruth);
    std::vector<double> kidnaps;
    if (!opt->meta.empty()) kidnaps = readCaseMeta(opt->meta).kidnaps;
    const EvaluationReport report = evaluate(estimate, truth, kidnaps, opt->params);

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
    if (!opt->json.empty())
      io::writeFileAtomically(opt->json, evaluationToJson(report).dump(2) + '\n');
    return report.whole_run.n > 0 ? 0 : 1;
  });
}

}  // namespace bioloc::cli
