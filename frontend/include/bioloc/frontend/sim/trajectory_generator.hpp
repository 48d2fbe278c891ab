#pragma once

#include <cstddef>
#include <vector>

#include "bioloc/frontend/sim/path_planner.hpp"
#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/true_path.hpp"
#include "bioloc/frontend/sim/world.hpp"

namespace bioloc::sim {

/// @brief How the simulated robot drives: a differential-drive (unicycle) robot steered like a
/// tele-operated one, from goal to random goal, with pauses and fast starts.
struct MotionParams {
  double control_rate = 100.0;             ///< Hz: ticks at which (v, w) may change
  double robot_radius = 0.2;               ///< m: the robot's footprint
  double safety_clearance = 0.3;           ///< m: the centre never comes closer to a wall
  double min_cruise_speed = 0.2;           ///< m/s: each route's cruise speed is drawn from
  double max_cruise_speed = 0.6;           ///< m/s:   [min, max]
  double max_turn_rate = 1.2;              ///< rad/s
  double acceleration = 0.4;               ///< m/s² when speeding up
  double fast_start_acceleration = 1.2;    ///< m/s² when starting after a pause
  double deceleration = 0.8;               ///< m/s² when braking
  double turn_acceleration = 3.0;          ///< rad/s²
  double lookahead = 0.5;                  ///< m: pure-pursuit look-ahead along the route
  double heading_gain = 2.0;               ///< 1/s: turn rate per radian of heading error
  double max_driving_heading_error = 1.0;  ///< rad: above it the robot turns on the spot
  double pause_rate = 1.0 / 30.0;          ///< pauses per second of driving (a Poisson process)
  double goal_pause_probability = 0.3;     ///< chance of a pause on reaching a goal
  double min_pause = 1.0;                  ///< s: a pause lasts uniform [min, max] once stopped
  double max_pause = 3.0;                  ///< s
  double min_goal_distance = 4.0;          ///< m: goals are at least this far apart
};

/// @brief A kidnapping to schedule: at `stamp` (s) the robot is carried to a random usable
/// pose whose distance from where it was lies in [min_distance, max_distance] (m).
struct KidnapSpec {
  double stamp = 0.0;
  double min_distance = 0.0;
  double max_distance = 0.0;
};

/// @brief Everything that shapes the true trajectory.
struct TrajectoryParams {
  double duration = 200.0;  ///< s
  MotionParams motion;
  PlannerParams planner;
  std::vector<KidnapSpec> kidnaps;  ///< in time order, each within (0, duration)
};

/// @brief Statistics of a generated trajectory (for checks and the CLI's summary).
struct TrajectoryStats {
  std::size_t goals = 0;            ///< goals reached
  std::size_t pauses = 0;           ///< stops of min_pause..max_pause seconds
  std::size_t emergency_stops = 0;  ///< ticks on which the safety check zeroed the speed
};

/// @brief Drives the robot through `world` for params.duration seconds.
///
/// Starts at a random usable pose facing along its first route. Each tick steers towards a
/// look-ahead point on an A* route (see PathPlanner), with speed and turn-rate limits; a
/// candidate step that would bring the centre closer than safety_clearance to a wall is
/// replaced by turning on the spot, so the path is collision-free by construction.
/// Throws ConfigError for invalid parameters or a kidnap target that cannot be found.
TruePath generateTrajectory(const World& world, const TrajectoryParams& params, SimRandom& rng,
                            TrajectoryStats* stats = nullptr);

}  // namespace bioloc::sim
