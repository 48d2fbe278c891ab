#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "bioloc/core/trajectory.hpp"
#include "bioloc/core/viewcells/view_cell_relocalizer.hpp"
#include "bioloc/frontend/localization_config.hpp"
#include "bioloc/maps/occupancy_grid.hpp"

namespace bioloc {

/// @brief Which localizer a run uses.
enum class LocalizationMethod { PoseCell, Mcl };

/// @brief Parses "posecell" or "mcl"; throws ConfigError otherwise.
LocalizationMethod parseLocalizationMethod(const std::string& name);

/// @brief Where a long run is, for progress displays.
struct RunProgress {
  std::size_t scans = 0;     ///< laser messages processed
  std::size_t updates = 0;   ///< of which updated the localizer
  double log_seconds = 0.0;  ///< log time covered so far
  double wall_seconds = 0.0;
};

/// @brief One localization run over a CARMEN log.
struct LocalizationRunOptions {
  LocalizationMethod method = LocalizationMethod::PoseCell;
  LocalizationConfig config;
  std::optional<Pose2D> initial_pose;             ///< none: global localization
  std::array<double, 2> initial_sigma{0.3, 0.2};  ///< m, rad (with initial_pose)
  /// Pose cells: a landmarks file (docs/LANDMARKS.md) for the local view cells; none: the
  /// run has no view cells (pure pose-cell network).
  std::optional<std::filesystem::path> landmarks;
  /// Called about every progress_interval wall seconds, and once at the end.
  std::function<void(const RunProgress&)> progress;
  double progress_interval = 1.0;
};

/// @brief What a run produced and what it cost.
struct LocalizationRunResult {
  Trajectory trajectory;  ///< one pose per laser message, at its ipc timestamp
  std::size_t scans = 0;
  std::size_t updates = 0;
  std::size_t odometry_messages = 0;
  double wall_seconds = 0.0;                  ///< whole run including reading the log
  double update_seconds = 0.0;                ///< inside Localizer::update only
  double setup_seconds = 0.0;                 ///< building likelihood grids and initializing
  std::size_t reinitializations = 0;          ///< pose cells: times all activity died
  std::size_t view_cells = 0;                 ///< pose cells: view cells loaded (and registered)
  ViewCellStats view_cell_stats;              ///< pose cells: what the view cells did
  std::vector<ViewCellInjection> injections;  ///< pose cells: every injection, in order
};

/// @brief Localize along a CARMEN log on a map. Each laser message's robot pose field is
/// the odometry pose at that scan (CARMEN convention), so ODOM lines are only counted.
LocalizationRunResult runLocalization(const OccupancyGrid& map, const std::filesystem::path& log,
                                      const LocalizationRunOptions& options);

}  // namespace bioloc
