#pragma once

// The loop every localization run shares, whatever its scans come from (a CARMEN log, a
// ROS bag): the localizer built and started per the options, the driver's gate, the
// view-cell injections, progress reports and the result's counters.

#include <chrono>
#include <memory>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/localization_driver.hpp"
#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/localization_run.hpp"

namespace bioloc {

/// @brief Checks a run's options before any heavy work: the chosen method's parameters and
/// the prior.
/// @throws ConfigError naming the bad value.
void checkRunOptions(const LocalizationRunOptions& options);

/// @brief One run in progress: construct (builds and starts the localizer), feed() each
/// scan in order, then finish().
class LocalizationRunLoop {
 public:
  using Clock = std::chrono::steady_clock;

  /// @brief The localizer of options.method on `map`, with the view cells of
  /// options.landmarks, started from options.initial_pose or globally. `start` is when the
  /// run began (its setup time counts from there).
  /// @throws InputError for a map without free space or a bad landmarks file;
  ///         ConfigError for bad parameters.
  LocalizationRunLoop(const OccupancyGrid& map, const LocalizationRunOptions& options,
                      Clock::time_point start);

  /// @brief One scan taken when odometry read `odometry`; returns the pose reported for it.
  /// @throws InputError when the localizer rejects the scan (the caller names the source).
  const StampedPose& feed(const Pose2D& odometry, const LaserScan& scan);

  /// @brief Scans fed so far.
  [[nodiscard]] std::size_t scans() const { return driver_.scans(); }
  /// @brief The result so far; finish() completes its counters.
  [[nodiscard]] LocalizationRunResult& result() { return result_; }

  /// @brief The counters, the view cells' statistics, the wall time and a last progress
  /// report.
  LocalizationRunResult& finish();

 private:
  const LocalizationRunOptions& options_;
  Clock::time_point start_;
  std::unique_ptr<MapLocalizer> localizer_;
  LocalizationDriver driver_;
  LocalizationRunResult result_;
  double first_stamp_ = 0.0;
  double next_report_ = 0.0;
};

}  // namespace bioloc
