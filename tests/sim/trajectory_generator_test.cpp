#include "bioloc/frontend/sim/trajectory_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc::sim {
namespace {

struct Generated {
  World world;
  TruePath path;
  TrajectoryStats stats;
  TrajectoryParams params;
};

Generated generate(const char* world_name, std::uint64_t seed, std::vector<KidnapSpec> kidnaps = {},
                   double duration = 200.0) {
  World world = makeWorld(world_name, seed);
  TrajectoryParams params;
  params.duration = duration;
  params.kidnaps = std::move(kidnaps);
  SimRandom rng(seed);
  TrajectoryStats stats;
  TruePath path = generateTrajectory(world, params, rng, &stats);
  return {std::move(world), std::move(path), stats, params};
}

class TrajectoryOnWorld : public ::testing::TestWithParam<std::pair<const char*, std::uint64_t>> {
 protected:
  static const Generated& run() {
    static std::map<std::pair<std::string, std::uint64_t>, Generated> cache;
    const auto key = std::pair<std::string, std::uint64_t>(GetParam().first, GetParam().second);
    auto it = cache.find(key);
    if (it == cache.end())
      it = cache.emplace(key, generate(GetParam().first, GetParam().second)).first;
    return it->second;
  }
};

TEST_P(TrajectoryOnWorld, TicksAreEvenlySpacedOverTheDuration) {
  const Generated& g = run();
  const auto& s = g.path.samples();
  ASSERT_EQ(s.size(), 200u * 100u + 1u);
  for (std::size_t k = 0; k < s.size(); ++k)
    ASSERT_DOUBLE_EQ(s[k].stamp, static_cast<double>(k) / 100.0);
  EXPECT_DOUBLE_EQ(g.path.duration(), 200.0);
}

TEST_P(TrajectoryOnWorld, StaysClearOfEveryWall) {
  const Generated& g = run();
  const double radius = g.params.motion.robot_radius;
  double closest = std::numeric_limits<double>::infinity();
  // Every tick, and between ticks on the exact arcs.
  for (double t = 0.0; t <= g.path.duration(); t += 0.005) {
    const Pose2D p = g.path.poseAt(t);
    ASSERT_TRUE(g.world.isFree(p.x, p.y)) << "t = " << t;
    closest = std::min(closest, g.world.clearance(p.x, p.y));
  }
  EXPECT_GT(closest, radius);
  EXPECT_GE(closest, g.params.motion.safety_clearance - 0.01);
}

TEST_P(TrajectoryOnWorld, RespectsSpeedTurnRateAndAccelerationLimits) {
  const Generated& g = run();
  const MotionParams& m = g.params.motion;
  const auto& s = g.path.samples();
  const double dt = 1.0 / m.control_rate;
  EXPECT_EQ(g.stats.emergency_stops, 0u);
  for (std::size_t k = 0; k < s.size(); ++k) {
    ASSERT_GE(s[k].v, 0.0);
    ASSERT_LE(s[k].v, m.max_cruise_speed + 1e-12);
    ASSERT_LE(std::abs(s[k].w), m.max_turn_rate + 1e-12);
    if (k == 0 || k + 1 == s.size()) continue;  // the last tick has v = w = 0 by definition
    const double dv = (s[k].v - s[k - 1].v) / dt;
    ASSERT_LE(dv, std::max(m.acceleration, m.fast_start_acceleration) + 1e-9) << k;
    ASSERT_GE(dv, -m.deceleration - 1e-9) << k;
    ASSERT_LE(std::abs(s[k].w - s[k - 1].w) / dt, m.turn_acceleration + 1e-9) << k;
  }
}

TEST_P(TrajectoryOnWorld, DrivesLikeATeleoperatedRobot) {
  const Generated& g = run();
  const auto& s = g.path.samples();
  const double dt = 1.0 / g.params.motion.control_rate;
  // Stops: stretches with v = w = 0, each 1–3 s (plus a tick of rounding).
  std::vector<double> stops;
  double still = 0.0;
  for (const PathSample& p : s) {
    if (p.v == 0.0 && p.w == 0.0) {
      still += dt;
    } else {
      if (still > 0.5) stops.push_back(still);
      still = 0.0;
    }
  }
  EXPECT_GE(stops.size(), 2u);
  for (const double d : stops) {
    EXPECT_GE(d, g.params.motion.min_pause - 0.02);
    EXPECT_LE(d, g.params.motion.max_pause + 0.02);
  }
  // A pause still running at the end is not a completed stretch.
  EXPECT_GE(g.stats.pauses, stops.size());
  EXPECT_LE(g.stats.pauses, stops.size() + 1);
  // Speeds: cruising between 0.2 and 0.6 m/s, fast somewhere.
  std::vector<double> moving;
  for (const PathSample& p : s) {
    if (p.v > 0.05) moving.push_back(p.v);
  }
  std::sort(moving.begin(), moving.end());
  ASSERT_FALSE(moving.empty());
  EXPECT_GE(moving[moving.size() / 2], 0.2);
  EXPECT_GT(moving.back(), 0.35);
  // Fast starts: leaving a stop accelerates at the fast rate.
  bool fast_start = false;
  for (std::size_t k = 2; k < s.size(); ++k) {
    if (s[k - 2].v == 0.0 && s[k - 1].v == 0.0 && s[k].v > 0.0) {
      fast_start = fast_start || s[k].v / dt > g.params.motion.acceleration + 1e-9;
    }
  }
  EXPECT_TRUE(fast_start);
  EXPECT_GT(g.path.distanceTravelled(), 0.15 * g.path.duration());
}

// The true path follows its own ticks' arcs, and the wheel odometry is the same motion
// from the origin: true pose = start ⊕ wheel pose throughout (no kidnaps here).
TEST_P(TrajectoryOnWorld, WheelPosesIntegrateTheSameMotion) {
  const Generated& g = run();
  const auto& s = g.path.samples();
  const double dt = 1.0 / g.params.motion.control_rate;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Pose2D next = integrateUnicycle(s[k - 1].pose, s[k - 1].v, s[k - 1].w, dt);
    ASSERT_NEAR(next.x, s[k].pose.x, 1e-12);
    ASSERT_NEAR(next.y, s[k].pose.y, 1e-12);
    const Pose2D via_wheels = compose(s[0].pose, s[k].wheel_pose);
    ASSERT_NEAR(via_wheels.x, s[k].pose.x, 1e-8) << k;
    ASSERT_NEAR(via_wheels.y, s[k].pose.y, 1e-8) << k;
    ASSERT_NEAR(normalizeAngle(via_wheels.theta - s[k].pose.theta), 0.0, 1e-8) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, TrajectoryOnWorld,
                         ::testing::Values(std::pair<const char*, std::uint64_t>{"maze", 1},
                                           std::pair<const char*, std::uint64_t>{"maze", 2},
                                           std::pair<const char*, std::uint64_t>{"maze", 3},
                                           std::pair<const char*, std::uint64_t>{"office", 1},
                                           std::pair<const char*, std::uint64_t>{"office", 2},
                                           std::pair<const char*, std::uint64_t>{"hall", 1},
                                           std::pair<const char*, std::uint64_t>{"hall", 18}));

TEST(TrajectoryGenerator, SameRandomStreamSamePath) {
  const Generated a = generate("maze", 4, {}, 30.0);
  const Generated b = generate("maze", 4, {}, 30.0);
  ASSERT_EQ(a.path.samples().size(), b.path.samples().size());
  for (std::size_t k = 0; k < a.path.samples().size(); ++k) {
    ASSERT_EQ(a.path.samples()[k].pose.x, b.path.samples()[k].pose.x);
    ASSERT_EQ(a.path.samples()[k].pose.y, b.path.samples()[k].pose.y);
    ASSERT_EQ(a.path.samples()[k].v, b.path.samples()[k].v);
  }
  const World world = makeMazeWorld(4);
  TrajectoryParams params;
  params.duration = 30.0;
  SimRandom other(5);
  const TruePath c = generateTrajectory(world, params, other);
  EXPECT_NE(c.samples().back().pose.x, a.path.samples().back().pose.x);
}

TEST(TrajectoryGenerator, KidnapsTeleportAtTheirTimesWithoutMovingTheWheels) {
  const double inf = std::numeric_limits<double>::infinity();
  const Generated g = generate("maze", 1, {{50.0, 1.0, 3.0}, {150.0, 5.5, inf}});
  const auto& tp = g.path.teleports();
  ASSERT_EQ(tp.size(), 2u);
  EXPECT_DOUBLE_EQ(tp[0].stamp, 50.0);
  EXPECT_DOUBLE_EQ(tp[1].stamp, 150.0);
  const double d0 = std::hypot(tp[0].to.x - tp[0].from.x, tp[0].to.y - tp[0].from.y);
  const double d1 = std::hypot(tp[1].to.x - tp[1].from.x, tp[1].to.y - tp[1].from.y);
  EXPECT_GE(d0, 1.0);
  EXPECT_LE(d0, 3.0);
  EXPECT_GT(d1, 5.0);
  const auto& s = g.path.samples();
  const double dt = 1.0 / g.params.motion.control_rate;
  for (const Teleport& t : tp) {
    const auto k = static_cast<std::size_t>(std::llround(t.stamp * g.params.motion.control_rate));
    EXPECT_GE(g.world.clearance(t.to.x, t.to.y), g.params.planner.min_clearance - 1e-9);
    EXPECT_DOUBLE_EQ(s[k].pose.x, t.to.x);
    EXPECT_DOUBLE_EQ(s[k].pose.y, t.to.y);
    // Put down at rest: the first tick after the teleport starts from v = 0.
    EXPECT_LE(s[k].v, g.params.motion.fast_start_acceleration * dt + 1e-12);
    const Pose2D arrived = integrateUnicycle(s[k - 1].pose, s[k - 1].v, s[k - 1].w, dt);
    EXPECT_NEAR(arrived.x, t.from.x, 1e-12);
    // The wheels only saw the last tick's motion.
    const Pose2D wheel = integrateUnicycle(s[k - 1].wheel_pose, s[k - 1].v, s[k - 1].w, dt);
    EXPECT_NEAR(wheel.x, s[k].wheel_pose.x, 1e-12);
    EXPECT_NEAR(wheel.y, s[k].wheel_pose.y, 1e-12);
  }
}

TEST(TrajectoryGenerator, RejectsBadParameters) {
  const World world = makeMazeWorld(1);
  SimRandom rng(1);
  TrajectoryParams p;
  p.duration = 0.0;
  EXPECT_THROW((void)generateTrajectory(world, p, rng), ConfigError);
  p.duration = 10.0;
  p.kidnaps = {{20.0, 1.0, 2.0}};
  EXPECT_THROW((void)generateTrajectory(world, p, rng), ConfigError);
  p.kidnaps = {{5.0, 100.0, 200.0}};  // nowhere that far
  EXPECT_THROW((void)generateTrajectory(world, p, rng), ConfigError);
  p.kidnaps.clear();
  p.motion.safety_clearance = 0.1;  // below the robot radius
  EXPECT_THROW((void)generateTrajectory(world, p, rng), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
