// The only translation unit that includes rosbag: opening a bag, its index, and decoding
// the message types bioloc reads into the plain structs of rosbag_file.hpp.
#include "rosbag_file.hpp"

#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <string>
#include <system_error>
#include <utility>

#include "bioloc/core/error.hpp"
#include "ros_message_types.hpp"
#include "rosbag_structure.hpp"

namespace bioloc::detail {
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

// Readable without a hang: a FIFO or a device would block or never end.
void refuseNonRegular(const fs::path& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || !fs::exists(s)) throw InputError(path.string(), "cannot open: no such file");
  if (!fs::is_regular_file(s)) throw InputError(path.string(), "not a regular file");
}

}  // namespace

std::string normalizeFrame(const std::string& frame) {
  return !frame.empty() && frame.front() == '/' ? frame.substr(1) : frame;
}

struct BagFile::Impl {
  rosbag::Bag bag;
};

struct BagFile::Cursor::Impl {
  fs::path path;
  std::string topic, type;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  std::size_t count = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path.string(),
                     "topic " + topic + ", message " + std::to_string(count) + ": " + what);
  }
};

BagFile::BagFile(const fs::path& path) : path_(path), impl_(std::make_unique<Impl>()) {
  // rosbag reports some problems through console_bridge as well as by throwing; the
  // exception is what bioloc reports, on one line.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  refuseNonRegular(path);
  checkBagStructure(path);  // before rosbag, which trusts lengths and offsets
  // Every rosbag::Bag loads its encryption plugin library through pluginlib (dlopen) and
  // unloads it when destroyed: tens of milliseconds per bag, most of a small bag's reading
  // time. One Bag that lives as long as the process keeps the library loaded for the others.
  static const rosbag::Bag* const keep_plugins_loaded = new rosbag::Bag();
  (void)keep_plugins_loaded;
  try {
    impl_->bag.open(path.string(), rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException&) {
    throw InputError(path.string(),
                     "unindexed bag (its recording was cut off); `rosbag reindex` repairs it");
  } catch (const std::exception& e) {
    throw InputError(path.string(),
                     std::string("not a readable ROS bag (truncated or corrupt?): ") + e.what());
  }
  try {
    rosbag::View all(impl_->bag);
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
      rosbag::View one(impl_->bag, rosbag::TopicQuery(name));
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
  } catch (const std::exception& e) {
    throw InputError(path.string(), std::string("corrupt bag index: ") + e.what());
  }
}

BagFile::~BagFile() = default;

const BagTopic* BagFile::topic(const std::string& name) const {
  for (const BagTopic& t : summary_.topics) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

BagFile::Cursor BagFile::messages(const std::string& topic) const {
  const BagTopic* t = this->topic(topic);
  if (t == nullptr) throw std::logic_error("BagFile::messages: no topic " + topic);
  auto impl = std::make_unique<Cursor::Impl>();
  impl->path = path_;
  impl->topic = topic;
  impl->type = t->type;
  try {
    impl->view = std::make_unique<rosbag::View>(impl_->bag, rosbag::TopicQuery(topic));
    impl->it = impl->view->begin();
  } catch (const std::exception& e) {
    impl->fail(std::string("cannot be read (truncated or corrupt bag?): ") + e.what());
  }
  return Cursor(std::move(impl));
}

BagFile::Cursor::Cursor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BagFile::Cursor::~Cursor() = default;
BagFile::Cursor::Cursor(Cursor&&) noexcept = default;
BagFile::Cursor& BagFile::Cursor::operator=(Cursor&&) noexcept = default;

std::size_t BagFile::Cursor::count() const { return impl_->count; }

std::optional<BagMessage> BagFile::Cursor::next() {
  Impl& c = *impl_;
  try {
    if (c.it == c.view->end()) return std::nullopt;
    ++c.count;
    const rosbag::MessageInstance& m = *c.it;
    std::optional<BagMessage> out;
    if (c.type == ros_types::kLaserScan) {
      out = instantiate<ros1::LaserScan>(m);
    } else if (c.type == ros_types::kPointCloud2) {
      out = instantiate<ros1::PointCloud2>(m);
    } else if (c.type == ros_types::kOdometry) {
      out = instantiate<ros1::Odometry>(m);
    } else if (c.type == ros_types::kTFMessage || c.type == "tf/tfMessage") {
      out = instantiate<ros1::TFMessage>(m);  // tf/tfMessage: the same definition and MD5
    } else {
      c.fail("type " + c.type + " is not one bioloc reads");
    }
    ++c.it;
    return out;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    c.fail(std::string("does not decode (truncated or corrupt bag?): ") + e.what());
  }
}

}  // namespace bioloc::detail
