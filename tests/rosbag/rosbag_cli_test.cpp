// The CLI on bags: `info FILE.bag`, `convert bag` and `localize --bag`, and a bad topic as
// one error line that lists the bag's topics, with nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "apps/cli_process.hpp"
#include "rosbag/bag_writing.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
using test::bioloc;
using test::contains;

class RosbagCli : public ::testing::Test {
 protected:
  void SetUp() override { test::writeSmallBag(bag_); }
  test::ScratchDir scratch_;
  fs::path bag_ = scratch_.path() / "small.bag";
  std::string map_ = test::bundled("sim-maze-tracking/map.yaml").string();
};

TEST_F(RosbagCli, InfoListsTopicsTypesCountsAndRates) {
  const auto r = bioloc({"info", bag_.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "/scan")) << r.output;
  EXPECT_TRUE(contains(r.output, "sensor_msgs/LaserScan")) << r.output;
  EXPECT_TRUE(contains(r.output, "nav_msgs/Odometry")) << r.output;
  EXPECT_TRUE(contains(r.output, "21 msgs")) << r.output;
  EXPECT_TRUE(contains(r.output, "10.00 Hz")) << r.output;
}

TEST_F(RosbagCli, UnknownTopicIsOneLineListingTheTopics) {
  const fs::path out = scratch_.path() / "est.tum";
  const auto r = bioloc({"localize", "--bag", bag_.string(), "--scan-topic", "/laser",
                         "--odom-topic", "/odom", "--map", map_, "--initial-pose",
                         "14.25,4.95,2.356", "--output", out.string(), "--quiet"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(test::isOneLineErrorNaming(r, "small.bag"));
  EXPECT_TRUE(contains(r.output, "/scan (sensor_msgs/LaserScan)")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RosbagCli, ConvertThenLocalize) {
  const fs::path log = scratch_.path() / "small.log";
  auto r = bioloc({"convert", "bag", bag_.string(), "--scan-topic", "/scan", "--odom-topic",
                   "/odom", "--output", log.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "21 of 21 paired with odometry")) << r.output;
  const fs::path dir = scratch_.path() / "case";
  r = bioloc({"convert", "bag", bag_.string(), "--scan-topic", "/scan", "--odom-topic", "/odom",
              "--output", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "run.log"));
  EXPECT_TRUE(fs::exists(dir / "meta.json"));
  const fs::path est = scratch_.path() / "est.tum";
  r = bioloc({"localize", "--bag", bag_.string(), "--scan-topic", "/scan", "--odom-topic", "/odom",
              "--map", map_, "--initial-pose", "14.25,4.95,2.356", "--method", "mcl", "--output",
              est.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "bag: 21 of 21 scans paired with odometry")) << r.output;
  EXPECT_TRUE(fs::exists(est));
  // Neither or both scan topics: a usage error before the bag is read.
  r = bioloc({"convert", "bag", bag_.string(), "--output", log.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--scan-topic")) << r.output;
}

}  // namespace
}  // namespace bioloc
