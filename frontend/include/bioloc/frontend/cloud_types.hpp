#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace bioloc {

/// @brief A 3D point cloud: x, y, z in metres, in whatever frame its producer states.
/// Points may be NaN or infinite (a "no return" in an organized cloud); consumers skip them.
using Cloud3D = std::vector<Eigen::Vector3f>;

/// @brief A 3D pose as a position and roll, pitch, yaw (ROS convention: rotate by roll about
/// x, then pitch about y, then yaw about z, all about fixed axes: R = Rz(yaw) Ry(pitch)
/// Rx(roll)). OctoMap's pose6d uses the same convention.
struct PoseRPY {
  double x = 0.0;      ///< metres
  double y = 0.0;      ///< metres
  double z = 0.0;      ///< metres
  double roll = 0.0;   ///< radians
  double pitch = 0.0;  ///< radians
  double yaw = 0.0;    ///< radians
};

/// @brief The rigid transform of a pose: maps points in the posed frame into its parent.
Eigen::Isometry3d toIsometry(const PoseRPY& pose);

}  // namespace bioloc
