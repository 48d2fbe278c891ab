#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/trajectory.hpp"
#include "bioloc/core/viewcells/view_cell_relocalizer.hpp"
#include "bioloc/frontend/carmen_messages.hpp"
#include "bioloc/frontend/localization_config.hpp"

namespace bioloc {

/// @brief Which laser messages of a CARMEN log a run feeds to the localizer. A log may hold
/// several streams (FLASER and ROBOTLASER1 of the same laser, or a rear RLASER); feeding
/// all of them would answer each stamp twice, from different sensors.
enum class LaserChoice {
  Auto,         ///< the type of the first laser message in the log; the others are skipped
  FLaser,       ///< FLASER only
  RLaser,       ///< RLASER only
  RobotLaser1,  ///< ROBOTLASER1 only
};

/// @brief Parses "auto", "FLASER", "RLASER" or "ROBOTLASER1" (any case).
/// @throws ConfigError naming the valid names.
LaserChoice parseLaserChoice(const std::string& name);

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
  /// None: global localization. Must be finite (ConfigError otherwise, for both methods).
  std::optional<Pose2D> initial_pose;
  /// m, rad (with initial_pose); finite and >= 0 (ConfigError otherwise).
  std::array<double, 2> initial_sigma{0.3, 0.2};
  /// Which laser stream of the log to use (the CLI's `--laser`).
  LaserChoice laser = LaserChoice::Auto;
  /// Pose cells: a landmarks file (docs/LANDMARKS.md) for the local view cells; none: the
  /// run has no view cells (pure pose-cell network).
  std::optional<std::filesystem::path> landmarks;
  /// Keep each pose's whole estimate (status, covariance, hypotheses) in
  /// LocalizationRunResult::estimates, for `--status` and `--hypotheses`.
  bool keep_estimates = false;
  /// Called about every progress_interval wall seconds, and once at the end.
  std::function<void(const RunProgress&)> progress;
  double progress_interval = 1.0;
};

/// @brief What a run produced and what it cost.
struct LocalizationRunResult {
  Trajectory trajectory;  ///< one pose per laser message, at its ipc timestamp
  /// With keep_estimates: per trajectory pose, the estimate of the update that answered it
  /// (a gated scan repeats the last update's, with the pose moved by odometry).
  std::vector<PoseEstimate> estimates;
  std::size_t scans = 0;
  std::size_t updates = 0;
  std::size_t odometry_messages = 0;
  double wall_seconds = 0.0;    ///< whole run including reading the log
  double update_seconds = 0.0;  ///< inside Localizer::update only
  double setup_seconds = 0.0;   ///< building likelihood grids and initializing
  /// Times the belief was spread over the free space again: pose cells when all activity
  /// died, MCL when every particle left the map (an odometry jump).
  std::size_t reinitializations = 0;
  /// The laser type the run used (the first in the log under LaserChoice::Auto).
  std::optional<carmen::LaserType> laser_type;
  /// Laser messages of the other types, skipped (a warning for the CLI when not 0).
  std::size_t skipped_laser_messages = 0;
  std::size_t view_cells = 0;     ///< pose cells: view cells loaded (and registered)
  ViewCellStats view_cell_stats;  ///< pose cells: what the view cells did
  std::size_t map_searches = 0;   ///< pose cells: searches of the map for a poorly fitting scan
  std::size_t map_search_injections = 0;      ///< pose cells: places those searches injected
  std::vector<ViewCellInjection> injections;  ///< pose cells: every injection, in order
};

/// @brief Localize along a CARMEN log on a map. Each laser message's robot pose field is
/// the odometry pose at that scan (CARMEN convention), so ODOM lines are only counted.
/// Only the laser stream options.laser selects is used; the others are counted in
/// skipped_laser_messages.
/// @throws ConfigError for parameters outside their ranges, a non-finite initial pose or a
///         negative or non-finite initial sigma (before any work); InputError for a bad
///         log line, or a log without any laser message of the chosen type ("no laser
///         message (FLASER, RLASER or ROBOTLASER1) in the log").
LocalizationRunResult runLocalization(const OccupancyGrid& map, const std::filesystem::path& log,
                                      const LocalizationRunOptions& options);

}  // namespace bioloc
