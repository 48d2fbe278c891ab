// The covariance of a reported pose (poseCovariance, docs/CONFIDENCE.md): the scan fit's
// curvature makes it long along a corridor and tight in a corner, a scan without walls
// in reach says nothing, and a belief split between places covers them.
#include "bioloc/core/pose_covariance.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>
#include <vector>

#include "bioloc/core/fit_curvature.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc {
namespace {

constexpr double kResolution = 0.05;
constexpr double kTemperature = 0.1;

// A 12 m x 4 m map: walls along y = 1 and y = 3 from x = 1 to 11; with `corner`, also a
// wall across at x = 9.
LikelihoodGrid corridorField(bool corner) {
  OccupancyGrid map(GridGeometry{0.0, 0.0, kResolution, 240, 80}, Occupancy::Free);
  for (int ix = 20; ix < 220; ++ix) {
    map.set(ix, 20, Occupancy::Occupied);
    map.set(ix, 60, Occupancy::Occupied);
  }
  if (corner) {
    for (int iy = 20; iy <= 60; ++iy) map.set(180, iy, Occupancy::Occupied);
  }
  return buildLikelihoodField(map, {0.1, 2.0});
}

// Endpoints seen from `pose` (robot frame) of world points near the walls: every 0.2 m
// along both long walls between x = 3 and 7, and with `corner` up the cross wall; each
// off its wall by a few centimetres (alternating sides), as a noisy scan lands.
struct Endpoints {
  std::vector<double> x, y;
};
Endpoints endpointsNearWalls(const Pose2D& pose, bool corner) {
  std::vector<std::pair<double, double>> world;
  int k = 0;
  const auto offset = [&k] { return (k++ % 2 == 0 ? 1.0 : -1.0) * 0.02; };
  for (double x = 3.0; x <= 7.0; x += 0.2) {
    world.emplace_back(x, 1.025 + offset());
    world.emplace_back(x, 3.025 + offset());
  }
  if (corner) {
    for (double y = 1.2; y <= 2.8; y += 0.1) world.emplace_back(9.025 + offset(), y);
  }
  Endpoints e;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  for (const auto& [wx, wy] : world) {
    const double dx = wx - pose.x;
    const double dy = wy - pose.y;
    e.x.push_back(c * dx + s * dy);
    e.y.push_back(-s * dx + c * dy);
  }
  return e;
}

Eigen::Matrix3d covarianceAt(bool corner, const Pose2D& pose) {
  const LikelihoodGrid field = corridorField(corner);
  const Endpoints e = endpointsNearWalls(pose, corner);
  return poseCovariance(fitCurvature(field, pose, e.x, e.y), kTemperature, pose, {}, 0.0);
}

TEST(PoseCovariance, ACorridorIsUncertainAlongItsLength) {
  const Eigen::Matrix3d c = covarianceAt(false, {5.0, 2.0, 0.1});
  // Walls along x pin y and the heading down, not x.
  EXPECT_GT(c(0, 0), 1000.0 * c(1, 1));
  EXPECT_LT(std::sqrt(c(1, 1)), 0.05);
  EXPECT_LT(std::sqrt(c(2, 2)), 0.05);
  EXPECT_TRUE(c.allFinite());
}

TEST(PoseCovariance, ACornerPinsBothAxes) {
  const Pose2D pose{5.0, 2.0, 0.1};
  const Eigen::Matrix3d corridor = covarianceAt(false, pose);
  const Eigen::Matrix3d corner = covarianceAt(true, pose);
  EXPECT_LT(std::sqrt(corner(0, 0)), 0.05);
  EXPECT_LT(std::sqrt(corner(1, 1)), 0.05);
  EXPECT_LT(corner(0, 0), 1e-3 * corridor(0, 0));
  EXPECT_LT(corner(0, 0), 10.0 * corner(1, 1));
  // Symmetric and positive definite.
  EXPECT_EQ(corner, corner.transpose());
  EXPECT_GT(corner.determinant(), 0.0);
}

TEST(PoseCovariance, ScalesWithTheTemperatureAndTheResidual) {
  const Pose2D pose{5.0, 2.0, 0.0};
  const LikelihoodGrid field = corridorField(true);
  const Endpoints e = endpointsNearWalls(pose, true);
  const FitCurvature fit = fitCurvature(field, pose, e.x, e.y);
  EXPECT_GT(fit.mean_squared_residual, 0.0);
  EXPECT_LT(fit.mean_squared_residual, 0.1);  // every endpoint within 2 cm of a wall
  EXPECT_EQ(fit.endpoints, e.x.size());
  const Eigen::Matrix3d once = poseCovariance(fit, 0.1, pose, {}, 0.0);
  const Eigen::Matrix3d twice = poseCovariance(fit, 0.2, pose, {}, 0.0);
  EXPECT_NEAR(twice(0, 0), 2.0 * once(0, 0), 1e-12 * once(0, 0));
  FitCurvature worse = fit;
  worse.mean_squared_residual *= 4.0;
  EXPECT_NEAR(poseCovariance(worse, 0.1, pose, {}, 0.0)(1, 1), 4.0 * once(1, 1),
              1e-12 * once(1, 1));
}

TEST(PoseCovariance, AScanWithNoWallInReachSaysNothing) {
  const LikelihoodGrid field = corridorField(true);
  const FitCurvature none = fitCurvature(field, {5.0, 2.0, 0.0}, {}, {});
  EXPECT_EQ(none.endpoints, 0u);
  EXPECT_EQ(none.mean_squared_residual, 1.0);
  EXPECT_EQ(none.information, Eigen::Matrix3d::Zero());
  // Endpoints 1.5 m from any wall, beyond the field's reach of the gradient.
  const std::vector<double> far_x{0.0, 0.5, -0.5};
  const std::vector<double> far_y{0.0, 0.0, 0.0};
  const FitCurvature flat = fitCurvature(field, {5.0, 2.0, 0.0}, far_x, far_y);
  for (const FitCurvature& f : {none, flat}) {
    const Eigen::Matrix3d c = poseCovariance(f, kTemperature, {5.0, 2.0, 0.0}, {}, 0.0);
    EXPECT_TRUE(c.allFinite());
    EXPECT_GT(c(0, 0), 1e3);  // metres of standard deviation: unknown
    EXPECT_GT(c(2, 2), 1e3);
  }
}

TEST(PoseCovariance, ABeliefSplitBetweenTwoPlacesCoversBoth) {
  const Pose2D pose{5.0, 2.0, 0.0};
  const LikelihoodGrid field = corridorField(true);
  const Endpoints e = endpointsNearWalls(pose, true);
  const FitCurvature fit = fitCurvature(field, pose, e.x, e.y);
  HypothesisList split;
  split.push_back({{5.0, 2.0, 0.0}, Eigen::Matrix3d::Identity(), 0.5});
  split.push_back({{7.0, 2.0, 0.0}, Eigen::Matrix3d::Identity(), 0.5});
  const Eigen::Matrix3d sharp = poseCovariance(fit, kTemperature, pose, {}, 0.0);
  const Eigen::Matrix3d c = poseCovariance(fit, kTemperature, pose, split, 0.0);
  // The other place, 2 m off with half the weight: 0.5 * 2² = 2 m² more along x.
  EXPECT_NEAR(c(0, 0) - sharp(0, 0), 2.0, 1e-9);
  EXPECT_NEAR(c(1, 1), sharp(1, 1), 1e-12);
  // One hypothesis at the pose adds nothing.
  HypothesisList one;
  one.push_back({pose, Eigen::Matrix3d::Identity(), 0.9});
  EXPECT_EQ(poseCovariance(fit, kTemperature, pose, one, 0.0), sharp);
}

// The map's cells place each wall only to within a cell: res² / 12 on each position
// axis, whatever the fit says, and nothing on the heading.
TEST(PoseCovariance, AddsTheMapsQuantizationToThePosition) {
  const Pose2D pose{5.0, 2.0, 0.0};
  const LikelihoodGrid field = corridorField(true);
  const Endpoints e = endpointsNearWalls(pose, true);
  const FitCurvature fit = fitCurvature(field, pose, e.x, e.y);
  const Eigen::Matrix3d without = poseCovariance(fit, kTemperature, pose, {}, 0.0);
  const Eigen::Matrix3d with = poseCovariance(fit, kTemperature, pose, {}, 0.1);
  const Eigen::Matrix3d added = with - without;
  EXPECT_NEAR(added(0, 0), 0.01 / 12.0, 1e-15);
  EXPECT_NEAR(added(1, 1), 0.01 / 12.0, 1e-15);
  EXPECT_EQ(added(2, 2), 0.0);
  EXPECT_EQ(added(0, 1), 0.0);
}

}  // namespace
}  // namespace bioloc
