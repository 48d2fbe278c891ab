#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/frontend/sim/lidar_model.hpp"
#include "bioloc/frontend/sim/odometry_model.hpp"
#include "bioloc/frontend/sim/scenario.hpp"
#include "bioloc/frontend/sim/trajectory_generator.hpp"
#include "bioloc/frontend/sim/true_path.hpp"

namespace bioloc::sim {

/// @brief Everything that defines a simulated case. The same config gives the same files.
struct SimConfig {
  std::string world = "maze";  ///< a name from worldNames()
  Scenario scenario = Scenario::Tracking;
  std::uint64_t seed = 1;  ///< varies the world's layout and the whole run
  /// When set, varies the route and the noise instead of `seed`, in the world of `seed`:
  /// a second run through the same building (e.g. the mapping pass of the view cells).
  std::optional<std::uint64_t> run_seed;
  /// The campus's free area, m² (kMinCampusArea..kMaxCampusArea; the campus's default when
  /// unset); only the campus takes one.
  std::optional<double> free_area;
  double duration = 200.0;       ///< s, (0, 3600]
  double map_resolution = 0.05;  ///< m per cell of the written map, (0, 1]
  bool gzip_log = false;         ///< write run.log.gz instead of run.log
  LidarParams lidar;
  double odom_rate = 20.0;  ///< Hz
  OdometryNoise odom_noise;
  MotionParams motion;
  PlannerParams planner;
  std::array<double, 2> initial_sigma = {0.3, 0.2};  ///< meta.json's [m, rad] when a pose is given
  /// Kidnap scenario: the first teleport, at duration/4, goes this far (m)...
  std::array<double, 2> short_kidnap = {1.0, 3.0};
  /// ...and the second, at 3·duration/4, at least this far (m).
  double long_kidnap_min = 5.5;
};

/// @brief The most cells a written map may have (about 100 MB of map.pgm).
inline constexpr double kMaxMapCells = 1e8;

/// @brief Throws ConfigError unless the config can be simulated.
void validateSimConfig(const SimConfig& config);

/// @brief The kidnaps the config's scenario asks for (none unless Scenario::Kidnap).
std::vector<KidnapSpec> kidnapSchedule(const SimConfig& config);

/// @brief What simulateCase() did.
struct SimSummary {
  double duration = 0.0;  ///< s
  std::size_t scans = 0;
  std::size_t odometry = 0;  ///< ODOM messages
  double distance = 0.0;     ///< m driven (teleports excluded)
  std::vector<Teleport> teleports;
  TrajectoryStats trajectory;
};

/// @brief Options of simulateCase() that do not change its output.
struct SimOutputOptions {
  bool force = false;  ///< write into a non-empty directory (replacing the case's files)
  /// Called now and then with (simulated seconds done, total seconds).
  std::function<void(double, double)> progress;
};

/// @brief Simulates a run and writes it as a case directory: map.yaml + map.pgm (the world
/// rasterised), run.log or, with gzip_log, run.log.gz (CARMEN: ODOM at odom_rate; per scan
/// ROBOTLASER1 then TRUEPOS with the same stamps), groundtruth.tum (the true pose at each scan) and
/// meta.json.
///
/// Clock: stamps start at 0 s; scan i is at i / lidar.rate, odometry sample j at
/// j / odom_rate, and messages are written in time order, ODOM first on ties. A scan's
/// robot pose (ROBOTLASER1 robot_pose, TRUEPOS odom_pose) is the latest odometry sample at
/// or before it. The odometry frame starts at (0, 0, 0).
///
/// Throws ConfigError for a bad config, a map of more than kMaxMapCells cells or a non-empty
/// `directory` without options.force;
/// write errors propagate from the writers.
SimSummary simulateCase(const SimConfig& config, const std::filesystem::path& directory,
                        const SimOutputOptions& options = {});

}  // namespace bioloc::sim
