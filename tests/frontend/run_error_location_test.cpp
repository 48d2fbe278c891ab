// An error the localizer raises on one scan used to name no file ("laser scan at t=...:
// sensor offset ..."); runLocalization now names the log and the scan's line.
#include <gtest/gtest.h>

#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "formats_test_support.hpp"
#include "robustness/robustness_support.hpp"

namespace bioloc {
namespace {

// Three good scans, then one whose laser sits 2 km from the robot: its line is the fourth.
void writeLogWithAFarSensor(const std::filesystem::path& path) {
  carmen::LogWriter log(path);
  for (int k = 0; k < 4; ++k) {
    carmen::LaserMessage m;
    m.scan.stamp = 0.1 * k;
    m.scan.angle_min = -3.0;
    m.scan.angle_increment = 6.0 / 90.0;
    m.scan.range_max = 10.0;
    m.scan.ranges.assign(91, 1.0F);
    m.robot_pose = {1.0, 1.0, 0.0};
    m.laser_pose = k < 3 ? m.robot_pose : Pose2D{2001.0, 1.0, 0.0};
    m.scan.sensor_offset = between(m.robot_pose, m.laser_pose);  // what the writer checks
    m.stamps = {m.scan.stamp, "test", m.scan.stamp};
    log.write(m);
  }
  log.close();
}

class RunErrorLocation : public testing::TestWithParam<robustness::Method> {};

TEST_P(RunErrorLocation, AScanTheLocalizerRejectsNamesTheLogLine) {
  test::ScratchDir dir;
  const auto log = dir.file("run.log");
  writeLogWithAFarSensor(log);
  try {
    (void)runLocalization(robustness::asymmetricRoom().map, log,
                          robustness::runOptions(GetParam()));
    if (GetParam() == robustness::Method::PoseCell) FAIL() << "the 2 km sensor offset ran";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), log.string());
    EXPECT_EQ(e.line(), 4u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(BothMethods, RunErrorLocation,
                         testing::Values(robustness::Method::PoseCell, robustness::Method::Mcl));

}  // namespace
}  // namespace bioloc
