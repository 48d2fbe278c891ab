#pragma once

// Frames in a bag: the sensor's mount chained through /tf_static, and odometry as the
// odom -> base transform on /tf. ROS-free: works on rosbag_file.hpp's structs.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/cloud_types.hpp"
#include "rosbag_file.hpp"

namespace bioloc::detail {

/// The static transform tree of a bag (tf_static): each child's latest pose in its parent.
class StaticFrames {
 public:
  void add(const BagTransform& t);
  /// The pose of `frame` in `base`, chained through the tree; false when `frame` does not
  /// lead up to `base`.
  bool lookup(const std::string& base, const std::string& frame, Eigen::Isometry3d& out) const;
  /// "parent -> child" for every transform, for error messages.
  [[nodiscard]] std::string describe() const;

 private:
  std::vector<BagTransform> edges_;
};

/// A planar pose from a 3D one: x, y and the heading of the x axis.
Pose2D planarPose(const Eigen::Isometry3d& pose);

/// Roll, pitch and yaw (ROS convention, R = Rz Ry Rx) of a 3D pose.
PoseRPY toPoseRPY(const Eigen::Isometry3d& pose);

}  // namespace bioloc::detail
