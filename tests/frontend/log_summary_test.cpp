// summarizeLog on a hand-written log whose summary is known by construction.

#include "bioloc/frontend/log_summary.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "formats_test_support.hpp"

namespace bioloc {
namespace {

using test::ScratchDir;
using test::writeBytes;

constexpr double kPi = std::numbers::pi;

TEST(LogSummary, SummarizesScansStampsAndCounts) {
  ScratchDir dir;
  const auto path = dir.file("summary.log");
  std::string flaser360 = "FLASER 360";
  for (int i = 0; i < 360; ++i) flaser360 += " 2";
  writeBytes(path,
             "# a comment\n"
             "PARAM robot_front_laser_max 40 1e9 h 1e9\n"
             "ODOM 0 0 0 0 0 0 0.5 h 0.5\n" +
                 flaser360 + " 0 0 0 0 0 0 1.5 h 1.5\n" +
                 "NEFF 10\n"
                 "ROBOTLASER1 0 -1 1 0.5 20 0 0 3 1 nan 3 0 0 0 0 0 0 0 0 0 0 0 0 2.5 h 2.5\n"
                 "FLASER 2 1 1 0 0 0 0 0 0 7.25 h 7.25\n"
                 "ODOM 0 0 0 0 0 0 0 h 0\n");
  const LogSummary s = summarizeLog(path);
  EXPECT_EQ(s.stats.laser, 3u);
  EXPECT_EQ(s.stats.odom, 2u);
  EXPECT_EQ(s.stats.param, 1u);
  EXPECT_EQ(s.stats.comments, 1u);
  EXPECT_EQ(s.stats.skipped.at("NEFF"), 1u);
  EXPECT_EQ(s.stats.invalid_ranges, 1u);
  EXPECT_EQ(s.stats.backwards_stamps, 2u);  // PARAM at 1e9 -> ODOM, and the final ODOM
  EXPECT_EQ(s.first_stamp, 1.5);            // scans only
  EXPECT_EQ(s.last_stamp, 7.25);
  EXPECT_EQ(s.beams_min, 2u);
  EXPECT_EQ(s.beams_max, 360u);
  // The first scan: 360 beams over 180 degrees from -90, at 0.5 degrees.
  EXPECT_DOUBLE_EQ(s.angle_min, -kPi / 2);
  EXPECT_DOUBLE_EQ(s.angle_increment, kPi / 360);
  EXPECT_DOUBLE_EQ(s.angle_max, kPi / 2 - kPi / 360);
  EXPECT_DOUBLE_EQ(s.range_max, 40.0);
  EXPECT_EQ(s.laser_types_seen, (std::vector<std::string>{"FLASER", "ROBOTLASER1"}));
}

TEST(LogSummary, LogWithoutScansHasZeroScanFields) {
  ScratchDir dir;
  const auto path = dir.file("odom_only.log");
  writeBytes(path, "ODOM 0 0 0 0 0 0 3 h 3\n");
  const LogSummary s = summarizeLog(path);
  EXPECT_EQ(s.stats.odom, 1u);
  EXPECT_EQ(s.beams_max, 0u);
  EXPECT_EQ(s.first_stamp, 0.0);
  EXPECT_TRUE(s.laser_types_seen.empty());
}

TEST(LogSummary, BadLogIsAnInputError) {
  ScratchDir dir;
  const auto path = dir.file("bad.log");
  writeBytes(path, "ODOM 0 0 0 0 0 0 3 h 3\nFLASER 3 1 2 0 0 0 0 0 0 1 h 1\n");
  test::expectInputError([&] { summarizeLog(path); }, path, 2);
}

}  // namespace
}  // namespace bioloc
