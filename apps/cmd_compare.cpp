// `bioloc compare`: run both localizers on a case, evaluate, tabulate and plot.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/comparison_study.hpp"
#include "bioloc/io/output_directory.hpp"
#include "child_process.hpp"
#include "command_files.hpp"
#include "command_registry.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "thread_limit.hpp"

namespace bioloc::cli {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string case_dir, output, methods = "posecell,mcl", config, preset = "default", landmarks;
  std::string laser = "auto";
  int runs = 1;
  int threads = 0;
  bool plots = true, quiet = false, global = false;
  ComparisonOptions study;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    if (end > start) items.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return items;
}

// What the run said about itself (docs/CONFIDENCE.md), scored as `evaluate --status` does.
void printStatusLine(const StatusReport& s) {
  std::printf("  status: %.1f%% tracking, %.1f%% confidently wrong",
              100.0 * shareOf(s, LocalizationStatus::Tracking), 100.0 * s.confidently_wrong);
  if (s.nees.mean_nees) {
    std::printf(", NEES %.3g (3 expected), %.1f%% inside the 95%% ellipse", *s.nees.mean_nees,
                100.0 * s.nees.coverage);
  }
  for (const KidnapDetection& k : s.kidnap_detection) {
    if (k.delay) {
      std::printf("; kidnap at %.1f s detected after %.2f s", k.stamp, *k.delay);
    } else {
      std::printf("; kidnap at %.1f s not detected", k.stamp);
    }
  }
  std::printf("\n");
}

void printTable(const CompareOptions& o, const std::vector<MethodRun>& runs, const CaseMeta& meta) {
  std::printf("\n%s (%s), %d run%s per method\n", o.case_dir.c_str(), meta.scenario.c_str(),
              o.study.runs, o.study.runs > 1 ? "s" : "");
  std::printf("%-10s %9s %9s %9s %9s %9s %9s %7s %10s %9s\n", "method", "X [m]", "Y [m]",
              "Dist [m]", "RMSE [m]", "Yaw [deg]", "Max [m]", "<thr", "ms/update", "scans/s");
  for (const std::string& method : o.study.methods) {
    const ErrorStatistics s = meanStatistics(runs, method, false);
    double ms = 0.0, rate = 0.0;
    int n = 0;
    for (const MethodRun& r : runs) {
      if (r.method != method) continue;
      ms += r.cost.updates > 0 ? 1e3 * r.cost.update_seconds / static_cast<double>(r.cost.updates)
                               : 0.0;
      rate +=
          r.cost.wall_seconds > 0 ? static_cast<double>(r.cost.scans) / r.cost.wall_seconds : 0.0;
      ++n;
    }
    std::printf("%-10s %9.4f %9.4f %9.4f %9.4f %9.3f %9.4f %6.1f%% %10.3f %9.0f\n", method.c_str(),
                s.mean_abs_dx, s.mean_abs_dy, s.mean_dist, s.rmse_dist,
                s.mean_abs_dyaw * 180.0 / M_PI, s.max_dist, 100.0 * s.frac_below_thr, ms / n,
                rate / n);
  }
  for (const MethodRun& r : runs) {
    std::printf("%s run %d: ", r.method.c_str(), r.run + 1);
    if (r.report.converged) {
      std::printf("converged after %.2f s", *r.report.time_to_converge);
    } else {
      std::printf("never converged");
    }
    for (const KidnapRecovery& k : r.report.kidnaps) {
      if (k.recovered) {
        std::printf("; kidnap at %.1f s recovered after %.2f s", k.stamp, *k.recovery_time);
      } else {
        std::printf("; kidnap at %.1f s not recovered", k.stamp);
      }
    }
    std::printf("\n");
    printStatusLine(r.status_report);
  }
}

// Plots are a convenience: a machine without matplotlib still gets the numbers. The
// script draws into the staging directory, so the figures appear with the results.
void plot(const fs::path& results_dir, bool quiet) {
  const fs::path script = findScript("plot_compare.py");
  if (script.empty()) {
    std::fprintf(stderr, "bioloc: warning: no figures: plot_compare.py is not installed\n");
    return;
  }
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  // The script reads the map and trajectories through the Python module: this build's.
  std::vector<std::string> environment;
  if (const fs::path module = findPythonModuleDir(); !module.empty()) {
    std::string path = "PYTHONPATH=" + module.string();
    if (const char* old = std::getenv("PYTHONPATH"); old != nullptr && *old != '\0') {
      path += ":";
      path += old;
    }
    environment.push_back(path);
  }
  const ChildExit done =
      runChild({python, script.string(), results_dir.string()}, quiet, environment);
  if (!done.started) {
    std::fprintf(stderr, "bioloc: warning: no figures: cannot run %s\n", python.c_str());
  } else if (done.exit_code == 3) {
    std::fprintf(stderr, "bioloc: warning: no figures: plotting needs python3-matplotlib\n");
  } else if (done.exit_code == 4) {
    std::fprintf(stderr,
                 "bioloc: warning: no figures: plotting needs the Python module bioloc (build "
                 "the target bioloc_python)\n");
  } else if (done.exit_code != 0) {
    std::fprintf(stderr, "bioloc: warning: no figures: %s failed (%s %d)\n",
                 script.filename().c_str(), done.signal != 0 ? "signal" : "exit code",
                 done.signal != 0 ? done.signal : done.exit_code);
  }
}

void checkFiles(const CompareOptions& o) {
  CommandFiles files;
  files.caseDirectory(o.case_dir);
  files.input(o.config);
  files.input(o.landmarks);
  files.outputDirectory(o.output);
}

}  // namespace

void registerCompare(CLI::App& app, CommandRegistry& registry) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* sub =
      app.add_subcommand("compare", "Run both localizers on a case, evaluate and plot them");
  sub->footer(
      "A comparison study on one case directory: every method runs --runs times with seeds\n"
      "--seed, --seed+1, ... ; each run is evaluated as `bioloc evaluate` does. Writes to\n"
      "--output: <method>-run<k>.tum, <method>-run<k>-errors.csv, <method>-run<k>-status.csv\n"
      "(docs/CONFIDENCE.md), results.json, results.csv,\n"
      "and PNG figures (map with trajectories, error over time, convergence or kidnap\n"
      "recovery) when python3-matplotlib is installed. Prints the paper's Table I layout.\n"
      "Pose cells use the case's landmarks.txt (local view cells) when it has one, or\n"
      "--landmarks FILE; their injections go to <method>-run<k>-events.csv.\n"
      "Example:\n"
      "  bioloc compare --case data/sim-maze-kidnap --methods posecell,mcl --runs 3 \\\n"
      "                 --output results/kidnap");
  sub->add_option("--case", o->case_dir, "Case directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--output", o->output, "Directory for the results")->required();
  sub->add_option("--methods", o->methods, "Comma-separated: posecell,mcl")->capture_default_str();
  sub->add_option("--runs", o->study.runs, "Seeded runs per method")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub->add_option("--seed", o->study.first_seed, "Seed of the first run")
      ->capture_default_str()
      ->check(seedNumber());
  sub->add_option("--preset", o->preset, "Parameter preset (see localize --help)")
      ->capture_default_str();
  sub->add_option("--config", o->config, "YAML file of parameters")->check(CLI::ExistingFile);
  sub->add_flag("--global", o->study.global, "Ignore the case's initial pose");
  sub->add_option("--landmarks", o->landmarks, "Pose cells: this landmarks file, not the case's")
      ->check(CLI::ExistingFile);
  sub->add_flag("!--no-landmarks", o->study.use_case_landmarks,
                "Pose cells: no view cells, even if the case has landmarks");
  sub->add_option("--threads", o->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  sub->add_flag("!--no-plots", o->plots, "Do not draw the PNG figures");
  sub->add_option("--laser", o->laser,
                  "Laser stream of the log: auto, FLASER, RLASER or ROBOTLASER1")
      ->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No progress display");
  registry.add(sub, [o] {
    o->study.methods = splitList(o->methods);
    for (const std::string& m : o->study.methods) (void)parseLocalizationMethod(m);
    o->study.laser = parseLaserChoice(o->laser);
    o->study.config = localizationPreset(o->preset);
    if (!o->config.empty()) applyConfigYaml(o->config, o->study.config);
    if (!o->landmarks.empty()) o->study.landmarks = o->landmarks;
    if (!o->quiet) {
      // One line per run: each method's progress starts on a line of its own.
      auto line = std::make_shared<ProgressLine>();
      auto current = std::make_shared<std::pair<std::string, int>>("", -1);
      o->study.progress = [line, current](const std::string& method, int run, int runs,
                                          const RunProgress& p) {
        if (current->first != method || current->second != run) {
          line->restart();
          *current = {method, run};
        }
        line->show("  %-8s run %d/%d: %zu scans, %.1f s of log in %.1f s", method.c_str(), run + 1,
                   runs, p.scans, p.log_seconds, p.wall_seconds);
      };
    }
    checkFiles(*o);
    const CaseMeta meta = readCaseMeta(CaseDirectory{o->case_dir}.meta());
    io::OutputDirectory out(o->output, comparisonOutputLayout());
    const ThreadLimit limit(o->threads);
    const std::vector<MethodRun> runs = runComparison(o->case_dir, out.staging(), o->study);
    o->study.progress = nullptr;  // ends the last progress line
    writeComparisonJson(out.file("results.json"), o->case_dir, o->study, runs);
    writeComparisonCsv(out.file("results.csv"), runs);
    if (o->plots) plot(out.staging(), o->quiet);
    out.commit();
    printTable(*o, runs, meta);
    return 0;
  });
}

}  // namespace bioloc::cli
