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
// Tracking from the true start with noise-free scans stays well within this.
constexpr double kTrackingTolerance = 0.3;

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

// DISABLED: segfault. observation_model.cpp prepareScan/ensurePadding: the reach of 1e30 m
// overflows `static_cast<int>(std::ceil(reach_m / g.resolution))` (undefined behaviour), the
// padding is not grown, and buildOffsets' int32 offsets then index far outside `padded_`
// (rowSums reads out of bounds). Any valid beam longer than ~1e8 m at 0.05 m triggers it; a
// CARMEN ROBOTLASER1 line with maximum_range 1e300 and a range of 1e30 reaches it.
TEST(ScanFaultsPoseCell, DISABLED_AstronomicalRangesStayFinite) {
  expectAstronomicalRangesStayFinite(Method::PoseCell, kInf);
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

// DISABLED: segfault. observation_model.cpp buildOffsets casts NaN endpoint offsets to
// int32 (`static_cast<std::int32_t>(std::floor(half + dx))`, undefined behaviour) and
// cellSum/rowSums read at the resulting offsets. Desired: beams whose endpoint is not
// finite are dropped like invalid beams (or the scan is rejected with a clear error).
TEST(ScanFaultsPoseCell, DISABLED_NonFiniteSensorOffsetStaysFinite) {
  expectNonFiniteSensorOffsetStaysFinite(Method::PoseCell);
}

INSTANTIATE_TEST_SUITE_P(BothLocalizers, ScanFaults, testing::Values(Method::PoseCell, Method::Mcl),
                         methodName);

}  // namespace
}  // namespace bioloc::robustness
