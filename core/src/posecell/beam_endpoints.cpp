#include "bioloc/core/posecell/detail/beam_endpoints.hpp"

#include <cmath>

namespace bioloc::posecell {

void BeamEndpoints::refreshTrig(const LaserScan& scan) {
  const std::size_t n = scan.ranges.size();
  if (valid_ && n == count_ && scan.angle_min == angle_min_ &&
      scan.angle_increment == angle_increment_ && scan.sensor_offset.theta == mount_theta_) {
    return;
  }
  angle_min_ = scan.angle_min;
  angle_increment_ = scan.angle_increment;
  mount_theta_ = scan.sensor_offset.theta;
  count_ = n;
  valid_ = true;
  mount_cos_ = std::cos(mount_theta_);
  mount_sin_ = std::sin(mount_theta_);
  cos_.resize(n);
  sin_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cos_[i] = std::cos(scan.angle(i));
    sin_[i] = std::sin(scan.angle(i));
  }
}

void BeamEndpoints::compute(const LaserScan& scan, const std::vector<std::size_t>& beams,
                            std::vector<double>& x, std::vector<double>& y) {
  refreshTrig(scan);
  x.resize(beams.size());
  y.resize(beams.size());
  const Pose2D& o = scan.sensor_offset;
  for (std::size_t k = 0; k < beams.size(); ++k) {
    const std::size_t i = beams[k];
    const double r = scan.ranges[i];
    const double bx = r * cos_[i];
    const double by = r * sin_[i];
    x[k] = o.x + mount_cos_ * bx - mount_sin_ * by;
    y[k] = o.y + mount_sin_ * bx + mount_cos_ * by;
  }
}

}  // namespace bioloc::posecell
