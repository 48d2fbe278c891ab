#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/evaluation.hpp"
#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/io/output_directory.hpp"

namespace bioloc {

/// @brief A comparison study on one case directory: each method, K seeded runs.
struct ComparisonOptions {
  std::vector<std::string> methods{"posecell", "mcl"};
  int runs = 1;                           ///< seeded runs per method
  std::uint64_t first_seed = 1;           ///< run r uses seed first_seed + r
  LaserChoice laser = LaserChoice::Auto;  ///< the laser stream of the case's log
  LocalizationConfig config;              ///< parameters of both methods
  EvaluationParams evaluation;
  bool global = false;  ///< ignore the case's initial pose
  /// Pose cells: use the case's landmarks.txt when it has one (the local view cells).
  bool use_case_landmarks = true;
  /// Pose cells: this landmarks file instead of the case's.
  std::optional<std::filesystem::path> landmarks;
  /// Called during each run: method, run index (0-based), runs, progress.
  std::function<void(const std::string&, int, int, const RunProgress&)> progress;
};

/// @brief One run of one method: where its outputs went, how it scored, what it cost.
struct MethodRun {
  std::string method;
  int run = 0;
  std::uint64_t seed = 0;
  std::filesystem::path estimate;  ///< the TUM trajectory written
  std::filesystem::path errors;    ///< per-pose errors, CSV (stamp,dx,dy,dyaw,dist)
  std::filesystem::path status;    ///< per-pose status, CSV (docs/CONFIDENCE.md)
  EvaluationReport report;
  StatusReport status_report;  ///< what the run said about itself, scored (evaluate --status)
  LocalizationRunResult cost;  ///< trajectory moved out; counts and timings kept
};

/// @brief The entries of a comparison's output directory: what runComparison,
/// writeComparisonJson/Csv and the plotting script write. Anything else there is the
/// user's and is kept when the directory is written again.
io::DirectoryLayout comparisonOutputLayout();

/// @brief Run the study; writes <method>-run<r>.tum, -errors.csv and -status.csv per run into
/// out_dir (which must exist: the staging directory of an io::OutputDirectory), and -events.csv
/// (view-cell injections) for pose-cell runs with landmarks.
std::vector<MethodRun> runComparison(const std::filesystem::path& case_dir,
                                     const std::filesystem::path& out_dir,
                                     const ComparisonOptions& options);

/// @brief Mean of the Table-I statistics of a method's runs (whole run).
ErrorStatistics meanStatistics(const std::vector<MethodRun>& runs, const std::string& method,
                               bool after_convergence);

/// @brief results.json: the case, the parameters, every run and the per-method means.
void writeComparisonJson(const std::filesystem::path& path, const std::filesystem::path& case_dir,
                         const ComparisonOptions& options, const std::vector<MethodRun>& runs);

/// @brief results.csv: one row per run with the Table-I columns and costs.
void writeComparisonCsv(const std::filesystem::path& path, const std::vector<MethodRun>& runs);

}  // namespace bioloc
