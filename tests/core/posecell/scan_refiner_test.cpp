#include "bioloc/core/posecell/scan_refiner.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "bioloc/core/posecell/detail/beam_endpoints.hpp"
#include "bioloc/core/posecell/observation_model.hpp"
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

// The refinement as first written: a Gauss-Newton pass and then a separate scoring pass at
// every new pose. refine() scores a pose in the pass that linearizes it; the results must
// be the same bits.
RefinementResult refineTwoPasses(ScanRefiner& refiner, const Pose2D& start, const LaserScan& scan,
                                 int iterations, double gate_xy, double gate_theta) {
  // Prepares the endpoints (0 iterations: the start's score only).
  RefinementResult result = refiner.refine(start, scan, 0, 0, gate_xy, gate_theta);
  std::vector<std::size_t> beams;
  selectBeams(scan, 0, beams);
  BeamEndpoints endpoints;
  std::vector<double> ex, ey;
  endpoints.compute(scan, beams, ex, ey);
  Pose2D pose = start;
  Pose2D best = start;
  double best_score = result.start_score;
  for (int it = 0; it < iterations; ++it) {
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < ex.size(); ++k) {
      double fx = 0.0, fy = 0.0;
      const double f =
          refiner.sample(pose.x + c * ex[k] - s * ey[k], pose.y + s * ex[k] + c * ey[k], fx, fy);
      const Eigen::Vector3d j(-fx, -fy,
                              -(fx * (-s * ex[k] - c * ey[k]) + fy * (c * ex[k] - s * ey[k])));
      h += j * j.transpose();
      g += j * (1.0 - f);
    }
    h.diagonal() += 1e-6 * (h.diagonal().array() + 1e-9).matrix();
    const Eigen::Vector3d delta = -h.ldlt().solve(g);
    if (!delta.allFinite()) break;
    pose = {pose.x + delta.x(), pose.y + delta.y(), normalizeAngle(pose.theta + delta.z())};
    ++result.iterations;
    const double sc = refiner.score(pose);
    if (sc > best_score) {
      best_score = sc;
      best = pose;
    }
    if (delta.head<2>().norm() < 1e-5 && std::abs(delta.z()) < 1e-5) break;
  }
  const bool within = std::hypot(best.x - start.x, best.y - start.y) <= gate_xy &&
                      std::abs(normalizeAngle(best.theta - start.theta)) <= gate_theta;
  result.accepted = within && best_score > result.start_score;
  if (result.accepted) {
    result.pose = best;
    result.final_score = best_score;
  }
  return result;
}

TEST(ScanRefiner, OnePassPerPoseGivesTheBitsOfSeparateScoring) {
  ScanRefiner refiner(world().field);
  std::mt19937 rng(4);
  const Pose2D truth{3.03, 2.41, 0.52};
  const LaserScan scan = synthetic::simulateScan(world(), truth, 180, 0.01, rng);
  std::uniform_real_distribution<double> dxy(-0.08, 0.08), dt(-0.06, 0.06);
  int converged_early = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Pose2D start{truth.x + dxy(rng), truth.y + dxy(rng), truth.theta + dt(rng)};
    for (const int iterations : {1, 2, 5, 40}) {
      const RefinementResult expected =
          refineTwoPasses(refiner, start, scan, iterations, 0.3, 0.15);
      const RefinementResult r = refiner.refine(start, scan, 0, iterations, 0.3, 0.15);
      EXPECT_EQ(r.iterations, expected.iterations);
      EXPECT_EQ(r.accepted, expected.accepted);
      EXPECT_EQ(r.start_score, expected.start_score);
      EXPECT_EQ(r.final_score, expected.final_score);
      EXPECT_EQ(r.pose.x, expected.pose.x);
      EXPECT_EQ(r.pose.y, expected.pose.y);
      EXPECT_EQ(r.pose.theta, expected.pose.theta);
      converged_early += r.iterations < iterations ? 1 : 0;
    }
  }
  // Both ways out of the loop are exercised: the iteration limit and convergence.
  EXPECT_GT(converged_early, 0);
}

}  // namespace
}  // namespace bioloc::posecell
