// `bioloc localize`: run one localizer along a CARMEN log and write a TUM trajectory.
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bag_commands.hpp"
#include "bioloc/core/error.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/run_cost_json.hpp"
#include "bioloc/frontend/run_status_records.hpp"
#include "bioloc/frontend/status_log.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/frontend/view_cell_events.hpp"
#include "bioloc/io/output_file.hpp"
#include "bioloc/maps/map_loader.hpp"
#include "command_files.hpp"
#include "command_registry.hpp"
#include "ground_options.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "thread_limit.hpp"

namespace bioloc::cli {
namespace {

namespace fs = std::filesystem;

struct LocalizeOptions {
  std::string case_dir, map, log, output, method = "posecell", config, preset = "default";
  std::string summary_json, landmarks, events, laser = "auto", status, hypotheses;
  std::vector<double> initial_pose, initial_sigma;
  bool global = false, quiet = false, dump_config = false, no_landmarks = false;
  int threads = 0;
  std::optional<std::uint64_t> seed;
  MapLoadOptions map_options;  // the height band of an OctoMap --map
  BagOptions bag;              // --bag and its topics (bag_commands.hpp), instead of --log
};

std::string casePath(const LocalizeOptions& o, const std::string& given, const fs::path& in_case) {
  if (!given.empty()) return given;
  if (o.case_dir.empty()) return {};
  return in_case.string();
}

LocalizationConfig loadConfig(const LocalizeOptions& o) {
  LocalizationConfig config = localizationPreset(o.preset);
  if (!o.config.empty()) applyConfigYaml(o.config, config);
  if (o.seed) {
    config.mcl.seed = *o.seed;
    config.posecell.network.seed = *o.seed;
  }
  return config;
}

// What the run reads and writes, found and checked before any work.
struct LocalizeFiles {
  std::string map, log;
  std::optional<fs::path> landmarks;
};

LocalizeFiles checkFiles(const LocalizeOptions& o) {
  const CaseDirectory dir{o.case_dir};
  LocalizeFiles f{casePath(o, o.map, dir.mapYaml()), casePath(o, o.log, dir.runLog()), {}};
  if (!o.bag.bag.empty() && !o.log.empty()) throw ConfigError("give --log or --bag, not both");
  if (!o.bag.bag.empty()) f.log.clear();  // --case DIR --bag B: the case's map, the bag's scans
  if (f.map.empty() || (f.log.empty() && o.bag.bag.empty())) {
    throw ConfigError("give --map and --log (or --bag), or --case DIR");
  }
  if (o.output.empty()) throw ConfigError("give --output EST.tum");
  if (!o.landmarks.empty()) {
    f.landmarks = o.landmarks;
  } else if (!o.case_dir.empty() && !o.no_landmarks && fs::exists(dir.landmarks())) {
    f.landmarks = dir.landmarks();
  }
  if (o.no_landmarks) f.landmarks.reset();
  CommandFiles files;
  files.caseDirectory(o.case_dir);
  files.map(f.map);
  files.input(f.log);
  if (!o.bag.bag.empty()) checkLocalizeBag(o.bag, files);
  files.input(o.config);
  files.input(o.landmarks);
  files.output(o.output);
  files.output(o.events);
  files.output(o.summary_json);
  files.output(o.status);
  files.output(o.hypotheses);
  return f;
}

LocalizationRunOptions runOptions(const LocalizeOptions& o, const LocalizeFiles& files,
                                  const LocalizationConfig& config) {
  LocalizationRunOptions run;
  run.method = parseLocalizationMethod(o.method);
  run.config = config;
  if (!o.initial_pose.empty()) {
    run.initial_pose = Pose2D{o.initial_pose[0], o.initial_pose[1], o.initial_pose[2]};
  } else if (!o.case_dir.empty() && !o.global) {
    const CaseMeta meta = readCaseMeta(CaseDirectory{o.case_dir}.meta());
    run.initial_pose = meta.initial_pose;
    if (meta.initial_sigma) run.initial_sigma = *meta.initial_sigma;
  }
  if (!o.initial_sigma.empty()) run.initial_sigma = {o.initial_sigma[0], o.initial_sigma[1]};
  if (o.global) run.initial_pose.reset();
  run.landmarks = files.landmarks;
  run.laser = parseLaserChoice(o.laser);
  run.keep_estimates = !o.status.empty() || !o.hypotheses.empty();
  if (!o.quiet) {
    auto line = std::make_shared<ProgressLine>();
    run.progress = [line](const RunProgress& p) {
      line->show("  %zu scans (%zu updates), %.1f s of log in %.1f s wall", p.scans, p.updates,
                 p.log_seconds, p.wall_seconds);
    };
  }
  return run;
}

void warnSkippedLasers(const LocalizationRunResult& r) {
  if (r.skipped_laser_messages == 0 || !r.laser_type) return;
  std::fprintf(stderr,
               "bioloc: warning: the log has several laser streams; used %s, skipped %zu "
               "messages of the others (choose with --laser)\n",
               std::string(carmen::laserTypeName(*r.laser_type)).c_str(), r.skipped_laser_messages);
}

// The parallelism in effect: --threads if given, else what TBB chose for this machine.
int threadsInEffect() {
  return static_cast<int>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

void printReport(const LocalizeOptions& o, const LocalizationRunOptions& run,
                 const LocalizationRunResult& r) {
  const double ms_per_update =
      r.updates > 0 ? 1e3 * r.update_seconds / static_cast<double>(r.updates) : 0.0;
  const double scans_per_s =
      r.wall_seconds > 0 ? static_cast<double>(r.scans) / r.wall_seconds : 0.0;
  std::printf(
      "%s: %zu scans, %zu updates, %.3f ms per update, %.0f scans/s end to end "
      "(%.2f s wall, %.2f s setup, %d threads)\n",
      o.method.c_str(), r.scans, r.updates, ms_per_update, scans_per_s, r.wall_seconds,
      r.setup_seconds, threadsInEffect());
  if (r.reinitializations > 0) {
    std::printf(
        "%s: the belief died or left the map %zu times; re-initialized globally each time\n",
        o.method.c_str(), r.reinitializations);
  }
  if (run.landmarks && run.method == LocalizationMethod::PoseCell) {
    const ViewCellStats& v = r.view_cell_stats;
    std::printf(
        "view cells: %zu stored; %zu scans matched against them, %zu recognised, %zu "
        "hypotheses injected\n",
        r.view_cells, v.extractions, v.recognitions, v.injections);
  }
  if (r.map_searches > 0) {
    std::printf("%s: the scan stopped fitting; searched the map %zu times, %zu places injected\n",
                o.method.c_str(), r.map_searches, r.map_search_injections);
  }
}

void writeSummaryJson(const LocalizeOptions& o, const LocalizationRunResult& r) {
  nlohmann::json j = runCostToJson(r);
  j["method"] = o.method;
  j["threads"] = threadsInEffect();
  io::writeFileAtomically(o.summary_json, j.dump(2) + '\n');
}

void writeStatusFiles(const LocalizeOptions& o, const LocalizationRunResult& r) {
  if (!o.status.empty()) writeStatusCsv(o.status, statusRecords(r));
  if (!o.hypotheses.empty()) writeHypothesesCsv(o.hypotheses, hypothesisRecords(r));
}

int runLocalize(const LocalizeOptions& o) {
  const LocalizationConfig config = loadConfig(o);
  if (o.dump_config) {
    std::fputs(configToYaml(config).c_str(), stdout);
    return 0;
  }
  const LocalizeFiles files = checkFiles(o);
  LocalizationRunOptions run = runOptions(o, files, config);

  const ThreadLimit limit(o.threads);
  const OccupancyGrid map = loadMap(files.map, o.map_options);
  LocalizationRunResult r =
      o.bag.bag.empty() ? runLocalization(map, files.log, run) : runLocalizeBag(map, o.bag, run);
  run.progress = nullptr;  // ends the progress line
  warnSkippedLasers(r);
  if (run.keep_estimates) writeStatusFiles(o, r);  // before the trajectory is sorted
  sortByStampWarning(r.trajectory);
  writeTum(o.output, r.trajectory);
  printReport(o, run, r);
  if (!o.events.empty()) writeInjectionsCsv(o.events, r.injections);
  if (!o.summary_json.empty()) writeSummaryJson(o, r);
  return 0;
}

}  // namespace

void registerLocalize(CLI::App& app, CommandRegistry& registry) {
  auto o = std::make_shared<LocalizeOptions>();
  CLI::App* sub = app.add_subcommand(
      "localize", "Localize along a CARMEN log with the pose-cell network or MCL");
  sub->footer(
      "Localize along a CARMEN log on a map and write one TUM pose per laser message\n"
      "(stamped with its ipc timestamp, from the first scan on, before convergence too).\n"
      "Methods:\n"
      "  posecell  the pose-cell attractor network (Zhuang et al.), sparse and parallel\n"
      "  mcl       Monte Carlo Localization with AMCL's models and defaults\n"
      "Without --initial-pose the run is global: the belief starts over all free space.\n"
      "With --case DIR, the map, log and (unless --global) the initial pose come from the\n"
      "case directory. An OctoMap --map (.bt, .ot) is sliced over --z-min..--z-max first\n"
      "(docs/OCTOMAP.md). Parameters: --preset, then --config YAML (docs/PARAMETERS.md);\n"
      "--dump-config prints the result.\n"
      "Local view cells (pose cells only): landmarks from `bioloc map` (docs/LANDMARKS.md),\n"
      "given by --landmarks or the case's landmarks.txt, re-inject activity where a familiar\n"
      "place is recognised while localization is uncertain: this is what recovers from\n"
      "kidnapping. --no-landmarks runs the bare network; --events writes the injections.\n"
      "Confidence (both methods, docs/CONFIDENCE.md): --status writes each pose's status\n"
      "(initializing, tracking, ambiguous, lost), covariance and hypothesis count;\n"
      "--hypotheses the distinct poses the belief holds. `bioloc evaluate --status` scores them.\n"
      "Examples:\n"
      "  bioloc localize --case data/sim-maze-tracking --method posecell --output est.tum\n"
      "  bioloc localize --map map.yaml --log run.log --method mcl --preset augmented \\\n"
      "                  --output est.tum --threads 2\n"
      "  bioloc localize --map data/octomap/fr_079.bt --z-min 0.2 --z-max 1.8 --log run.log \\\n"
      "                  --initial-pose 0.5,0,0 --output est.tum\n"
      "  bioloc localize --bag run.bag --scan-topic /scan --odom-topic /odom --map map.yaml \\\n"
      "                  --initial-pose 0,0,0 --output est.tum\n" +
      bagSourceHelp());
  sub->add_option("--case", o->case_dir, "Case directory (map.yaml, run.log, meta.json)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--map", o->map, "ROS map YAML, or OctoMap .bt/.ot with --z-min/--z-max")
      ->check(CLI::ExistingFile);
  sub->add_option("--z-min", o->map_options.z_min, "OctoMap --map: bottom of the height band, m")
      ->check(finiteNumber());
  sub->add_option("--z-max", o->map_options.z_max, "OctoMap --map: top of the height band, m")
      ->check(finiteNumber());
  addGroundOptions(sub, o->map_options);  // --z-reference, --max-slope (ground_options.hpp)
  sub->add_option("--log", o->log, "CARMEN log (.log, .clf, .gz)")->check(CLI::ExistingFile);
  sub->add_option("--method", o->method, "posecell or mcl")
      ->capture_default_str()
      ->check(CLI::IsMember({"posecell", "mcl"}));
  sub->add_option("--output", o->output, "Estimated trajectory to write (TUM)");
  sub->add_option("--initial-pose", o->initial_pose, "Initial estimate X,Y,YAW (m, m, rad)")
      ->check(finiteNumber())
      ->delimiter(',')
      ->expected(3);
  sub->add_option("--initial-sigma", o->initial_sigma,
                  "Standard deviations SXY,SYAW of the initial estimate (m, rad)")
      ->check(nonNegativeNumber())
      ->delimiter(',')
      ->expected(2);
  sub->add_flag("--global", o->global, "Ignore any initial pose: localize globally");
  sub->add_option("--preset", o->preset,
                  "default | paper (pose cells as printed) | amcl | augmented | amcl_literal")
      ->capture_default_str();
  sub->add_option("--config", o->config, "YAML file of parameters (overrides the preset)")
      ->check(CLI::ExistingFile);
  sub->add_flag("--dump-config", o->dump_config, "Print the parameters in effect and exit");
  sub->add_option("--seed", o->seed, "Seed of the random numbers (same seed, same output)")
      ->check(seedNumber());
  sub->add_option("--threads", o->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--summary-json", o->summary_json, "Write the run's cost figures as JSON");
  sub->add_option("--landmarks", o->landmarks,
                  "Pose cells: landmarks file of the view cells (default: the case's)")
      ->check(CLI::ExistingFile);
  sub->add_flag("--no-landmarks", o->no_landmarks, "Pose cells: no view cells");
  sub->add_option("--events", o->events, "Write the view-cell injections as CSV");
  sub->add_option("--status", o->status,
                  "Write per pose: stamp,status,confidence,cov_xx,cov_xy,cov_yy,cov_yawyaw,"
                  "hypotheses (CSV; docs/CONFIDENCE.md)");
  sub->add_option("--hypotheses", o->hypotheses,
                  "Write per pose its top hypotheses: stamp,rank,x,y,yaw,weight (CSV)");
  sub->add_option("--laser", o->laser,
                  "Laser stream of the log: auto (the first type in the log), FLASER, RLASER "
                  "or ROBOTLASER1")
      ->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No progress line");
  addLocalizeBagOptions(sub, o->bag);
  registry.add(sub, [o] { return runLocalize(*o); });
}

}  // namespace bioloc::cli
