// A CARMEN log with both FLASER and ROBOTLASER1 lines used to feed both streams to the
// localizer: two poses per stamp, from two sensors. runLocalization now uses one stream
// (LocalizationRunOptions::laser): under auto the type of the first laser message, the
// others skipped and counted (LocalizationRunResult::skipped_laser_messages).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "robustness/robustness_support.hpp"

namespace bioloc {
namespace {

using namespace bioloc::robustness;

// FLASER's fixed layout: 180 beams from -pi/2, one degree apart.
const LidarLayout kFlaserLayout{180, -kPi / 2.0, kPi / 180.0, 10.0};

std::string flaserLine(const Pose2D& pose, const LaserScan& scan) {
  std::ostringstream line;
  line.precision(17);
  line << "FLASER " << scan.ranges.size();
  for (const float r : scan.ranges) line << ' ' << r;
  for (int k = 0; k < 2; ++k) line << ' ' << pose.x << ' ' << pose.y << ' ' << pose.theta;
  line << ' ' << scan.stamp << " host " << scan.stamp << '\n';
  return line.str();
}

// Each step logged twice: as FLASER (first) and as ROBOTLASER1, at the same stamp.
std::string mixedLog(std::size_t steps) {
  const World& world = asymmetricRoom();
  const std::vector<Pose2D> path = truePath(steps);
  std::string log = "# a log from a robot whose logger wrote both laser messages\n";
  for (std::size_t k = 0; k < steps; ++k) {
    const double stamp = 0.1 * static_cast<double>(k);
    log += flaserLine(path[k], castScan(world.map, path[k], stamp, kFlaserLayout));
    log += robotLaser1Line(path[k], castScan(world.map, path[k], stamp));
  }
  return log;
}

LocalizationRunResult runOn(const std::string& log_text, LaserChoice choice, ScratchDir& dir) {
  writeBytes(dir.file("mixed.log"), log_text);
  LocalizationRunOptions options = runOptions(Method::PoseCell);
  options.laser = choice;
  return runLocalization(asymmetricRoom().map, dir.file("mixed.log"), options);
}

TEST(CarmenLaserChoice, AutoTakesTheFirstLaserTypeAndCountsTheOthers) {
  ScratchDir dir;
  const LocalizationRunResult r = runOn(mixedLog(10), LaserChoice::Auto, dir);
  EXPECT_EQ(r.trajectory.size(), 10u) << "one pose per stamp";
  EXPECT_EQ(r.scans, 10u);
  ASSERT_TRUE(r.laser_type.has_value());
  EXPECT_EQ(*r.laser_type, carmen::LaserType::FLaser);
  EXPECT_EQ(r.skipped_laser_messages, 10u);
  for (std::size_t k = 1; k < r.trajectory.size(); ++k) {
    EXPECT_GT(r.trajectory[k].stamp, r.trajectory[k - 1].stamp);
  }
}

TEST(CarmenLaserChoice, AnExplicitChoiceTakesOnlyThatType) {
  ScratchDir dir;
  const LocalizationRunResult r = runOn(mixedLog(10), LaserChoice::RobotLaser1, dir);
  EXPECT_EQ(r.trajectory.size(), 10u);
  ASSERT_TRUE(r.laser_type.has_value());
  EXPECT_EQ(*r.laser_type, carmen::LaserType::RobotLaser1);
  EXPECT_EQ(r.skipped_laser_messages, 10u);
  // ROBOTLASER1 carries the full 360-degree scans: tracking holds.
  EXPECT_LT(distance(r.trajectory.back().pose, truePath(10).back()), 0.3);
}

TEST(CarmenLaserChoice, AChoiceTheLogDoesNotHoldIsAnInputError) {
  ScratchDir dir;
  try {
    (void)runOn(mixedLog(5), LaserChoice::RLaser, dir);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), dir.file("mixed.log").string());
    EXPECT_NE(std::string(e.what()).find("no RLASER message in the log (10 laser messages"),
              std::string::npos)
        << e.what();
  }
}

TEST(CarmenLaserChoice, ASingleStreamLogSkipsNothing) {
  ScratchDir dir;
  std::string log;
  for (const LogScan& s : driveScans(6)) log += robotLaser1Line(s.odom, s.scan);
  const LocalizationRunResult r = runOn(log, LaserChoice::Auto, dir);
  EXPECT_EQ(r.trajectory.size(), 6u);
  EXPECT_EQ(r.skipped_laser_messages, 0u);
}

TEST(CarmenLaserChoice, NamesParseInAnyCase) {
  EXPECT_EQ(parseLaserChoice("auto"), LaserChoice::Auto);
  EXPECT_EQ(parseLaserChoice("FLASER"), LaserChoice::FLaser);
  EXPECT_EQ(parseLaserChoice("rlaser"), LaserChoice::RLaser);
  EXPECT_EQ(parseLaserChoice("RobotLaser1"), LaserChoice::RobotLaser1);
  try {
    (void)parseLaserChoice("SONAR");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("auto, FLASER, RLASER or ROBOTLASER1"), std::string::npos);
  }
}

}  // namespace
}  // namespace bioloc
