#pragma once

// The messages of a bag as plain structs: what the bag backend (librosbag-storage's side,
// frontend/rosbag_backend/) decodes and the ROS-free bag reader consumes.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "bioloc/core/laser_scan.hpp"

namespace bioloc::detail {

/// A LaserScan message: the geometry as recorded (float32 on the wire).
struct BagLaserScan {
  double stamp = 0.0;
  std::string frame;
  LaserScan scan;  // stamp set; sensor_offset zero
};

/// One field of a PointCloud2 (sensor_msgs/PointField).
struct BagPointField {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;  // PointField::FLOAT32 = 7, FLOAT64 = 8, ...
  std::uint32_t count = 0;
};

/// A PointCloud2 message, undecoded: decodePointCloud2 turns it into points.
struct BagPointCloud {
  double stamp = 0.0;
  std::string frame;
  std::uint32_t height = 0, width = 0, point_step = 0, row_step = 0;
  bool big_endian = false;
  std::vector<BagPointField> fields;
  std::vector<std::uint8_t> data;
};

/// A nav_msgs/Odometry message's pose.
struct BagOdometry {
  double stamp = 0.0;
  std::string frame, child;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// One transform of a TFMessage: child's pose in parent.
struct BagTransform {
  double stamp = 0.0;
  std::string parent, child;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
};

/// The transforms of one TFMessage.
struct BagTransforms {
  std::vector<BagTransform> transforms;
};

using BagMessage = std::variant<BagLaserScan, BagPointCloud, BagOdometry, BagTransforms>;

/// Which decoder a topic's messages go through (one per BagMessage alternative).
enum class BagMessageKind { kLaserScan, kPointCloud2, kOdometry, kTFMessage };

}  // namespace bioloc::detail
