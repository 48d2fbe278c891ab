#include "bioloc/frontend/cloud_sequence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "bioloc/frontend/cloud_projection.hpp"
#include "bioloc/frontend/cloud_sequence_log.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "frontend/formats_test_support.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

const Cloud3D kCloud = {{1.0f, 0.0f, 0.5f}, {0.0f, 2.0f, 0.5f}};

TEST(CloudSequence, FileNamesAreStampsInNumericOrder) {
  test::ScratchDir dir;
  for (const char* name : {"10.0.pcd", "0.5.pcd", "2.pcd"}) writePcd(dir.file(name), kCloud);
  test::writeBytes(dir.file("notes.txt"), "not a cloud");
  const std::vector<CloudFrame> frames = listCloudSequence(dir.path());
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].stamp, 0.5);
  EXPECT_EQ(frames[1].stamp, 2.0);
  EXPECT_EQ(frames[2].stamp, 10.0);
  EXPECT_EQ(frames[2].file, dir.file("10.0.pcd"));
}

TEST(CloudSequence, KittiLayoutTakesStampsFromTimesTxt) {
  test::ScratchDir dir;
  fs::create_directory(dir.file("velodyne"));
  for (const char* name : {"000001.bin", "000000.bin", "000002.bin"}) {
    writeKittiBin(dir.file("velodyne") / name, kCloud);
  }
  test::writeBytes(dir.file("times.txt"), "0.000000e+00\n# comment\n1.036e-01\n\n2.072e-01\n");
  const std::vector<CloudFrame> frames = listCloudSequence(dir.path());
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].file, dir.file("velodyne") / "000000.bin");
  EXPECT_EQ(frames[1].stamp, 0.1036);
  EXPECT_EQ(frames[2].file, dir.file("velodyne") / "000002.bin");
}

TEST(CloudSequence, BadFoldersNameTheCulprit) {
  test::ScratchDir dir;
  test::expectInputError([&] { listCloudSequence(dir.path()); }, dir.path(), 0);  // empty
  test::expectInputError([&] { listCloudSequence(dir.file("absent")); }, dir.file("absent"), 0);
  writeKittiBin(dir.file("a.bin"), kCloud);
  test::expectInputError([&] { listCloudSequence(dir.path()); }, dir.file("a.bin"), 0);  // name
  writeKittiBin(dir.file("b.bin"), kCloud);
  test::writeBytes(dir.file("times.txt"), "1.0\n");
  test::expectInputError([&] { listCloudSequence(dir.path()); }, dir.file("times.txt"), 0);
  test::writeBytes(dir.file("times.txt"), "1.0\n0.5\n");
  test::expectInputError([&] { listCloudSequence(dir.path()); }, dir.file("times.txt"), 2);
  test::writeBytes(dir.file("times.txt"), "1.0\nlater\n");
  test::expectInputError([&] { listCloudSequence(dir.path()); }, dir.file("times.txt"), 2);
  test::writeBytes(dir.file("times.txt"), "1\n2\n3\n");
  test::expectInputError([&] { listCloudSequence(dir.path()); }, dir.file("times.txt"), 3);
  writePcd(dir.file("c.pcd"), kCloud);
  test::expectInputError([&] { listCloudSequence(dir.path()); }, dir.path(), 0);  // mixed

  test::ScratchDir twins;
  writePcd(twins.file("1.pcd"), kCloud);
  writePcd(twins.file("1.0.pcd"), kCloud);
  try {
    listCloudSequence(twins.path());
    ADD_FAILURE() << "same stamp twice";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("same stamp"), std::string::npos) << e.what();
  }
}

TEST(CloudSequence, OdometryFromTumAndCarmenAgrees) {
  test::ScratchDir dir;
  const Trajectory truth = {
      {1.0, {0.0, 0.0, 0.0}}, {2.0, {1.0, 0.5, 0.3}}, {3.5, {2.0, 1.0, -3.0}}};
  writeTum(dir.file("odom.tum"), truth);
  {
    carmen::LogWriter log(dir.file("odom.log.gz"));
    for (const StampedPose& p : truth) {
      carmen::OdomMessage m;
      m.pose = p.pose;
      m.stamps = {p.stamp, "host", p.stamp};
      log.write(m);
      carmen::ParamMessage param;
      param.name = "x";
      param.value = "y";
      log.write(param);
    }
    log.close();
  }
  const Trajectory tum = readOdometry(dir.file("odom.tum"));
  const Trajectory carmen = readOdometry(dir.file("odom.log.gz"));
  ASSERT_EQ(tum.size(), 3u);
  ASSERT_EQ(carmen.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(carmen[i].stamp, truth[i].stamp);
    EXPECT_EQ(carmen[i].pose.x, truth[i].pose.x);
    EXPECT_NEAR(tum[i].pose.y, truth[i].pose.y, 1e-6);
    EXPECT_NEAR(tum[i].pose.theta, carmen[i].pose.theta, 1e-6);
  }
  test::writeBytes(dir.file("back.log"),
                   "ODOM 0 0 0 0 0 0 2.0 h 2.0\nODOM 1 0 0 0 0 0 1.0 h 1.0\n");
  test::expectInputError([&] { readOdometry(dir.file("back.log")); }, dir.file("back.log"), 2);
  test::writeBytes(dir.file("none.log"), "PARAM a b 1.0 h 1.0\n");
  test::expectInputError([&] { readOdometry(dir.file("none.log")); }, dir.file("none.log"), 0);
}

TEST(CloudSequence, OdometryIsInterpolatedBetweenReadings) {
  const Trajectory odometry = {{1.0, {0.0, 0.0, 3.0}}, {2.0, {1.0, -2.0, -3.0}}};
  EXPECT_FALSE(odometryAt(odometry, 0.999));
  EXPECT_FALSE(odometryAt(odometry, 2.001));
  EXPECT_FALSE(odometryAt({}, 1.0));
  const Pose2D start = *odometryAt(odometry, 1.0);
  EXPECT_EQ(start.theta, 3.0);
  const Pose2D end = *odometryAt(odometry, 2.0);
  EXPECT_EQ(end.x, 1.0);
  const Pose2D quarter = *odometryAt(odometry, 1.25);
  EXPECT_DOUBLE_EQ(quarter.x, 0.25);
  EXPECT_DOUBLE_EQ(quarter.y, -0.5);
  // From 3 to -3 rad the short way passes through pi: a quarter of 2 pi - 6 past 3.
  EXPECT_NEAR(quarter.theta, normalizeAngle(3.0 + 0.25 * (2 * kPi - 6.0)), 1e-12);
}

TEST(CloudSequence, LogHoldsTheProjectionAtTheOdometryPose) {
  test::ScratchDir dir;
  const Cloud3D a = {{2.0f, 0.0f, 0.5f}, {0.0f, -1.0f, 0.5f}, {5.0f, 5.0f, 3.0f}};
  const Cloud3D b = {{-1.0f, 1.0f, 0.2f}};
  writeKittiBin(dir.file("0.bin"), a);
  writeKittiBin(dir.file("1.bin"), b);
  writeKittiBin(dir.file("2.bin"), b);
  const std::vector<CloudFrame> frames = {
      {0.5, dir.file("0.bin")}, {1.5, dir.file("1.bin")}, {9.0, dir.file("2.bin")}};
  const Trajectory odometry = {{0.0, {0.0, 0.0, 0.0}}, {2.0, {2.0, 0.0, 1.0}}};
  CloudProjectionParams projection;
  projection.binning.beams = 90;
  std::size_t calls = 0;
  const CloudLogReport report = writeCloudSequenceLog(
      frames, odometry, projection, dir.file("run.log"),
      [&](std::size_t done, std::size_t total) { calls += done <= total ? 1 : 100; });
  EXPECT_EQ(calls, 3u);
  EXPECT_EQ(report.clouds, 3u);
  EXPECT_EQ(report.written, 2u);
  EXPECT_EQ(report.without_odometry, 1u);
  EXPECT_EQ(report.totals.input, 4u);

  const std::vector<carmen::Message> messages = test::readAll(dir.file("run.log"));
  ASSERT_EQ(messages.size(), 4u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& odom = std::get<carmen::OdomMessage>(messages[2 * k]);
    const auto& laser = std::get<carmen::LaserMessage>(messages[2 * k + 1]);
    const Pose2D pose = *odometryAt(odometry, frames[k].stamp);
    test::expectSamePose(odom.pose, pose);
    test::expectSamePose(laser.robot_pose, pose);
    test::expectSamePose(laser.laser_pose, pose);
    EXPECT_EQ(laser.scan.stamp, frames[k].stamp);
    EXPECT_EQ(odom.stamps.ipc, frames[k].stamp);
    const LaserScan expected = projectCloud(k == 0 ? a : b, projection);
    ASSERT_EQ(laser.scan.ranges.size(), expected.ranges.size());
    EXPECT_NEAR(laser.scan.angle_min, expected.angle_min, 1e-12);
    EXPECT_NEAR(laser.scan.angle_increment, expected.angle_increment, 1e-12);
    for (std::size_t i = 0; i < expected.ranges.size(); ++i) {
      EXPECT_EQ(laser.scan.isValid(i), expected.isValid(i)) << i;
      if (expected.isValid(i)) {
        EXPECT_EQ(laser.scan.ranges[i], expected.ranges[i]);
      }
    }
  }
}

}  // namespace
}  // namespace bioloc
