// LogReader on small hand-written logs: every message type, the beam layout rules, the
// counters, and one test per class of bad input (each error names the file and line).

#include "bioloc/frontend/carmen_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>

#include "bioloc/frontend/carmen_writer.hpp"
#include "formats_test_support.hpp"

namespace bioloc::carmen {
namespace {

using test::expectInputError;
using test::ScratchDir;
using test::writeBytes;

constexpr double kPi = std::numbers::pi;

// A FLASER line with n beams of the given range and the given pose in both pose fields.
std::string flaserLine(const std::string& type, std::size_t n, const std::string& range,
                       const std::string& pose = "1 2 0.5", const std::string& stamp = "10") {
  std::string line = type + " " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i) line += " " + range;
  return line + " " + pose + " " + pose + " " + stamp + " host " + stamp + "\n";
}

// A ROBOTLASER1 line: 3 beams from start -1 rad, 0.5 rad apart, max 20 m, two remissions.
std::string robotLaserLine(const std::string& ranges = "1 2 3", const std::string& num = "3",
                           const std::string& max_range = "20",
                           const std::string& remissions = "2 0.25 0.75") {
  return "ROBOTLASER1 4 -1 1 0.5 " + max_range + " 0.01 1 " + num + " " + ranges + " " +
         remissions + " 1 2.5 1.5707963267948966 1 2 1.5707963267948966 0.3 0.1 0.2 0.15 0.05 " +
         "42.5 robot 42.75\n";
}

std::optional<Message> readOne(const std::string& content, ScratchDir& dir) {
  const auto path = dir.file("one.log");
  writeBytes(path, content);
  LogReader reader(path);
  return reader.next();
}

TEST(CarmenReader, ParsesOdom) {
  ScratchDir dir;
  const auto m = readOne("ODOM 1.5 -2.25 0.5 0.3 -0.1 0.05 100.25 host1 100.5\n", dir);
  ASSERT_TRUE(m.has_value());
  const auto& odom = std::get<OdomMessage>(*m);
  EXPECT_EQ(odom.pose.x, 1.5);
  EXPECT_EQ(odom.pose.y, -2.25);
  EXPECT_EQ(odom.pose.theta, 0.5);
  EXPECT_EQ(odom.tv, 0.3);
  EXPECT_EQ(odom.rv, -0.1);
  EXPECT_EQ(odom.accel, 0.05);
  EXPECT_EQ(odom.stamps.ipc, 100.25);
  EXPECT_EQ(odom.stamps.host, "host1");
  EXPECT_EQ(odom.stamps.logger, 100.5);
  EXPECT_EQ(ipcStamp(*m), 100.25);
}

TEST(CarmenReader, FlaserBeamLayoutFollowsGmapping) {
  // n beams over 180 degrees from -90: pi/n apart for even n, pi/(n-1) for odd n.
  struct Case {
    std::size_t beams;
    double increment;
  };
  for (const Case c : {Case{180, kPi / 180}, Case{181, kPi / 180}, Case{360, kPi / 360},
                       Case{361, kPi / 360}, Case{4, kPi / 4}, Case{5, kPi / 4}}) {
    ScratchDir dir;
    const auto m = readOne(flaserLine("FLASER", c.beams, "1.5"), dir);
    ASSERT_TRUE(m.has_value());
    const auto& laser = std::get<LaserMessage>(*m);
    EXPECT_EQ(laser.type, LaserType::FLaser);
    ASSERT_EQ(laser.scan.ranges.size(), c.beams);
    EXPECT_DOUBLE_EQ(laser.scan.angle_min, -kPi / 2) << c.beams;
    EXPECT_DOUBLE_EQ(laser.scan.angle_increment, c.increment) << c.beams;
    EXPECT_EQ(laser.scan.range_min, 0.0);
    EXPECT_DOUBLE_EQ(laser.scan.range_max, 81.9);
    EXPECT_EQ(laser.scan.validCount(), c.beams);
  }
}

TEST(CarmenReader, FlaserPosesStampsAndZeroSensorOffset) {
  ScratchDir dir;
  const auto m = readOne("FLASER 2 1.25 2.5 1 2 0.5 3 4 0.25 10.5 host 11\n", dir);
  ASSERT_TRUE(m.has_value());
  const auto& laser = std::get<LaserMessage>(*m);
  EXPECT_EQ(laser.scan.ranges, (std::vector<float>{1.25f, 2.5f}));
  EXPECT_EQ(laser.laser_pose.x, 1.0);
  EXPECT_EQ(laser.laser_pose.y, 2.0);
  EXPECT_EQ(laser.laser_pose.theta, 0.5);
  EXPECT_EQ(laser.robot_pose.x, 3.0);
  EXPECT_EQ(laser.robot_pose.y, 4.0);
  EXPECT_EQ(laser.robot_pose.theta, 0.25);
  EXPECT_EQ(laser.scan.sensor_offset.x, 0.0);
  EXPECT_EQ(laser.scan.sensor_offset.y, 0.0);
  EXPECT_EQ(laser.scan.sensor_offset.theta, 0.0);
  EXPECT_EQ(laser.stamps.ipc, 10.5);
  EXPECT_EQ(laser.stamps.logger, 11.0);
  EXPECT_EQ(laser.scan.stamp, 10.5);
}

TEST(CarmenReader, RangeMaxComesFromTheMatchingParam) {
  ScratchDir dir;
  const auto path = dir.file("params.log");
  writeBytes(path, flaserLine("FLASER", 2, "1") + flaserLine("RLASER", 2, "1") +
                       "PARAM robot_front_laser_max 50 1 h 1\n" + flaserLine("FLASER", 2, "1") +
                       flaserLine("RLASER", 2, "1") + "PARAM robot_rear_laser_max 30.5 1 h 1\n" +
                       flaserLine("RLASER", 2, "1") + flaserLine("FLASER", 2, "1"));
  LogReader reader(path);
  std::vector<std::pair<LaserType, double>> seen;
  while (auto m = reader.next()) {
    if (const auto* l = std::get_if<LaserMessage>(&*m))
      seen.emplace_back(l->type, l->scan.range_max);
  }
  const std::vector<std::pair<LaserType, double>> expected = {
      {LaserType::FLaser, 81.9}, {LaserType::RLaser, 81.9}, {LaserType::FLaser, 50.0},
      {LaserType::RLaser, 81.9}, {LaserType::RLaser, 30.5}, {LaserType::FLaser, 50.0}};
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(reader.stats().laser, 6u);
  EXPECT_EQ(reader.stats().param, 2u);
}

TEST(CarmenReader, RangesAtOrAboveRangeMaxAreNoReturn) {
  ScratchDir dir;
  const auto m = readOne("FLASER 4 81.89 81.9 81.91 0 0 0 0 0 0 0 1 h 1\n", dir);
  const auto& scan = std::get<LaserMessage>(*m).scan;
  EXPECT_TRUE(scan.isValid(0));
  EXPECT_FALSE(scan.isValid(1));
  EXPECT_FALSE(scan.isValid(2));
  EXPECT_TRUE(scan.isValid(3));  // 0 m is at range_min: a reading
}

TEST(CarmenReader, NonFiniteAndNegativeRangesBecomeCountedInvalidBeams) {
  ScratchDir dir;
  const auto path = dir.file("bad_ranges.log");
  writeBytes(path,
             "FLASER 6 1 nan inf -inf -0.5 2 0 0 0 0 0 0 1 h 1\n" + robotLaserLine("NaN 1 -3"));
  LogReader reader(path);
  const auto first = reader.next();
  const auto& scan = std::get<LaserMessage>(*first).scan;
  ASSERT_EQ(scan.ranges.size(), 6u);
  EXPECT_EQ(scan.ranges[0], 1.0f);
  for (std::size_t i = 1; i <= 4; ++i) {
    EXPECT_TRUE(std::isnan(scan.ranges[i])) << i;
    EXPECT_FALSE(scan.isValid(i)) << i;
  }
  EXPECT_EQ(scan.ranges[5], 2.0f);
  EXPECT_EQ(reader.stats().invalid_ranges, 4u);
  const auto second = reader.next();
  const auto& rl = std::get<LaserMessage>(*second).scan;
  EXPECT_TRUE(std::isnan(rl.ranges[0]));
  EXPECT_EQ(rl.ranges[1], 1.0f);
  EXPECT_TRUE(std::isnan(rl.ranges[2]));
  EXPECT_EQ(reader.stats().invalid_ranges, 6u);
}

TEST(CarmenReader, ParsesRobotLaser1) {
  ScratchDir dir;
  const auto m = readOne(robotLaserLine(), dir);
  ASSERT_TRUE(m.has_value());
  const auto& l = std::get<LaserMessage>(*m);
  EXPECT_EQ(l.type, LaserType::RobotLaser1);
  EXPECT_EQ(l.laser_kind, 4);
  EXPECT_EQ(l.scan.angle_min, -1.0);
  EXPECT_EQ(l.scan.angle_increment, 0.5);
  EXPECT_EQ(l.scan.range_max, 20.0);
  EXPECT_EQ(l.scan.range_min, 0.0);
  EXPECT_EQ(l.accuracy, 0.01);
  EXPECT_EQ(l.remission_mode, 1);
  EXPECT_EQ(l.scan.ranges, (std::vector<float>{1.0f, 2.0f, 3.0f}));
  EXPECT_EQ(l.remissions, (std::vector<float>{0.25f, 0.75f}));
  EXPECT_EQ(l.laser_pose.y, 2.5);
  EXPECT_EQ(l.robot_pose.y, 2.0);
  EXPECT_EQ(l.tv, 0.3);
  EXPECT_EQ(l.rv, 0.1);
  EXPECT_EQ(l.forward_safety_dist, 0.2);
  EXPECT_EQ(l.side_safety_dist, 0.15);
  EXPECT_EQ(l.turn_axis, 0.05);
  EXPECT_EQ(l.stamps.ipc, 42.5);
  EXPECT_EQ(l.stamps.host, "robot");
  EXPECT_EQ(l.stamps.logger, 42.75);
  EXPECT_EQ(l.scan.stamp, 42.5);
  // Robot at (1, 2) facing +y, laser 0.5 m further along +y: 0.5 m ahead in the robot frame.
  EXPECT_NEAR(l.scan.sensor_offset.x, 0.5, 1e-12);
  EXPECT_NEAR(l.scan.sensor_offset.y, 0.0, 1e-12);
  EXPECT_NEAR(l.scan.sensor_offset.theta, 0.0, 1e-12);
}

TEST(CarmenReader, ParsesTruePos) {
  ScratchDir dir;
  const auto m = readOne("TRUEPOS 1 2 3 4 5 -1 7.5 sim 8\n", dir);
  const auto& t = std::get<TruePosMessage>(*m);
  EXPECT_EQ(t.true_pose.x, 1.0);
  EXPECT_EQ(t.true_pose.y, 2.0);
  EXPECT_EQ(t.true_pose.theta, 3.0);
  EXPECT_EQ(t.odom_pose.x, 4.0);
  EXPECT_EQ(t.odom_pose.y, 5.0);
  EXPECT_EQ(t.odom_pose.theta, -1.0);
  EXPECT_EQ(t.stamps.ipc, 7.5);
  EXPECT_EQ(t.stamps.host, "sim");
  EXPECT_EQ(t.stamps.logger, 8.0);
}

TEST(CarmenReader, ParsesParamForms) {
  ScratchDir dir;
  const auto path = dir.file("param.log");
  writeBytes(path,
             "PARAM robot_use_laser on 1071078718.462369 merci 1071078718.462368\n"
             "PARAM laser_dev /dev/usb/ttyUSB1 option 2 h 3\n"
             "PARAM robot_acceleration 0.50 nohost 0\n");
  LogReader reader(path);
  const auto a = std::get<ParamMessage>(*reader.next());
  EXPECT_EQ(a.name, "robot_use_laser");
  EXPECT_EQ(a.value, "on");
  EXPECT_EQ(a.stamps.ipc, 1071078718.462369);
  EXPECT_EQ(a.stamps.host, "merci");
  EXPECT_EQ(a.stamps.logger, 1071078718.462368);
  const auto b = std::get<ParamMessage>(*reader.next());
  EXPECT_EQ(b.value, "/dev/usb/ttyUSB1 option");
  EXPECT_EQ(b.stamps.ipc, 2.0);
  const auto c = std::get<ParamMessage>(*reader.next());  // the older 5-field form
  EXPECT_EQ(c.name, "robot_acceleration");
  EXPECT_EQ(c.value, "0.50");
  EXPECT_EQ(c.stamps.host, "nohost");
  EXPECT_EQ(c.stamps.ipc, 0.0);
  EXPECT_EQ(c.stamps.logger, 0.0);
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_EQ(reader.stats().param, 3u);
}

TEST(CarmenReader, CountsCommentsSkippedTypesAndLines) {
  ScratchDir dir;
  const auto path = dir.file("mixed.log");
  writeBytes(path,
             "# message formats defined: PARAM SYNC ODOM FLASER RLASER\n"
             "#PARAM simulator_num_readings 181 nohost 0\n"
             "\n"
             "   \t\n"
             "NEFF 10\n"
             "ODOM 0 0 0 0 0 0 1 h 1\n"
             "SYNC whatever 1 2 3\n"
             "NEFF 9.5\n"
             "RAWLASER1 0 -1.5 3.14 0.01 80 0.01 0 0\n"
             "  # indented comment\n"
             "ODOM 0 0 0 0 0 0 2 h 2");  // last line without newline
  LogReader reader(path);
  EXPECT_EQ(reader.lineNumber(), 0u);
  ASSERT_TRUE(reader.next().has_value());
  EXPECT_EQ(reader.lineNumber(), 6u);
  ASSERT_TRUE(reader.next().has_value());
  EXPECT_EQ(reader.lineNumber(), 11u);
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_FALSE(reader.next().has_value());
  const ReaderStats& s = reader.stats();
  EXPECT_EQ(s.lines, 11u);
  EXPECT_EQ(s.comments, 3u);
  EXPECT_EQ(s.odom, 2u);
  EXPECT_EQ(s.laser + s.truepos + s.param, 0u);
  const std::map<std::string, std::size_t> skipped = {{"NEFF", 2}, {"SYNC", 1}, {"RAWLASER1", 1}};
  EXPECT_EQ(s.skipped, skipped);
  EXPECT_EQ(reader.path(), path);
}

TEST(CarmenReader, ToleratesWindowsLineEndings) {
  ScratchDir dir;
  const auto path = dir.file("crlf.log");
  writeBytes(path,
             "# comment\r\nODOM 1 2 3 0 0 0 5 host 6\r\n\r\nFLASER 2 1 2 0 0 0 0 0 0 7 h 8\r\n");
  LogReader reader(path);
  const auto odom = std::get<OdomMessage>(*reader.next());
  EXPECT_EQ(odom.stamps.logger, 6.0);
  const auto laser = std::get<LaserMessage>(*reader.next());
  EXPECT_EQ(laser.stamps.logger, 8.0);
  EXPECT_EQ(laser.stamps.host, "h");
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_EQ(reader.stats().lines, 4u);
}

TEST(CarmenReader, BackwardsStampsAreCountedNotRejected) {
  ScratchDir dir;
  const auto path = dir.file("backwards.log");
  writeBytes(path,
             "ODOM 0 0 0 0 0 0 5 h 5\n"
             "ODOM 0 0 0 0 0 0 4 h 4\n"  // backwards
             "ODOM 0 0 0 0 0 0 4 h 4\n"  // equal: fine
             "NEFF 3\n"                  // no stamp: ignored
             "ODOM 0 0 0 0 0 0 6 h 6\n"
             "ODOM 0 0 0 0 0 0 0 h 0\n");  // backwards
  LogReader reader(path);
  std::vector<double> stamps;
  while (auto m = reader.next()) stamps.push_back(ipcStamp(*m));
  EXPECT_EQ(stamps, (std::vector<double>{5, 4, 4, 6, 0}));
  EXPECT_EQ(reader.stats().backwards_stamps, 2u);
}

TEST(CarmenReader, HandlesVeryLongLines) {
  // 100000 beams: a line of ~500 kB, longer than any read chunk.
  constexpr std::size_t kBeams = 100000;
  std::string line = "ROBOTLASER1 0 -1 1 0.00001 100 0.01 0 " + std::to_string(kBeams);
  for (std::size_t i = 0; i < kBeams; ++i) {
    line += ' ';
    line += std::to_string(i % 97);
    line += ".5";
  }
  line += " 0 0 0 0 0 0 0 0 0 0 0 0 9 h 9\n";
  ScratchDir dir;
  const auto path = dir.file("long.log");
  writeBytes(path, "ODOM 0 0 0 0 0 0 1 h 1\n" + line + line + "ODOM 0 0 0 0 0 0 10 h 10\n");
  LogReader reader(path);
  ASSERT_TRUE(std::holds_alternative<OdomMessage>(*reader.next()));
  for (int k = 0; k < 2; ++k) {
    const auto m = reader.next();
    const auto& scan = std::get<LaserMessage>(*m).scan;
    ASSERT_EQ(scan.ranges.size(), kBeams);
    for (std::size_t i = 0; i < kBeams; i += 997) {
      ASSERT_EQ(scan.ranges[i], static_cast<float>(i % 97) + 0.5f) << i;
    }
  }
  EXPECT_TRUE(std::holds_alternative<OdomMessage>(*reader.next()));
  EXPECT_EQ(reader.lineNumber(), 4u);
}

TEST(CarmenReader, ReaderContinuesAfterABadLine) {
  ScratchDir dir;
  const auto path = dir.file("continue.log");
  writeBytes(path, "ODOM 0 0 0 0 0 0 1 h 1\nODOM 0 0 x 0 0 0 2 h 2\nODOM 0 0 0 0 0 0 3 h 3\n");
  LogReader reader(path);
  EXPECT_EQ(ipcStamp(*reader.next()), 1.0);
  expectInputError([&] { reader.next(); }, path, 2);
  EXPECT_EQ(ipcStamp(*reader.next()), 3.0);
  EXPECT_EQ(reader.stats().odom, 2u);
}

// One bad line after a good one: the error must name the file and line 2.
struct BadLine {
  const char* name;
  std::string line;
};

void PrintTo(const BadLine& value, std::ostream* os) { *os << value.name; }

class CarmenReaderBadInput : public testing::TestWithParam<BadLine> {};

TEST_P(CarmenReaderBadInput, ThrowsInputErrorNamingFileAndLine) {
  ScratchDir dir;
  const auto path = dir.file(std::string(GetParam().name) + ".log");
  writeBytes(path, "# header\n" + GetParam().line + "ODOM 0 0 0 0 0 0 1 h 1\n");
  LogReader reader(path);
  expectInputError([&] { reader.next(); }, path, 2);
}

INSTANTIATE_TEST_SUITE_P(
    EachClass, CarmenReaderBadInput,
    testing::Values(
        BadLine{"odom_too_few_fields", "ODOM 0 0 0 0 0 1 h 1\n"},
        BadLine{"odom_too_many_fields", "ODOM 0 0 0 0 0 0 0 1 h 1\n"},
        BadLine{"odom_not_a_number", "ODOM 0 0 abc 0 0 0 1 h 1\n"},
        BadLine{"odom_trailing_garbage", "ODOM 0 0 0.5x 0 0 0 1 h 1\n"},
        BadLine{"odom_nan_pose", "ODOM nan 0 0 0 0 0 1 h 1\n"},
        BadLine{"odom_inf_stamp", "ODOM 0 0 0 0 0 0 inf h 1\n"},
        BadLine{"odom_nan_logger_stamp", "ODOM 0 0 0 0 0 0 1 h nan\n"},
        BadLine{"flaser_truncated", "FLASER 4 1 2 3 0 0 0 0 0 0 1 h 1\n"},
        BadLine{"flaser_extra_field", "FLASER 2 1 2 0 0 0 0 0 0 9 1 h 1\n"},
        BadLine{"flaser_only_type", "FLASER\n"},
        BadLine{"flaser_negative_count", "FLASER -2 1 2 0 0 0 0 0 0 1 h 1\n"},
        BadLine{"flaser_absurd_count", "FLASER 200000 1 2 0 0 0 0 0 0 1 h 1\n"},
        BadLine{"flaser_fractional_count", "FLASER 2.5 1 2 0 0 0 0 0 0 1 h 1\n"},
        BadLine{"flaser_range_not_a_number", "FLASER 2 1 1.2.3 0 0 0 0 0 0 1 h 1\n"},
        BadLine{"flaser_inf_pose", "FLASER 2 1 2 0 inf 0 0 0 0 1 h 1\n"},
        BadLine{"flaser_nan_odom_pose", "FLASER 2 1 2 0 0 0 0 0 nan 1 h 1\n"},
        BadLine{"rlaser_truncated", "RLASER 2 1 2 0 0 0 0 0 0 1 h\n"},
        BadLine{"robotlaser_truncated_head", "ROBOTLASER1 0 -1 1 0.5\n"},
        BadLine{"robotlaser_range_count_mismatch", robotLaserLine("1 2", "3", "20", "0")},
        BadLine{"robotlaser_remission_count_mismatch", robotLaserLine("1 2 3", "3", "20", "3 1")},
        BadLine{"robotlaser_absurd_remissions", robotLaserLine("1 2 3", "3", "20", "100001 1")},
        BadLine{"robotlaser_zero_max_range", robotLaserLine("1 2 3", "3", "0")},
        BadLine{"robotlaser_nan_remission", robotLaserLine("1 2 3", "3", "20", "1 nan")},
        BadLine{"robotlaser_nan_start",
                "ROBOTLASER1 0 nan 1 0.5 20 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 "
                "0 1 h 1\n"},
        BadLine{"truepos_too_few", "TRUEPOS 1 2 3 4 5 6 1 h\n"},
        BadLine{"truepos_inf", "TRUEPOS 1 2 -inf 4 5 6 1 h 1\n"},
        BadLine{"param_too_few", "PARAM name value 1\n"},
        BadLine{"param_bad_stamp", "PARAM name value x h 1\n"},
        BadLine{"param_bad_laser_max", "PARAM robot_front_laser_max far 1 h 1\n"},
        BadLine{"param_negative_laser_max", "PARAM robot_rear_laser_max -3 1 h 1\n"},
        BadLine{"binary_garbage", std::string("\x01\x02\xff\xfe garbage\n")},
        BadLine{"not_a_type", "{\"json\": true}\n"}),
    [](const testing::TestParamInfo<BadLine>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(CarmenReader, MissingFileIsAnInputErrorNamingIt) {
  ScratchDir dir;
  const auto path = dir.file("does_not_exist.log");
  expectInputError([&] { LogReader reader(path); }, path, 0);
  expectInputError([&] { LogReader reader(dir.path()); }, dir.path(), 0);
}

void readToEnd(const std::filesystem::path& path) {
  LogReader reader(path);
  while (reader.next()) {
  }
}

TEST(CarmenReader, CorruptGzipIsAnInputError) {
  ScratchDir dir;
  const auto path = dir.file("corrupt.log.gz");
  // A gzip header (magic, deflate, no flags) followed by bytes that are not deflate data.
  writeBytes(path,
             std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03", 10) + std::string(64, '\xff'));
  expectInputError([&] { readToEnd(path); }, path, 0);
}

TEST(CarmenReader, TruncatedGzipIsAnInputError) {
  ScratchDir dir;
  const auto whole = dir.file("whole.log.gz");
  {
    LogWriter writer(whole);
    for (int i = 0; i < 2000; ++i) {
      writer.write(
          OdomMessage{{0.001 * i, -0.002 * i, 0.5}, 0.1, 0.0, 0.0, {1.0 * i, "h", 1.0 * i}});
    }
    writer.close();
  }
  readToEnd(whole);  // intact
  const std::string bytes = test::readBytes(whole);
  const auto cut = dir.file("cut.log.gz");
  writeBytes(cut, bytes.substr(0, bytes.size() / 2));
  expectInputError([&] { readToEnd(cut); }, cut, 0);
}

}  // namespace
}  // namespace bioloc::carmen
