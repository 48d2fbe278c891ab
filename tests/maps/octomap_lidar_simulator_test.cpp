#include "bioloc/maps/octomap_lidar_simulator.hpp"

#include <tbb/global_control.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bioloc/core/error.hpp"
#include "maps/octomap_test_trees.hpp"

namespace bioloc {
namespace {

constexpr double kPi = std::numbers::pi;

// A wall one voxel thick whose near face is the plane x = 2 (voxels x in [2.0, 2.1)),
// spanning y in [-3, 3) and z in [-1, 2).
octomap::OcTree wallTree() {
  octomap::OcTree tree(0.1);
  for (int y = -30; y < 30; ++y) {
    for (int z = -10; z < 20; ++z) test::setBlock(tree, 20, y, z, 1, true);
  }
  return tree;
}

SpinningLidarModel coarseModel() {
  SpinningLidarModel m;
  m.rings = 5;
  m.azimuth_step = kPi / 36;  // 5 degrees
  return m;
}

TEST(OctomapLidarSimulator, BeamsStopOnTheWallFace) {
  const octomap::OcTree tree = wallTree();
  const SpinningLidarModel m = coarseModel();
  const Eigen::Isometry3d pose = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.03));
  const std::vector<Eigen::Vector3f> points = simulateSpinningLidar(tree, pose, m);
  // Firings with |azimuth| <= 50 degrees reach the wall inside its extent; beyond 60 degrees
  // they pass its end, and nothing else is in the tree.
  int expected_min = 0, expected_max = 0;
  for (int k = 0; k < 72; ++k) {
    const double a = std::remainder(k * m.azimuth_step, 2 * kPi);
    expected_min += std::abs(a) <= 50 * kPi / 180 + 1e-9 ? m.rings : 0;
    expected_max += std::abs(a) < 60 * kPi / 180 ? m.rings : 0;
  }
  EXPECT_GE(static_cast<int>(points.size()), expected_min);
  EXPECT_LE(static_cast<int>(points.size()), expected_max);
  for (const Eigen::Vector3f& p : points) {
    EXPECT_NEAR(p.x(), 2.0, 2e-3);  // on the face, in the sensor frame (origin at x = 0)
    EXPECT_LT(std::abs(p.y()), 3.0f);
    // Each point lies on one of the rings' cones.
    const double elevation = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    const double ring = (elevation - m.elevation_min) / ((m.elevation_max - m.elevation_min) / 4);
    EXPECT_NEAR(ring, std::round(ring), 1e-3);
  }
}

TEST(OctomapLidarSimulator, PointsAreInTheSensorFrame) {
  const octomap::OcTree tree = wallTree();
  SpinningLidarModel m = coarseModel();
  m.rings = 1;
  m.elevation_min = m.elevation_max = 0.0;
  // Sensor at (0.5, 0.2, 0.03), turned +90 degrees: the wall (x = 2 in the world) lies at
  // sensor y = -1.5.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(0.5, 0.2, 0.03));
  pose.rotate(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  const std::vector<Eigen::Vector3f> points = simulateSpinningLidar(tree, pose, m);
  ASSERT_FALSE(points.empty());
  for (const Eigen::Vector3f& p : points) {
    EXPECT_NEAR(p.y(), -1.5, 2e-3);
    EXPECT_NEAR(p.z(), 0.0, 1e-5);
  }
  // The straight-ahead-of-the-wall firing (sensor azimuth -90 degrees) is 1.5 m long.
  const bool has_perpendicular = std::any_of(points.begin(), points.end(), [](const auto& p) {
    return std::abs(p.x()) < 1e-4 && std::abs(p.norm() - 1.5) < 2e-3;
  });
  EXPECT_TRUE(has_perpendicular);
}

TEST(OctomapLidarSimulator, RangeLimitsDropReturns) {
  const octomap::OcTree tree = wallTree();
  SpinningLidarModel m = coarseModel();
  m.range_max = 1.9;
  EXPECT_TRUE(simulateSpinningLidar(tree, Eigen::Isometry3d::Identity(), m).empty());
  m.range_max = 30.0;
  m.range_min = 2.5;  // only slanted beams (range 2 / cos > 2.5) remain
  for (const Eigen::Vector3f& p : simulateSpinningLidar(tree, Eigen::Isometry3d::Identity(), m)) {
    EXPECT_GE(p.norm(), 2.5f);
  }
}

TEST(OctomapLidarSimulator, NoiseIsGaussianAndReproducible) {
  const octomap::OcTree tree = wallTree();
  SpinningLidarModel m = coarseModel();
  m.rings = 16;
  m.azimuth_step = kPi / 720;
  m.range_noise = 0.01;
  const Eigen::Isometry3d pose = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.03));
  const std::vector<Eigen::Vector3f> a = simulateSpinningLidar(tree, pose, m, 42);
  std::vector<Eigen::Vector3f> single_thread;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    single_thread = simulateSpinningLidar(tree, pose, m, 42);
  }
  EXPECT_EQ(a, single_thread);
  EXPECT_NE(a, simulateSpinningLidar(tree, pose, m, 43));
  // Along each beam the error is range - 2 / (unit direction's x).
  double sum = 0.0, sum_sq = 0.0;
  for (const Eigen::Vector3f& p : a) {
    const Eigen::Vector3d d = p.cast<double>().normalized();
    const double error = p.cast<double>().norm() - 2.0 / d.x();
    sum += error;
    sum_sq += error * error;
  }
  const double n = static_cast<double>(a.size());
  ASSERT_GT(n, 5000);
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.01, 0.0005);
}

TEST(OctomapLidarSimulator, InvalidModelsAreConfigErrors) {
  const octomap::OcTree tree = wallTree();
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  auto bad = [&](auto change) {
    SpinningLidarModel m = coarseModel();
    change(m);
    EXPECT_THROW(simulateSpinningLidar(tree, pose, m), ConfigError);
  };
  bad([](SpinningLidarModel& m) { m.rings = 0; });
  bad([](SpinningLidarModel& m) { m.azimuth_step = 0.0; });
  bad([](SpinningLidarModel& m) { m.elevation_min = 0.5, m.elevation_max = 0.1; });
  bad([](SpinningLidarModel& m) { m.range_max = m.range_min; });
  bad([](SpinningLidarModel& m) { m.range_noise = -1.0; });
}

}  // namespace
}  // namespace bioloc
