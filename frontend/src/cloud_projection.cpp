#include "bioloc/frontend/cloud_projection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

constexpr double kPi = std::numbers::pi;
// Lets a user-typed -3.1416 or 3.1416 count as the circle's ends.
constexpr double kAngleSlack = 1e-4;

void checkBinning(const ScanBinning& b) {
  if (b.beams < 1) throw ConfigError("the scan needs at least one beam");
  if (!(b.angle_min >= -kPi - kAngleSlack && b.angle_max <= kPi + kAngleSlack &&
        b.angle_min < b.angle_max)) {
    throw ConfigError("scan angles must satisfy -pi <= angle_min < angle_max <= pi (radians)");
  }
  if (!(b.range_min >= 0.0 && b.range_max > b.range_min && std::isfinite(b.range_max))) {
    throw ConfigError("scan ranges must satisfy 0 <= range_min < range_max < inf (metres)");
  }
}

bool isFinite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// The bins' edges, computed once so that every comparison uses the same doubles.
class BinEdges {
 public:
  explicit BinEdges(const ScanBinning& b)
      : min_(b.angle_min), increment_((b.angle_max - b.angle_min) / b.beams), edges_(b.beams + 1) {
    for (int i = 0; i < b.beams; ++i) edges_[i] = b.angle_min + i * increment_;
    edges_[b.beams] = b.angle_max;
  }
  [[nodiscard]] double increment() const { return increment_; }

  // The bin holding bearing a, or -1 outside [angle_min, angle_max].
  [[nodiscard]] int binOf(double a) const {
    const int beams = static_cast<int>(edges_.size()) - 1;
    if (a < edges_.front() || a > edges_.back()) return -1;
    int i = static_cast<int>(std::floor((a - min_) / increment_));
    i = std::clamp(i, 0, beams - 1);
    // The division may land one bin off near an edge; the edges decide.
    while (i > 0 && a < edges_[i]) --i;
    while (i < beams - 1 && a >= edges_[i + 1]) ++i;
    return i;
  }

 private:
  double min_;
  double increment_;
  std::vector<double> edges_;
};

}  // namespace

void checkProjection(const CloudProjectionParams& p) {
  const PoseRPY& m = p.mount;
  for (const double v : {m.x, m.y, m.z, m.roll, m.pitch, m.yaw}) {
    if (!std::isfinite(v)) throw ConfigError("the sensor mount pose must be finite");
  }
  if (!(std::isfinite(p.z_min) && std::isfinite(p.z_max) && p.z_min <= p.z_max)) {
    throw ConfigError("the height band must satisfy z_min <= z_max (finite metres)");
  }
  if (!(p.voxel_size >= 0.0 && std::isfinite(p.voxel_size))) {
    throw ConfigError("the voxel size must be 0 (off) or a positive number of metres");
  }
  checkBinning(p.binning);
  if (p.z_reference == ZReference::Ground) checkLocalGroundParams(p.local_ground);
}

LaserScan binPoints(const Cloud3D& points, const ScanBinning& binning, ProjectionStats* stats) {
  checkBinning(binning);
  ProjectionStats local;
  ProjectionStats& s = stats != nullptr ? *stats : local;
  const BinEdges edges(binning);
  LaserScan scan;
  scan.angle_increment = edges.increment();
  scan.angle_min = binning.angle_min + scan.angle_increment / 2.0;
  scan.range_min = binning.range_min;
  scan.range_max = binning.range_max;
  scan.ranges.assign(static_cast<std::size_t>(binning.beams),
                     std::numeric_limits<float>::quiet_NaN());
  for (const Eigen::Vector3f& p : points) {
    if (!isFinite(p)) {
      ++s.non_finite;
      continue;
    }
    const double x = p.x(), y = p.y();
    const auto range = static_cast<float>(std::hypot(x, y));
    if (!(range >= binning.range_min && range < binning.range_max)) {
      ++s.outside_range;
      continue;
    }
    const int bin = edges.binOf(std::atan2(y, x));
    if (bin < 0) {
      ++s.outside_fov;
      continue;
    }
    ++s.binned;
    float& r = scan.ranges[static_cast<std::size_t>(bin)];
    if (!(r <= range)) r = range;  // NaN (empty) or farther: keep the nearer return
  }
  for (const float r : scan.ranges) s.filled_beams += std::isnan(r) ? 0 : 1;
  return scan;
}

LaserScan projectCloud(const Cloud3D& cloud, const CloudProjectionParams& params,
                       ProjectionStats* stats, Cloud3D* binning_input) {
  checkProjection(params);
  ProjectionStats local;
  ProjectionStats& s = stats != nullptr ? *stats : local;
  s = {};
  s.input = cloud.size();
  const Eigen::Isometry3d mount = toIsometry(params.mount);
  Cloud3D robot;
  robot.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud) {
    if (!isFinite(p)) {
      ++s.non_finite;
      continue;
    }
    robot.push_back((mount * p.cast<double>()).cast<float>());
  }
  const bool relative = params.z_reference == ZReference::Ground;
  // Estimated before RANSAC removes the ground: the local ground is made of those points.
  // Points beyond range_max are never binned: the ground grid need not reach them.
  LocalGroundParams ground_params = params.local_ground;
  ground_params.extent = std::min(ground_params.extent, params.binning.range_max);
  const GroundSurface local_ground =
      relative ? estimateLocalGround(robot, ground_params) : GroundSurface{};
  if (params.ground.enabled) robot = removeGround(robot, params.ground, &s.ground);
  Cloud3D band;
  band.reserve(robot.size());
  for (const Eigen::Vector3f& p : robot) {
    const double h = relative ? heightAboveGround(local_ground, p) : p.z();
    if (h >= params.z_min && h <= params.z_max) {  // false for NaN: no ground there
      band.push_back(p);
    } else {
      ++s.outside_band;
    }
  }
  if (params.voxel_size > 0.0) band = voxelDownsample(band, params.voxel_size);
  s.binning_input = band.size();
  LaserScan scan = binPoints(band, params.binning, &s);
  if (binning_input != nullptr) *binning_input = std::move(band);
  return scan;
}

}  // namespace bioloc
