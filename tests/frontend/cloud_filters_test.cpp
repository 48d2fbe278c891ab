#include "bioloc/frontend/cloud_filters.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <tuple>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

using VoxelKey = std::tuple<int, int, int>;

// Points kept well inside their 0.1 m cube (offsets 0.01 .. 0.09), so that no rounding can
// move one across a face, with the centroid of each cube computed in double.
Cloud3D cubeInteriorCloud(std::map<VoxelKey, Eigen::Vector3d>* centroids) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cube(-20, 20);
  std::uniform_real_distribution<double> offset(0.01, 0.09);
  std::map<VoxelKey, std::pair<Eigen::Vector3d, int>> sums;
  Cloud3D cloud;
  for (int i = 0; i < 4000; ++i) {
    const VoxelKey key{cube(rng), cube(rng) / 4, cube(rng) / 8};
    const Eigen::Vector3d p(0.1 * std::get<0>(key) + offset(rng),
                            0.1 * std::get<1>(key) + offset(rng),
                            0.1 * std::get<2>(key) + offset(rng));
    cloud.push_back(p.cast<float>());
    auto& [sum, n] = sums.try_emplace(key, Eigen::Vector3d::Zero(), 0).first->second;
    sum += cloud.back().cast<double>();
    ++n;
  }
  for (const auto& [key, s] : sums) (*centroids)[key] = s.first / s.second;
  return cloud;
}

TEST(CloudFilters, VoxelGridGivesOneCentroidPerOccupiedCube) {
  std::map<VoxelKey, Eigen::Vector3d> expected;
  const Cloud3D cloud = cubeInteriorCloud(&expected);
  const Cloud3D filtered = voxelDownsample(cloud, 0.1);
  ASSERT_EQ(filtered.size(), expected.size());
  for (const Eigen::Vector3f& p : filtered) {
    const VoxelKey key{static_cast<int>(std::floor(p.x() / 0.1)),
                       static_cast<int>(std::floor(p.y() / 0.1)),
                       static_cast<int>(std::floor(p.z() / 0.1))};
    ASSERT_EQ(expected.count(key), 1u);
    EXPECT_LT((p.cast<double>() - expected[key]).norm(), 1e-5);
  }
  EXPECT_TRUE(voxelDownsample({}, 0.1).empty());
  EXPECT_THROW(voxelDownsample(cloud, 0.0), ConfigError);
  EXPECT_THROW(voxelDownsample(cloud, -1.0), ConfigError);
  EXPECT_THROW(voxelDownsample(cloud, NAN), ConfigError);
}

TEST(CloudFilters, VoxelGridSkipsNonFinitePointsAndOrdersCubesByIndex) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Cloud3D cloud = {{0.05f, 0.05f, 0.15f},
                         {nan, 0.0f, 0.0f},
                         {0.15f, 0.05f, 0.05f},
                         {0.17f, 0.07f, 0.05f},
                         {0.0f, INFINITY, 0.0f}};
  const Cloud3D filtered = voxelDownsample(cloud, 0.1);
  ASSERT_EQ(filtered.size(), 2u);
  // x varies fastest, z slowest: the cube at (1, 0, 0) comes before the one at (0, 0, 1).
  EXPECT_NEAR(filtered[0].x(), 0.16f, 1e-6);
  EXPECT_NEAR(filtered[0].y(), 0.06f, 1e-6);
  EXPECT_NEAR(filtered[1].z(), 0.15f, 1e-6);
  EXPECT_TRUE(voxelDownsample({{nan, nan, nan}}, 0.1).empty());
  EXPECT_THROW(voxelDownsample({{-1e30f, -1e30f, -1e30f}, {1e30f, 1e30f, 1e30f}}, 1e-3),
               ConfigError);
}

// A noisy floor at z = 0.02 and a wall at x = 2 rising from z = 0.2.
Cloud3D floorAndWall(double floor_slope) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.005);
  Cloud3D cloud;
  for (int i = -40; i < 40; ++i) {
    for (int j = -40; j < 40; ++j) {
      const double x = 0.05 * i, y = 0.05 * j;
      cloud.push_back(Eigen::Vector3d(x, y, 0.02 + floor_slope * x + noise(rng)).cast<float>());
    }
  }
  for (int j = -40; j < 40; ++j) {
    for (int k = 0; k < 20; ++k)
      cloud.push_back(Eigen::Vector3d(2.0, 0.05 * j, 0.2 + 0.05 * k).cast<float>());
  }
  return cloud;
}

TEST(CloudFilters, GroundRemovalTakesTheFloorAndLeavesTheWall) {
  const Cloud3D cloud = floorAndWall(0.0);
  GroundRemovalParams params;
  params.enabled = true;
  std::size_t removed = 0;
  const Cloud3D kept = removeGround(cloud, params, &removed);
  EXPECT_EQ(removed, 6400u);  // every floor point lies within 5 cm (10 sigma) of the fit
  EXPECT_EQ(kept.size(), 1600u);
  for (const Eigen::Vector3f& p : kept) EXPECT_EQ(p.x(), 2.0f);
  EXPECT_EQ(removeGround(cloud, params), kept);  // deterministic
}

TEST(CloudFilters, ASteepOrSmallPlaneIsNotGround) {
  GroundRemovalParams params;
  params.enabled = true;
  params.max_height = 10.0;
  std::size_t removed = 1;
  // A 30 degree ramp is steeper than max_tilt; only its near-flat strips could fit.
  removeGround(floorAndWall(std::tan(0.52)), params, &removed);
  EXPECT_LT(removed, 1000u);
  // Too few candidates under max_height.
  params.max_height = -1.0;
  removeGround(floorAndWall(0.0), params, &removed);
  EXPECT_EQ(removed, 0u);
  params.max_height = 0.3;
  params.min_inliers = 7000;
  removeGround(floorAndWall(0.0), params, &removed);
  EXPECT_EQ(removed, 0u);
}

}  // namespace
}  // namespace bioloc
