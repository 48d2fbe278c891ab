#include "bioloc/core/posecell/scan_refiner.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/posecell/synthetic_world.hpp"

namespace bioloc::posecell {
namespace {

const synthetic::SyntheticWorld& world() {
  static const synthetic::SyntheticWorld w = synthetic::makeLRoom(0.15);
  return w;
}

TEST(ScanRefiner, GradientMatchesFiniteDifferences) {
  const ScanRefiner refiner(world().field);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(0.5, 7.5), y(0.5, 4.5);
  for (int i = 0; i < 50; ++i) {
    // Stay off the cell-centre lines, where the bilinear gradient jumps.
    const double px = x(rng) + 0.0123;
    const double py = y(rng) + 0.0071;
    double gx = 0.0, gy = 0.0, dummy = 0.0;
    refiner.sample(px, py, gx, gy);
    const double h = 1e-6;
    const double fx =
        (refiner.sample(px + h, py, dummy, dummy) - refiner.sample(px - h, py, dummy, dummy)) /
        (2 * h);
    const double fy =
        (refiner.sample(px, py + h, dummy, dummy) - refiner.sample(px, py - h, dummy, dummy)) /
        (2 * h);
    EXPECT_NEAR(gx, fx, 1e-4 * (1.0 + std::abs(fx)));
    EXPECT_NEAR(gy, fy, 1e-4 * (1.0 + std::abs(fy)));
  }
}

TEST(ScanRefiner, ConvergesFromASubCellOffsetToTheTruePose) {
  ScanRefiner refiner(world().field);
  std::mt19937 rng(2);
  const Pose2D truth{3.03, 2.41, 0.52};
  const LaserScan scan = synthetic::simulateScan(world(), truth, 180, 0.0, rng);
  const Pose2D start{truth.x + 0.06, truth.y - 0.05, truth.theta + 0.04};
  const RefinementResult r = refiner.refine(start, scan, 0, 10, 0.3, 0.15);
  ASSERT_TRUE(r.accepted);
  EXPECT_GT(r.final_score, r.start_score);
  EXPECT_LT(std::hypot(r.pose.x - truth.x, r.pose.y - truth.y), 0.015);
  EXPECT_LT(std::abs(normalizeAngle(r.pose.theta - truth.theta)), 0.01);
}

TEST(ScanRefiner, GateRejectsAFarRefinement) {
  ScanRefiner refiner(world().field);
  std::mt19937 rng(3);
  const Pose2D truth{3.03, 2.41, 0.52};
  const LaserScan scan = synthetic::simulateScan(world(), truth, 180, 0.0, rng);
  const Pose2D start{truth.x + 0.06, truth.y - 0.05, truth.theta + 0.04};
  // The refinement would move ~8 cm: a 2 cm gate refuses it and keeps the start.
  const RefinementResult r = refiner.refine(start, scan, 0, 10, 0.02, 0.15);
  EXPECT_FALSE(r.accepted);
  EXPECT_DOUBLE_EQ(r.pose.x, start.x);
  EXPECT_DOUBLE_EQ(r.pose.y, start.y);
}

}  // namespace
}  // namespace bioloc::posecell
