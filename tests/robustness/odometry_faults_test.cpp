// Fault injection on odometry, through the Localizer classes and through runLocalization on
// synthetic CARMEN logs: jumps, overflowing and non-finite motion, time going backwards,
// duplicated stamps, very high message rates. Defined behaviour: one finite pose per scan;
// activity that leaves the map re-initializes the pose cells (counted); a motion that is
// not finite is a clear error.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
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

// DISABLED: path integration allocates scratch in proportion to the shift in cells (the
// spread of the per-layer offsets, axis_pass.cpp applyAxisPass: `length = kE + hi - lo`):
// a 1e5 m step takes ~1.4 GB, 1e7 m throws std::bad_alloc and 1e9 m std::length_error.
// Desired: the same as a jump off the map, activity leaves the network and it
// re-initializes (a shift beyond the network's extent clears the field directly).
TEST(OdometryFaultsPoseCell, DISABLED_HugeFiniteMotionReinitializes) {
  for (const double m : {1e7, 1e12}) {
    SCOPED_TRACE(m);
    const World& world = asymmetricRoom();
    PoseCellLocalizer localizer(world.field, world.field, world.free_mask, testPoseCellParams());
    for (const PoseEstimate& e : driveWithJump(localizer, {m, -m, 0.0})) {
      EXPECT_TRUE(isUsable(e));
    }
    EXPECT_GE(localizer.reinitializations(), 1u);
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

// DISABLED: PoseCellLocalizer::update accepts a NaN motion and path integration casts
// NaN shifts to int (path_integrator.cpp twoTapShift: undefined behaviour; UBSan reports
// it). Desired: ConfigError, as MclLocalizer does.
TEST(OdometryFaultsPoseCell, DISABLED_NonFiniteMotionIsAClearError) {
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

// DISABLED: a run over a log whose clock goes backwards produces a trajectory writeTum
// refuses (std::invalid_argument, "stamp ... lower than the previous one"), so `bioloc
// localize` loses the whole run at the very end. Desired: the run's output can always be
// written, e.g. runLocalization skips scans whose stamp is lower than the last one with a
// counted warning (LocalizationRunResult::skipped_scans), or the reader rejects the line.
TEST_P(OdometryFaults, DISABLED_TrajectoryOfABackwardsClockCanBeWritten) {
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(20);
  for (std::size_t k = 10; k < scans.size(); ++k) scans[k].scan.stamp -= 5.0;
  writeLog(dir.file("run.log"), scans);
  const LocalizationRunResult r =
      runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam()));
  EXPECT_NO_THROW(writeTum(dir.file("est.tum"), r.trajectory));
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

// DISABLED: CARMEN accepts any finite pose, and between() of ODOM poses near +/-1e308
// overflows to inf/NaN: MCL then throws ConfigError ("MCL odometry motion must be finite",
// no file or line) and the pose-cell network integrates a non-finite shift. Desired: the
// log is rejected with an InputError naming the file and line, or the scan is skipped with
// a counted warning.
TEST_P(OdometryFaults, DISABLED_OverflowingOdometryInALogIsAnInputError) {
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(6);
  scans[3].odom = {1e308, 1e308, 0.0};
  scans[4].odom = {-1e308, -1e308, 3.0};
  {
    std::ofstream log(dir.file("run.log"));
    for (const LogScan& s : scans) log << robotLaser1Line(s.odom, s.scan);
  }
  EXPECT_THROW(runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam())),
               InputError);
}

INSTANTIATE_TEST_SUITE_P(BothLocalizers, OdometryFaults,
                         testing::Values(Method::PoseCell, Method::Mcl), methodName);

}  // namespace
}  // namespace bioloc::robustness
