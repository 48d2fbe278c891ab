#include "bioloc/frontend/landmarks/corner_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bioloc/frontend/cloud_filters.hpp"
#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc {
namespace {

struct BearingSample {
  double bearing;
  Eigen::Vector2f point;
};

// A strict total order, so that equal bearings cannot make the order depend on the sort.
bool byBearing(const BearingSample& a, const BearingSample& b) {
  if (a.bearing != b.bearing) return a.bearing < b.bearing;
  if (a.point.x() != b.point.x()) return a.point.x() < b.point.x();
  return a.point.y() < b.point.y();
}

// The samples in bearing order around the origin, starting after the widest bearing gap.
std::vector<Eigen::Vector2f> orderAlongScan(const Cloud3D& samples, const Eigen::Vector2f& origin) {
  std::vector<BearingSample> sorted;
  sorted.reserve(samples.size());
  for (const Eigen::Vector3f& s : samples) {
    const Eigen::Vector2f p = s.head<2>();
    const Eigen::Vector2f d = p - origin;
    sorted.push_back({std::atan2(static_cast<double>(d.y()), static_cast<double>(d.x())), p});
  }
  std::sort(sorted.begin(), sorted.end(), byBearing);
  std::size_t start = 0;
  double widest = -1.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const std::size_t prev = (i + sorted.size() - 1) % sorted.size();
    double gap = sorted[i].bearing - sorted[prev].bearing;
    if (i == 0) gap += 2.0 * std::numbers::pi;  // across the ±pi seam
    if (gap > widest) {
      widest = gap;
      start = i;
    }
  }
  std::vector<Eigen::Vector2f> ordered;
  ordered.reserve(sorted.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    ordered.push_back(sorted[(start + i) % sorted.size()].point);
  }
  return ordered;
}

}  // namespace

std::vector<Eigen::Vector2f> scanPointsInRobotFrame(const LaserScan& scan) {
  std::vector<Eigen::Vector2f> points;
  points.reserve(scan.ranges.size());
  const Pose2D& offset = scan.sensor_offset;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.isValid(i)) continue;
    const double r = scan.ranges[i];
    const double a = scan.angle(i);
    const Pose2D beam = compose(offset, {r * std::cos(a), r * std::sin(a), 0.0});
    points.emplace_back(static_cast<float>(beam.x), static_cast<float>(beam.y));
  }
  return points;
}

bool coversFullCircle(const LaserScan& scan) {
  const double sweep = static_cast<double>(scan.ranges.size()) * std::abs(scan.angle_increment);
  // Half a beam of slack: a 360-beam scan at 1° covers the circle exactly.
  return sweep >= 2.0 * std::numbers::pi - 0.5 * std::abs(scan.angle_increment);
}

CornerExtractor::CornerExtractor(const ViewCellParams& params) : params_(params) {
  validateCornerExtraction(params_);
}

Landmark CornerExtractor::extract(const LaserScan& scan) const {
  const Eigen::Vector2f origin(static_cast<float>(scan.sensor_offset.x),
                               static_cast<float>(scan.sensor_offset.y));
  Landmark landmark;
  for (const Corner& c : cornersOf(scanPointsInRobotFrame(scan), origin, coversFullCircle(scan))) {
    landmark.corners.push_back(c.position);
  }
  return landmark;
}

std::vector<Corner> CornerExtractor::cornersOf(const std::vector<Eigen::Vector2f>& points,
                                               const Eigen::Vector2f& sensor_origin,
                                               bool full_circle) const {
  Cloud3D cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector2f& p : points) {
    if (p.allFinite()) cloud.emplace_back(p.x(), p.y(), 0.0f);
  }
  if (cloud.size() < 2 * params_.curvature_neighbours + 1) return {};
  const Cloud3D samples = voxelDownsample(cloud, params_.voxel_size);
  return detectCornersAlongScan(orderAlongScan(samples, sensor_origin), sensor_origin, full_circle,
                                params_);
}

}  // namespace bioloc
