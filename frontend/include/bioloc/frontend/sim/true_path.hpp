#pragma once

#include <vector>

#include "bioloc/core/pose2d.hpp"

namespace bioloc::sim {

/// @brief Moves a unicycle (differential drive) from `pose` for dt seconds at constant
/// forward speed v (m/s) and turn rate w (rad/s): an exact circular arc (a line when w = 0).
Pose2D integrateUnicycle(const Pose2D& pose, double v, double w, double dt);

/// @brief The robot's state at one control tick; (v, w) hold until the next tick (the last
/// tick of a path has v = w = 0).
struct PathSample {
  double stamp = 0.0;  ///< seconds
  Pose2D pose;         ///< true pose in the world (map) frame
  Pose2D wheel_pose;   ///< what noise-free wheel odometry reads: motion only, no teleports
  double v = 0.0;      ///< m/s
  double w = 0.0;      ///< rad/s
};

/// @brief A kidnapping: at `stamp` the robot is carried from `from` to `to` without moving its
/// wheels.
struct Teleport {
  double stamp = 0.0;
  Pose2D from;
  Pose2D to;
};

/// @brief The robot's true motion over a run: control ticks at a fixed rate, exact unicycle
/// arcs between them, and teleports on ticks.
class TruePath {
 public:
  TruePath() = default;
  /// @brief A path from ticks at control_rate Hz (samples[k].stamp == k / control_rate).
  TruePath(double control_rate, std::vector<PathSample> samples, std::vector<Teleport> teleports);

  /// @brief The true pose at time t (clamped to [0, duration()]).
  [[nodiscard]] Pose2D poseAt(double t) const;
  /// @brief The noise-free odometry pose at time t (clamped to [0, duration()]).
  [[nodiscard]] Pose2D wheelPoseAt(double t) const;
  /// @brief The tick in force at time t: the last one at or before it.
  [[nodiscard]] const PathSample& sampleAt(double t) const;

  /// @brief Seconds from the first tick to the last.
  [[nodiscard]] double duration() const;
  /// @brief Control ticks per second.
  [[nodiscard]] double controlRate() const { return control_rate_; }
  /// @brief All ticks in time order.
  [[nodiscard]] const std::vector<PathSample>& samples() const { return samples_; }
  /// @brief All kidnappings in time order.
  [[nodiscard]] const std::vector<Teleport>& teleports() const { return teleports_; }
  /// @brief Metres driven (teleports excluded).
  [[nodiscard]] double distanceTravelled() const;

 private:
  double control_rate_ = 100.0;
  std::vector<PathSample> samples_;
  std::vector<Teleport> teleports_;
};

}  // namespace bioloc::sim
