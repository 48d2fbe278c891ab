// LogWriter: every message type reads back equal (plain and gzip), invalid beams come
// back invalid, the output is atomic, and messages a reader would reject are refused.

#include "bioloc/frontend/carmen_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "bioloc/frontend/carmen_reader.hpp"
#include "formats_test_support.hpp"

namespace bioloc::carmen {
namespace {

using test::expectSameMessage;
using test::readAll;
using test::ScratchDir;

constexpr double kPi = std::numbers::pi;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

MessageStamps stampsAt(double t, const std::string& host = "bioloc") {
  return MessageStamps{t, host, t + 0.001};
}

// Values with many significant digits, so that any precision loss shows.
OdomMessage odomMessage(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  OdomMessage m;
  m.pose = {u(rng), u(rng), u(rng) / 30.0};
  m.tv = u(rng) / 100.0;
  m.rv = u(rng) / 100.0;
  m.accel = u(rng) / 1000.0;
  m.stamps = stampsAt(1071078718.462310 + u(rng), "merci");
  return m;
}

LaserMessage flaserMessage(std::mt19937& rng, LaserType type, std::size_t beams, double range_max) {
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::uniform_real_distribution<float> r(0.0f, static_cast<float>(range_max) * 0.99f);
  LaserMessage m;
  m.type = type;
  m.scan.angle_min = -kPi / 2;
  m.scan.angle_increment =
      beams % 2 == 0 ? kPi / static_cast<double>(beams) : kPi / static_cast<double>(beams - 1);
  m.scan.range_max = range_max;
  for (std::size_t i = 0; i < beams; ++i) m.scan.ranges.push_back(r(rng));
  m.laser_pose = {u(rng), u(rng), u(rng) / 4.0};
  m.robot_pose = m.laser_pose;
  m.stamps = stampsAt(1234.5678901234 + u(rng));
  m.scan.stamp = m.stamps.ipc;
  return m;
}

LaserMessage robotLaserMessage(std::mt19937& rng, std::size_t beams) {
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::uniform_real_distribution<float> r(0.1f, 29.0f);
  LaserMessage m;
  m.type = LaserType::RobotLaser1;
  m.laser_kind = 4;
  m.scan.angle_min = -2.35619449;
  m.scan.angle_increment = 0.00436332313;
  m.scan.range_max = 30.0;
  for (std::size_t i = 0; i < beams; ++i) m.scan.ranges.push_back(r(rng));
  m.accuracy = 0.03;
  m.remission_mode = 1;
  for (std::size_t i = 0; i < beams / 10; ++i) m.remissions.push_back(r(rng) / 29.0f);
  m.robot_pose = {u(rng), u(rng), u(rng) / 4.0};
  m.laser_pose = compose(m.robot_pose, Pose2D{0.27, -0.01, 0.002});
  m.scan.sensor_offset = between(m.robot_pose, m.laser_pose);
  m.tv = 0.25;
  m.rv = -0.125;
  m.forward_safety_dist = 0.3;
  m.side_safety_dist = 0.2;
  m.turn_axis = 1e6;
  m.stamps = stampsAt(1e9 + u(rng));
  m.scan.stamp = m.stamps.ipc;
  return m;
}

class LogWriterRoundTrip : public testing::TestWithParam<std::string> {};

TEST_P(LogWriterRoundTrip, EveryMessageTypeReadsBackEqual) {
  ScratchDir dir;
  const auto path = dir.file("round" + GetParam());
  std::mt19937 rng(7);
  std::vector<Message> written;
  written.emplace_back(ParamMessage{"robot_front_laser_max", "50", stampsAt(0.5)});
  written.emplace_back(
      ParamMessage{"laser_front_laser_dev", "/dev/usb/ttyUSB1 a b", stampsAt(0.6)});
  written.emplace_back(ParamMessage{"robot_rear_laser_max", "20.25", stampsAt(0.7, "other")});
  for (int k = 0; k < 20; ++k) {
    written.emplace_back(odomMessage(rng));
    written.emplace_back(flaserMessage(rng, LaserType::FLaser, 360, 50.0));
    written.emplace_back(flaserMessage(rng, LaserType::FLaser, 181, 50.0));
    written.emplace_back(flaserMessage(rng, LaserType::RLaser, 180, 20.25));
    written.emplace_back(robotLaserMessage(rng, 1080));
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    written.emplace_back(TruePosMessage{{u(rng), u(rng), u(rng) / 20.0},
                                        {u(rng), u(rng), u(rng) / 20.0},
                                        stampsAt(u(rng) + 100.0, "sim")});
  }
  {
    LogWriter writer(path);
    writer.writeComment("written by a test\nsecond comment line");
    for (const auto& m : written) writer.write(m);
    writer.close();
  }
  carmen::LogReader reader(path);
  std::vector<Message> read;
  while (auto m = reader.next()) read.push_back(std::move(*m));
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    SCOPED_TRACE("message " + std::to_string(i));
    expectSameMessage(read[i], written[i]);
  }
  EXPECT_EQ(reader.stats().comments, 2u);
  EXPECT_EQ(reader.stats().invalid_ranges, 0u);
}

INSTANTIATE_TEST_SUITE_P(PlainAndGzip, LogWriterRoundTrip, testing::Values(".log", ".log.gz"),
                         [](const testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param == ".log" ? std::string("plain") : "gzip";
                         });

TEST(LogWriter, GzipOutputIsCompressed) {
  ScratchDir dir;
  std::mt19937 rng(3);
  for (const char* name : {"a.log", "a.log.gz"}) {
    LogWriter writer(dir.file(name));
    for (int k = 0; k < 50; ++k) writer.write(flaserMessage(rng, LaserType::FLaser, 360, 81.9));
    writer.close();
  }
  const std::string gz = test::readBytes(dir.file("a.log.gz"));
  ASSERT_GE(gz.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);  // gzip magic
  EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
  EXPECT_LT(gz.size(), std::filesystem::file_size(dir.file("a.log")) / 2);
}

TEST(LogWriter, InvalidBeamsComeBackInvalid) {
  ScratchDir dir;
  const auto path = dir.file("invalid.log");
  LaserMessage flaser;
  flaser.type = LaserType::FLaser;
  flaser.scan.angle_min = -kPi / 2;
  flaser.scan.angle_increment = kPi / 6;
  flaser.scan.range_max = 30.0;  // below the 81.9 m a reader assumes without a PARAM
  flaser.scan.ranges = {1.0f, kNaN, std::numeric_limits<float>::infinity(), -2.0f, 30.0f, 45.0f};
  LaserMessage robot = flaser;
  robot.type = LaserType::RobotLaser1;
  robot.scan.range_min = 0.5;
  robot.scan.range_max = 80.99;  // not a float: the no-return value must still reach it
  robot.scan.ranges = {1.0f, kNaN, 0.25f, 80.98f, 85.0f, 2.0f};
  {
    LogWriter writer(path);
    writer.write(flaser);
    writer.write(robot);
    writer.close();
  }
  const auto messages = readAll(path);
  ASSERT_EQ(messages.size(), 2u);
  const auto& f = std::get<LaserMessage>(messages[0]).scan;
  ASSERT_EQ(f.ranges.size(), 6u);
  EXPECT_TRUE(f.isValid(0));
  EXPECT_EQ(f.ranges[0], 1.0f);
  for (std::size_t i = 1; i < 6; ++i) EXPECT_FALSE(f.isValid(i)) << "FLASER beam " << i;
  const auto& r = std::get<LaserMessage>(messages[1]).scan;
  const std::vector<bool> expected_valid = {true, false, false, true, false, true};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(r.isValid(i), expected_valid[i]) << "ROBOTLASER1 beam " << i;
  }
  EXPECT_NEAR(r.range_max, 80.99, 1e-5);
}

TEST(LogWriter, IsAtomic) {
  ScratchDir dir;
  const auto path = dir.file("atomic.log");
  test::writeBytes(path, "ODOM 0 0 0 0 0 0 1 old 1\n");
  test::writeBytes(dir.file("atomic.log.tmp"), "a user's own file\n");
  std::mt19937 rng(5);
  {
    LogWriter writer(path);
    writer.write(odomMessage(rng));
    // The previous log is untouched until close(), and the data has no name yet.
    EXPECT_EQ(std::get<OdomMessage>(readAll(path).at(0)).stamps.host, "old");
    writer.close();
  }
  EXPECT_EQ(test::readBytes(dir.file("atomic.log.tmp")), "a user's own file\n");
  EXPECT_EQ(std::get<OdomMessage>(readAll(path).at(0)).stamps.host, "merci");

  // Without close(), the destructor leaves neither a temp file nor a new log.
  const auto other = dir.file("interrupted.log.gz");
  {
    LogWriter writer(other);
    writer.write(odomMessage(rng));
  }
  EXPECT_FALSE(std::filesystem::exists(other));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 2u);  // atomic.log and the user's atomic.log.tmp: no temp file left
}

TEST(LogWriter, UnwritablePathThrows) {
  ScratchDir dir;
  EXPECT_THROW(LogWriter(dir.file("missing_dir") / "x.log"), std::runtime_error);
}

TEST(LogWriter, RejectsMessagesTheReaderWouldReject) {
  ScratchDir dir;
  const auto path = dir.file("reject.log");
  LogWriter writer(path);
  std::mt19937 rng(11);
  OdomMessage odom = odomMessage(rng);
  odom.pose.x = NAN;
  EXPECT_THROW(writer.write(odom), std::invalid_argument);
  odom = odomMessage(rng);
  odom.stamps.ipc = INFINITY;
  EXPECT_THROW(writer.write(odom), std::invalid_argument);
  odom = odomMessage(rng);
  odom.stamps.host = "two words";
  EXPECT_THROW(writer.write(odom), std::invalid_argument);
  odom.stamps.host = "";
  EXPECT_THROW(writer.write(odom), std::invalid_argument);

  LaserMessage laser = flaserMessage(rng, LaserType::FLaser, 360, 81.9);
  laser.scan.angle_increment = kPi / 180;  // 360 beams at 1 degree: not a FLASER layout
  EXPECT_THROW(writer.write(laser), std::invalid_argument);
  laser = flaserMessage(rng, LaserType::FLaser, 360, 81.9);
  laser.scan.angle_min = 0.0;
  EXPECT_THROW(writer.write(laser), std::invalid_argument);
  laser = flaserMessage(rng, LaserType::RLaser, 360, 81.9);
  laser.scan.sensor_offset = {0.1, 0.0, 0.0};
  EXPECT_THROW(writer.write(laser), std::invalid_argument);

  LaserMessage robot = robotLaserMessage(rng, 10);
  robot.scan.sensor_offset.x += 0.5;  // disagrees with the two poses
  EXPECT_THROW(writer.write(robot), std::invalid_argument);
  robot = robotLaserMessage(rng, 10);
  robot.scan.range_max = 0.0;
  EXPECT_THROW(writer.write(robot), std::invalid_argument);
  robot = robotLaserMessage(rng, 10);
  robot.remissions.push_back(kNaN);
  EXPECT_THROW(writer.write(robot), std::invalid_argument);

  EXPECT_THROW(writer.write(ParamMessage{"two words", "v", stampsAt(1)}), std::invalid_argument);
  EXPECT_THROW(writer.write(ParamMessage{"name", "", stampsAt(1)}), std::invalid_argument);
  EXPECT_THROW(writer.write(ParamMessage{"name", "a  b", stampsAt(1)}), std::invalid_argument);
  EXPECT_THROW(writer.write(ParamMessage{"name", "a\nb", stampsAt(1)}), std::invalid_argument);
  EXPECT_THROW(writer.write(ParamMessage{"robot_front_laser_max", "far", stampsAt(1)}),
               std::invalid_argument);

  // Rejected messages left nothing behind: the log holds only the valid one.
  writer.write(odomMessage(rng));
  writer.close();
  EXPECT_EQ(readAll(path).size(), 1u);
}

TEST(LogWriter, RealLogSurvivesReadWriteRead) {
  const auto source =
      std::filesystem::path(BIOLOC_DATA_DIR) / "radish" / "freiburg-101-corrected.log.gz";
  ScratchDir dir;
  const auto copy = dir.file("copy.log.gz");
  const auto original = readAll(source);
  {
    LogWriter writer(copy);
    for (const auto& m : original) writer.write(m);
    writer.close();
  }
  const auto again = readAll(copy);
  ASSERT_EQ(again.size(), original.size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    const auto* a = std::get_if<LaserMessage>(&original[i]);
    if (a == nullptr) {
      expectSameMessage(again[i], original[i]);
      continue;
    }
    // No-return beams are rewritten as a no-return value, so compare validity and the
    // valid ranges; everything else must be identical.
    const auto& b = std::get<LaserMessage>(again[i]);
    ASSERT_EQ(a->scan.ranges.size(), b.scan.ranges.size());
    for (std::size_t j = 0; j < a->scan.ranges.size(); ++j) {
      ASSERT_EQ(a->scan.isValid(j), b.scan.isValid(j)) << "message " << i << " beam " << j;
      if (a->scan.isValid(j)) {
        ASSERT_EQ(a->scan.ranges[j], b.scan.ranges[j]);
      }
    }
    LaserMessage same_ranges = b;
    same_ranges.scan.ranges = a->scan.ranges;
    expectSameMessage(Message(same_ranges), original[i]);
  }
}

}  // namespace
}  // namespace bioloc::carmen
