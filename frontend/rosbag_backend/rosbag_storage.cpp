// The only translation unit that includes rosbag: opening a bag, its index, and decoding
// the message types bioloc reads into the plain structs of rosbag_messages.hpp. This is the
// bag backend (rosbag_backend.hpp): the module libbioloc_rosbag.so in a shared build.
#include "rosbag_backend.hpp"

#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>

#include <cmath>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "bioloc/core/error.hpp"
#include "ros_message_types.hpp"
#include "rosbag_structure.hpp"

namespace bioloc::detail {

// The never-destroyed rosbag::Bag of RosbagStorage's constructor. Of external linkage, so that
// the compiler keeps the pointer and a leak checker sees the bag as reachable (a function's
// static that is never read is optimized away, and the bag reported as leaked).
rosbag::Bag* plugin_keeper = nullptr;

namespace {

namespace fs = std::filesystem;

// Seconds from a ROS stamp, through integer nanoseconds: for stamps of up to nine decimals
// (all of them, below 2^53 ns = 104 days) this is the double nearest the decimal value, so
// a stamp written from a double d reads back as d, and equal stamps stay equal.
double seconds(const ros::Time& t) {
  const auto ns = static_cast<std::int64_t>(t.sec) * 1000000000 + static_cast<std::int64_t>(t.nsec);
  return static_cast<double>(ns) / 1e9;
}

// A pose from a ROS position and orientation; the quaternion is normalized (recorders
// write them with float noise), and one that cannot be is refused.
template <class Vector, class Quaternion>
Eigen::Isometry3d isometry(const Vector& p, const Quaternion& q, const char* what) {
  Eigen::Quaterniond r(q.w, q.x, q.y, q.z);
  const double norm = r.norm();
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(norm) ||
      norm < 1e-6) {
    throw std::invalid_argument(std::string(what) +
                                " is not a pose (non-finite position or zero quaternion)");
  }
  r.coeffs() /= norm;
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r.toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return out;
}

// A frame name without the leading '/' of ROS 1's older tf ("/base_link" is "base_link").
std::string normalizeFrame(const std::string& frame) {
  return !frame.empty() && frame.front() == '/' ? frame.substr(1) : frame;
}

std::string str(const auto& ros_string) {
  return std::string(ros_string.begin(), ros_string.end());
}

BagLaserScan decode(const ros1::LaserScan& m) {
  BagLaserScan out;
  out.stamp = seconds(m.header.stamp);
  out.frame = normalizeFrame(str(m.header.frame_id));
  out.scan.stamp = out.stamp;
  out.scan.angle_min = m.angle_min;
  out.scan.angle_increment = m.angle_increment;
  out.scan.range_min = m.range_min;
  out.scan.range_max = m.range_max;
  out.scan.ranges.assign(m.ranges.begin(), m.ranges.end());
  return out;
}

BagPointCloud decode(const ros1::PointCloud2& m) {
  BagPointCloud out;
  out.stamp = seconds(m.header.stamp);
  out.frame = normalizeFrame(str(m.header.frame_id));
  out.height = m.height;
  out.width = m.width;
  out.point_step = m.point_step;
  out.row_step = m.row_step;
  out.big_endian = m.is_bigendian != 0;
  for (const auto& f : m.fields) out.fields.push_back({str(f.name), f.offset, f.datatype, f.count});
  out.data.assign(m.data.begin(), m.data.end());
  return out;
}

BagOdometry decode(const ros1::Odometry& m) {
  BagOdometry out;
  out.stamp = seconds(m.header.stamp);
  out.frame = normalizeFrame(str(m.header.frame_id));
  out.child = normalizeFrame(str(m.child_frame_id));
  out.pose = isometry(m.pose.pose.position, m.pose.pose.orientation, "the odometry pose");
  return out;
}

BagTransforms decode(const ros1::TFMessage& m) {
  BagTransforms out;
  for (const auto& t : m.transforms) {
    BagTransform b;
    b.stamp = seconds(t.header.stamp);
    b.parent = normalizeFrame(str(t.header.frame_id));
    b.child = normalizeFrame(str(t.child_frame_id));
    b.transform = isometry(t.transform.translation, t.transform.rotation, "a transform");
    out.transforms.push_back(std::move(b));
  }
  return out;
}

// Instantiates a message of type M, refusing one whose definition differs from M's.
template <class M>
BagMessage instantiate(const rosbag::MessageInstance& m) {
  const boost::shared_ptr<M> message = m.instantiate<M>();
  if (!message) {
    throw std::invalid_argument(
        "its definition differs from " + std::string(ros::message_traits::DataType<M>::value()) +
        "'s (MD5 " + m.getMD5Sum() + ", expected " + ros::message_traits::MD5Sum<M>::value() + ")");
  }
  return decode(*message);
}

// The messages of one topic through a rosbag::View.
class RosbagStream final : public BagMessageStream {
 public:
  RosbagStream(const rosbag::Bag& bag, const std::string& topic, BagMessageKind kind)
      : view_(bag, rosbag::TopicQuery(topic)), it_(view_.begin()), kind_(kind) {}

  std::optional<BagMessage> next() override {
    if (it_ == view_.end()) return std::nullopt;
    const rosbag::MessageInstance& m = *it_;
    std::optional<BagMessage> out = decode(m);
    ++it_;
    return out;
  }

 private:
  [[nodiscard]] BagMessage decode(const rosbag::MessageInstance& m) const {
    switch (kind_) {
      case BagMessageKind::kLaserScan:
        return instantiate<ros1::LaserScan>(m);
      case BagMessageKind::kPointCloud2:
        return instantiate<ros1::PointCloud2>(m);
      case BagMessageKind::kOdometry:
        return instantiate<ros1::Odometry>(m);
      case BagMessageKind::kTFMessage:
        return instantiate<ros1::TFMessage>(m);
    }
    throw std::logic_error("RosbagStream: unknown message kind");
  }

  rosbag::View view_;
  rosbag::View::iterator it_;
  BagMessageKind kind_;
};

// An open rosbag::Bag and its index.
class RosbagStorage final : public BagStorage {
 public:
  explicit RosbagStorage(const fs::path& path);

  [[nodiscard]] const BagSummary& summary() const override { return summary_; }
  [[nodiscard]] std::unique_ptr<BagMessageStream> messages(const std::string& topic,
                                                           BagMessageKind kind) const override {
    return std::make_unique<RosbagStream>(bag_, topic, kind);
  }

 private:
  void readIndex();

  rosbag::Bag bag_;
  BagSummary summary_;
};

RosbagStorage::RosbagStorage(const fs::path& path) {
  // rosbag reports some problems through console_bridge as well as by throwing; the
  // exception is what bioloc reports, on one line.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  checkBagStructure(path);  // before rosbag, which trusts lengths and offsets
  // Every rosbag::Bag loads its encryption plugin library through pluginlib (dlopen) and
  // unloads it when destroyed: tens of milliseconds per bag, most of a small bag's reading
  // time. One Bag that lives as long as the process keeps the library loaded for the others.
  static const bool kept = [] {
    plugin_keeper = new rosbag::Bag();
    return true;
  }();
  (void)kept;
  try {
    bag_.open(path.string(), rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException&) {
    throw InputError(path.string(),
                     "unindexed bag (its recording was cut off); `rosbag reindex` repairs it");
  } catch (const std::exception& e) {
    throw InputError(path.string(),
                     std::string("not a readable ROS bag (truncated or corrupt?): ") + e.what());
  }
  try {
    readIndex();
  } catch (const std::exception& e) {
    throw InputError(path.string(), std::string("corrupt bag index: ") + e.what());
  }
}

void RosbagStorage::readIndex() {
  rosbag::View all(bag_);
  std::map<std::string, BagTopic> topics;
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    BagTopic& t = topics[c->topic];
    t.name = c->topic;
    if (t.type.empty()) {
      t.type = c->datatype;
    } else if (t.type != c->datatype) {
      t.type += "|" + c->datatype;  // two publishers of different types: no type matches
    }
  }
  for (auto& [name, t] : topics) {
    rosbag::View one(bag_, rosbag::TopicQuery(name));
    t.messages = one.size();
    if (t.messages > 0) {
      t.first_stamp = seconds(one.getBeginTime());
      t.last_stamp = seconds(one.getEndTime());
    }
    summary_.topics.push_back(t);
  }
  summary_.messages = all.size();
  if (summary_.messages > 0) {
    summary_.start = seconds(all.getBeginTime());
    summary_.end = seconds(all.getEndTime());
  }
}

std::unique_ptr<BagStorage> openBag(const fs::path& path) {
  return std::make_unique<RosbagStorage>(path);
}

}  // namespace
}  // namespace bioloc::detail

const bioloc::detail::BagBackend* bioloc_rosbag_backend() {
  static const bioloc::detail::BagBackend backend{bioloc::detail::kBagBackendInterface,
                                                  BIOLOC_VERSION, &bioloc::detail::openBag};
  return &backend;
}
