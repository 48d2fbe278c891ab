#include "bioloc/frontend/sim/cue_visibility.hpp"

namespace bioloc::sim {

std::size_t cueBeams(const World& world, const LaserScan& scan, const Pose2D& robot_pose) {
  if (!world.hasCue()) return 0;
  const Pose2D sensor = compose(robot_pose, scan.sensor_offset);
  std::size_t count = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const RayHit hit =
        world.castRayHit(sensor.x, sensor.y, sensor.theta + scan.angle(i), scan.range_max);
    if (hit.wall && world.isCue(*hit.wall) && hit.range < scan.range_max) ++count;
  }
  return count;
}

void StampIntervals::add(double stamp, bool marked) {
  if (marked && open_) {
    intervals_.back()[1] = stamp;
  } else if (marked) {
    intervals_.push_back({stamp, stamp});
  }
  open_ = marked;
}

}  // namespace bioloc::sim
