// BagScanReader: a bag's scans (LaserScan, or PointCloud2 projected to a planar scan), each
// paired with the odometry interpolated at its stamp.
#include "bioloc/frontend/rosbag_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_sequence.hpp"
#include "rosbag_file.hpp"
#include "rosbag_frames.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
using detail::BagFile;

// A level mount within this much roll or pitch still gives a planar scan; a tilted LaserScan
// would need its bearings re-projected, which a planar localizer cannot do.
constexpr double kLevelTolerance = 0.5 * std::numbers::pi / 180.0;

std::string listTopics(const BagSummary& summary) {
  std::string out;
  for (const BagTopic& t : summary.topics) {
    out += (out.empty() ? "" : ", ") + t.name + " (" + t.type + ")";
  }
  return out.empty() ? "none" : out;
}

// The topic, which must exist and be of one of the types.
void requireTopic(const BagFile& bag, const std::string& name, const std::string& type,
                  const std::string& alias = {}) {
  const BagTopic* t = bag.topic(name);
  if (t == nullptr) {
    throw InputError(bag.path().string(),
                     "no topic " + name + " in the bag; its topics: " + listTopics(bag.summary()));
  }
  if (t->type != type && (alias.empty() || t->type != alias)) {
    throw InputError(bag.path().string(),
                     "topic " + name + " is " + t->type + ", expected " + type);
  }
}

// Refuses a stream whose header stamps decrease (equal stamps are allowed).
class StampOrder {
 public:
  StampOrder(const BagFile& bag, std::string topic) : bag_(bag), topic_(std::move(topic)) {}
  void check(double stamp, std::size_t index) {
    if (index > 1 && stamp < last_) {
      char text[160];
      std::snprintf(text, sizeof text, "timestamps go backwards (header stamp %.9f s after %.9f s)",
                    stamp, last_);
      throw InputError(bag_.path().string(),
                       "topic " + topic_ + ", message " + std::to_string(index) + ": " + text);
    }
    last_ = stamp;
  }

 private:
  const BagFile& bag_;
  std::string topic_;
  double last_ = 0.0;
};

Trajectory readOdometryTopic(const BagFile& bag, const std::string& topic) {
  requireTopic(bag, topic, ros_types::kOdometry);
  Trajectory out;
  BagFile::Cursor cursor = bag.messages(topic);
  StampOrder order(bag, topic);
  while (auto m = cursor.next()) {
    const auto& odom = std::get<detail::BagOdometry>(*m);
    order.check(odom.stamp, cursor.count());
    out.push_back({odom.stamp, detail::planarPose(odom.pose)});
  }
  if (out.empty()) throw InputError(bag.path().string(), "topic " + topic + " has no message");
  return out;
}

Trajectory readOdometryTf(const BagFile& bag, const BagSource& s) {
  requireTopic(bag, s.tf_topic, ros_types::kTFMessage, "tf/tfMessage");
  Trajectory out;
  std::vector<std::string> pairs;  // the frame pairs seen, for the error message
  BagFile::Cursor cursor = bag.messages(s.tf_topic);
  StampOrder order(bag, s.tf_topic + " (" + s.odom_frame + " -> " + s.base_frame + ")");
  while (auto m = cursor.next()) {
    for (const detail::BagTransform& t : std::get<detail::BagTransforms>(*m).transforms) {
      if (t.parent == s.odom_frame && t.child == s.base_frame) {
        order.check(t.stamp, cursor.count());
        out.push_back({t.stamp, detail::planarPose(t.transform)});
      } else if (pairs.size() < 20) {
        const std::string pair = t.parent + " -> " + t.child;
        if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
      }
    }
  }
  if (out.empty()) {
    std::string seen;
    for (const std::string& p : pairs) seen += (seen.empty() ? "" : ", ") + p;
    throw InputError(bag.path().string(),
                     "topic " + s.tf_topic + ": no transform " + s.odom_frame + " -> " +
                         s.base_frame + " (it holds " + (seen.empty() ? "none" : seen) +
                         "); set --odom-frame/--base-frame, or give --odom-topic");
  }
  return out;
}

detail::StaticFrames readStaticFrames(const BagFile& bag, const std::string& topic) {
  detail::StaticFrames frames;
  if (bag.topic(topic) == nullptr) return frames;
  requireTopic(bag, topic, ros_types::kTFMessage, "tf/tfMessage");
  BagFile::Cursor cursor = bag.messages(topic);
  while (auto m = cursor.next()) {
    for (const detail::BagTransform& t : std::get<detail::BagTransforms>(*m).transforms) {
      frames.add(t);
    }
  }
  return frames;
}

void checkFinite(const std::string& what, double value) {
  if (!std::isfinite(value)) throw ConfigError(what + " must be finite");
}

}  // namespace

void validateBagSource(const BagSource& s) {
  if (s.scan_topic.empty() == s.cloud_topic.empty()) {
    throw ConfigError(
        "give one of --scan-topic (sensor_msgs/LaserScan) and --cloud-topic "
        "(sensor_msgs/PointCloud2)");
  }
  if (s.odom_topic.empty() && (s.odom_frame.empty() || s.base_frame.empty())) {
    throw ConfigError("--odom-frame and --base-frame must not be empty");
  }
  if (s.sensor_pose) {
    const PoseRPY& p = *s.sensor_pose;
    for (const double v : {p.x, p.y, p.z, p.roll, p.pitch, p.yaw}) checkFinite("--sensor-pose", v);
  }
  if (!s.cloud_topic.empty()) {
    // The projection's own checks, on an empty cloud: bad parameters fail now, not at the
    // first cloud after the odometry has been read.
    (void)projectCloud({}, s.projection);
  }
}

struct BagScanReader::Impl {
  BagSource source;
  std::unique_ptr<BagFile> bag;
  std::optional<BagFile::Cursor> cursor;
  std::string topic;
  StampOrder order;
  Trajectory odometry;
  detail::StaticFrames static_frames;
  bool mounted = false;
  BagReadStats stats;

  Impl(const fs::path& path, const BagSource& s)
      : source(s),
        bag(std::make_unique<BagFile>(path)),
        topic(s.scan_topic.empty() ? s.cloud_topic : s.scan_topic),
        order(*bag, topic) {}

  // The mount of the first scan's frame: --sensor-pose, the same frame as the robot's, or
  // the tf_static chain.
  void mount(const std::string& frame) {
    stats.sensor_frame = frame;
    mounted = true;
    if (source.sensor_pose) {
      stats.mount = *source.sensor_pose;
      stats.mount_source = "--sensor-pose";
      return;
    }
    if (frame.empty() || frame == source.base_frame) {
      stats.mount_source = "same frame as " + source.base_frame;
      return;
    }
    Eigen::Isometry3d pose;
    if (!static_frames.lookup(source.base_frame, frame, pose)) {
      throw InputError(bag->path().string(), "topic " + source.tf_static_topic +
                                                 ": no transform chain from " + source.base_frame +
                                                 " to the sensor frame " + frame + " of " + topic +
                                                 " (it holds " + static_frames.describe() +
                                                 "); give --sensor-pose or --base-frame");
    }
    stats.mount = detail::toPoseRPY(pose);
    stats.mount_source = source.tf_static_topic + " " + source.base_frame + " -> " + frame;
  }

  LaserScan toScan(const detail::BagLaserScan& m) {
    const PoseRPY& p = stats.mount;
    if (std::abs(p.roll) > kLevelTolerance || std::abs(p.pitch) > kLevelTolerance) {
      throw InputError(bag->path().string(),
                       "topic " + topic + ": the sensor frame " + stats.sensor_frame +
                           " is tilted (roll " + std::to_string(p.roll) + ", pitch " +
                           std::to_string(p.pitch) +
                           " rad); a LaserScan must be mounted level (or give --sensor-pose)");
    }
    const LaserScan& s = m.scan;
    for (const double v : {s.angle_min, s.angle_increment, s.range_min, s.range_max}) {
      if (!std::isfinite(v)) {
        throw InputError(bag->path().string(), "topic " + topic + ", message " +
                                                   std::to_string(cursor->count()) +
                                                   ": non-finite scan geometry");
      }
    }
    LaserScan out = s;
    out.sensor_offset = {p.x, p.y, p.yaw};
    return out;
  }

  LaserScan toScan(const detail::BagPointCloud& m) {
    Cloud3D points;
    try {
      points = detail::decodePointCloud2(m);
    } catch (const std::invalid_argument& e) {
      throw InputError(bag->path().string(), "topic " + topic + ", message " +
                                                 std::to_string(cursor->count()) + ": " + e.what());
    }
    CloudProjectionParams projection = source.projection;
    projection.mount = stats.mount;
    ProjectionStats s;
    LaserScan scan = projectCloud(points, projection, &s);
    scan.stamp = m.stamp;
    ProjectionStats& t = stats.projection;
    t.input += s.input;
    t.non_finite += s.non_finite;
    t.ground += s.ground;
    t.outside_band += s.outside_band;
    t.binning_input += s.binning_input;
    t.outside_fov += s.outside_fov;
    t.outside_range += s.outside_range;
    t.binned += s.binned;
    t.filled_beams += s.filled_beams;
    return scan;
  }
};

BagScanReader::BagScanReader(const fs::path& bag, const BagSource& source) {
  validateBagSource(source);
  impl_ = std::make_unique<Impl>(bag, source);
  Impl& r = *impl_;
  if (!source.scan_topic.empty()) {
    requireTopic(*r.bag, source.scan_topic, ros_types::kLaserScan);
  } else {
    requireTopic(*r.bag, source.cloud_topic, ros_types::kPointCloud2);
  }
  r.odometry = source.odom_topic.empty() ? readOdometryTf(*r.bag, source)
                                         : readOdometryTopic(*r.bag, source.odom_topic);
  r.stats.odometry_samples = r.odometry.size();
  if (!source.sensor_pose) r.static_frames = readStaticFrames(*r.bag, source.tf_static_topic);
  r.cursor.emplace(r.bag->messages(r.topic));
}

BagScanReader::~BagScanReader() = default;
BagScanReader::BagScanReader(BagScanReader&&) noexcept = default;
BagScanReader& BagScanReader::operator=(BagScanReader&&) noexcept = default;

std::optional<BagScan> BagScanReader::next() {
  Impl& r = *impl_;
  while (auto m = r.cursor->next()) {
    ++r.stats.scan_messages;
    const double stamp = std::visit(
        [](const auto& x) -> double {
          if constexpr (requires { x.stamp; }) return x.stamp;
          return 0.0;
        },
        *m);
    r.order.check(stamp, r.cursor->count());
    const std::optional<Pose2D> odometry = odometryAt(r.odometry, stamp);
    if (!r.mounted) {
      const auto* laser = std::get_if<detail::BagLaserScan>(&*m);
      const auto* cloud = std::get_if<detail::BagPointCloud>(&*m);
      r.mount(laser != nullptr ? laser->frame : cloud != nullptr ? cloud->frame : std::string());
    }
    if (!odometry) {
      ++r.stats.without_odometry;
      continue;
    }
    BagScan out;
    if (const auto* laser = std::get_if<detail::BagLaserScan>(&*m)) {
      out.scan = r.toScan(*laser);
    } else {
      out.scan = r.toScan(std::get<detail::BagPointCloud>(*m));
    }
    out.odometry = *odometry;
    ++r.stats.scans;
    return out;
  }
  return std::nullopt;
}

const Trajectory& BagScanReader::odometry() const { return impl_->odometry; }
const BagReadStats& BagScanReader::stats() const { return impl_->stats; }
const fs::path& BagScanReader::path() const { return impl_->bag->path(); }

}  // namespace bioloc
