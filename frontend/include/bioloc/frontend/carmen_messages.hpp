#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/pose2d.hpp"

/// @brief The messages of a CARMEN text log (http://carmen.sourceforge.net), the format of
/// the classic Radish data sets.
namespace bioloc::carmen {

/// @brief Which laser line a LaserMessage came from (or is written as).
enum class LaserType { FLaser, RLaser, RobotLaser1 };

/// @brief The line's message type for a laser type: "FLASER", "RLASER" or "ROBOTLASER1".
std::string_view laserTypeName(LaserType type);

/// @brief The three trailing fields of every CARMEN message.
struct MessageStamps {
  double ipc = 0.0;             ///< seconds, when the message was published (the stamp to use)
  std::string host = "bioloc";  ///< the publishing host's name (one token, no whitespace)
  double logger = 0.0;          ///< seconds, when the logger received the message
};

/// @brief `ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp`.
struct OdomMessage {
  Pose2D pose;           ///< odometry pose (m, m, rad), as logged (angle not normalized)
  double tv = 0;         ///< translational velocity, m/s
  double rv = 0;         ///< rotational velocity, rad/s
  double accel = 0;      ///< acceleration, m/s²
  MessageStamps stamps;  ///< trailing stamps
};

/// @brief A FLASER, RLASER or ROBOTLASER1 line.
///
/// FLASER/RLASER lines carry neither the beam layout nor the maximum range: the reader
/// derives them (see LogReader). Their two pose fields are, in practice (the CARMEN
/// logger and the Radish logs), both robot poses, so scan.sensor_offset is zero for them.
/// For ROBOTLASER1, scan.sensor_offset is between(robot_pose, laser_pose).
struct LaserMessage {
  LaserType type = LaserType::RobotLaser1;  ///< which line
  LaserScan scan;                           ///< the sweep; scan.stamp == stamps.ipc
  Pose2D laser_pose;                        ///< laser pose as logged (x y theta)
  /// FLASER/RLASER: odom_x odom_y odom_theta; ROBOTLASER1: robot_pose_*.
  Pose2D robot_pose;
  int laser_kind = 0;              ///< ROBOTLASER1 laser_type (a CARMEN laser model code)
  double accuracy = 0.0;           ///< ROBOTLASER1 accuracy, metres
  int remission_mode = 0;          ///< ROBOTLASER1 remission mode (0 = none)
  std::vector<float> remissions;   ///< ROBOTLASER1 remission values, one per entry logged
  double tv = 0;                   ///< ROBOTLASER1 laser_tv, m/s
  double rv = 0;                   ///< ROBOTLASER1 laser_rv, rad/s
  double forward_safety_dist = 0;  ///< ROBOTLASER1 forward_safety_dist, metres
  double side_safety_dist = 0;     ///< ROBOTLASER1 side_safty_dist, metres
  double turn_axis = 0;            ///< ROBOTLASER1 turn_axis, metres
  MessageStamps stamps;            ///< trailing stamps
};

/// @brief `TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ...stamps`: simulator
/// ground truth.
struct TruePosMessage {
  Pose2D true_pose;      ///< ground-truth pose
  Pose2D odom_pose;      ///< odometry pose at the same time
  MessageStamps stamps;  ///< trailing stamps
};

/// @brief `PARAM param_name param_value ...stamps`: one configuration value.
struct ParamMessage {
  std::string name;      ///< one token, e.g. "robot_front_laser_max"
  std::string value;     ///< one or more tokens separated by single spaces
  MessageStamps stamps;  ///< trailing stamps
};

/// @brief Any message the reader returns and the writer writes.
using Message = std::variant<OdomMessage, LaserMessage, TruePosMessage, ParamMessage>;

/// @brief The ipc timestamp of any message, seconds.
double ipcStamp(const Message& message);

}  // namespace bioloc::carmen
