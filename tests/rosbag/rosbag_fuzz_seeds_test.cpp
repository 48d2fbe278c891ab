// The fuzz target's seeds (tests/fuzz/corpus/fuzz_rosbag): small valid bags, one per way a
// bag feeds bioloc, each under the 8 KiB fuzz.sh gives an input. This test checks they read
// back as intended; BIOLOC_FUZZ_SEEDS=DIR writes them to DIR to refresh the corpus.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bioloc/frontend/rosbag_reader.hpp"
#include "rosbag/bag_writing.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

LaserScan threeBeams(double t) {
  LaserScan s;
  s.stamp = t;
  s.angle_min = -1.0;
  s.angle_increment = 1.0;
  s.range_max = 5.0;
  s.ranges = {1.0f, 2.0f, NAN};
  return s;
}

void writeSeed(const fs::path& path, bool tf, bool cloud, rosbag::compression::CompressionType c) {
  rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
  bag.setCompression(c);
  if (tf) {
    ros1::TFMessage mount;
    mount.transforms.push_back(test::transform(0, "base_link", "laser", {0.2, 0, 0.1}, 0.3));
    bag.write("/tf_static", test::recordTime(0), mount, test::compactConnection<ros1::TFMessage>());
  }
  for (int k = 0; k < 3; ++k) {
    const double t = k;
    if (tf) {
      ros1::TFMessage m;
      m.transforms.push_back(test::transform(t, "odom", "base_link", {0.5 * k, 0, 0.1 * k}));
      bag.write("/tf", test::recordTime(t), m, test::compactConnection<ros1::TFMessage>());
    } else {
      bag.write("/odom", test::recordTime(t), test::odometryMessage(t, {0.5 * k, 0, 0.1 * k}),
                test::compactConnection<ros1::Odometry>());
    }
    if (cloud) {
      bag.write("/points", test::recordTime(t + 0.5),
                test::cloudMessage(t + 0.5, tf ? "laser" : "base_link",
                                   {{1.0f, 0.0f, 0.5f}, {0.0f, 2.0f, 0.5f}, {-1.0f, -1.0f, 0.2f}}),
                test::compactConnection<ros1::PointCloud2>());
    } else {
      bag.write("/scan", test::recordTime(t + 0.5),
                test::scanMessage(threeBeams(t + 0.5), tf ? "laser" : "base_link"),
                test::compactConnection<ros1::LaserScan>());
    }
  }
}

TEST(RosbagFuzzSeeds, SmallBagsThatReadBack) {
  test::ScratchDir scratch;
  const char* out = std::getenv("BIOLOC_FUZZ_SEEDS");
  const fs::path dir = out != nullptr ? fs::path(out) : scratch.path();
  fs::create_directories(dir);
  struct Seed {
    const char* name;
    bool tf, cloud;
    rosbag::compression::CompressionType compression;
  };
  for (const Seed& s : {Seed{"scan-odom.bag", false, false, rosbag::compression::Uncompressed},
                        Seed{"scan-tf.bag", true, false, rosbag::compression::Uncompressed},
                        Seed{"cloud-odom.bag", false, true, rosbag::compression::Uncompressed},
                        Seed{"cloud-tf-lz4.bag", true, true, rosbag::compression::LZ4},
                        Seed{"scan-odom-bz2.bag", false, false, rosbag::compression::BZ2}}) {
    const fs::path path = dir / s.name;
    writeSeed(path, s.tf, s.cloud, s.compression);
    EXPECT_LE(fs::file_size(path), 8192U) << s.name;
    BagSource source;
    (s.cloud ? source.cloud_topic : source.scan_topic) = s.cloud ? "/points" : "/scan";
    if (!s.tf) source.odom_topic = "/odom";
    BagScanReader reader(path, source);
    std::size_t scans = 0;
    while (auto scan = reader.next()) {
      ++scans;
      if (s.tf && !s.cloud) {
        EXPECT_NEAR(scan->scan.sensor_offset.theta, 0.1, 1e-9) << s.name;
      }
    }
    EXPECT_EQ(scans, 2U) << s.name;  // the third is after the last odometry sample
    EXPECT_EQ(reader.stats().without_odometry, 1U) << s.name;
  }
}

}  // namespace
}  // namespace bioloc
