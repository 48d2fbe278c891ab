#include "bioloc/frontend/comparison_study.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/cue_visibility.hpp"
#include "bioloc/frontend/evaluation_json.hpp"
#include "bioloc/frontend/run_cost_json.hpp"
#include "bioloc/frontend/run_status_records.hpp"
#include "bioloc/frontend/status_log.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/frontend/view_cell_events.hpp"
#include "bioloc/io/output_file.hpp"
#include "bioloc/maps/ros_map_io.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

void writeErrorsCsv(const fs::path& path, const std::vector<PoseError>& errors) {
  io::OutputFile out(path);
  out.write("stamp,dx,dy,dyaw,dist\n");
  char line[160];
  for (const PoseError& e : errors) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.6f\n", e.stamp, e.dx, e.dy, e.dyaw,
                  e.dist);
    out.write(line);
  }
  out.commit();
}

// What `evaluate --status` reads, from the file as written and the case's meta.json.
StatusEvaluationInput statusInput(const fs::path& status, const CaseMeta& meta,
                                  const std::optional<std::vector<TimeInterval>>& cue) {
  StatusEvaluationInput input;
  input.statuses = readStatusCsv(status);
  input.kidnaps = meta.kidnaps;
  input.cue_visible = cue;
  return input;
}

}  // namespace

io::DirectoryLayout comparisonOutputLayout() {
  return {{"results.json", "results.csv", "trajectories.png", "errors.png", "convergence.png",
           "kidnap.png"},
          {"*-run*.tum", "*-run*-errors.csv", "*-run*-events.csv", "*-run*-status.csv"}};
}

std::vector<MethodRun> runComparison(const fs::path& case_dir, const fs::path& out_dir,
                                     const ComparisonOptions& options) {
  if (options.runs < 1) throw ConfigError("--runs must be at least 1");
  const CaseDirectory dir{case_dir};
  const CaseMeta meta = readCaseMeta(dir.meta());
  const Trajectory truth = readTum(dir.groundTruth());
  const std::optional<std::vector<TimeInterval>> cue = cueVisibility(meta, dir.meta().string());
  const OccupancyGrid map = loadRosMap(dir.mapYaml());

  std::vector<MethodRun> runs;
  for (const std::string& method : options.methods) {
    for (int r = 0; r < options.runs; ++r) {
      LocalizationRunOptions run;
      run.method = parseLocalizationMethod(method);
      run.config = options.config;
      run.laser = options.laser;
      run.keep_estimates = true;
      const std::uint64_t seed = options.first_seed + static_cast<std::uint64_t>(r);
      run.config.mcl.seed = seed;
      run.config.posecell.network.seed = seed;
      if (!options.global) run.initial_pose = meta.initial_pose;
      if (meta.initial_sigma) run.initial_sigma = *meta.initial_sigma;
      if (options.landmarks) {
        run.landmarks = options.landmarks;
      } else if (options.use_case_landmarks && fs::exists(dir.landmarks())) {
        run.landmarks = dir.landmarks();
      }
      if (options.progress) {
        run.progress = [&options, &method, r](const RunProgress& p) {
          options.progress(method, r, options.runs, p);
        };
      }
      MethodRun m;
      m.method = method;
      m.run = r;
      m.seed = seed;
      m.cost = runLocalization(map, dir.runLog(), run);
      const std::string stem = method + "-run" + std::to_string(r + 1);
      m.estimate = out_dir / (stem + ".tum");
      m.errors = out_dir / (stem + "-errors.csv");
      m.status = out_dir / (stem + "-status.csv");
      writeStatusCsv(m.status, statusRecords(m.cost));  // in stamp order, as the TUM file
      sortByStampWarning(m.cost.trajectory, method + " run " + std::to_string(r + 1));
      writeTum(m.estimate, m.cost.trajectory);
      // Score the file as written, so `bioloc evaluate` on it reproduces these numbers.
      m.report = evaluate(readTum(m.estimate), truth, meta.kidnaps, options.evaluation);
      writeErrorsCsv(m.errors, m.report.errors);
      m.status_report =
          evaluateStatus(readTum(m.estimate), truth, statusInput(m.status, meta, cue));
      if (run.method == LocalizationMethod::PoseCell && run.landmarks) {
        writeInjectionsCsv(out_dir / (stem + "-events.csv"), m.cost.injections);
      }
      m.cost.injections.clear();
      m.cost.estimates.clear();
      m.cost.estimates.shrink_to_fit();
      m.cost.trajectory.clear();
      m.cost.trajectory.shrink_to_fit();
      runs.push_back(std::move(m));
    }
  }
  return runs;
}

ErrorStatistics meanStatistics(const std::vector<MethodRun>& runs, const std::string& method,
                               bool after_convergence) {
  ErrorStatistics mean;
  int count = 0;
  for (const MethodRun& r : runs) {
    if (r.method != method) continue;
    const ErrorStatistics& s = after_convergence ? r.report.after_convergence : r.report.whole_run;
    if (s.n == 0) continue;
    mean.n += s.n;
    mean.mean_abs_dx += s.mean_abs_dx;
    mean.mean_abs_dy += s.mean_abs_dy;
    mean.mean_dist += s.mean_dist;
    mean.rmse_dist += s.rmse_dist;
    mean.mean_abs_dyaw += s.mean_abs_dyaw;
    mean.max_dist = std::max(mean.max_dist, s.max_dist);
    mean.frac_below_thr += s.frac_below_thr;
    ++count;
  }
  if (count == 0) return {};
  const double k = count;
  mean.mean_abs_dx /= k;
  mean.mean_abs_dy /= k;
  mean.mean_dist /= k;
  mean.rmse_dist /= k;
  mean.mean_abs_dyaw /= k;
  mean.frac_below_thr /= k;
  return mean;
}

void writeComparisonJson(const fs::path& path, const fs::path& case_dir,
                         const ComparisonOptions& options, const std::vector<MethodRun>& runs) {
  nlohmann::json methods = nlohmann::json::object();
  for (const std::string& method : options.methods) {
    nlohmann::json list = nlohmann::json::array();
    double ms = 0.0;
    int n = 0;
    for (const MethodRun& r : runs) {
      if (r.method != method) continue;
      nlohmann::json j = evaluationToJson(r.report);
      j["run"] = r.run + 1;
      j["seed"] = r.seed;
      j["estimate"] = r.estimate.filename().string();
      j["cost"] = runCostToJson(r.cost);
      j["status"] = statusToJson(r.status_report);
      ms += j["cost"]["ms_per_update"].get<double>();
      ++n;
      list.push_back(j);
    }
    methods[method] = {
        {"runs", list},
        {"mean_whole_run", statisticsToJson(meanStatistics(runs, method, false))},
        {"mean_after_convergence", statisticsToJson(meanStatistics(runs, method, true))},
        {"mean_ms_per_update", n > 0 ? ms / n : 0.0}};
  }
  const nlohmann::json j = {{"case", case_dir.string()},
                            {"runs_per_method", options.runs},
                            {"first_seed", options.first_seed},
                            {"global", options.global},
                            {"methods", methods}};
  io::writeFileAtomically(path, j.dump(2) + '\n');
}

void writeComparisonCsv(const fs::path& path, const std::vector<MethodRun>& runs) {
  io::OutputFile out(path);
  out.write(
      "method,run,seed,n,mean_abs_dx,mean_abs_dy,mean_dist,rmse_dist,mean_abs_dyaw_rad,"
      "max_dist,frac_below_thr,converged,time_to_converge_s,ms_per_update,scans_per_s,"
      "confidently_wrong,nees,coverage95\n");
  char line[512];
  for (const MethodRun& r : runs) {
    const ErrorStatistics& s = r.report.whole_run;
    const double updates = static_cast<double>(r.cost.updates);
    std::snprintf(
        line, sizeof line,
        "%s,%d,%llu,%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%d,%s,%.4f,%.1f,%.4f,%.4f,%.4f\n",
        r.method.c_str(), r.run + 1, static_cast<unsigned long long>(r.seed), s.n, s.mean_abs_dx,
        s.mean_abs_dy, s.mean_dist, s.rmse_dist, s.mean_abs_dyaw, s.max_dist, s.frac_below_thr,
        r.report.converged ? 1 : 0,
        r.report.time_to_converge ? std::to_string(*r.report.time_to_converge).c_str() : "",
        r.cost.updates > 0 ? 1e3 * r.cost.update_seconds / updates : 0.0,
        r.cost.wall_seconds > 0 ? static_cast<double>(r.cost.scans) / r.cost.wall_seconds : 0.0,
        r.status_report.confidently_wrong, r.status_report.nees.mean_nees.value_or(NAN),
        r.status_report.nees.coverage);
    out.write(line);
  }
  out.commit();
}

}  // namespace bioloc
