// project-scan --z-reference ground: a band above the local ground of the cloud itself.
#include "bioloc/frontend/cloud_local_ground.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_projection.hpp"

namespace bioloc {
namespace {

const double kRamp = std::tan(15.0 * std::numbers::pi / 180.0);

// The ground a robot at the origin sees: flat out to x = 2 m, then a 15 degree ramp up.
double terrain(double x, double) { return x > 2.0 ? (x - 2.0) * kRamp : 0.0; }

// Ground points every 5 cm over [-8, 12] x [-8, 8], a wall across y in [-1, 1] at x = 9 m
// (on the ramp, 0 .. 1.2 m above it) and a post at (-4, -4), 0 .. 2 m above the ground.
Cloud3D rampCloud() {
  Cloud3D cloud;
  for (double x = -8.0; x < 12.0; x += 0.05) {
    for (double y = -8.0; y < 8.0; y += 0.05) {
      cloud.emplace_back(static_cast<float>(x), static_cast<float>(y),
                         static_cast<float>(terrain(x, y)));
    }
  }
  for (double y = -1.0; y <= 1.0; y += 0.05) {
    for (double h = 0.0; h <= 1.2; h += 0.05) {
      cloud.emplace_back(9.0f, static_cast<float>(y), static_cast<float>(terrain(9.0, y) + h));
    }
  }
  for (double h = 0.0; h <= 2.0; h += 0.05) {
    cloud.emplace_back(-4.0f, -4.0f, static_cast<float>(h));
  }
  return cloud;
}

CloudProjectionParams band(ZReference reference) {
  CloudProjectionParams p;
  p.z_min = 0.3;
  p.z_max = 1.5;
  p.z_reference = reference;
  p.binning.range_max = 20.0;
  return p;
}

TEST(CloudLocalGround, TheGroundOfARampIsTheRamp) {
  const GroundSurface g = estimateLocalGround(rampCloud());
  for (const double x : {-6.0, 0.0, 3.0, 6.0, 11.0}) {
    const double h = heightAboveGround(g, Eigen::Vector3f(static_cast<float>(x), 3.0f, 0.0f));
    EXPECT_NEAR(-h, terrain(x, 3.0), 0.1) << x;
  }
  // Under the wall and the post the ground is the ramp's, not their tops.
  EXPECT_NEAR(-heightAboveGround(g, {9.0f, 0.0f, 0.0f}), terrain(9.0, 0.0), 0.15);
  EXPECT_NEAR(heightAboveGround(g, {-4.0f, -4.0f, 0.0f}), 0.0, 0.1);
  // Off the grid: no ground.
  EXPECT_TRUE(std::isnan(heightAboveGround(g, {100.0f, 0.0f, 0.0f})));
}

TEST(CloudLocalGround, GroundBandKeepsTheObstaclesAndNoGround) {
  ProjectionStats s;
  const LaserScan scan = projectCloud(rampCloud(), band(ZReference::Ground), &s);
  int wall = 0, other = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (std::isnan(r)) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    // The wall's ends at y = +-1 lie in the bins whose centres are within a bin of them.
    const bool toward_wall = std::atan2(1.0, 9.0) + scan.angle_increment >= std::abs(a);
    const bool toward_post = std::abs(a + 3 * std::numbers::pi / 4) < 0.02;
    if (toward_wall && std::abs(r * std::cos(a) - 9.0) < 0.1) {
      ++wall;
    } else if (toward_post && std::abs(r - std::hypot(4.0, 4.0)) < 0.1) {
      ++other;  // the post
    } else {
      ADD_FAILURE() << "a beam at " << a << " rad, " << r << " m: the ground got into the band";
    }
  }
  EXPECT_GE(wall, 12);  // 2 m of wall at 9 m: 12.7 degrees of 1 degree beams
  EXPECT_EQ(other, 1);
  // The fixed band cuts the ramp between 1.1 m and 5.6 m ahead: ground in every beam ahead.
  const LaserScan fixed = projectCloud(rampCloud(), band(ZReference::Absolute));
  const float ahead = fixed.ranges[fixed.ranges.size() / 2];
  EXPECT_NEAR(ahead, 2.0 + 0.3 / kRamp, 0.1);
}

TEST(CloudLocalGround, BadParametersAreConfigErrors) {
  LocalGroundParams p;
  p.cell_size = 0.0;
  EXPECT_THROW(estimateLocalGround(rampCloud(), p), ConfigError);
  CloudProjectionParams q = band(ZReference::Ground);
  q.local_ground.surface.max_slope_deg = 90.0;
  EXPECT_THROW(projectCloud({}, q), ConfigError);
  EXPECT_EQ(estimateLocalGround({}).height.cells.size(), 0u);
}

}  // namespace
}  // namespace bioloc
