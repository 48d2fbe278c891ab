#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/trajectory.hpp"
#include "bioloc/frontend/cloud_projection.hpp"
#include "bioloc/frontend/cloud_types.hpp"

/// ROS 1 bags (format 2.0, as rosbag record writes them), read through Debian's
/// librosbag-storage. No ROS type or header appears here: the bag's messages come out as
/// bioloc's LaserScan, Pose2D and Cloud3D.
namespace bioloc {

/// @brief The message types a bag reader understands, by their ROS names.
namespace ros_types {
inline constexpr const char* kLaserScan = "sensor_msgs/LaserScan";
inline constexpr const char* kPointCloud2 = "sensor_msgs/PointCloud2";
inline constexpr const char* kOdometry = "nav_msgs/Odometry";
inline constexpr const char* kTFMessage = "tf2_msgs/TFMessage";  ///< also read: tf/tfMessage
}  // namespace ros_types

/// @brief One topic of a bag, as its index describes it.
struct BagTopic {
  std::string name;          ///< e.g. "/scan"
  std::string type;          ///< ROS data type, e.g. "sensor_msgs/LaserScan"
  std::size_t messages = 0;  ///< messages recorded on it
  double first_stamp = 0.0;  ///< s, record time of the first message (the bag's clock)
  double last_stamp = 0.0;   ///< s, record time of the last message
  /// @brief Messages per second over the recorded span; 0 with fewer than two messages.
  [[nodiscard]] double rate() const;
};

/// @brief What `bioloc info FILE.bag` prints.
struct BagSummary {
  std::size_t messages = 0;      ///< over all topics
  double start = 0.0;            ///< s, record time of the first message
  double end = 0.0;              ///< s, record time of the last message
  std::vector<BagTopic> topics;  ///< sorted by name
};

/// @brief Opens a bag and reads its index (not its messages).
/// @throws InputError naming the file: not a bag, truncated, unindexed (cut off while
/// recording: `rosbag reindex` repairs it), or another format version.
BagSummary summarizeBag(const std::filesystem::path& bag);

/// @brief Where in a bag the scans, the odometry and the sensor mounting come from.
struct BagSource {
  /// sensor_msgs/LaserScan topic; exactly one of scan_topic and cloud_topic is given.
  std::string scan_topic;
  /// sensor_msgs/PointCloud2 topic: each cloud is projected to a planar scan (projectCloud
  /// with `projection`, its mount replaced by the sensor's pose found as below).
  std::string cloud_topic;
  /// nav_msgs/Odometry topic; empty: odometry is the odom_frame -> base_frame transform on
  /// tf_topic.
  std::string odom_topic;
  std::string tf_topic = "/tf";                ///< tf2_msgs/TFMessage (or tf/tfMessage)
  std::string tf_static_topic = "/tf_static";  ///< the sensor mounting, unless sensor_pose
  std::string odom_frame = "odom";             ///< parent frame of the /tf odometry
  std::string base_frame = "base_link";        ///< the robot frame (odometry child, mount parent)
  /// The sensor's pose in base_frame; none: chained from tf_static_topic, base_frame to the
  /// scan's header frame (identity when they are the same frame).
  std::optional<PoseRPY> sensor_pose;
  CloudProjectionParams projection;  ///< cloud_topic only (its `mount` is ignored)
};

/// @brief Checks a BagSource before any file is read.
/// @throws ConfigError: neither or both of scan_topic and cloud_topic, an empty frame name,
/// a non-finite sensor pose, or invalid projection parameters (cloud_topic).
void validateBagSource(const BagSource& source);

/// @brief One scan of a bag, paired with the odometry at its stamp.
struct BagScan {
  LaserScan scan;   ///< stamp = header stamp; sensor_offset = the mount (x, y, yaw)
  Pose2D odometry;  ///< odometry interpolated at scan.stamp (odometryAt), never the nearest
};

/// @brief What a BagScanReader has seen.
struct BagReadStats {
  std::size_t scan_messages = 0;     ///< messages read on the scan or cloud topic
  std::size_t scans = 0;             ///< returned, each with its odometry
  std::size_t without_odometry = 0;  ///< skipped: no odometry sample before and after
  std::size_t odometry_samples = 0;  ///< odometry poses read (topic or /tf)
  std::string sensor_frame;          ///< header frame of the first scan or cloud
  std::string mount_source;          ///< "--sensor-pose", the tf_static chain, or "same frame"
  PoseRPY mount;                     ///< the sensor's pose in base_frame
  ProjectionStats projection;        ///< cloud_topic: summed over the projected clouds
};

/// @brief Streams the scans of a bag in bag order, each paired with its odometry.
///
/// The constructor reads the whole odometry (topic or /tf) first, so that every scan can
/// be interpolated between the samples around it; a scan outside the odometry's time span
/// is skipped and counted (BagReadStats::without_odometry). Stamps are header stamps.
///
/// Every error is an InputError whose message names the file and, where it applies, the
/// topic (and the message's 1-based index on it): a topic missing from the bag (the message
/// lists the topics there are), a topic of another type, header stamps that go backwards
/// on the scan or odometry stream, a message that does not decode (a truncated chunk,
/// another message definition), no odometry at all, a sensor frame that tf_static does not
/// link to base_frame, a LaserScan mounted tilted (only level mounts are planar scans),
/// non-finite scan geometry.
class BagScanReader {
 public:
  /// @brief Opens the bag and reads its odometry and sensor mount.
  /// @throws ConfigError (validateBagSource) before the file is opened; InputError.
  BagScanReader(const std::filesystem::path& bag, const BagSource& source);
  ~BagScanReader();
  BagScanReader(BagScanReader&&) noexcept;
  BagScanReader& operator=(BagScanReader&&) noexcept;
  BagScanReader(const BagScanReader&) = delete;
  BagScanReader& operator=(const BagScanReader&) = delete;

  /// @brief The next scan with odometry, or nullopt at the end of the topic.
  std::optional<BagScan> next();
  /// @brief The odometry stream the scans are paired with, sorted by stamp.
  [[nodiscard]] const Trajectory& odometry() const;
  /// @brief Counts so far.
  [[nodiscard]] const BagReadStats& stats() const;
  /// @brief The bag being read.
  [[nodiscard]] const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bioloc
