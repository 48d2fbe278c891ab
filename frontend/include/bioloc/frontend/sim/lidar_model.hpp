#pragma once

#include <numbers>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/world.hpp"

namespace bioloc::sim {

/// @brief The simulated 2D LiDAR.
struct LidarParams {
  int beams = 360;                      ///< beams per scan
  double fov = 2.0 * std::numbers::pi;  ///< rad, field of view, centred on the sensor's x axis
  double rate = 10.0;                   ///< Hz, scans per second
  double range_min = 0.05;              ///< m, shorter readings are not readings
  double range_max = 12.0;              ///< m, no return beyond; "no return" is written as this
  double range_noise = 0.01;            ///< m, standard deviation of the Gaussian range error
  double dropout = 0.01;                ///< probability that a beam returns nothing
  double quantum = 0.001;               ///< m, ranges are rounded to this step (0: not rounded)
  Pose2D sensor_offset;                 ///< the sensor's pose in the robot frame
};

/// @brief Throws ConfigError unless the parameters make a scan (beams >= 1, 0 < fov <= 2π,
/// rate > 0, 0 <= range_min < range_max, noise >= 0, 0 <= dropout <= 1, quantum >= 0).
void validateLidarParams(const LidarParams& params);

/// @brief First beam's bearing: -fov/2.
double lidarAngleMin(const LidarParams& params);

/// @brief Angle between beams: fov/beams for a full circle (no beam twice), else
/// fov/(beams - 1) so that the first and last beams lie on the field of view's edges.
double lidarAngleIncrement(const LidarParams& params);

/// @brief One scan from `robot_pose` by exact ray casting against the world's walls.
///
/// Per beam: the true range r (World::castRay from the sensor pose robot_pose ⊕
/// sensor_offset), plus Gaussian noise N(0, range_noise²), clamped at 0 and rounded to
/// `quantum`. A beam whose wall is at or beyond range_max, whose noisy range reaches it, or
/// that drops out (probability `dropout`) reads range_max (the nearest float not below it),
/// which LaserScan treats as no return. Every beam draws one uniform and one Gaussian number
/// whatever happens, so the random stream does not depend on the geometry.
LaserScan simulateScan(const World& world, const LidarParams& params, const Pose2D& robot_pose,
                       double stamp, SimRandom& rng);

}  // namespace bioloc::sim
