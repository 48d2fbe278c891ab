// Fault injection on odometry, through the Localizer classes and through runLocalization on
// synthetic CARMEN logs: jumps, overflowing and non-finite motion, time going backwards,
// duplicated stamps, very high message rates. Defined behaviour: one finite pose per scan;
// activity that leaves the map re-initializes the pose cells (counted); a motion that is
// not finite is a clear error.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "robustness_support.hpp"

namespace bioloc::robustness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class OdometryFaults : public testing::TestWithParam<Method> {};

// Drives 20 scans, replacing the motion of scan 10 by `jump`; returns the estimates.
std::vector<PoseEstimate> driveWithJump(Localizer& localizer, const Pose2D& jump) {
  const World& world = asymmetricRoom();
  const std::vector<Pose2D> path = truePath(20);
  localizer.initializeGaussian(path.front(), 0.2, 0.1);
  std::vector<PoseEstimate> estimates;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Pose2D motion = k == 0 ? Pose2D{} : k == 10 ? jump : between(path[k - 1], path[k]);
    localizer.update(motion, castScan(world.map, path[k], 0.1 * static_cast<double>(k)));
    estimates.push_back(localizer.estimate());
  }
  return estimates;
}

TEST_P(OdometryFaults, JumpWithinTheMapStaysFinite) {
  auto localizer = makeLocalizer(GetParam());
  for (const PoseEstimate& e : driveWithJump(*localizer, {2.0, -1.5, 1.0})) {
    EXPECT_TRUE(isUsable(e));
  }
}

TEST_P(OdometryFaults, JumpOffTheMapStaysFinite) {
  auto localizer = makeLocalizer(GetParam());
  for (const PoseEstimate& e : driveWithJump(*localizer, {30.0, 0.0, 0.0})) {
    EXPECT_TRUE(isUsable(e));
  }
}

TEST(OdometryFaultsPoseCell, JumpOffTheMapReinitializesAndRelocalizes) {
  // All activity leaves the map: the network must re-initialize over the free space (and
  // count it) rather than go silent, and the remaining clean scans find the robot again.
  const World& world = asymmetricRoom();
  PoseCellLocalizer localizer(world.field, world.field, world.free_mask, testPoseCellParams());
  const std::vector<PoseEstimate> estimates = driveWithJump(localizer, {30.0, 0.0, 0.0});
  EXPECT_GE(localizer.reinitializations(), 1u);
  ASSERT_TRUE(localizer.lastReinitialization().has_value());
  EXPECT_EQ(localizer.lastReinitialization()->update, 11u);  // the jump is the 11th update
  ASSERT_TRUE(isUsable(estimates.back()));
  EXPECT_LT(distance(estimates.back().pose, truePath(20).back()), 0.3);
}

TEST_P(OdometryFaults, KilometreJumpStaysFinite) {
  auto localizer = makeLocalizer(GetParam());
  for (const PoseEstimate& e : driveWithJump(*localizer, {1e3, -1e3, 0.0})) {
    EXPECT_TRUE(isUsable(e));
  }
}

TEST(OdometryFaultsMcl, HugeFiniteMotionStaysFinite) {
  // 1e7 m and 1e12 m in one step: finite, so valid motions, far beyond any map.
  for (const double m : {1e7, 1e12}) {
    SCOPED_TRACE(m);
    auto localizer = makeLocalizer(Method::Mcl);
    for (const PoseEstimate& e : driveWithJump(*localizer, {m, -m, 0.0})) {
      EXPECT_TRUE(isUsable(e));
    }
  }
}

// A step longer than the network moves every cell off it, as a jump off the map does: the
// network is cleared before path integration (whose scratch grows with the shift: 1e7 m
// used to throw std::bad_alloc, 1e9 m std::length_error) and re-initializes, counted.
TEST(OdometryFaultsPoseCell, HugeFiniteMotionReinitializes) {
  for (const double m : {1e7, 1e12}) {
    SCOPED_TRACE(m);
    const World& world = asymmetricRoom();
    PoseCellLocalizer localizer(world.field, world.field, world.free_mask, testPoseCellParams());
    for (const PoseEstimate& e : driveWithJump(localizer, {m, -m, 0.0})) {
      EXPECT_TRUE(isUsable(e));
    }
    EXPECT_GE(localizer.reinitializations(), 1u);
    ASSERT_TRUE(localizer.lastReinitialization().has_value());
    EXPECT_EQ(localizer.lastReinitialization()->update, 11u);  // the jump's update
  }
}

// A NaN motion cannot be integrated: a ConfigError, after which the localizer still holds
// its belief and keeps working.
void expectNonFiniteMotionIsAClearError(Localizer& localizer) {
  const World& world = asymmetricRoom();
  const Pose2D start = truePath(1).front();
  localizer.initializeGaussian(start, 0.2, 0.1);
  localizer.update({}, castScan(world.map, start, 0.0));
  EXPECT_THROW(localizer.update({kNaN, 0.0, 0.0}, castScan(world.map, start, 0.1)), ConfigError);
  EXPECT_TRUE(isUsable(localizer.estimate()));
  localizer.update({}, castScan(world.map, start, 0.2));
  EXPECT_TRUE(isUsable(localizer.estimate()));
  EXPECT_LT(distance(localizer.estimate().pose, start), 0.3);
}

TEST(OdometryFaultsMcl, NonFiniteMotionIsAClearError) {
  auto localizer = makeLocalizer(Method::Mcl);
  expectNonFiniteMotionIsAClearError(*localizer);
}

// A NaN motion used to reach path integration, which cast NaN shifts to int (undefined
// behaviour). Now PoseCellNetwork::step rejects it first, as MclLocalizer does.
TEST(OdometryFaultsPoseCell, NonFiniteMotionIsAClearError) {
  auto localizer = makeLocalizer(Method::PoseCell);
  expectNonFiniteMotionIsAClearError(*localizer);
}

// Through runLocalization: logs written by LogWriter, read back by LogReader.

TEST_P(OdometryFaults, DuplicatedStampsGiveOnePosePerScan) {
  ScratchDir dir;
  std::vector<LogScan> scans;
  for (const LogScan& s : driveScans(15)) {
    scans.push_back(s);
    scans.push_back(s);  // the same message logged twice
  }
  writeLog(dir.file("run.log"), scans);
  const LocalizationRunResult r =
      runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam()));
  expectOnePosePerScan(r, scans);
  EXPECT_NO_THROW(writeTum(dir.file("est.tum"), r.trajectory));
}

TEST_P(OdometryFaults, HighMessageRatesAreCountedNotDropped) {
  // Scans 1 ms apart (a 1 kHz "LiDAR") with 40 ODOM messages each.
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(60);
  for (std::size_t k = 0; k < scans.size(); ++k)
    scans[k].scan.stamp = 1e-3 * static_cast<double>(k);
  writeLog(dir.file("run.log"), scans, 40);
  const LocalizationRunResult r =
      runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam()));
  expectOnePosePerScan(r, scans);
  EXPECT_EQ(r.odometry_messages, 40 * scans.size());
  EXPECT_LT(distance(r.trajectory.back().pose, scans.back().odom), 0.3);
}

TEST_P(OdometryFaults, TimeGoingBackwardsGivesOnePosePerScan) {
  // The log's clock jumps back 5 s halfway: the reader counts it (a warning) and the run
  // still answers every scan at the scan's own stamp.
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(20);
  for (std::size_t k = 10; k < scans.size(); ++k) scans[k].scan.stamp -= 5.0;
  writeLog(dir.file("run.log"), scans);
  carmen::LogReader reader(dir.file("run.log"));
  while (reader.next()) {
  }
  EXPECT_EQ(reader.stats().backwards_stamps, 1u);
  const LocalizationRunResult r =
      runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam()));
  expectOnePosePerScan(r, scans);
}

// A run over a log whose clock goes backwards answers every scan at its own stamp, out of
// order, which writeTum refuses. sortByStamp puts the trajectory in stamp order and counts
// the poses that were out of order (the warning `bioloc localize` prints); every pose is
// written with its own stamp and reads back.
TEST_P(OdometryFaults, TrajectoryOfABackwardsClockCanBeWritten) {
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(20);
  for (std::size_t k = 10; k < scans.size(); ++k) scans[k].scan.stamp -= 5.0;
  writeLog(dir.file("run.log"), scans);
  LocalizationRunResult r =
      runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam()));
  const Trajectory in_run_order = r.trajectory;
  EXPECT_THROW(writeTum(dir.file("est.tum"), r.trajectory), std::invalid_argument);
  EXPECT_EQ(sortByStamp(r.trajectory), 10u);  // the 10 scans after the jump back
  ASSERT_NO_THROW(writeTum(dir.file("est.tum"), r.trajectory));
  const Trajectory read = readTum(dir.file("est.tum"));
  ASSERT_EQ(read.size(), scans.size());
  // The second half (stamps -4.0 .. -3.1) comes first, each half in run order.
  for (std::size_t k = 0; k < read.size(); ++k) {
    const StampedPose& expected = in_run_order[(k + 10) % 20];
    EXPECT_NEAR(read[k].stamp, expected.stamp, 1e-6) << k;
    EXPECT_NEAR(read[k].pose.x, expected.pose.x, 1e-6) << k;
    EXPECT_NEAR(read[k].pose.y, expected.pose.y, 1e-6) << k;
  }
  // A sorted trajectory is left alone.
  const Trajectory sorted = r.trajectory;
  EXPECT_EQ(sortByStamp(r.trajectory), 0u);
  for (std::size_t k = 0; k < sorted.size(); ++k) EXPECT_EQ(r.trajectory[k].stamp, sorted[k].stamp);
}

TEST(OdometryFaultsRun, PoseCellJumpInTheLogIsReportedAsAReinitialization) {
  // Odometry that teleports 30 m east between two scans (a reset odometry frame).
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(20);
  for (std::size_t k = 10; k < scans.size(); ++k) scans[k].odom.x += 30.0;
  writeLog(dir.file("run.log"), scans);
  const LocalizationRunResult r =
      runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(Method::PoseCell));
  expectOnePosePerScan(r, scans);
  EXPECT_GE(r.reinitializations, 1u);
}

// ODOM/laser poses near +/-1e308 are finite, but their difference overflows to inf/NaN
// (MCL used to throw a ConfigError without file or line, the pose cells integrated a
// non-finite shift). The CARMEN reader now rejects pose coordinates beyond 1e9 m, naming
// the file and the line.
TEST_P(OdometryFaults, OverflowingOdometryInALogIsAnInputError) {
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(6);
  scans[3].odom = {1e308, 1e308, 0.0};
  scans[4].odom = {-1e308, -1e308, 3.0};
  std::string log;
  for (const LogScan& s : scans) log += robotLaser1Line(s.odom, s.scan);
  writeBytes(dir.file("run.log"), log);
  try {
    runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam()));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), dir.file("run.log").string());
    EXPECT_EQ(e.line(), 4u) << e.what();  // the first overflowing pose
  }
}

INSTANTIATE_TEST_SUITE_P(BothLocalizers, OdometryFaults,
                         testing::Values(Method::PoseCell, Method::Mcl), methodName);

}  // namespace
}  // namespace bioloc::robustness
