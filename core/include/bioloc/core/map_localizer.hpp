#pragma once

// The one way to build a localizer on a map, for every caller: the CLI's runs, compare,
// the Python module and programs that embed bioloc (bioloc/bioloc.hpp).

#include <cstddef>
#include <memory>
#include <string_view>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/localizer_config.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/odometry_covariance.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/scan_fit.hpp"
#include "bioloc/core/status_monitor.hpp"
#include "bioloc/core/update_gate.hpp"

namespace bioloc {

class MclLocalizer;
class PoseCellLocalizer;

/// @brief Which localizer a run uses.
enum class LocalizationMethod { PoseCell, Mcl };

/// @brief Parses "posecell" or "mcl".
/// @throws ConfigError for any other name.
[[nodiscard]] LocalizationMethod parseLocalizationMethod(std::string_view name);

/// @brief "posecell" or "mcl".
[[nodiscard]] std::string_view methodName(LocalizationMethod method);

/// @brief A localizer of either method on one map, with the same rules for both:
/// - it owns what it reads: the likelihood grids are built from the map once and shared
///   by the engine's models, so the map itself may go away after construction;
/// - update() before any initialization starts globally;
/// - each update() returns the estimate (pose, 3×3 covariance, the belief's share), with
///   its status, its distinct hypotheses and the scan's fit, by one StatusMonitor whose
///   rules (docs/CONFIDENCE.md) do not depend on the method; the covariance is the scan
///   fit's at the pose plus the hypotheses' spread (poseCovariance), by one rule too;
/// - gate() is the method's UpdateGate, for callers that skip scans while the robot
///   stands still (LocalizationDriver applies it to odometry poses).
/// No file I/O happens in any call. One thread drives one localizer.
class MapLocalizer final : public Localizer {
 public:
  /// @brief Builds `method`'s localizer on `map` with `config` (not initialized).
  /// @throws ConfigError (ParameterError) for a parameter outside its range, or a map
  ///         without free space; ResourceLimitError for a map too large for the method.
  MapLocalizer(LocalizationMethod method, const LocalizationConfig& config,
               const OccupancyGrid& map);
  ~MapLocalizer() override;
  MapLocalizer(const MapLocalizer&) = delete;
  MapLocalizer& operator=(const MapLocalizer&) = delete;

  void initializeGlobal() override;
  void initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) override;
  PoseEstimate update(const Pose2D& motion, const LaserScan& scan) override;
  [[nodiscard]] PoseEstimate estimate() const override;
  [[nodiscard]] std::size_t reinitializations() const override;

  /// @brief The method this localizer runs.
  [[nodiscard]] LocalizationMethod method() const { return method_; }
  /// @brief When a scan is worth an update, per the method's parameters.
  [[nodiscard]] const UpdateGate& gate() const { return gate_; }
  /// @brief How the covariance of a scan the gate skips grows with the odometry
  /// (StatusParams::odometry_xy_noise, odometry_yaw_noise), for LocalizationDriver.
  [[nodiscard]] const OdometryNoise& odometryNoise() const { return odometry_noise_; }
  /// @brief Whether any initialize call or update has happened.
  [[nodiscard]] bool initialized() const { return initialized_; }
  /// @brief The pose-cell engine (view cells attach here, diagnostics read it), or null
  /// for MCL.
  [[nodiscard]] PoseCellLocalizer* poseCells() { return posecell_; }
  [[nodiscard]] const PoseCellLocalizer* poseCells() const { return posecell_; }
  /// @brief The MCL engine, or null for the pose cells.
  [[nodiscard]] const MclLocalizer* mcl() const { return mcl_; }
  /// @brief What turns the belief into a status.
  [[nodiscard]] const StatusMonitor& statusMonitor() const { return monitor_; }

 private:
  // The engine's estimate with its status, after a global start or re-initialization.
  [[nodiscard]] PoseEstimate unsettledEstimate() const;

  LocalizationMethod method_;
  UpdateGate gate_;
  std::unique_ptr<Localizer> engine_;
  PoseCellLocalizer* posecell_ = nullptr;
  MclLocalizer* mcl_ = nullptr;
  bool initialized_ = false;
  double covariance_temperature_;  // StatusParams::covariance_temperature
  OdometryNoise odometry_noise_;
  // The method's smooth likelihood field scores the fit and its curvature, so no grid is
  // built twice.
  SharedLikelihoodGrid field_;
  std::unique_ptr<ScanFit> fit_;
  StatusMonitor monitor_;
  std::size_t reinitializations_seen_ = 0;
  PoseEstimate last_;
};

/// @brief A localizer for `method` with `config` on `map`; see MapLocalizer.
[[nodiscard]] std::unique_ptr<MapLocalizer> makeLocalizer(LocalizationMethod method,
                                                          const LocalizationConfig& config,
                                                          const OccupancyGrid& map);

}  // namespace bioloc
