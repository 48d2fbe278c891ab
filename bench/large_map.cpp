// Setup and tracking cost on a campus-sized map (bench/large_world.hpp: 5500 x 5500 cells at
// 0.05 m, 30 M cells): each stage that builds a localizer from a map, the whole
// makeLocalizer of each method, and one tracking update on that map and on a 100 x 100 m
// crop of it, at 1 and 2 threads (the first argument). A map this size must set up in well
// under a second, and a tracking update must cost what it costs on a small map.
//
//   bench_large_map --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// `bench_large_map --write_case=DIR` instead writes the same map and a 2000-scan tracking
// log along its street to DIR (map.yaml, map.pgm, run.log), to time `bioloc localize` end
// to end; see docs/PERFORMANCE.md, "Large maps: setup and tracking cost".

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bioloc/core/distance_transform.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/localizer_config.hpp"
#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/mcl/free_space_sampler.hpp"
#include "bioloc/core/obstacle_surface.hpp"
#include "bioloc/core/posecell/activity_init.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/core/posecell/pose_cell_network.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/io/output_directory.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "large_world.hpp"

namespace {

using bioloc::LocalizationMethod;

// The robot's street, its step and its LiDAR.
constexpr double kStep = 0.1;          // metres per scan
constexpr double kRangeMax = 80.0;     // metres, an outdoor LiDAR
constexpr int kTrackedSteps = 100;     // the benchmark drives forward this far, then back
constexpr int kCaseScans = 2000;       // scans of the written log (10 Hz, 200 m)
constexpr double kPriorSigmaXy = 0.3;  // the CLI's default --initial-sigma
constexpr double kPriorSigmaTheta = 0.2;

const bioloc::OccupancyGrid& largeMap() {
  static const bioloc::OccupancyGrid map = bench::makeLargeMap();
  return map;
}

// The street's part of the large map: 100 x 100 m (4 M cells) around the tracked drive, at
// the same world coordinates, to show that an update costs the same on either.
const bioloc::OccupancyGrid& streetMap() {
  static const bioloc::OccupancyGrid map = [] {
    constexpr int kX0 = 0;
    constexpr int kY0 = 1500;  // y = 75 m
    constexpr int kSide = 2000;
    const bioloc::OccupancyGrid& large = largeMap();
    bioloc::GridGeometry g = large.geometry();
    g.origin_x += kX0 * g.resolution;
    g.origin_y += kY0 * g.resolution;
    g.width = kSide;
    g.height = kSide;
    bioloc::OccupancyGrid crop(g);
    for (int iy = 0; iy < kSide; ++iy) {
      for (int ix = 0; ix < kSide; ++ix) crop.set(ix, iy, large.at(kX0 + ix, kY0 + iy));
    }
    return crop;
  }();
  return map;
}

// Scans along the street, forward then back, with the motions that lead to each.
struct TrackedDrive {
  std::vector<bioloc::LaserScan> scans;
  std::vector<bioloc::Pose2D> motions;
};

TrackedDrive driveOn(const bioloc::OccupancyGrid& map) {
  TrackedDrive d;
  for (int k = 1; k <= 2 * kTrackedSteps; ++k) {
    const int at = k <= kTrackedSteps ? k : 2 * kTrackedSteps - k;
    d.scans.push_back(bench::castScan(map, bench::streetPose(at, kStep), kRangeMax));
    d.motions.push_back({k <= kTrackedSteps ? kStep : -kStep, 0.0, 0.0});
  }
  return d;
}

const TrackedDrive& largeMapDrive() {
  static const TrackedDrive drive = driveOn(largeMap());
  return drive;
}

const TrackedDrive& streetMapDrive() {
  static const TrackedDrive drive = driveOn(streetMap());
  return drive;
}

// The thread count of a benchmark (its first argument), for as long as it runs.
tbb::global_control threadLimit(const benchmark::State& state) {
  return tbb::global_control(tbb::global_control::max_allowed_parallelism,
                             static_cast<std::size_t>(state.range(0)));
}

void setCounters(benchmark::State& state) {
  const auto cells = static_cast<double>(largeMap().geometry().size());
  state.counters["map_cells"] = cells;
  state.counters["ns/cell"] = benchmark::Counter(
      cells, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_DistanceTransform(benchmark::State& state) {
  const auto limit = threadLimit(state);
  for (auto _ : state) benchmark::DoNotOptimize(bioloc::distanceToOccupied(largeMap()));
  setCounters(state);
}

void BM_LikelihoodField(benchmark::State& state) {
  const auto limit = threadLimit(state);
  const bioloc::LikelihoodFieldParams params = bioloc::LocalizationConfig{}.posecell.field;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bioloc::buildLikelihoodField(largeMap(), params));
  }
  setCounters(state);
}

void BM_ObstacleSurface(benchmark::State& state) {
  const auto limit = threadLimit(state);
  for (auto _ : state) benchmark::DoNotOptimize(bioloc::obstacleSurface(largeMap()));
  setCounters(state);
}

void BM_OccupancyMaxGrid(benchmark::State& state) {
  const auto limit = threadLimit(state);
  for (auto _ : state) benchmark::DoNotOptimize(bioloc::buildOccupancyMaxGrid(largeMap()));
  setCounters(state);
}

void BM_FreeMask(benchmark::State& state) {
  const auto limit = threadLimit(state);
  for (auto _ : state) benchmark::DoNotOptimize(largeMap().freeMask());
  setCounters(state);
}

// The pose-cell network on the field: brick lattices, the observation's padded copy, kernels.
void BM_PoseCellNetwork(benchmark::State& state) {
  const auto limit = threadLimit(state);
  const bioloc::PoseCellSetup setup;
  const bioloc::SharedLikelihoodGrid field =
      bioloc::shareGrid(bioloc::buildLikelihoodField(largeMap(), setup.field));
  for (auto _ : state) {
    const bioloc::PoseCellNetwork network(field, setup.network);
    benchmark::DoNotOptimize(&network);
  }
  setCounters(state);
}

void BM_PoseCellFreeCells(benchmark::State& state) {
  const auto limit = threadLimit(state);
  const bioloc::PoseCellSetup setup;
  const auto geometry = bioloc::posecell::PoseCellGeometry::covering(
      largeMap().geometry(), setup.network.cell_size_xy, setup.network.cell_size_theta);
  const auto mask = largeMap().freeMask();
  for (auto _ : state) benchmark::DoNotOptimize(bioloc::posecell::freeCells(geometry, mask));
  setCounters(state);
}

void BM_MclFreeSpaceSampler(benchmark::State& state) {
  const auto limit = threadLimit(state);
  const auto mask = largeMap().freeMask();
  for (auto _ : state) {
    const bioloc::mcl::FreeSpaceSampler sampler(mask);
    benchmark::DoNotOptimize(sampler.freeCellCount());
  }
  setCounters(state);
}

LocalizationMethod methodOf(const benchmark::State& state) {
  return state.range(1) == 0 ? LocalizationMethod::PoseCell : LocalizationMethod::Mcl;
}

// What `bioloc localize` counts as setup when tracking from a prior: the localizer and its
// Gaussian start.
void BM_MakeLocalizer(benchmark::State& state) {
  const auto limit = threadLimit(state);
  const LocalizationMethod method = methodOf(state);
  const bioloc::LocalizationConfig config;
  for (auto _ : state) {
    auto localizer = bioloc::makeLocalizer(method, config, largeMap());
    localizer->initializeGaussian(bench::streetPose(0, kStep), kPriorSigmaXy, kPriorSigmaTheta);
    benchmark::DoNotOptimize(localizer.get());
  }
  state.SetLabel(std::string(bioloc::methodName(method)));
  setCounters(state);
}

// One tracking update, the robot driving up and down 10 m of street.
void runTracking(benchmark::State& state, const bioloc::OccupancyGrid& map,
                 const TrackedDrive& drive) {
  const auto limit = threadLimit(state);
  const LocalizationMethod method = methodOf(state);
  auto localizer = bioloc::makeLocalizer(method, bioloc::LocalizationConfig{}, map);
  localizer->initializeGaussian(bench::streetPose(0, kStep), kPriorSigmaXy, kPriorSigmaTheta);
  std::size_t k = 0;
  // Settle the prior into a tracking packet (or particle cloud) first.
  for (int i = 0; i < 20; ++i, k = (k + 1) % drive.scans.size()) {
    localizer->update(drive.motions[k], drive.scans[k]);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(localizer->update(drive.motions[k], drive.scans[k]));
    k = (k + 1) % drive.scans.size();
  }
  state.SetLabel(std::string(bioloc::methodName(method)));
}

void BM_TrackingUpdate(benchmark::State& state) { runTracking(state, largeMap(), largeMapDrive()); }

// The same on the 100 x 100 m crop.
void BM_TrackingUpdateStreetMap(benchmark::State& state) {
  runTracking(state, streetMap(), streetMapDrive());
}

// A global start (no prior) with the robot at the street's start: the pose-cell engine's
// first update after initializeGlobal() (which builds the pooled grids: setup, not timed),
// coarse to fine or, with state.range(1) != 0, scoring every free cell
// (global_start_floor = 0, the former start). Counters: the cells scored and kept, and
// whether the estimate after that update is within kConvergedXy / kConvergedTheta.
constexpr double kConvergedXy = 0.3;     // metres
constexpr double kConvergedTheta = 0.1;  // radians

bool closeTo(const bioloc::Pose2D& estimate, const bioloc::Pose2D& truth) {
  return std::hypot(estimate.x - truth.x, estimate.y - truth.y) < kConvergedXy &&
         std::abs(bioloc::wrapAngle(estimate.theta - truth.theta)) < kConvergedTheta;
}

std::unique_ptr<bioloc::MapLocalizer> globalStart(const benchmark::State& state,
                                                  const bioloc::OccupancyGrid& map) {
  bioloc::LocalizationConfig config;
  if (state.range(1) != 0) config.posecell.network.global_start_floor = 0.0;
  auto localizer = bioloc::makeLocalizer(LocalizationMethod::PoseCell, config, map);
  localizer->initializeGlobal();
  return localizer;
}

void runGlobalStartFirstUpdate(benchmark::State& state, const bioloc::OccupancyGrid& map,
                               const TrackedDrive& drive) {
  const auto limit = threadLimit(state);
  bool converged = true;
  bioloc::posecell::GlobalStartStats stats;
  for (auto _ : state) {
    state.PauseTiming();
    auto localizer = globalStart(state, map);
    state.ResumeTiming();
    const bioloc::PoseEstimate e = localizer->update(drive.motions[0], drive.scans[0]);
    state.PauseTiming();
    converged = converged && closeTo(e.pose, bench::streetPose(1, kStep));
    stats = localizer->poseCells()->network().globalStartStats();
    localizer.reset();  // freed untimed
    state.ResumeTiming();
  }
  state.counters["free_cells"] = static_cast<double>(stats.free_cells);
  state.counters["scored"] = static_cast<double>(stats.scored);
  state.counters["bounded"] = static_cast<double>(stats.bounded);
  state.counters["kept"] = static_cast<double>(stats.kept);
  state.counters["converged"] = converged ? 1.0 : 0.0;
  state.SetLabel(state.range(1) != 0 ? "exhaustive" : "coarse-to-fine");
}

void BM_GlobalStartFirstUpdate(benchmark::State& state) {
  runGlobalStartFirstUpdate(state, largeMap(), largeMapDrive());
}

void BM_GlobalStartFirstUpdateStreetMap(benchmark::State& state) {
  runGlobalStartFirstUpdate(state, streetMap(), streetMapDrive());
}

// From the global start's first update until the estimate is within kConvergedXy /
// kConvergedTheta of the truth (at most the drive's forward half); counter: scans taken.
void BM_GlobalStartToConvergence(benchmark::State& state) {
  const auto limit = threadLimit(state);
  const TrackedDrive& drive = largeMapDrive();
  double scans = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto localizer = globalStart(state, largeMap());
    state.ResumeTiming();
    scans = -1.0;  // never within kTrackedSteps scans
    for (int k = 0; k < kTrackedSteps; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (closeTo(localizer->update(drive.motions[i], drive.scans[i]).pose,
                  bench::streetPose(k + 1, kStep))) {
        scans = k + 1;
        break;
      }
    }
    state.PauseTiming();
    localizer.reset();
    state.ResumeTiming();
  }
  state.counters["scans"] = scans;
}

void threadsAndStarts(benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads", "exhaustive"})->Args({1, 0})->Args({2, 0});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void threads(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
}

void threadsAndMethods(benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads", "mcl"});
  for (const int t : {1, 2}) {
    for (const int m : {0, 1}) b->Args({t, m});
  }
  b->UseRealTime();
}

BENCHMARK(BM_DistanceTransform)->Apply(threads);
BENCHMARK(BM_LikelihoodField)->Apply(threads);
BENCHMARK(BM_ObstacleSurface)->Apply(threads);
BENCHMARK(BM_OccupancyMaxGrid)->Apply(threads);
BENCHMARK(BM_FreeMask)->Apply(threads);
BENCHMARK(BM_PoseCellNetwork)->Apply(threads);
BENCHMARK(BM_PoseCellFreeCells)->Apply(threads);
BENCHMARK(BM_MclFreeSpaceSampler)->Apply(threads);
BENCHMARK(BM_MakeLocalizer)->Apply(threadsAndMethods)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackingUpdate)->Apply(threadsAndMethods)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackingUpdateStreetMap)->Apply(threadsAndMethods)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GlobalStartFirstUpdate)->Apply(threadsAndStarts);
// The exhaustive start needs 20 GB on the large map: it is timed on the street's crop only,
// once per repetition (tens of seconds, 2 GB).
BENCHMARK(BM_GlobalStartFirstUpdateStreetMap)->Apply(threadsAndStarts)->Args({2, 1})->Iterations(1);
BENCHMARK(BM_GlobalStartToConvergence)->Apply(threadsAndStarts);

// The end-to-end case: the map as map.yaml + map.pgm and a log of kCaseScans scans along
// the street (ROBOTLASER1, odometry exact, 10 Hz). Start it with --initial-pose 30,125,0.
void writeCase(const std::filesystem::path& dir) {
  bioloc::io::OutputDirectory out(dir, {{"map.yaml", "map.pgm", "run.log"}, {}});
  bioloc::saveRosMap(largeMap(), out.file("map.yaml"));
  bioloc::carmen::LogWriter log(out.file("run.log"));
  log.writeComment("bench_large_map: " + std::to_string(kCaseScans) +
                   " scans along the street y = 125 m from x = 30 m, exact odometry");
  for (int k = 0; k < kCaseScans; ++k) {
    bioloc::carmen::LaserMessage m;
    m.type = bioloc::carmen::LaserType::RobotLaser1;
    m.robot_pose = bench::streetPose(k, kStep);
    m.laser_pose = m.robot_pose;
    m.scan = bench::castScan(largeMap(), m.robot_pose, kRangeMax);
    m.scan.stamp = 0.1 * k;
    m.stamps.ipc = m.scan.stamp;
    m.stamps.logger = m.scan.stamp;
    log.write(m);
  }
  log.close();
  out.commit();
  std::printf(
      "wrote %s (map.yaml, map.pgm, run.log): bioloc localize --map %s/map.yaml "
      "--log %s/run.log --initial-pose 30,125,0\n",
      dir.c_str(), dir.c_str(), dir.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  constexpr const char* kWriteCase = "--write_case=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], kWriteCase, std::strlen(kWriteCase)) == 0) {
      try {
        writeCase(argv[i] + std::strlen(kWriteCase));
        return 0;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_large_map: %s\n", e.what());
        return 1;
      }
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
