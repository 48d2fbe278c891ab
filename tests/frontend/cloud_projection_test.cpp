#include "bioloc/frontend/cloud_projection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

ScanBinning quarters() {  // 4 bins of 90 degrees with edges at -pi, -pi/2, 0, pi/2, pi
  ScanBinning b;
  b.beams = 4;
  b.range_min = 0.0;
  return b;
}

// The binning's definition, bin by bin: bin i holds bearings [e_i, e_(i+1)), the last
// bin also angle_max; e_i = angle_min + i * (angle_max - angle_min) / beams.
std::vector<float> bruteForceBins(const Cloud3D& points, const ScanBinning& b) {
  std::vector<std::pair<double, float>> planar;  // bearing, planar range of finite points
  for (const Eigen::Vector3f& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
    planar.emplace_back(std::atan2(static_cast<double>(p.y()), static_cast<double>(p.x())),
                        static_cast<float>(std::hypot(static_cast<double>(p.x()), p.y())));
  }
  const double inc = (b.angle_max - b.angle_min) / b.beams;
  std::vector<float> ranges(static_cast<std::size_t>(b.beams), kNaN);
  for (int i = 0; i < b.beams; ++i) {
    const double lo = b.angle_min + i * inc;
    const bool last = i + 1 == b.beams;
    const double hi = last ? b.angle_max : b.angle_min + (i + 1) * inc;
    for (const auto& [a, r] : planar) {
      const bool inside = a >= lo && (a < hi || (last && a == hi));
      if (!inside || r < b.range_min || r >= b.range_max) continue;
      float& best = ranges[static_cast<std::size_t>(i)];
      if (std::isnan(best) || r < best) best = r;
    }
  }
  return ranges;
}

void expectSameRanges(const std::vector<float>& a, const std::vector<float>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE((std::isnan(a[i]) && std::isnan(b[i])) || a[i] == b[i])
        << "beam " << i << ": " << a[i] << " vs " << b[i];
  }
}

TEST(CloudProjection, ScanLayoutPutsBeamsAtBinCentres) {
  const LaserScan scan = binPoints({}, quarters());
  ASSERT_EQ(scan.ranges.size(), 4u);
  EXPECT_DOUBLE_EQ(scan.angle_increment, kPi / 2);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(scan.angle(i), -kPi + (static_cast<double>(i) + 0.5) * kPi / 2, 1e-12);
    EXPECT_TRUE(std::isnan(scan.ranges[i]));  // empty bins are NaN
  }
  EXPECT_EQ(scan.validCount(), 0u);
  EXPECT_EQ(scan.sensor_offset.x, 0.0);
}

TEST(CloudProjection, APointOnABinEdgeGoesToTheUpperBin) {
  ProjectionStats stats;
  // Bearing 0 is the edge between bins 1 and 2; bearing -pi/2 between bins 0 and 1.
  const LaserScan scan = binPoints({{2.0f, 0.0f, 0.0f}, {0.0f, -3.0f, 0.0f}}, quarters(), &stats);
  EXPECT_TRUE(std::isnan(scan.ranges[0]));
  EXPECT_EQ(scan.ranges[1], 3.0f);
  EXPECT_EQ(scan.ranges[2], 2.0f);
  EXPECT_TRUE(std::isnan(scan.ranges[3]));
  EXPECT_EQ(stats.binned, 2u);
  EXPECT_EQ(stats.filled_beams, 2u);
}

TEST(CloudProjection, BearingPiFallsInTheLastBin) {
  // atan2(+0, -1) = pi = angle_max: the closed end of the last bin.
  const LaserScan scan = binPoints({{-1.0f, 0.0f, 0.0f}}, quarters());
  EXPECT_EQ(scan.ranges[3], 1.0f);
  // atan2(-0, -1) = -pi = angle_min: the first bin.
  const LaserScan other = binPoints({{-1.0f, -0.0f, 0.0f}}, quarters());
  EXPECT_EQ(other.ranges[0], 1.0f);
}

TEST(CloudProjection, PointsBehindAFrontFieldOfViewAreDropped) {
  ScanBinning b;
  b.beams = 2;
  b.angle_min = -kPi / 2;
  b.angle_max = kPi / 2;
  b.range_min = 0.0;
  ProjectionStats stats;
  const LaserScan scan = binPoints({{0.0f, 1.0f, 0.0f},      // bearing pi/2 = angle_max: kept
                                    {0.0f, -2.0f, 0.0f},     // bearing -pi/2 = angle_min: kept
                                    {-1.0f, 0.001f, 0.0f},   // behind
                                    {-1.0f, -0.5f, 0.0f},    // behind
                                    {-0.001f, 1.0f, 0.0f}},  // just past angle_max
                                   b, &stats);
  EXPECT_EQ(scan.ranges[0], 2.0f);
  EXPECT_EQ(scan.ranges[1], 1.0f);
  EXPECT_EQ(stats.outside_fov, 3u);
  EXPECT_EQ(stats.binned, 2u);
}

TEST(CloudProjection, TheNearestReturnOfABinIsKept) {
  Cloud3D points = {{3.0f, 0.1f, 0.0f}, {1.0f, 0.2f, 5.0f}, {2.0f, 0.3f, -1.0f}};
  for (int k = 0; k < 3; ++k) {
    std::rotate(points.begin(), points.begin() + 1, points.end());
    const LaserScan scan = binPoints(points, quarters());
    EXPECT_EQ(scan.ranges[2], static_cast<float>(std::hypot(1.0, 0.2f)));
  }
}

TEST(CloudProjection, NonFinitePointsAreSkipped) {
  ProjectionStats stats;
  const LaserScan scan =
      binPoints({{kNaN, 0.0f, 0.0f}, {kInf, 1.0f, 0.0f}, {1.0f, -kInf, 0.0f}, {1.0f, 1.0f, kNaN}},
                quarters(), &stats);
  EXPECT_EQ(stats.non_finite, 4u);
  EXPECT_EQ(scan.validCount(), 0u);
}

TEST(CloudProjection, RangeLimitsAreHalfOpen) {
  ScanBinning b = quarters();
  b.range_min = 0.5;
  b.range_max = 5.0;
  ProjectionStats stats;
  const LaserScan scan = binPoints({{0.5f, 0.0f, 0.0f},     // = range_min: kept
                                    {-0.499f, 0.0f, 0.0f},  // below range_min
                                    {0.0f, 5.0f, 0.0f},     // = range_max: dropped
                                    {0.0f, 4.999f, 0.0f},   // kept
                                    {0.0f, -0.0f, 0.0f},    // zero range
                                    {3.0f, -4.0f, 0.0f}},   // = 5: dropped
                                   b, &stats);
  EXPECT_EQ(scan.ranges[2], 0.5f);
  EXPECT_TRUE(std::isnan(scan.ranges[1]));
  EXPECT_EQ(scan.ranges[3], 4.999f);
  EXPECT_EQ(stats.outside_range, 4u);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!std::isnan(scan.ranges[i])) {
      EXPECT_TRUE(scan.isValid(i));
    }
  }
}

TEST(CloudProjection, RandomCloudsMatchTheBinByBinDefinition) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coordinate(-12.0f, 12.0f);
  for (int trial = 0; trial < 8; ++trial) {
    Cloud3D points(3000);
    for (auto& p : points) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    points[7] = {kNaN, 1.0f, 1.0f};
    ScanBinning b;
    b.beams = 37 + 100 * trial;
    b.angle_min = trial % 2 == 0 ? -kPi : -2.0;
    b.angle_max = trial % 3 == 0 ? kPi : 1.3;
    b.range_min = 0.3;
    b.range_max = 9.0;
    expectSameRanges(binPoints(points, b).ranges, bruteForceBins(points, b));
  }
}

CloudProjectionParams bandOnly(double z_min, double z_max) {
  CloudProjectionParams p;
  p.z_min = z_min;
  p.z_max = z_max;
  p.binning = quarters();
  return p;
}

TEST(CloudProjection, TheHeightBandIsInclusive) {
  ProjectionStats stats;
  const float above = std::nextafter(1.5f, 2.0f);
  const float below = std::nextafter(0.25f, 0.0f);
  const LaserScan scan = projectCloud({{1.0f, 0.5f, 1.5f},      // bin 2, on z_max
                                       {-1.0f, 0.5f, 0.25f},    // bin 3, on z_min
                                       {0.5f, -1.0f, above},    // bin 1, above
                                       {-0.5f, -1.0f, below}},  // bin 0, below
                                      bandOnly(0.25, 1.5), &stats);
  EXPECT_TRUE(std::isnan(scan.ranges[0]));
  EXPECT_TRUE(std::isnan(scan.ranges[1]));
  EXPECT_FALSE(std::isnan(scan.ranges[2]));
  EXPECT_FALSE(std::isnan(scan.ranges[3]));
  EXPECT_EQ(stats.input, 4u);
  EXPECT_EQ(stats.outside_band, 2u);
  EXPECT_EQ(stats.binning_input, 2u);
}

TEST(CloudProjection, TheMountTransformComesFirst) {
  // Yawed +90 degrees and 0.5 m forward: sensor +x is robot +y, seen from (0.5, 0).
  CloudProjectionParams p = bandOnly(-1.0, 1.0);
  p.mount.x = 0.5;
  p.mount.yaw = kPi / 2;
  p.binning.beams = 360;
  Cloud3D robot_points;
  const LaserScan scan = projectCloud({{2.0f, 0.0f, 0.0f}}, p, nullptr, &robot_points);
  ASSERT_EQ(robot_points.size(), 1u);
  EXPECT_NEAR(robot_points[0].x(), 0.5, 1e-6);
  EXPECT_NEAR(robot_points[0].y(), 2.0, 1e-6);
  const double expected_range = std::hypot(0.5, 2.0);
  const double expected_bearing = std::atan2(2.0, 0.5);
  ASSERT_EQ(scan.validCount(), 1u);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.isValid(i)) continue;
    EXPECT_NEAR(scan.ranges[i], expected_range, 1e-6);
    EXPECT_NEAR(scan.angle(i), expected_bearing, scan.angle_increment / 2);
  }
  // Upside down (roll pi): a point 0.8 m above the sensor is 0.8 m below it.
  CloudProjectionParams flipped = bandOnly(0.5, 1.0);
  EXPECT_EQ(projectCloud({{2.0f, 0.0f, 0.8f}}, flipped).validCount(), 1u);
  flipped.mount.roll = kPi;
  EXPECT_EQ(projectCloud({{2.0f, 0.0f, 0.8f}}, flipped).validCount(), 0u);
  // Pitched down 30 degrees at 1 m height: a point 2 m ahead along the sensor's x axis lies
  // at x = 2 cos 30, z = 1 - 2 sin 30 = 0 in the robot frame.
  CloudProjectionParams pitched = bandOnly(-0.01, 0.01);
  pitched.mount.z = 1.0;
  pitched.mount.pitch = kPi / 6;
  const LaserScan ahead = projectCloud({{2.0f, 0.0f, 0.0f}}, pitched);
  EXPECT_NEAR(ahead.ranges[2], 2.0 * std::cos(kPi / 6), 1e-6);
}

TEST(CloudProjection, VoxelAndGroundStagesRunInsideTheBand) {
  // A floor at z = 0 (1 cm grid, 2 m x 2 m) and a wall at x = 3 from z = 0.1 up.
  Cloud3D cloud;
  for (int i = -100; i < 100; ++i) {
    for (int j = -100; j < 100; ++j)
      cloud.push_back(Eigen::Vector3d(0.01 * i + 0.005, 0.01 * j, 0.0).cast<float>());
  }
  for (int j = -50; j < 50; ++j) {
    for (int k = 2; k < 22; ++k)
      cloud.push_back(Eigen::Vector3d(3.0, 0.02 * j, 0.05 * k).cast<float>());
  }
  CloudProjectionParams p = bandOnly(-0.1, 1.0);
  p.binning.beams = 8;
  const LaserScan with_floor = projectCloud(cloud, p);
  EXPECT_LT(with_floor.ranges[4], 0.1f);  // the floor is the nearest return ahead
  p.ground.enabled = true;
  ProjectionStats stats;
  const LaserScan without_floor = projectCloud(cloud, p, &stats);
  EXPECT_EQ(stats.ground, 40000u);
  EXPECT_NEAR(without_floor.ranges[4], 3.0, 1e-5);
  p.voxel_size = 0.1;
  const LaserScan voxelized = projectCloud(cloud, p, &stats);
  EXPECT_GT(stats.binning_input, 100u);  // 2000 wall points in 10 cm cubes
  EXPECT_LT(stats.binning_input, 300u);
  EXPECT_NEAR(voxelized.ranges[4], 3.0, 1e-3);  // centroids of a flat wall stay on it
}

TEST(CloudProjection, InvalidParametersAreConfigErrors) {
  auto bad = [](auto change) {
    CloudProjectionParams p;
    change(p);
    EXPECT_THROW(projectCloud({{1.0f, 0.0f, 0.5f}}, p), ConfigError);
  };
  bad([](CloudProjectionParams& p) { p.binning.beams = 0; });
  bad([](CloudProjectionParams& p) { p.binning.angle_min = 1.0, p.binning.angle_max = 1.0; });
  bad([](CloudProjectionParams& p) { p.binning.angle_max = 4.0; });
  bad([](CloudProjectionParams& p) { p.binning.angle_min = -3.5; });
  bad([](CloudProjectionParams& p) { p.binning.range_max = p.binning.range_min; });
  bad([](CloudProjectionParams& p) { p.binning.range_min = -1.0; });
  bad([](CloudProjectionParams& p) { p.z_min = 2.0, p.z_max = 1.0; });
  bad([](CloudProjectionParams& p) { p.z_max = std::nan(""); });
  bad([](CloudProjectionParams& p) { p.voxel_size = -0.1; });
  bad([](CloudProjectionParams& p) { p.mount.yaw = INFINITY; });
  bad([](CloudProjectionParams& p) { p.ground.enabled = true, p.ground.max_iterations = 0; });
}

}  // namespace
}  // namespace bioloc
