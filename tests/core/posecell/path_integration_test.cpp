#include "bioloc/core/posecell/path_integrator.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "bioloc/core/posecell/activity_init.hpp"
#include "bioloc/core/posecell/packet_estimator.hpp"
#include "core/posecell/dense_reference.hpp"

namespace bioloc::posecell {
namespace {

namespace ref = reference;

TEST(PathIntegrator, MatchesDenseScatterOnRandomActivity) {
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(7);
  // Small, sub-cell, negative, multi-brick (> 8 cells) and pure-rotation steps.
  const Pose2D motions[] = {{0.03, 0.0, 0.0},  {0.27, -0.11, 0.2}, {-0.4, 0.05, -1.3},
                            {1.05, 0.33, 2.9}, {0.0, 0.0, 0.35},   {0.0, 0.0, 0.0},
                            {0.1, 0.0, -3.0}};
  for (const Pose2D& m : motions) {
    const ref::DenseVolume dense = ref::randomActivity(g, rng);
    BrickField field;
    BrickField scratch(g);
    ref::toField(dense, field);
    PassWorkspace ws;
    PathIntegrator integrator;
    integrator.apply(m, field, scratch, ws);
    SCOPED_TRACE(testing::Message() << "motion " << m.x << " " << m.y << " " << m.theta);
    ref::expectMatches(field, ref::pathIntegrate(dense, m), 1e-5);
  }
}

// A packet at heading theta' driving forward must move along theta' in the world
// (the paper's printed index signs would move it backwards).
TEST(PathIntegrator, PacketMovesWithTheRobotInEveryDirection) {
  GridGeometry map;
  map.resolution = 0.05;
  map.width = 200;
  map.height = 200;
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, std::numbers::pi / 36.0);
  for (const double heading : {0.0, std::numbers::pi / 2, 3.0, -2.0, 0.7}) {
    BrickField field(g);
    BrickField scratch(g);
    PassWorkspace ws;
    const Pose2D start{5.02, 4.97, heading};
    injectActivity(field, start, 1.0);
    PathIntegrator integrator;
    const Pose2D motion{0.23, 0.04, 0.0};  // forward and a little to the left
    integrator.apply(motion, field, scratch, ws);
    PacketEstimator estimator;
    const PacketEstimate e = estimator.estimate(field, 0.0f);
    // The packet sits on two layers around `heading`; its centroid moves along their mean.
    double ex = 0.0, ey = 0.0, total = 0.0;
    const double w = g.cellCoordTheta(heading);
    const int t0 = static_cast<int>(std::floor(w));
    for (int k = 0; k <= 1; ++k) {
      const double share = k == 0 ? 1.0 - (w - t0) : w - t0;
      const Pose2D p = compose(Pose2D{start.x, start.y, g.centerTheta(t0 + k)}, motion);
      ex += share * p.x;
      ey += share * p.y;
      total += share;
    }
    SCOPED_TRACE(testing::Message() << "heading " << heading);
    EXPECT_NEAR(e.pose.x, ex / total, 1e-4);
    EXPECT_NEAR(e.pose.y, ey / total, 1e-4);
    // And the packet really moved forward, not backward.
    const double along =
        (e.pose.x - start.x) * std::cos(heading) + (e.pose.y - start.y) * std::sin(heading);
    EXPECT_GT(along, 0.2);
  }
}

TEST(PathIntegrator, RotationMovesThePacketInTheta) {
  GridGeometry map;
  map.resolution = 0.1;
  map.width = 40;
  map.height = 40;
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, std::numbers::pi / 36.0);
  BrickField field(g);
  BrickField scratch(g);
  PassWorkspace ws;
  injectActivity(field, {2.0, 2.0, 3.1}, 1.0);
  PathIntegrator integrator;
  integrator.apply({0.0, 0.0, 0.3}, field, scratch, ws);  // across the +-pi seam
  PacketEstimator estimator;
  const PacketEstimate e = estimator.estimate(field, 0.0f);
  EXPECT_NEAR(normalizeAngle(e.pose.theta - (3.1 + 0.3)), 0.0, 2e-3);
  EXPECT_NEAR(field.sum(), 1.0, 1e-6);  // nothing lost away from the map edge
}

// 100 steps of mixed motion (forward, backward, sideways, turns): trilinear shifts keep the
// centroid exact, so the packet lands where the robot went. Turns are whole theta bins
// here, so the packet stays on one layer; sub-bin turns spread it over layers (the
// attractor dynamics, tested in network_dynamics_test, keep it together).
TEST(PathIntegrator, HundredMixedStepsLandWhereTheRobotWent) {
  GridGeometry map;
  map.resolution = 0.05;
  map.width = 300;
  map.height = 300;
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, std::numbers::pi / 36.0);
  BrickField field(g);
  BrickField scratch(g);
  PassWorkspace ws;
  Pose2D robot{7.5, 7.5, g.centerTheta(5)};
  injectActivity(field, robot, 1.0);
  PathIntegrator integrator;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(-0.17, 0.23);
  std::uniform_int_distribution<int> turn(-3, 3);
  for (int i = 0; i < 100; ++i) {
    const Pose2D m{step(rng), 0.5 * step(rng), turn(rng) * g.cell_size_theta};
    integrator.apply(m, field, scratch, ws);
    robot = compose(robot, m);
  }
  PacketEstimator estimator;
  const PacketEstimate e = estimator.estimate(field, 0.0f);
  EXPECT_LT(std::hypot(e.pose.x - robot.x, e.pose.y - robot.y), 0.5 * g.cell_size_xy);
  EXPECT_NEAR(normalizeAngle(e.pose.theta - robot.theta), 0.0, 1e-6);
  EXPECT_NEAR(field.sum(), 1.0, 1e-4);
}

}  // namespace
}  // namespace bioloc::posecell
