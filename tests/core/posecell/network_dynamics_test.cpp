#include "bioloc/core/posecell/pose_cell_network.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/posecell/synthetic_world.hpp"

namespace bioloc {
namespace {

using posecell::synthetic::flatGrid;

// Without observations, excitation spreads and (local and global) inhibition trims: the
// attractor must hold a packet at a steady size, neither dying nor diffusing away.
TEST(PoseCellNetwork, ExcitationAndInhibitionKeepAPacketStableOver1000Steps) {
  // The default has local inhibition off (docs/POSECELL_SWEEP.md); this test is about the
  // two together, so it turns inhibition on at its former default.
  PoseCellParams params;
  params.inhibition_coefficient = 0.3;
  PoseCellNetwork net(flatGrid(12.0), params);
  net.initializeGaussian({6.0, 6.0, 1.0}, 0.15, 0.1);
  std::vector<double> spread;
  std::vector<std::size_t> cells;
  for (int i = 1; i <= 1000; ++i) {
    net.step({0.0, 0.0, 0.0}, nullptr);
    ASSERT_FALSE(net.empty()) << "step " << i;
    if (i % 100 == 0) {
      const posecell::PacketEstimate& p = net.lastPacket();
      spread.push_back(std::sqrt(p.covariance(0, 0) + p.covariance(1, 1)));
      cells.push_back(net.activeCellCount());
    }
  }
  for (std::size_t k = 1; k < spread.size(); ++k) {
    EXPECT_NEAR(spread[k], spread[0], 0.1 * spread[0]) << "after " << (k + 1) * 100 << " steps";
    EXPECT_NEAR(static_cast<double>(cells[k]), static_cast<double>(cells[0]),
                0.1 * static_cast<double>(cells[0]));
  }
  const posecell::PacketEstimate& p = net.lastPacket();
  EXPECT_NEAR(p.pose.x, 6.0, 0.05);
  EXPECT_NEAR(p.pose.y, 6.0, 0.05);
  EXPECT_NEAR(normalizeAngle(p.pose.theta - 1.0), 0.0, 0.05);
  EXPECT_GT(p.confidence, 0.8);
  EXPECT_LT(spread.back(), 0.5);  // still a packet, not a blur over the map
  EXPECT_NEAR(net.activity().sum(), 1.0, 1e-5);
}

// The full dynamics (no observations) carried along 100 steps of mixed motion. Measured:
// the attractor's nonlinear trimming (clamping inhibition, global inhibition) loses a few
// percent of every sub-bin turn (the leading edge of a shifted packet is trimmed more than
// the trailing one), so heading lags and position error grows with distance: 0.6-1.4
// cells over these ~6 m. Observations remove it in practice; this bounds the drift.
TEST(PoseCellNetwork, PacketFollowsHundredStepsOfMixedMotion) {
  PoseCellNetwork net(flatGrid(16.0), PoseCellParams{});
  Pose2D robot{3.0, 4.0, 0.3};
  net.initializeGaussian(robot, 0.05, 0.03);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> forward(0.0, 0.12), side(-0.02, 0.02), turn(-0.15, 0.2);
  for (int i = 0; i < 100; ++i) {
    const Pose2D m{forward(rng), side(rng), turn(rng)};
    robot = compose(robot, m);
    net.step(m, nullptr);
  }
  const posecell::PacketEstimate& p = net.lastPacket();
  const double k = net.geometry().cell_size_xy;
  EXPECT_LT(std::hypot(p.pose.x - robot.x, p.pose.y - robot.y), 2.0 * k)
      << "robot " << robot.x << " " << robot.y << " packet " << p.pose.x << " " << p.pose.y;
  EXPECT_LT(std::abs(normalizeAngle(p.pose.theta - robot.theta)),
            0.5 * net.geometry().cell_size_theta);
}

}  // namespace
}  // namespace bioloc
