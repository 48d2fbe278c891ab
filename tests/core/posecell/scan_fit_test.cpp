// ScanFit: the share of endpoints near the map, read off a Gaussian likelihood field.
#include "bioloc/core/scan_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "bioloc/core/error.hpp"
#include "core/posecell/synthetic_world.hpp"

namespace bioloc {
namespace {

using posecell::synthetic::makeLRoom;
using posecell::synthetic::simulateScan;

constexpr double kSigma = 0.1;  // makeLRoom's field

TEST(ScanFit, AScanFitsWhereItWasTakenAndNotElsewhere) {
  const auto world = makeLRoom(kSigma);
  ScanFit fit(shareGrid(world.field), kSigma, 1.0, 0.1, 90);
  std::mt19937 rng(3);
  const Pose2D truth{1.5, 1.0, 0.3};
  const LaserScan scan = simulateScan(world, truth, 180, 0.01, rng);
  EXPECT_GT(fit(truth, scan), 0.95);
  EXPECT_LT(fit({truth.x + 1.0, truth.y + 0.7, truth.theta}, scan), 0.5);
  EXPECT_LT(fit({truth.x, truth.y, truth.theta + 0.6}, scan), 0.5);
}

// One occupied cell: the field is exp(-d²/2σ²) around it. An endpoint counts exactly when
// its cell lies within the inlier distance of that cell.
TEST(ScanFit, CountsEndpointsWithinTheInlierDistance) {
  GridGeometry g;
  g.resolution = 0.05;
  g.width = 200;
  g.height = 200;
  LikelihoodGrid field;
  field.values = Grid2D<float>(g, 0.0f);
  const int wall = 100;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double d = std::hypot(ix - wall, iy - wall) * g.resolution;
      field.values.at(ix, iy) = static_cast<float>(std::exp(-d * d / (2.0 * kSigma * kSigma)));
    }
  }
  ScanFit fit(shareGrid(field), kSigma, 1.0, 0.1, 0);
  LaserScan scan;
  scan.range_min = 0.0;
  scan.range_max = 100.0;
  scan.angle_min = 0.0;
  scan.angle_increment = 0.0;  // every beam straight ahead
  // From 1 m left of the wall cell's centre: ranges landing 0, 1, 2 (= 0.1 m) and 3 cells short.
  const Pose2D pose{g.cellCenterX(wall) - 1.0, g.cellCenterY(wall), 0.0};
  scan.ranges = {1.0f, 0.95f, 0.9f, 0.85f};
  EXPECT_DOUBLE_EQ(fit(pose, scan), 0.75);
}

TEST(ScanFit, NoValidBeamOrAnAbsurdRangeDoesNotFit) {
  const auto world = makeLRoom(kSigma);
  ScanFit fit(shareGrid(world.field), kSigma, 1.0, 0.1, 90);
  LaserScan scan;
  scan.range_min = 0.05;
  scan.range_max = 1e38;
  scan.angle_increment = 0.1;
  scan.ranges = {std::numeric_limits<float>::quiet_NaN(), 0.0f};
  EXPECT_EQ(fit({1.0, 1.0, 0.0}, scan), 0.0);
  scan.ranges = {1e30f, 1e30f};
  EXPECT_EQ(fit({1.0, 1.0, 0.0}, scan), 0.0);
}

TEST(ScanFit, RefusesAnInlierDistanceTheFieldCannotResolve) {
  const auto world = makeLRoom(kSigma);
  EXPECT_THROW(ScanFit(shareGrid(world.field), kSigma, 1.0, 1.0, 90), ConfigError);
  EXPECT_THROW(ScanFit(shareGrid(world.field), kSigma, 1.0, 0.0, 90), ConfigError);
  EXPECT_THROW(ScanFit(shareGrid(world.field), 0.0, 1.0, 0.1, 90), ConfigError);
}

}  // namespace
}  // namespace bioloc
