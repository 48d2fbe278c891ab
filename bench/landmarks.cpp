// Cost of landmark extraction (CornerExtractor::extract: scan -> points -> PCL VoxelGrid ->
// bearing sort -> curvature -> suppression -> refinement) per scan, single-threaded, on the
// real Radish Freiburg 079 scans (180°, 360 beams) and on simulated 360° maze scans.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <variant>
#include <vector>

#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/landmarks/corner_extractor.hpp"
#include "bioloc/frontend/sim/lidar_model.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace {

// The first `count` scans of the log, or none if the data is not where expected.
std::vector<bioloc::LaserScan> radishScans(std::size_t count) {
  // bench/ has no data-directory define: find data/ beside this source file.
  const std::filesystem::path path = std::filesystem::path(__FILE__).parent_path().parent_path() /
                                     "data" / "radish" / "freiburg-079-corrected.log.gz";
  std::vector<bioloc::LaserScan> scans;
  if (!std::filesystem::exists(path)) return scans;
  bioloc::carmen::LogReader reader(path);
  while (scans.size() < count) {
    const auto message = reader.next();
    if (!message) break;
    if (const auto* laser = std::get_if<bioloc::carmen::LaserMessage>(&*message)) {
      scans.push_back(laser->scan);
    }
  }
  return scans;
}

// Scans from random free poses of the simulated maze.
std::vector<bioloc::LaserScan> mazeScans(std::size_t count, int beams) {
  const bioloc::sim::World maze = bioloc::sim::makeMazeWorld(7);
  bioloc::sim::LidarParams lidar;
  lidar.beams = beams;
  bioloc::sim::SimRandom rng(3);
  const bioloc::sim::Box2 b = maze.bounds();
  std::vector<bioloc::LaserScan> scans;
  while (scans.size() < count) {
    const bioloc::Pose2D pose{rng.uniform(b.x0, b.x1), rng.uniform(b.y0, b.y1),
                              rng.uniform(-3.14159, 3.14159)};
    if (maze.clearance(pose.x, pose.y) < 0.3 || !maze.isFree(pose.x, pose.y)) continue;
    scans.push_back(bioloc::sim::simulateScan(maze, lidar, pose, 0.0, rng));
  }
  return scans;
}

void runExtraction(benchmark::State& state, const std::vector<bioloc::LaserScan>& scans) {
  if (scans.empty()) {
    state.SkipWithError("no scans (data/radish/freiburg-079-corrected.log.gz not found)");
    return;
  }
  const bioloc::CornerExtractor extractor{bioloc::ViewCellParams{}};
  std::size_t next = 0;
  std::size_t corners = 0;
  for (auto _ : state) {
    const bioloc::Landmark landmark = extractor.extract(scans[next]);
    corners += landmark.corners.size();
    benchmark::DoNotOptimize(landmark.corners.data());
    next = (next + 1) % scans.size();
  }
  state.counters["corners/scan"] =
      static_cast<double>(corners) / static_cast<double>(state.iterations());
  state.counters["scans/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ExtractRadish079(benchmark::State& state) {
  static const std::vector<bioloc::LaserScan> scans = radishScans(1000);
  runExtraction(state, scans);
}
BENCHMARK(BM_ExtractRadish079)->Unit(benchmark::kMicrosecond);

void BM_ExtractSimMaze(benchmark::State& state) {
  const std::vector<bioloc::LaserScan> scans = mazeScans(200, static_cast<int>(state.range(0)));
  runExtraction(state, scans);
}
BENCHMARK(BM_ExtractSimMaze)->Arg(360)->Arg(720)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
