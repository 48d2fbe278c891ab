// LogReader on the real Radish logs bundled in data/radish. The expected counts were taken
// from the files themselves with zcat and awk (e.g. `zcat f | awk '{c[$1]++} END {...}'`),
// not from this reader. Lines are awk's NR: 101's last line has no newline, so `wc -l`
// reports one fewer.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>

#include "bioloc/frontend/carmen_reader.hpp"

namespace bioloc::carmen {
namespace {

struct RadishLog {
  const char* file;
  std::size_t lines, flaser, odom, param, neff, comments, backwards, beams, valid_beams;
  double first_scan_stamp, last_scan_stamp;
};

void PrintTo(const RadishLog& value, std::ostream* os) { *os << value.file; }

const RadishLog kLogs[] = {
    {"freiburg-079-corrected.log.gz", 19496, 4791, 9725, 187, 4791, 2, 4792, 1724760, 1688756,
     0.227623, 1061.5},
    {"freiburg-101-corrected.log.gz", 5324, 292, 4569, 168, 292, 3, 292, 105120, 92565, 158.415,
     1077.35},
};

class RadishLogTest : public testing::TestWithParam<RadishLog> {};

TEST_P(RadishLogTest, MatchesTheFilesOwnCounts) {
  const RadishLog& expected = GetParam();
  LogReader reader(std::filesystem::path(BIOLOC_DATA_DIR) / "radish" / expected.file);
  std::size_t scans = 0;
  std::size_t beams = 0;
  std::size_t valid = 0;
  std::size_t poses_differ = 0;
  double first = NAN;
  double last = NAN;
  while (const auto message = reader.next()) {
    const auto* laser = std::get_if<LaserMessage>(&*message);
    if (laser == nullptr) continue;
    ++scans;
    EXPECT_EQ(laser->type, LaserType::FLaser);
    ASSERT_EQ(laser->scan.ranges.size(), 360u) << "scan " << scans;
    beams += laser->scan.ranges.size();
    valid += laser->scan.validCount();
    // The README: both pose fields carry the corrected pose.
    const bool same = laser->laser_pose.x == laser->robot_pose.x &&
                      laser->laser_pose.y == laser->robot_pose.y &&
                      laser->laser_pose.theta == laser->robot_pose.theta;
    poses_differ += same ? 0 : 1;
    // PARAM robot_front_laser_max 80.99, rounded down to a float.
    EXPECT_NEAR(laser->scan.range_max, 80.99, 1e-5);
    EXPECT_DOUBLE_EQ(laser->scan.angle_min, -std::numbers::pi / 2);
    EXPECT_DOUBLE_EQ(laser->scan.angle_increment, std::numbers::pi / 360);  // 0.5 degrees
    if (scans == 1) first = laser->scan.stamp;
    last = laser->scan.stamp;
  }
  const ReaderStats& s = reader.stats();
  EXPECT_EQ(s.lines, expected.lines);
  EXPECT_EQ(s.laser, expected.flaser);
  EXPECT_EQ(scans, expected.flaser);
  EXPECT_EQ(s.odom, expected.odom);
  EXPECT_EQ(s.param, expected.param);
  EXPECT_EQ(s.truepos, 0u);
  EXPECT_EQ(s.comments, expected.comments);
  const std::map<std::string, std::size_t> skipped = {{"NEFF", expected.neff}};
  EXPECT_EQ(s.skipped, skipped);
  EXPECT_EQ(s.invalid_ranges, 0u);  // no NaN or negative ranges in these logs
  EXPECT_EQ(s.backwards_stamps, expected.backwards);
  EXPECT_EQ(beams, expected.beams);
  EXPECT_EQ(valid, expected.valid_beams);  // ranges below 80.99 m
  EXPECT_EQ(poses_differ, 0u);
  EXPECT_DOUBLE_EQ(first, expected.first_scan_stamp);
  EXPECT_DOUBLE_EQ(last, expected.last_scan_stamp);
}

INSTANTIATE_TEST_SUITE_P(Bundled, RadishLogTest, testing::ValuesIn(kLogs),
                         [](const testing::TestParamInfo<RadishLog>& param_info) {
                           return std::string(param_info.param.file).substr(9, 3);
                         });

TEST(RadishLog, Freiburg079FirstScanValuesAsPrinted) {
  LogReader reader(std::filesystem::path(BIOLOC_DATA_DIR) / "radish" /
                   "freiburg-079-corrected.log.gz");
  std::optional<Message> message;
  while ((message = reader.next()) && !std::holds_alternative<LaserMessage>(*message)) {
  }
  ASSERT_TRUE(message.has_value());
  const auto& laser = std::get<LaserMessage>(*message);
  // From the log's first FLASER line: "FLASER 360 1.65 1.66 1.63 ... 81.91 ...
  // 0.00123601 -0.00106807 2.85e-05 ... 0.227623 pippo 0.227623".
  EXPECT_EQ(laser.scan.ranges[0], 1.65f);
  EXPECT_EQ(laser.scan.ranges[1], 1.66f);
  EXPECT_EQ(laser.scan.ranges[2], 1.63f);
  EXPECT_EQ(laser.scan.ranges[25], 81.91f);
  EXPECT_FALSE(laser.scan.isValid(25));
  EXPECT_EQ(laser.laser_pose.x, 0.00123601);
  EXPECT_EQ(laser.laser_pose.y, -0.00106807);
  EXPECT_EQ(laser.laser_pose.theta, 2.85e-05);
  EXPECT_EQ(laser.stamps.host, "pippo");
  EXPECT_EQ(laser.stamps.ipc, 0.227623);
  // Duration as the README states it: about 1060 s.
  double last = laser.stamps.ipc;
  while (const auto m = reader.next()) {
    if (std::holds_alternative<LaserMessage>(*m)) last = ipcStamp(*m);
  }
  EXPECT_NEAR(last - laser.stamps.ipc, 1060.0, 5.0);
}

}  // namespace
}  // namespace bioloc::carmen
