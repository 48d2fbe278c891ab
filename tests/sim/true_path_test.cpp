#include "bioloc/frontend/sim/true_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

TEST(IntegrateUnicycle, StraightLineAndQuarterCircle) {
  const Pose2D line = integrateUnicycle({1, 2, std::numbers::pi / 2}, 0.5, 0.0, 2.0);
  EXPECT_NEAR(line.x, 1.0, 1e-15);
  EXPECT_NEAR(line.y, 3.0, 1e-15);
  // Radius v/w = 2 m, a quarter turn from the origin facing +x ends at (2, 2) facing +y.
  const Pose2D arc = integrateUnicycle({0, 0, 0}, 1.0, 0.5, std::numbers::pi);
  EXPECT_NEAR(arc.x, 2.0, 1e-12);
  EXPECT_NEAR(arc.y, 2.0, 1e-12);
  EXPECT_NEAR(arc.theta, std::numbers::pi / 2, 1e-12);
  const Pose2D circle = integrateUnicycle({3, 4, 1}, 1.0, 1.0, 2.0 * std::numbers::pi);
  EXPECT_NEAR(circle.x, 3.0, 1e-12);
  EXPECT_NEAR(circle.y, 4.0, 1e-12);
  const Pose2D spin = integrateUnicycle({3, 4, 1}, 0.0, 2.0, 0.25);
  EXPECT_DOUBLE_EQ(spin.x, 3.0);
  EXPECT_DOUBLE_EQ(spin.y, 4.0);
  EXPECT_NEAR(spin.theta, 1.5, 1e-15);
}

TEST(IntegrateUnicycle, SplittingAStepChangesNothing) {
  const Pose2D start{0.3, -0.7, 2.9};
  for (const double w : {0.0, 1e-12, 0.3, -1.1}) {
    const Pose2D whole = integrateUnicycle(start, 0.6, w, 0.8);
    const Pose2D halves = integrateUnicycle(integrateUnicycle(start, 0.6, w, 0.3), 0.6, w, 0.5);
    EXPECT_NEAR(whole.x, halves.x, 1e-12) << "w " << w;
    EXPECT_NEAR(whole.y, halves.y, 1e-12) << "w " << w;
    EXPECT_NEAR(normalizeAngle(whole.theta - halves.theta), 0.0, 1e-12) << "w " << w;
  }
  // A tiny turn rate is the arc's series expansion, without cancellation: turn = w·dt,
  // local step (v·dt·(1 - turn²/6), v·dt·turn/2).
  const double w = 1e-9;
  const double turn = w * 0.4;
  const Pose2D tiny = integrateUnicycle({0, 0, 0}, 0.6, w, 0.4);
  EXPECT_NEAR(tiny.x, 0.24 * (1.0 - turn * turn / 6.0), 1e-16);
  EXPECT_NEAR(tiny.y, 0.24 * turn / 2.0, 1e-22);
  EXPECT_DOUBLE_EQ(tiny.theta, turn);
}

// Three ticks at 10 Hz: drive at 1 m/s along x, then turn on the spot, then stop.
TruePath threeTicks() {
  std::vector<PathSample> s(4);
  s[0] = {0.0, {0, 0, 0}, {0, 0, 0}, 1.0, 0.0};
  s[1] = {0.1, integrateUnicycle(s[0].pose, 1.0, 0.0, 0.1), {0.1, 0, 0}, 0.0, 2.0};
  s[2] = {0.2, integrateUnicycle(s[1].pose, 0.0, 2.0, 0.1), {0.1, 0, 0.2}, 1.0, 0.0};
  s[3] = {0.3,
          integrateUnicycle(s[2].pose, 1.0, 0.0, 0.1),
          {0.1 + 0.1 * std::cos(0.2), 0.0, 0.2},
          0.0,
          0.0};
  return TruePath(10.0, s, {{0.2, s[2].pose, s[2].pose}});
}

TEST(TruePath, InterpolatesAlongEachTicksArc) {
  const TruePath path = threeTicks();
  EXPECT_NEAR(path.duration(), 0.3, 1e-15);
  EXPECT_NEAR(path.poseAt(0.05).x, 0.05, 1e-15);
  EXPECT_NEAR(path.poseAt(0.15).theta, 0.1, 1e-15);
  EXPECT_NEAR(path.poseAt(0.15).x, 0.1, 1e-15);
  EXPECT_EQ(path.sampleAt(0.1).w, 2.0);
  EXPECT_EQ(path.sampleAt(0.0999).v, 1.0);
  EXPECT_NEAR(path.distanceTravelled(), 0.2, 1e-15);
  EXPECT_EQ(path.teleports().size(), 1u);
}

TEST(TruePath, ClampsOutsideItsTimeSpan) {
  const TruePath path = threeTicks();
  EXPECT_DOUBLE_EQ(path.poseAt(-1.0).x, 0.0);
  EXPECT_DOUBLE_EQ(path.poseAt(10.0).x, path.samples().back().pose.x);
  EXPECT_DOUBLE_EQ(path.wheelPoseAt(10.0).x, path.samples().back().wheel_pose.x);
}

TEST(TruePath, RejectsAnEmptyPathOrABadRate) {
  EXPECT_THROW(TruePath(10.0, {}, {}), ConfigError);
  EXPECT_THROW(TruePath(0.0, {PathSample{}}, {}), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
