#pragma once

// The one door to librosbag-storage: a bag's index and its messages, decoded into plain
// structs. Only rosbag_file.cpp includes ROS headers (they pull in boost); everything
// above it is ROS-free.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/frontend/cloud_types.hpp"
#include "bioloc/frontend/rosbag_reader.hpp"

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

/// A frame name without the leading '/' of ROS 1's older tf ("/base_link" is "base_link").
std::string normalizeFrame(const std::string& frame);

/// Points of a PointCloud2 (x, y, z as float32 or float64, any endianness), in the
/// cloud's frame; NaN points are kept (consumers skip them).
/// @throws std::invalid_argument with a short reason for an inconsistent layout.
Cloud3D decodePointCloud2(const BagPointCloud& cloud);

/// An opened bag.
class BagFile {
 public:
  /// Opens the bag and reads its index.
  /// @throws InputError naming the file (not a bag, truncated, unindexed, ...).
  explicit BagFile(const std::filesystem::path& path);
  ~BagFile();
  BagFile(const BagFile&) = delete;
  BagFile& operator=(const BagFile&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] const BagSummary& summary() const { return summary_; }
  /// The topic of that name, or null.
  [[nodiscard]] const BagTopic* topic(const std::string& name) const;

  /// The messages of one topic in bag (record time) order, decoded by the topic's type
  /// (one of ros_types).
  class Cursor {
   public:
    ~Cursor();
    Cursor(Cursor&&) noexcept;
    Cursor& operator=(Cursor&&) noexcept;
    /// The next message, or nullopt at the end.
    /// @throws InputError "FILE: topic T, message N: ..." when it does not decode.
    std::optional<BagMessage> next();
    /// Messages returned so far (the 1-based index of the last one).
    [[nodiscard]] std::size_t count() const;

   private:
    friend class BagFile;
    struct Impl;
    explicit Cursor(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
  };

  /// A cursor over `topic`, which must exist and be of a type in ros_types.
  [[nodiscard]] Cursor messages(const std::string& topic) const;

 private:
  struct Impl;
  std::filesystem::path path_;
  std::unique_ptr<Impl> impl_;
  BagSummary summary_;
};

}  // namespace bioloc::detail
