#include "step_input_check.hpp"

#include <cmath>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc::posecell {
namespace {

// No LiDAR is mounted farther than this from the robot's origin, metres.
constexpr double kMaxSensorOffset = 1000.0;

bool finitePose(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// Farthest a beam endpoint or a step can reach and still matter: from any cell centre to
// any point of the network, with two cells to spare for the observation's 2x2
// neighbourhood and path integration's trilinear split.
double networkReach(const PoseCellGeometry& g) {
  return std::hypot(g.nx * g.cell_size_xy, g.ny * g.cell_size_xy) + 2.0 * g.cell_size_xy;
}

// Reused by every step on this thread, so an absurd scan costs a copy but no allocation
// once the capacity has grown to the scan size.
LaserScan& scratchScan() {
  thread_local LaserScan scratch;
  return scratch;
}

}  // namespace

CheckedStepInput checkStepInput(const Pose2D& motion, const LaserScan* scan, BrickField& field) {
  if (!finitePose(motion)) throw ConfigError("pose-cell odometry motion must be finite");
  const double reach = networkReach(field.geometry());
  CheckedStepInput input{motion, scan, false, 0};
  if (scan != nullptr) {
    const Pose2D& o = scan->sensor_offset;
    if (!finitePose(o) || !std::isfinite(scan->angle_min) ||
        !std::isfinite(scan->angle_increment)) {
      throw InputError("laser scan at t=" + std::to_string(scan->stamp),
                       "sensor offset and beam angles must be finite");
    }
    // Shortening beams bounds the endpoints only up to the offset itself.
    if (std::hypot(o.x, o.y) > kMaxSensorOffset) {
      throw InputError("laser scan at t=" + std::to_string(scan->stamp),
                       "sensor offset lies more than 1 km from the robot");
    }
    // |endpoint| >= range - |offset| (triangle inequality): beyond this range the endpoint
    // is off the map from every cell, and it still is when the range is shortened to it.
    // Shortened, the observation scores it the same (the outside value) without sizing its
    // padding or offsets by an astronomical reach.
    const double limit = reach + std::hypot(o.x, o.y);
    const auto clamped = static_cast<float>(limit);
    const std::size_t n = scan->ranges.size();
    std::size_t first_absurd = n;
    for (std::size_t i = 0; i < n && first_absurd == n; ++i) {
      if (scan->isValid(i) && scan->ranges[i] > limit) first_absurd = i;
    }
    if (first_absurd < n) {
      LaserScan& copy = scratchScan();
      copy.stamp = scan->stamp;
      copy.angle_min = scan->angle_min;
      copy.angle_increment = scan->angle_increment;
      copy.range_min = scan->range_min;
      copy.range_max = scan->range_max;
      copy.sensor_offset = scan->sensor_offset;
      copy.ranges.assign(scan->ranges.begin(), scan->ranges.end());
      for (std::size_t i = first_absurd; i < n; ++i) {
        if (copy.isValid(i) && copy.ranges[i] > limit) {
          copy.ranges[i] = clamped;
          ++input.clamped_beams;
        }
      }
      input.scan = &copy;
    }
  }
  // Every layer moves by the same distance (a rotation of the robot-frame step), so a step
  // longer than the network leaves nothing on it.
  if (std::hypot(motion.x, motion.y) > reach) {
    field.clear();
    input.motion = Pose2D{};
    input.motion_left_network = true;
  }
  return input;
}

}  // namespace bioloc::posecell
