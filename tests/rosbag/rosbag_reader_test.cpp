// BagScanReader on small hand-written bags: pairing by interpolation, skipped scans, frames
// and mounts, and every kind of bad bag as one InputError naming the file (and the topic).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <tuple>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/rosbag_reader.hpp"
#include "rosbag/bag_writing.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

LaserScan fourBeams(double stamp) {
  LaserScan s;
  s.stamp = stamp;
  s.angle_min = -1.5;
  s.angle_increment = 1.0;
  s.range_min = 0.1;
  s.range_max = 10.0;
  s.ranges = {1.0f, 2.0f, 3.0f, 4.0f};
  return s;
}

// Odometry at 1 s and 2 s; scans at 0.5, 1.25, 2 and 2.5 s (the first and last have no
// odometry around them).
void writePairingBag(const fs::path& path, const std::string& frame = "base_link") {
  rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
  bag.write("/odom", test::recordTime(1.0), test::odometryMessage(1.0, {0.0, 0.0, 3.0}));
  bag.write("/odom", test::recordTime(2.0), test::odometryMessage(2.0, {1.0, 2.0, -3.0}));
  for (const double t : {0.5, 1.25, 2.0, 2.5}) {
    bag.write("/scan", test::recordTime(t), test::scanMessage(fourBeams(t), frame));
  }
}

BagSource scanAndOdom() {
  BagSource s;
  s.scan_topic = "/scan";
  s.odom_topic = "/odom";
  return s;
}

// Reads every scan; returns the error message ("" when none).
std::string readAll(const fs::path& bag, const BagSource& source) {
  try {
    BagScanReader reader(bag, source);
    while (reader.next()) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class RosbagReader : public ::testing::Test {
 protected:
  fs::path file(const std::string& name) const { return scratch_.path() / name; }
  test::ScratchDir scratch_;
};

TEST_F(RosbagReader, InterpolatesOdometryAtEachScanAndSkipsScansOutsideIt) {
  writePairingBag(file("pairing.bag"));
  BagScanReader reader(file("pairing.bag"), scanAndOdom());
  const auto a = reader.next();
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->scan.stamp, 1.25);
  // A quarter of the way, the heading along the shorter arc through pi (not the nearest
  // sample, which would be x = 0).
  EXPECT_NEAR(a->odometry.x, 0.25, 1e-12);
  EXPECT_NEAR(a->odometry.y, 0.5, 1e-12);
  EXPECT_NEAR(std::abs(a->odometry.theta), 3.0 + 0.25 * (2 * M_PI - 6.0), 1e-12);
  ASSERT_EQ(a->scan.ranges.size(), 4U);
  EXPECT_EQ(a->scan.ranges[2], 3.0f);
  EXPECT_DOUBLE_EQ(a->scan.angle_min, -1.5);
  const auto b = reader.next();
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->odometry.x, 1.0, 1e-12);  // at the last sample's stamp exactly
  EXPECT_FALSE(reader.next());
  EXPECT_EQ(reader.stats().scan_messages, 4U);
  EXPECT_EQ(reader.stats().scans, 2U);
  EXPECT_EQ(reader.stats().without_odometry, 2U);
  EXPECT_EQ(reader.stats().odometry_samples, 2U);
}

TEST_F(RosbagReader, MountIsChainedThroughTfStatic) {
  {
    rosbag::Bag bag(file("mount.bag").string(), rosbag::bagmode::Write);
    ros1::TFMessage statics;
    statics.transforms.push_back(test::transform(0, "base_link", "mast", {0.1, 0.0, 0.0}, 0.3));
    statics.transforms.push_back(test::transform(0, "/mast", "laser", {0.1, 0.0, 0.5}, 0.2));
    bag.write("/tf_static", test::recordTime(0.0), statics);
    ros1::TFMessage odom;
    odom.transforms.push_back(test::transform(1.0, "odom", "base_link", {0, 0, 0}));
    bag.write("/tf", test::recordTime(1.0), odom);
    odom.transforms[0] = test::transform(2.0, "odom", "base_link", {1, 0, 0});
    bag.write("/tf", test::recordTime(2.0), odom);
    bag.write("/scan", test::recordTime(1.5), test::scanMessage(fourBeams(1.5), "laser"));
  }
  BagSource s;
  s.scan_topic = "/scan";
  BagScanReader reader(file("mount.bag"), s);
  const auto scan = reader.next();
  ASSERT_TRUE(scan);
  EXPECT_NEAR(scan->odometry.x, 0.5, 1e-12);
  EXPECT_NEAR(scan->scan.sensor_offset.x, 0.2, 1e-12);
  EXPECT_NEAR(scan->scan.sensor_offset.y, 0.0, 1e-12);
  EXPECT_NEAR(scan->scan.sensor_offset.theta, 0.5, 1e-12);
  EXPECT_NEAR(reader.stats().mount.z, 0.5, 1e-12);
  EXPECT_EQ(reader.stats().sensor_frame, "laser");

  // --sensor-pose wins over tf_static.
  s.sensor_pose = PoseRPY{-0.3, 0.1, 0.0, 0.0, 0.0, 1.0};
  BagScanReader given(file("mount.bag"), s);
  EXPECT_NEAR(given.next()->scan.sensor_offset.theta, 1.0, 1e-12);
  EXPECT_EQ(given.stats().mount_source, "--sensor-pose");

  // A frame the tree does not reach, and a tilted LaserScan, are refused.
  s.sensor_pose.reset();
  s.base_frame = "chassis";
  std::string e = readAll(file("mount.bag"), s);
  EXPECT_TRUE(contains(e, "chassis")) << e;  // no odometry odom -> chassis on /tf
  s.odom_frame = "odom";
  s.base_frame = "base_link";
  s.sensor_pose = PoseRPY{0, 0, 0, 0.3, 0, 0};
  e = readAll(file("mount.bag"), s);
  EXPECT_TRUE(contains(e, "tilted")) << e;
}

TEST_F(RosbagReader, MissingMountNamesTheFrames) {
  writePairingBag(file("laser-frame.bag"), "laser");
  const std::string e = readAll(file("laser-frame.bag"), scanAndOdom());
  EXPECT_TRUE(contains(e, "laser-frame.bag")) << e;
  EXPECT_TRUE(contains(e, "no transform chain from base_link to the sensor frame laser")) << e;
}

TEST_F(RosbagReader, UnknownTopicListsTheTopicsThereAre) {
  writePairingBag(file("topics.bag"));
  BagSource s = scanAndOdom();
  s.scan_topic = "/laser";
  const std::string e = readAll(file("topics.bag"), s);
  EXPECT_TRUE(contains(e, "topics.bag: no topic /laser in the bag")) << e;
  EXPECT_TRUE(contains(e, "/odom (nav_msgs/Odometry)")) << e;
  EXPECT_TRUE(contains(e, "/scan (sensor_msgs/LaserScan)")) << e;
}

TEST_F(RosbagReader, WrongTypeOnATopicIsRefused) {
  writePairingBag(file("types.bag"));
  BagSource s = scanAndOdom();
  s.scan_topic = "/odom";
  std::string e = readAll(file("types.bag"), s);
  EXPECT_TRUE(contains(e, "topic /odom is nav_msgs/Odometry, expected sensor_msgs/LaserScan")) << e;
  s = scanAndOdom();
  s.odom_topic = "/scan";
  e = readAll(file("types.bag"), s);
  EXPECT_TRUE(contains(e, "topic /scan is sensor_msgs/LaserScan, expected nav_msgs/Odometry")) << e;
  s = scanAndOdom();
  s.scan_topic.clear();
  s.cloud_topic = "/scan";
  e = readAll(file("types.bag"), s);
  EXPECT_TRUE(contains(e, "expected sensor_msgs/PointCloud2")) << e;
}

// A publisher with another definition of the type (its MD5 differs): the message is not
// decoded as if it were ours.
TEST_F(RosbagReader, AnotherMessageDefinitionIsRefused) {
  {
    rosbag::Bag bag(file("md5.bag").string(), rosbag::bagmode::Write);
    bag.write("/odom", test::recordTime(1.0), test::odometryMessage(1.0, {}));
    bag.write("/odom", test::recordTime(2.0), test::odometryMessage(2.0, {}));
    auto header = test::compactConnection<ros1::LaserScan>();
    (*header)["md5sum"] = "0123456789abcdef0123456789abcdef";
    bag.write("/scan", test::recordTime(1.5), test::scanMessage(fourBeams(1.5), "base_link"),
              header);
  }
  const std::string e = readAll(file("md5.bag"), scanAndOdom());
  EXPECT_TRUE(contains(e, "md5.bag: topic /scan, message 1: ")) << e;
  EXPECT_TRUE(contains(e, "definition differs from sensor_msgs/LaserScan's")) << e;
}

// A PointCloud2 whose layout does not fit its data, or has no z.
TEST_F(RosbagReader, InconsistentCloudsNameTheMessage) {
  ros1::PointCloud2 short_data = test::cloudMessage(1.5, "base_link", {{1, 2, 3}, {4, 5, 6}});
  short_data.data.resize(20);
  ros1::PointCloud2 no_z = test::cloudMessage(1.6, "base_link", {{1, 2, 3}});
  no_z.fields.pop_back();
  for (const auto& [name, cloud, why] :
       {std::tuple{"short.bag", short_data, "fewer than height * row_step"},
        std::tuple{"no-z.bag", no_z, "no field z"}}) {
    {
      rosbag::Bag bag(file(name).string(), rosbag::bagmode::Write);
      bag.write("/odom", test::recordTime(1.0), test::odometryMessage(1.0, {}));
      bag.write("/odom", test::recordTime(2.0), test::odometryMessage(2.0, {}));
      bag.write("/points", test::recordTime(1.5), cloud);
    }
    BagSource s;
    s.cloud_topic = "/points";
    s.odom_topic = "/odom";
    const std::string e = readAll(file(name), s);
    EXPECT_TRUE(contains(e, std::string(name) + ": topic /points, message 1: ")) << e;
    EXPECT_TRUE(contains(e, why)) << e;
  }
}

TEST_F(RosbagReader, BackwardsTimestampsNameTheTopicAndMessage) {
  {
    rosbag::Bag bag(file("backwards.bag").string(), rosbag::bagmode::Write);
    bag.write("/odom", test::recordTime(1.0), test::odometryMessage(1.0, {}));
    bag.write("/odom", test::recordTime(3.0), test::odometryMessage(3.0, {}));
    // Recorded in order, stamped out of order (a sensor clock that jumped back).
    bag.write("/scan", test::recordTime(1.5), test::scanMessage(fourBeams(2.0), "base_link"));
    bag.write("/scan", test::recordTime(1.6), test::scanMessage(fourBeams(1.9), "base_link"));
  }
  const std::string e = readAll(file("backwards.bag"), scanAndOdom());
  EXPECT_TRUE(contains(e, "backwards.bag: topic /scan, message 2: timestamps go backwards")) << e;

  {
    rosbag::Bag bag(file("odom-backwards.bag").string(), rosbag::bagmode::Write);
    bag.write("/odom", test::recordTime(1.0), test::odometryMessage(2.0, {}));
    bag.write("/odom", test::recordTime(3.0), test::odometryMessage(1.0, {}));
    bag.write("/scan", test::recordTime(1.5), test::scanMessage(fourBeams(1.5), "base_link"));
  }
  const std::string o = readAll(file("odom-backwards.bag"), scanAndOdom());
  EXPECT_TRUE(contains(o, "topic /odom, message 2: timestamps go backwards")) << o;
}

TEST_F(RosbagReader, TfWithoutTheOdometryPairListsThePairs) {
  {
    rosbag::Bag bag(file("tf.bag").string(), rosbag::bagmode::Write);
    ros1::TFMessage tf;
    tf.transforms.push_back(test::transform(1.0, "map", "odom", {}));
    bag.write("/tf", test::recordTime(1.0), tf);
    bag.write("/scan", test::recordTime(1.0), test::scanMessage(fourBeams(1.0), "base_link"));
  }
  BagSource s;
  s.scan_topic = "/scan";
  const std::string e = readAll(file("tf.bag"), s);
  EXPECT_TRUE(contains(e, "topic /tf: no transform odom -> base_link (it holds map -> odom)")) << e;
}

// Cut a bag anywhere: an InputError naming the file, never a crash or a hang.
TEST_F(RosbagReader, TruncatedBagsAreInputErrors) {
  writePairingBag(file("whole.bag"));
  const std::string bytes = test::readBytes(file("whole.bag"));
  std::size_t refused_at_open = 0;
  for (std::size_t cut = 0; cut < bytes.size(); cut += 97) {
    test::writeBytes(file("cut.bag"), bytes.substr(0, cut));
    const std::string e = readAll(file("cut.bag"), scanAndOdom());
    EXPECT_TRUE(contains(e, "cut.bag: ")) << "cut at " << cut << ": " << e;
    refused_at_open += contains(e, "truncated") ? 1 : 0;
  }
  EXPECT_GT(refused_at_open, 0U);
}

// rosbag record writes the index when it closes the bag: a recording cut off has none, and
// its header says index_pos = 0.
TEST_F(RosbagReader, UnindexedBagSaysSo) {
  writePairingBag(file("indexed.bag"));
  std::string bytes = test::readBytes(file("indexed.bag"));
  const std::size_t at = bytes.find("index_pos=");
  ASSERT_NE(at, std::string::npos);
  std::memset(&bytes[at + 10], 0, 8);
  test::writeBytes(file("unindexed.bag"), bytes);
  const std::string e = readAll(file("unindexed.bag"), scanAndOdom());
  EXPECT_TRUE(contains(e, "unindexed.bag: unindexed bag")) << e;
  EXPECT_TRUE(contains(e, "rosbag reindex")) << e;
}

TEST_F(RosbagReader, NotABagAndNotAFile) {
  test::writeBytes(file("text.bag"), "ODOM 0 0 0 0 0 0 0 host 0\n");
  std::string e = readAll(file("text.bag"), scanAndOdom());
  EXPECT_TRUE(contains(e, "text.bag: not a ROS bag")) << e;
  fs::create_directory(file("dir.bag"));
  e = readAll(file("dir.bag"), scanAndOdom());
  EXPECT_TRUE(contains(e, "dir.bag: not a regular file")) << e;
  EXPECT_THROW(summarizeBag(file("missing.bag")), InputError);
}

TEST_F(RosbagReader, SourceIsCheckedBeforeTheBagIsRead) {
  BagSource s;
  EXPECT_THROW(validateBagSource(s), ConfigError);  // no scan topic
  s.scan_topic = "/scan";
  s.cloud_topic = "/points";
  EXPECT_THROW(validateBagSource(s), ConfigError);  // both
  s.cloud_topic.clear();
  s.sensor_pose = PoseRPY{NAN, 0, 0, 0, 0, 0};
  EXPECT_THROW(BagScanReader(file("never-opened.bag"), s), ConfigError);
  s.sensor_pose.reset();
  s.scan_topic.clear();
  s.cloud_topic = "/points";
  s.projection.binning.beams = 0;
  EXPECT_THROW(validateBagSource(s), ConfigError);
}

TEST_F(RosbagReader, SummaryListsTopicsCountsAndRates) {
  writePairingBag(file("summary.bag"));
  const BagSummary s = summarizeBag(file("summary.bag"));
  ASSERT_EQ(s.topics.size(), 2U);
  EXPECT_EQ(s.messages, 6U);
  EXPECT_EQ(s.topics[0].name, "/odom");
  EXPECT_EQ(s.topics[0].type, "nav_msgs/Odometry");
  EXPECT_EQ(s.topics[0].messages, 2U);
  EXPECT_NEAR(s.topics[0].rate(), 1.0, 1e-6);
  EXPECT_EQ(s.topics[1].name, "/scan");
  EXPECT_EQ(s.topics[1].messages, 4U);
  EXPECT_NEAR(s.topics[1].rate(), 1.5, 1e-6);  // 3 intervals over 2 s
  EXPECT_NEAR(s.end - s.start, 2.0, 1e-6);
}

}  // namespace
}  // namespace bioloc
