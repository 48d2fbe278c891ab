// OctoMap's sample 3D scan (octomap/share/data/scan.dat, bundled as data/octomap/scan.dat.gz)
// projected to a planar scan and checked against a brute-force projection.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "bioloc/frontend/cloud_io.hpp"
#include "bioloc/frontend/cloud_projection.hpp"

namespace bioloc {
namespace {

Cloud3D sampleScan() {
  return readCloud(std::filesystem::path(BIOLOC_DATA_DIR) / "octomap" / "scan.dat.gz");
}

// For each beam, every point is tested against the beam's bin and the band, the nearest
// kept: no shared code with the projection, only the documented definitions.
std::vector<float> bruteForceProjection(const Cloud3D& cloud, const CloudProjectionParams& p) {
  const ScanBinning& b = p.binning;
  const Eigen::Isometry3d mount = toIsometry(p.mount);
  struct Planar {
    double bearing;
    float range;
  };
  std::vector<Planar> planar;  // the band's points: bearing and planar range
  for (const Eigen::Vector3f& sensor : cloud) {
    const Eigen::Vector3f q = (mount * sensor.cast<double>()).cast<float>();
    if (!(q.z() >= p.z_min && q.z() <= p.z_max)) continue;
    planar.push_back({std::atan2(static_cast<double>(q.y()), static_cast<double>(q.x())),
                      static_cast<float>(std::hypot(static_cast<double>(q.x()), q.y()))});
  }
  const double inc = (b.angle_max - b.angle_min) / b.beams;
  std::vector<float> ranges(static_cast<std::size_t>(b.beams),
                            std::numeric_limits<float>::quiet_NaN());
  for (int i = 0; i < b.beams; ++i) {
    const double lo = b.angle_min + i * inc;
    const bool last = i + 1 == b.beams;
    const double hi = last ? b.angle_max : b.angle_min + (i + 1) * inc;
    for (const Planar& q : planar) {
      if (!(q.bearing >= lo && (q.bearing < hi || (last && q.bearing == hi)))) continue;
      if (!(q.range >= b.range_min && q.range < b.range_max)) continue;
      float& best = ranges[static_cast<std::size_t>(i)];
      if (std::isnan(best) || q.range < best) best = q.range;
    }
  }
  return ranges;
}

void expectSameRanges(const LaserScan& scan, const std::vector<float>& expected) {
  ASSERT_EQ(scan.ranges.size(), expected.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const float a = scan.ranges[i], b = expected[i];
    if (!((std::isnan(a) && std::isnan(b)) || a == b)) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(CloudRealScan, ProjectionMatchesBruteForce) {
  const Cloud3D cloud = sampleScan();
  CloudProjectionParams p;
  p.z_min = 0.2;  // the scan's frame has z up with the floor near z = 0
  p.z_max = 1.5;
  p.binning.beams = 360;
  ProjectionStats stats;
  const LaserScan scan = projectCloud(cloud, p, &stats);
  expectSameRanges(scan, bruteForceProjection(cloud, p));
  // The scan covers the half-space ahead (x >= -0.08 m): about half of the beams.
  EXPECT_GT(stats.filled_beams, 160u);
  EXPECT_LT(stats.filled_beams, 200u);
  EXPECT_GT(stats.outside_band, 10000u);
  EXPECT_EQ(stats.input, cloud.size());
}

TEST(CloudRealScan, MountedAndNarrowedProjectionMatchesBruteForce) {
  const Cloud3D cloud = sampleScan();
  CloudProjectionParams p;
  p.mount = {0.3, -0.1, 0.4, 0.02, -0.03, 0.7};
  p.z_min = 0.5;
  p.z_max = 1.2;
  p.binning.beams = 541;
  p.binning.angle_min = -2.0;
  p.binning.angle_max = 2.5;
  p.binning.range_min = 1.0;
  p.binning.range_max = 12.0;
  expectSameRanges(projectCloud(cloud, p), bruteForceProjection(cloud, p));
}

}  // namespace
}  // namespace bioloc
