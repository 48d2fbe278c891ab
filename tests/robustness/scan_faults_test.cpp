// Fault injection on the scans both localizers receive: dropouts, "no return" everywhere,
// a blacked-out half, no beams at all, a scan from another LiDAR, absurd ranges. Defined
// behaviour: a beam that is not a reading is skipped (LaserScan::isValid); a scan with no
// usable beam updates nothing but the motion; every estimate stays finite, and tracking
// survives a stretch of such scans.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "bioloc/core/error.hpp"
#include "robustness_support.hpp"

namespace bioloc::robustness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kSteps = 40;
// The faulty stretch: scans [kFaultBegin, kFaultEnd) of the drive.
constexpr std::size_t kFaultBegin = 10;
constexpr std::size_t kFaultEnd = 25;
// Tracking from the true start with noise-free scans stays within this. The drive turns
// 90° within one 0.1 m step at its corner; MCL samples that turn as arcs (it exceeds
// mcl.max_motion_step_a) and, with the room's 200-1000 particles, ends up to 0.32 m off.
constexpr double kTrackingTolerance = 0.4;

using ScanFault = std::function<void(LaserScan&)>;

// Tracks the drive from the true start, applying the fault to the scans of the faulty
// stretch, and returns every estimate.
std::vector<PoseEstimate> trackWithFault(Method method, const ScanFault& fault) {
  const World& world = asymmetricRoom();
  auto localizer = makeLocalizer(method);
  const std::vector<Pose2D> path = truePath(kSteps);
  localizer->initializeGaussian(path.front(), 0.2, 0.1);
  std::vector<PoseEstimate> estimates;
  for (std::size_t k = 0; k < path.size(); ++k) {
    LaserScan scan = castScan(world.map, path[k], 0.1 * static_cast<double>(k));
    if (k >= kFaultBegin && k < kFaultEnd) fault(scan);
    const Pose2D motion = k == 0 ? Pose2D{} : between(path[k - 1], path[k]);
    localizer->update(motion, scan);
    estimates.push_back(localizer->estimate());
  }
  return estimates;
}

void expectUsableAndTracking(const std::vector<PoseEstimate>& estimates, double tolerance) {
  const std::vector<Pose2D> path = truePath(kSteps);
  ASSERT_EQ(estimates.size(), path.size());
  for (std::size_t k = 0; k < estimates.size(); ++k) {
    EXPECT_TRUE(isUsable(estimates[k])) << "scan " << k;
  }
  EXPECT_LT(distance(estimates.back().pose, path.back()), tolerance)
      << "lost track after the faulty scans";
}

class ScanFaults : public testing::TestWithParam<Method> {};

TEST_P(ScanFaults, CleanDriveTracks) {
  // The reference the faulty runs are held to.
  expectUsableAndTracking(trackWithFault(GetParam(), [](LaserScan&) {}), kTrackingTolerance);
}

TEST_P(ScanFaults, ScansFullOfNaNAreSkipped) {
  expectUsableAndTracking(trackWithFault(GetParam(),
                                         [](LaserScan& s) {
                                           for (float& r : s.ranges) r = NAN;
                                         }),
                          kTrackingTolerance);
}

TEST_P(ScanFaults, InfiniteAndNegativeRangesAreSkipped) {
  expectUsableAndTracking(trackWithFault(GetParam(),
                                         [](LaserScan& s) {
                                           for (std::size_t i = 0; i < s.ranges.size(); ++i) {
                                             s.ranges[i] = i % 2 == 0 ? INFINITY : -1.0f;
                                           }
                                         }),
                          kTrackingTolerance);
}

TEST_P(ScanFaults, AllMaxRangeScansAreSkipped) {
  // "No return" on every beam (at and beyond range_max): no beam is a reading.
  expectUsableAndTracking(
      trackWithFault(GetParam(),
                     [](LaserScan& s) {
                       for (std::size_t i = 0; i < s.ranges.size(); ++i) {
                         s.ranges[i] = static_cast<float>(s.range_max + (i % 2 == 0 ? 0.0 : 5.0));
                       }
                     }),
      kTrackingTolerance);
}

TEST_P(ScanFaults, ZeroBeamScansAreSkipped) {
  expectUsableAndTracking(trackWithFault(GetParam(), [](LaserScan& s) { s.ranges.clear(); }),
                          kTrackingTolerance);
}

TEST_P(ScanFaults, BlackedOutHalfStillTracks) {
  // One half of the field of view returns nothing (a dropout, NaN).
  expectUsableAndTracking(trackWithFault(GetParam(),
                                         [](LaserScan& s) {
                                           for (std::size_t i = 0; i < s.ranges.size() / 2; ++i) {
                                             s.ranges[i] = NAN;
                                           }
                                         }),
                          kTrackingTolerance);
}

TEST_P(ScanFaults, CoveredHalfReadingZeroStaysFinite) {
  // A covered window reads 0 m: valid readings that contradict the map. The estimate may
  // degrade but must stay finite, and the drive ends within a looser bound.
  expectUsableAndTracking(trackWithFault(GetParam(),
                                         [](LaserScan& s) {
                                           for (std::size_t i = 0; i < s.ranges.size() / 2; ++i) {
                                             s.ranges[i] = 0.0f;
                                           }
                                         }),
                          2.0 * kTrackingTolerance);
}

TEST_P(ScanFaults, ScanFromTheWrongLidarLayoutStaysFinite) {
  // A 180-degree, 1-degree LiDAR's ranges read as if they covered 360 degrees: every
  // endpoint is in the wrong place. Nothing to track on, but nothing may break either.
  const World& world = asymmetricRoom();
  auto localizer = makeLocalizer(GetParam());
  const std::vector<Pose2D> path = truePath(kSteps);
  localizer->initializeGaussian(path.front(), 0.2, 0.1);
  const LidarLayout sick{181, -kPi / 2.0, kPi / 180.0, 8.0};
  for (std::size_t k = 0; k < path.size(); ++k) {
    LaserScan scan = castScan(world.map, path[k], 0.1 * static_cast<double>(k), sick);
    scan.angle_min = -kPi;
    scan.angle_increment = 2.0 * kPi / 181.0;
    localizer->update(k == 0 ? Pose2D{} : between(path[k - 1], path[k]), scan);
    ASSERT_TRUE(isUsable(localizer->estimate())) << "scan " << k;
  }
}

TEST_P(ScanFaults, AbsurdBeamLayoutStaysFinite) {
  // Increments far beyond a turn and a start angle of a million radians.
  const World& world = asymmetricRoom();
  auto localizer = makeLocalizer(GetParam());
  const std::vector<Pose2D> path = truePath(10);
  localizer->initializeGaussian(path.front(), 0.2, 0.1);
  for (std::size_t k = 0; k < path.size(); ++k) {
    LaserScan scan = castScan(world.map, path[k], 0.1 * static_cast<double>(k));
    scan.angle_min = 1e6;
    scan.angle_increment = 7.5;
    localizer->update(k == 0 ? Pose2D{} : between(path[k - 1], path[k]), scan);
    ASSERT_TRUE(isUsable(localizer->estimate())) << "scan " << k;
  }
}

TEST_P(ScanFaults, EveryBeamOffTheMapStaysFinite) {
  // Valid but far readings (1 km, within a range_max of 2 km): every endpoint falls off
  // the map, where both observation models score the outside value.
  expectUsableAndTracking(trackWithFault(GetParam(),
                                         [](LaserScan& s) {
                                           s.range_max = 2000.0;
                                           for (float& r : s.ranges) r = 1000.0f;
                                         }),
                          2.0 * kTrackingTolerance);
}

// MCL's z_rand term needs range_max: a scan with usable beams and an infinite range_max
// is a clear InputError (documented on MclLocalizer::update), not a silent NaN weight.
TEST(ScanFaultsMcl, InfiniteRangeMaxIsAnInputError) {
  const World& world = asymmetricRoom();
  auto localizer = makeLocalizer(Method::Mcl);
  const Pose2D start = truePath(1).front();
  localizer->initializeGaussian(start, 0.2, 0.1);
  LaserScan scan = castScan(world.map, start, 0.0);
  scan.range_max = kInf;
  EXPECT_THROW(localizer->update({}, scan), InputError);
  // The filter is still usable after the rejected scan.
  EXPECT_TRUE(isUsable(localizer->estimate()));
  localizer->update({}, castScan(world.map, start, 0.1));
  EXPECT_TRUE(isUsable(localizer->estimate()));
}

// The pose-cell observation needs no range_max: every finite, non-negative range is used.
TEST(ScanFaultsPoseCell, InfiniteRangeMaxUsesEveryFiniteBeam) {
  expectUsableAndTracking(
      trackWithFault(Method::PoseCell, [](LaserScan& s) { s.range_max = kInf; }),
      kTrackingTolerance);
}

// Ranges of 1e30 m are valid readings by LaserScan's rules (finite, below range_max). The
// defined behaviour is the off-map case above: endpoints score the outside value.
void expectAstronomicalRangesStayFinite(Method method, double range_max) {
  expectUsableAndTracking(trackWithFault(method,
                                         [range_max](LaserScan& s) {
                                           s.range_max = range_max;
                                           for (float& r : s.ranges) r = 1e30f;
                                         }),
                          2.0 * kTrackingTolerance);
}

TEST(ScanFaultsMcl, AstronomicalRangesStayFinite) {
  // MCL's z_rand term needs a finite range_max.
  expectAstronomicalRangesStayFinite(Method::Mcl, 1e38);
}

// Ranges of 1e30 m used to crash the pose cells (segfault): the observation's padding
// overflowed int and its endpoint offsets indexed far outside the padded grid. Now
// PoseCellNetwork::step shortens every beam that cannot reach the map from any cell to
// the network's reach, where it scores the same outside value.
TEST(ScanFaultsPoseCell, AstronomicalRangesStayFinite) {
  expectAstronomicalRangesStayFinite(Method::PoseCell, kInf);
}

// A beam the map cannot see from any cell scores the outside value, however long it is:
// the network runs bit for bit as on a scan whose such beams end just off the map (10.15 m
// in the 8 m x 6 m room, whose diagonal is 10 m).
TEST(ScanFaultsPoseCell, AstronomicalRangesScoreLikeBeamsJustOffTheMap) {
  const World& world = asymmetricRoom();
  const std::vector<Pose2D> path = truePath(12);
  PoseCellParams params = testPoseCellParams();
  params.max_beams = 0;  // every beam, so the same beams are used in both runs
  PoseCellNetwork astronomical(world.field, params);
  PoseCellNetwork just_off(world.field, params);
  astronomical.initializeGaussian(path.front(), 0.2, 0.1);
  just_off.initializeGaussian(path.front(), 0.2, 0.1);
  for (std::size_t k = 0; k < path.size(); ++k) {
    LaserScan a = castScan(world.map, path[k], 0.1 * static_cast<double>(k));
    a.range_max = kInf;
    LaserScan b = a;
    for (std::size_t i = 0; i < a.ranges.size(); i += 3) {
      a.ranges[i] = i % 2 == 0 ? 1e30f : 1e6f;
      b.ranges[i] = 10.15f;
    }
    const Pose2D motion = k == 0 ? Pose2D{} : between(path[k - 1], path[k]);
    astronomical.step(motion, &a);
    just_off.step(motion, &b);
    ASSERT_FALSE(astronomical.empty()) << "scan " << k;
    ASSERT_EQ(astronomical.activeCellCount(), just_off.activeCellCount()) << "scan " << k;
    ASSERT_EQ(astronomical.activity().sum(), just_off.activity().sum()) << "scan " << k;
    ASSERT_EQ(astronomical.lastPacket().pose.x, just_off.lastPacket().pose.x) << "scan " << k;
    ASSERT_EQ(astronomical.lastPacket().pose.y, just_off.lastPacket().pose.y) << "scan " << k;
  }
}

// A sensor offset that is not finite: between() of two huge CARMEN poses overflows.
void expectNonFiniteSensorOffsetStaysFinite(Method method) {
  expectUsableAndTracking(trackWithFault(method,
                                         [](LaserScan& s) {
                                           s.sensor_offset = {kNaN, kNaN, kNaN};
                                         }),
                          2.0 * kTrackingTolerance);
}

TEST(ScanFaultsMcl, NonFiniteSensorOffsetStaysFinite) {
  expectNonFiniteSensorOffsetStaysFinite(Method::Mcl);
}

// A NaN sensor offset used to crash the pose cells (NaN endpoint offsets cast to int).
// The pose cells have no use for a scan whose endpoints are all undefined: an InputError
// naming the scan, the network left as it was and usable with the next scan.
TEST(ScanFaultsPoseCell, NonFiniteOrAbsurdSensorOffsetIsAnInputError) {
  const World& world = asymmetricRoom();
  auto localizer = makeLocalizer(Method::PoseCell);
  const Pose2D start = truePath(1).front();
  localizer->initializeGaussian(start, 0.2, 0.1);
  localizer->update({}, castScan(world.map, start, 0.0));
  const PoseEstimate before = localizer->estimate();
  // Not finite, or finite but absurd (a LiDAR 1e30 m from the robot).
  for (const Pose2D offset : {Pose2D{kNaN, 0.0, 0.0}, Pose2D{0.0, kInf, 0.0},
                              Pose2D{0.0, 0.0, kNaN}, Pose2D{1e30, 0.0, 0.0}}) {
    LaserScan scan = castScan(world.map, start, 0.1);
    scan.sensor_offset = offset;
    EXPECT_THROW(localizer->update({}, scan), InputError);
  }
  LaserScan bad_angles = castScan(world.map, start, 0.1);
  bad_angles.angle_increment = kNaN;
  EXPECT_THROW(localizer->update({}, bad_angles), InputError);
  EXPECT_EQ(localizer->estimate().pose.x, before.pose.x);
  EXPECT_EQ(localizer->estimate().pose.y, before.pose.y);
  localizer->update({}, castScan(world.map, start, 0.2));
  EXPECT_TRUE(isUsable(localizer->estimate()));
  EXPECT_LT(distance(localizer->estimate().pose, start), kTrackingTolerance);
}

INSTANTIATE_TEST_SUITE_P(BothLocalizers, ScanFaults, testing::Values(Method::PoseCell, Method::Mcl),
                         methodName);

}  // namespace
}  // namespace bioloc::robustness
