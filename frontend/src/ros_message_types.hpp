#pragma once

// The ROS 1 message types bioloc reads from bags, and the one trick that makes Debian's
// generated message headers compile as C++20. Include this (never the message headers
// directly), and only from the few .cpp files that talk to rosbag: these headers pull in
// boost and cost seconds of compile time each.
//
// Why the allocator: genmsg writes every message as a template over a ContainerAllocator and
// spells its member containers `ContainerAllocator::template rebind<T>::other`. C++20
// removed std::allocator<T>::rebind, so the plain typedefs (sensor_msgs::LaserScan, which
// use std::allocator<void>) no longer compile. The messages are instantiated here with an
// allocator that is std::allocator plus the nested rebind: the same wire format, MD5 sums
// and data type names (their traits do not depend on the allocator), so rosbag reads and
// writes them as usual.

#include <memory>

namespace bioloc::ros1 {

/// @brief std::allocator with the nested `rebind` that C++20 dropped and ROS 1 messages use.
template <class T>
struct Allocator : std::allocator<T> {
  using value_type = T;
  Allocator() noexcept = default;
  template <class U>
  Allocator(const Allocator<U>& /*other*/) noexcept {}  // NOLINT: implicit, as allocators are
  template <class U>
  struct rebind {
    using other = Allocator<U>;
  };
};

template <class T, class U>
bool operator==(const Allocator<T>& /*a*/, const Allocator<U>& /*b*/) noexcept {
  return true;  // stateless: any instance frees what any other allocated
}

}  // namespace bioloc::ros1

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

namespace bioloc::ros1 {

using LaserScan = sensor_msgs::LaserScan_<Allocator<void>>;      ///< sensor_msgs/LaserScan
using PointCloud2 = sensor_msgs::PointCloud2_<Allocator<void>>;  ///< sensor_msgs/PointCloud2
using PointField = sensor_msgs::PointField_<Allocator<void>>;    ///< sensor_msgs/PointField
using Odometry = nav_msgs::Odometry_<Allocator<void>>;           ///< nav_msgs/Odometry
using TFMessage = tf2_msgs::TFMessage_<Allocator<void>>;         ///< tf2_msgs/TFMessage
using TransformStamped = geometry_msgs::TransformStamped_<Allocator<void>>;

}  // namespace bioloc::ros1
