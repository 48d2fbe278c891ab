// The sensor's mount from a bag's static transforms, and planar poses from 3D ones.
#include "rosbag_frames.hpp"

#include <algorithm>
#include <cmath>

namespace bioloc::detail {

void StaticFrames::add(const BagTransform& t) {
  // A frame has one parent: a later message replaces the earlier one (a re-latched tree).
  for (BagTransform& e : edges_) {
    if (e.child == t.child) {
      e = t;
      return;
    }
  }
  edges_.push_back(t);
}

bool StaticFrames::lookup(const std::string& base, const std::string& frame,
                          Eigen::Isometry3d& out) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string current = frame;
  // Each step climbs one edge: more steps than edges means a cycle.
  for (std::size_t steps = 0; steps <= edges_.size(); ++steps) {
    if (current == base) {
      out = pose;
      return true;
    }
    const BagTransform* up = nullptr;
    for (const BagTransform& e : edges_) {
      if (e.child == current) up = &e;
    }
    if (up == nullptr) return false;
    pose = up->transform * pose;
    current = up->parent;
  }
  return false;
}

std::string StaticFrames::describe() const {
  std::string out;
  for (const BagTransform& e : edges_) {
    out += (out.empty() ? "" : ", ") + e.parent + " -> " + e.child;
  }
  return out.empty() ? "none" : out;
}

Pose2D planarPose(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  return {pose.translation().x(), pose.translation().y(), std::atan2(r(1, 0), r(0, 0))};
}

PoseRPY toPoseRPY(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  PoseRPY out;
  out.x = pose.translation().x();
  out.y = pose.translation().y();
  out.z = pose.translation().z();
  // R = Rz(yaw) Ry(pitch) Rx(roll): r(2,0) = -sin(pitch).
  out.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  out.roll = std::atan2(r(2, 1), r(2, 2));
  out.yaw = std::atan2(r(1, 0), r(0, 0));
  return out;
}

}  // namespace bioloc::detail
