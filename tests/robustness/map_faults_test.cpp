// Fault injection on the map: no free space, a single cell, no walls, a map whose only
// free cell is walled in by unknown space. Defined behaviour: a map without free space is
// a clear error before any work; any other map localizes with one finite pose per scan.

#include <gtest/gtest.h>

#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "robustness_support.hpp"

namespace bioloc::robustness {
namespace {

GridGeometry geometry(int width, int height, double resolution) {
  GridGeometry g;
  g.resolution = resolution;
  g.width = width;
  g.height = height;
  return g;
}

class MapFaults : public testing::TestWithParam<Method> {};

TEST_P(MapFaults, MapWithoutFreeSpaceIsAnInputError) {
  ScratchDir dir;
  writeLog(dir.file("run.log"), driveScans(3));
  for (const Occupancy fill : {Occupancy::Occupied, Occupancy::Unknown}) {
    const OccupancyGrid map(geometry(40, 30, 0.05), fill);
    EXPECT_THROW(runLocalization(map, dir.file("run.log"), runOptions(GetParam())), InputError);
  }
}

TEST_P(MapFaults, LocalizerRefusesAMaskWithoutFreeSpace) {
  const OccupancyGrid map(geometry(40, 30, 0.05), Occupancy::Occupied);
  const LikelihoodGrid field = buildLikelihoodField(map, {0.1, 1.0});
  const Grid2D<std::uint8_t> mask = map.freeMask();
  if (GetParam() == Method::PoseCell) {
    EXPECT_THROW(PoseCellLocalizer(field, field, mask, testPoseCellParams()), ConfigError);
  } else {
    EXPECT_THROW(MclLocalizer(field, mask, testMclParams()), ConfigError);
  }
}

TEST_P(MapFaults, EmptyMapIsAnError) {
  // Zero cells: nothing to localize on; never a division by zero or an empty-vector read.
  ScratchDir dir;
  writeLog(dir.file("run.log"), driveScans(2));
  const OccupancyGrid map;
  EXPECT_THROW(runLocalization(map, dir.file("run.log"), runOptions(GetParam())), InputError);
}

TEST_P(MapFaults, OneByOneMapLocalizesOnItsOnlyCell) {
  // A single free cell 5 cm wide: the only place the robot can be.
  ScratchDir dir;
  const std::vector<LogScan> scans = driveScans(5);
  writeLog(dir.file("run.log"), scans);
  GridGeometry g = geometry(1, 1, 0.05);
  g.origin_x = 2.0;
  g.origin_y = 3.0;
  const OccupancyGrid map(g, Occupancy::Free);
  const LocalizationRunResult r =
      runLocalization(map, dir.file("run.log"), runOptions(GetParam(), /*tracking=*/false));
  expectOnePosePerScan(r, scans);
  // Global start: the belief lies on the map's one cell, within the network's cell size.
  const Pose2D& first = r.trajectory.front().pose;
  EXPECT_NEAR(first.x, 2.025, 0.1);
  EXPECT_NEAR(first.y, 3.025, 0.1);
}

TEST_P(MapFaults, MapWithoutWallsStaysFinite) {
  // All free, nothing occupied: the distance transform is +inf everywhere and the field
  // is flat. Nothing to match, but the run must answer every scan.
  ScratchDir dir;
  const std::vector<LogScan> scans = driveScans(10);
  writeLog(dir.file("run.log"), scans);
  const OccupancyGrid map(geometry(160, 120, 0.05), Occupancy::Free);
  expectOnePosePerScan(runLocalization(map, dir.file("run.log"), runOptions(GetParam())), scans);
  expectOnePosePerScan(runLocalization(map, dir.file("run.log"), runOptions(GetParam(), false)),
                       scans);
}

// One free map cell in unknown space, with a few walls far away.
LocalizationRunResult runOnFreeIsland(Method method, std::vector<LogScan>& scans) {
  ScratchDir dir;
  scans = driveScans(8);
  writeLog(dir.file("run.log"), scans);
  OccupancyGrid map(geometry(160, 120, 0.05), Occupancy::Unknown);
  map.set(20, 60, Occupancy::Free);
  for (int ix = 100; ix < 160; ++ix) map.set(ix, 10, Occupancy::Occupied);
  return runLocalization(map, dir.file("run.log"), runOptions(method, false));
}

TEST(MapFaultsMcl, FreeIslandInUnknownSpaceStaysFinite) {
  std::vector<LogScan> scans;
  const LocalizationRunResult r = runOnFreeIsland(Method::Mcl, scans);
  expectOnePosePerScan(r, scans);
}

// The pose cells used to throw ConfigError here: freeCells() samples the mask at pose-cell
// centres (0.1 m cells on a 0.05 m map), which miss this cell. When no centre is free it
// now takes the pose cell holding each free map cell, so every map with free space
// localizes.
TEST(MapFaultsPoseCell, FreeIslandInUnknownSpaceStaysFinite) {
  std::vector<LogScan> scans;
  const LocalizationRunResult r = runOnFreeIsland(Method::PoseCell, scans);
  expectOnePosePerScan(r, scans);
  // A global start on the island: the belief lies in the pose cell holding map cell (20, 60).
  EXPECT_NEAR(r.trajectory.front().pose.x, 1.025, 0.1);
  EXPECT_NEAR(r.trajectory.front().pose.y, 3.025, 0.1);
}

TEST_P(MapFaults, TrackingStartOffTheMapStaysFinite) {
  // An initial pose 1 km away: nothing of the Gaussian lands on the map. The pose cells
  // fall back to a global start (documented), and so does MCL when none of its particles
  // lands on the map.
  ScratchDir dir;
  const std::vector<LogScan> scans = driveScans(8);
  writeLog(dir.file("run.log"), scans);
  LocalizationRunOptions o = runOptions(GetParam());
  o.initial_pose = Pose2D{1000.0, -1000.0, 0.0};
  expectOnePosePerScan(runLocalization(asymmetricRoom().map, dir.file("run.log"), o), scans);
}

INSTANTIATE_TEST_SUITE_P(BothLocalizers, MapFaults, testing::Values(Method::PoseCell, Method::Mcl),
                         methodName);

}  // namespace
}  // namespace bioloc::robustness
