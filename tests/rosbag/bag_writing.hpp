#pragma once

// Test bags, written with the rosbag C++ API: from a CARMEN case (its ODOM and ROBOTLASER1
// lines), or message by message. The message types are frontend/src's (C++20-safe).

#include <rosbag/bag.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "ros_message_types.hpp"

namespace bioloc::test {

/// A ROS time from seconds (>= 0).
inline ros::Time rosTime(double t) { return ros::Time(t); }

/// rosbag refuses record times below 1 ns; header stamps may be 0.
inline ros::Time recordTime(double t) { return ros::Time(t) + ros::Duration(0, 1); }

inline geometry_msgs::Quaternion_<ros1::Allocator<void>> yawQuaternion(double yaw) {
  geometry_msgs::Quaternion_<ros1::Allocator<void>> q;
  q.x = 0;
  q.y = 0;
  q.z = std::sin(yaw / 2);
  q.w = std::cos(yaw / 2);
  return q;
}

inline ros1::Odometry odometryMessage(double t, const Pose2D& p) {
  ros1::Odometry m;
  m.header.stamp = rosTime(t);
  m.header.frame_id = "odom";
  m.child_frame_id = "base_link";
  m.pose.pose.position.x = p.x;
  m.pose.pose.position.y = p.y;
  m.pose.pose.orientation = yawQuaternion(p.theta);
  return m;
}

inline ros1::TransformStamped transform(double t, const std::string& parent,
                                        const std::string& child, const Pose2D& p, double z = 0.0) {
  ros1::TransformStamped m;
  m.header.stamp = rosTime(t);
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = p.x;
  m.transform.translation.y = p.y;
  m.transform.translation.z = z;
  m.transform.rotation = yawQuaternion(p.theta);
  return m;
}

inline ros1::LaserScan scanMessage(const LaserScan& s, const std::string& frame) {
  ros1::LaserScan m;
  m.header.stamp = rosTime(s.stamp);
  m.header.frame_id = frame;
  m.angle_min = static_cast<float>(s.angle_min);
  m.angle_increment = static_cast<float>(s.angle_increment);
  m.angle_max = static_cast<float>(s.angle_min +
                                   s.angle_increment * static_cast<double>(s.ranges.size() - 1));
  m.range_min = static_cast<float>(s.range_min);
  m.range_max = static_cast<float>(s.range_max);
  m.ranges.assign(s.ranges.begin(), s.ranges.end());
  return m;
}

/// How writeBagFromLog lays the case out.
struct CaseBagLayout {
  bool odom_topic = true;    ///< /odom (nav_msgs/Odometry) from the ODOM lines
  bool tf_odometry = false;  ///< /tf odom -> base_link from the ODOM lines
  std::string scan_topic = "/scan";
};

/// The case's ODOM lines as odometry and its ROBOTLASER1 lines as LaserScans in base_link
/// (the case's sensor offset is zero), in log order.
inline void writeBagFromLog(const std::filesystem::path& log, const std::filesystem::path& bag,
                            const CaseBagLayout& layout = {}) {
  rosbag::Bag out(bag.string(), rosbag::bagmode::Write);
  carmen::LogReader reader(log);
  while (auto m = reader.next()) {
    if (const auto* o = std::get_if<carmen::OdomMessage>(&*m)) {
      const double t = o->stamps.ipc;
      if (layout.odom_topic) out.write("/odom", recordTime(t), odometryMessage(t, o->pose));
      if (layout.tf_odometry) {
        ros1::TFMessage tf;
        tf.transforms.push_back(transform(t, "odom", "base_link", o->pose));
        out.write("/tf", recordTime(t), tf);
      }
    } else if (const auto* l = std::get_if<carmen::LaserMessage>(&*m)) {
      out.write(layout.scan_topic, recordTime(l->scan.stamp), scanMessage(l->scan, "base_link"));
    }
  }
  out.close();
}

/// Odometry on /odom and a five-beam scan on /scan (frame base_link) every 0.1 s for 2 s.
inline void writeSmallBag(const std::filesystem::path& path) {
  rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;
    bag.write("/odom", recordTime(t), odometryMessage(t, {0.01 * k, 0.0, 0.0}));
    LaserScan s;
    s.stamp = t;
    s.angle_min = -3.0;
    s.angle_increment = 1.5;
    s.range_max = 12.0;
    s.ranges = {1.0f, 2.0f, 1.5f, 0.8f, 2.2f};
    bag.write("/scan", recordTime(t), scanMessage(s, "base_link"));
  }
}

/// A PointCloud2 of float32 x, y, z (16-byte points, as Velodyne drivers lay them out).
inline ros1::PointCloud2 cloudMessage(double t, const std::string& frame,
                                      const std::vector<Eigen::Vector3f>& points) {
  ros1::PointCloud2 m;
  m.header.stamp = rosTime(t);
  m.header.frame_id = frame;
  m.height = 1;
  m.width = static_cast<std::uint32_t>(points.size());
  m.point_step = 16;
  m.row_step = m.point_step * m.width;
  m.is_dense = 0;
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    ros1::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = ros1::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.data.resize(static_cast<std::size_t>(m.row_step));
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::memcpy(&m.data[16 * k], points[k].data(), 12);
  }
  return m;
}

}  // namespace bioloc::test

namespace bioloc::test {

/// A connection header without the message definition (rosbag record writes the full text,
/// a few kB per type; readers do not need it): bags small enough for a fuzzer's seeds.
template <class M>
boost::shared_ptr<ros::M_string> compactConnection() {
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::DataType<M>::value();
  (*header)["md5sum"] = ros::message_traits::MD5Sum<M>::value();
  (*header)["message_definition"] = "";
  (*header)["callerid"] = "/bioloc_test";
  (*header)["latching"] = "0";
  return header;
}

}  // namespace bioloc::test
