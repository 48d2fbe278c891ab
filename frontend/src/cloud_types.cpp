#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc {

Eigen::Isometry3d toIsometry(const PoseRPY& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.x, pose.y, pose.z);
  t.linear() = (Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pose.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(pose.roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

}  // namespace bioloc
