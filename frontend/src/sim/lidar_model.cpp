#include "bioloc/frontend/sim/lidar_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {

void validateLidarParams(const LidarParams& p) {
  if (p.beams < 1) throw ConfigError("the LiDAR needs at least 1 beam");
  if (!(p.fov > 0.0) || p.fov > 2.0 * std::numbers::pi + 1e-12) {
    throw ConfigError("the LiDAR field of view must be in (0, 360] degrees");
  }
  if (!(p.rate > 0.0) || !std::isfinite(p.rate)) throw ConfigError("the LiDAR rate must be > 0 Hz");
  if (!(p.range_min >= 0.0) || !(p.range_max > p.range_min) || !std::isfinite(p.range_max)) {
    throw ConfigError("the LiDAR ranges need 0 <= range_min < range_max (finite)");
  }
  if (!(p.range_noise >= 0.0) || !std::isfinite(p.range_noise)) {
    throw ConfigError("the LiDAR range noise must be >= 0 m");
  }
  if (!(p.dropout >= 0.0 && p.dropout <= 1.0)) {
    throw ConfigError("the LiDAR dropout probability must be in [0, 1]");
  }
  if (!(p.quantum >= 0.0) || !std::isfinite(p.quantum)) {
    throw ConfigError("the LiDAR range quantum must be >= 0 m");
  }
}

double lidarAngleMin(const LidarParams& params) { return -0.5 * params.fov; }

double lidarAngleIncrement(const LidarParams& params) {
  const bool full_circle = params.fov >= 2.0 * std::numbers::pi - 1e-9;
  if (full_circle || params.beams == 1) return params.fov / params.beams;
  return params.fov / (params.beams - 1);
}

LaserScan simulateScan(const World& world, const LidarParams& params, const Pose2D& robot_pose,
                       double stamp, SimRandom& rng) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = lidarAngleMin(params);
  scan.angle_increment = lidarAngleIncrement(params);
  scan.range_min = params.range_min;
  scan.range_max = params.range_max;
  scan.sensor_offset = params.sensor_offset;
  scan.ranges.resize(static_cast<std::size_t>(params.beams));
  const Pose2D sensor = compose(robot_pose, params.sensor_offset);
  // "No return" must stay >= range_max after the cast to float, or it would read as a beam.
  float no_return = static_cast<float>(params.range_max);
  if (static_cast<double>(no_return) < params.range_max) {
    no_return = std::nextafter(no_return, std::numeric_limits<float>::infinity());
  }
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const bool dropped = rng.uniform() < params.dropout;
    const double error = params.range_noise * rng.gaussian();
    const double truth =
        world.castRay(sensor.x, sensor.y, sensor.theta + scan.angle(i), params.range_max);
    double range = std::max(0.0, truth + error);
    if (params.quantum > 0.0) range = std::round(range / params.quantum) * params.quantum;
    const bool no_hit = dropped || truth >= params.range_max || range >= params.range_max;
    scan.ranges[i] = no_hit ? no_return : static_cast<float>(range);
  }
  return scan;
}

}  // namespace bioloc::sim
