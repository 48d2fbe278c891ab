// The memory and time bound of a large map: 100 m x 100 m at 0.02 m (25 million cells),
// loaded from ROS map_server files, turned into a likelihood field, and given to both
// localizers for a few tracking updates. The budget below is what bioloc promises for a
// map of this size on one machine; it is checked in builds without sanitizers (a sanitized
// build only checks that it completes).

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/log_odds_mapper.hpp"
#include "bioloc/maps/map_size_limit.hpp"
#include "bioloc/maps/pgm_io.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "robustness_support.hpp"
#include "support/sanitizer_build.hpp"

namespace bioloc::robustness {
namespace {

using test::kSanitized;

// The budget for loading the map (YAML + 25 MB PGM) and building its likelihood field:
// the grid (1 byte per cell), the field (4 bytes per cell) and the distance transform's
// scratch, about 10 bytes per cell at the peak.
constexpr double kLoadBudgetMiB = 400.0;
// Both localizers on that map, tracking: each copies what it reads (pose cells: two float
// grids; MCL: the free-cell list), so about 20 bytes per cell more.
constexpr double kLocalizerBudgetMiB = 800.0;

// Resident and peak resident memory of this process, MiB (/proc/self/status).
double statusMiB(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  }
  return -1.0;
}

// Resets the peak (VmHWM) to the current resident size (Linux >= 4.0), so a test can
// measure its own peak in a binary that ran other tests before.
bool resetPeakMemory() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.close();
  return static_cast<bool>(out);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A 100 m square building: outer walls and a wall every 10 m with doorways.
OccupancyGrid hundredMetreBuilding() {
  GridGeometry g;
  g.resolution = 0.02;
  g.width = 5000;
  g.height = 5000;
  OccupancyGrid map(g, Occupancy::Free);
  for (int i = 0; i < g.width; ++i) {
    for (int wall = 0; wall <= 5000; wall += 500) {
      const int w = std::min(wall, 4999);
      const bool doorway = i % 500 > 200 && i % 500 < 260;
      if (doorway && w != 0 && w != 4999) continue;
      map.set(i, w, Occupancy::Occupied);
      map.set(w, i, Occupancy::Occupied);
    }
  }
  return map;
}

TEST(LargeMap, HundredMetresAtTwoCentimetresFitsTheBudget) {
  ScratchDir dir;
  saveRosMap(hundredMetreBuilding(), dir.file("big.yaml"));
  const bool can_measure = resetPeakMemory();
  const double rss_before = statusMiB("VmRSS");

  const auto load_start = std::chrono::steady_clock::now();
  const OccupancyGrid map = loadRosMap(dir.file("big.yaml"));
  const LikelihoodGrid field = buildLikelihoodField(map, {0.1, 1.0});
  const Grid2D<std::uint8_t> mask = map.freeMask();
  const double load_seconds = secondsSince(load_start);
  const double load_peak = statusMiB("VmHWM") - rss_before;
  ASSERT_EQ(map.geometry().size(), 25'000'000u);
  RecordProperty("load_seconds", std::to_string(load_seconds));
  RecordProperty("load_peak_mib", std::to_string(load_peak));
  std::printf("[ budget   ] load + field: %.2f s, peak +%.0f MiB\n", load_seconds, load_peak);

  // Track a few scans in one room of the building with each localizer.
  const Pose2D start{5.0, 5.0, 0.3};
  const LidarLayout lidar{360, -kPi, 2.0 * kPi / 360.0, 20.0};
  const auto run_start = std::chrono::steady_clock::now();
  for (const Method method : {Method::PoseCell, Method::Mcl}) {
    std::unique_ptr<Localizer> localizer;
    if (method == Method::PoseCell) {
      localizer = std::make_unique<PoseCellLocalizer>(field, field, mask, testPoseCellParams());
    } else {
      localizer = std::make_unique<MclLocalizer>(field, mask, testMclParams());
    }
    localizer->initializeGaussian(start, 0.2, 0.1);
    Pose2D pose = start;
    for (int k = 0; k < 5; ++k) {
      const Pose2D step{0.1, 0.0, 0.0};
      pose = compose(pose, step);
      localizer->update(step, castScan(map, pose, 0.1 * k, lidar));
      ASSERT_TRUE(isUsable(localizer->estimate()));
    }
    EXPECT_LT(distance(localizer->estimate().pose, pose), 0.3);
  }
  const double run_seconds = secondsSince(run_start);
  const double run_peak = statusMiB("VmHWM") - rss_before;
  RecordProperty("localizers_seconds", std::to_string(run_seconds));
  RecordProperty("localizers_peak_mib", std::to_string(run_peak));
  std::printf("[ budget   ] both localizers: %.2f s, peak +%.0f MiB\n", run_seconds, run_peak);

  if (kSanitized) GTEST_SKIP() << "budgets are for unsanitized builds; the run completed";
  // Times are recorded, not asserted: on a shared 2-core machine they vary with the load
  // (6 s alone, 10 s beside another suite); bench/ measures speed.
  if (can_measure) {
    EXPECT_LT(load_peak, kLoadBudgetMiB);
    EXPECT_LT(run_peak, kLocalizerBudgetMiB);
  }
}

TEST(MapSizeLimit, RefusesMapsBeyondTheCellLimit) {
  EXPECT_NO_THROW(checkMapSize(8192, 16384, "m"));  // exactly 2^27 cells
  EXPECT_THROW(checkMapSize(8192, 16385, "m"), InputError);
  EXPECT_THROW(checkMapSize(std::numeric_limits<double>::infinity(), 1, "m"), InputError);
  EXPECT_THROW(checkMapSize(std::numeric_limits<double>::quiet_NaN(), 1, "m"), InputError);
  try {
    checkMapSize(1e6, 1e6, "big.pgm", 2);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "big.pgm");
    EXPECT_EQ(e.line(), 2u);
  }
}

TEST(MapSizeLimit, MappingAtAFineResolutionIsRefusedBeforeAllocating) {
  // Two scans 2 km apart mapped at 1 cm: 4e10 cells (40 GB of log-odds alone), and sides
  // beyond int. A clear InputError, not std::bad_alloc or an int overflow.
  std::vector<PosedScan> scans;
  for (const double at : {0.0, 2000.0}) {
    PosedScan s;
    s.robot_pose = {at, at, 0.0};
    s.scan = castScan(asymmetricRoom().map, {1.0, 3.0, 0.0}, 0.0);
    scans.push_back(s);
  }
  LogOddsMapperParams params;
  params.resolution = 0.01;
  EXPECT_THROW(buildOccupancyMap(scans, params), InputError);
  params.resolution = 1e-7;  // 2e10 cells per side: beyond int
  EXPECT_THROW(buildOccupancyMap(scans, params), InputError);
}

TEST(LargeMap, PgmHeaderBeyondTheCellLimitIsRefused) {
  // 11586 x 11586 = 2^27 + 2^14 cells, with every byte the header promises.
  const std::string header = "P5\n11586 11586\n255\n";
  std::string bytes = header;
  bytes.resize(header.size() + 11586ull * 11586ull, '\xfe');
  EXPECT_THROW(parsePgm(bytes, "big.pgm"), InputError);
}

}  // namespace
}  // namespace bioloc::robustness
