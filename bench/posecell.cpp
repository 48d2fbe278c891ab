// Pose-cell network: per-stage and full-step timings in the regimes that matter (real
// tracking, replayed from the bundled runs; a wide 1 017-cell packet; the free space of a
// maze after a global start), their growth with the number of active cells (10^3 ... 10^7)
// and with beams (30 ... 1080), and the storage comparison (bricks vs a hash of single
// cells). The raw grid reads alone are in bench_roofline. Thread count is the last
// argument.
//
//   bench_posecell --benchmark_filter=Global --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <tbb/global_control.h>
#include <tsl/robin_map.h>

#include "bioloc/core/posecell/detail/axis_pass.hpp"
#include "bioloc/core/posecell/detail/gaussian_spread.hpp"
#include "posecell_world.hpp"
#include "tracking_replay.hpp"

namespace {

using bench::Regime;
namespace pc = bioloc::posecell;

enum class Stage { kFull, kPath, kObserve, kExcite, kInhibit, kGlobalNormPrune, kEstimate };

double peakResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

void runStage(benchmark::State& state, Regime& r, Stage stage, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  const bioloc::Pose2D motion{0.1, 0.0, 0.03};
  // Local inhibition is off by default; its stage is timed with the paper's s_i.
  bioloc::PoseCellNetwork& net = stage == Stage::kInhibit ? r.inhibiting : r.network;
  for (auto _ : state) {
    // Restoring the activity is not part of the stage: time the stage alone (manual
    // time; PauseTiming costs microseconds itself).
    net.activity() = r.start;
    const auto begin = std::chrono::steady_clock::now();
    switch (stage) {
      case Stage::kFull:
        net.step(motion, &r.scan);
        break;
      case Stage::kPath:
        net.integratePath(motion);
        break;
      case Stage::kObserve:
        net.observe(r.scan);
        break;
      case Stage::kExcite:
        net.excite();
        break;
      case Stage::kInhibit:
        net.inhibit();
        break;
      case Stage::kGlobalNormPrune:
        net.inhibitGlobally();
        net.normalize();
        net.prune();
        break;
      case Stage::kEstimate:
        benchmark::DoNotOptimize(net.estimatePacket());
        break;
    }
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  }
  state.counters["cells"] = static_cast<double>(r.start.activeCellCount());
  state.counters["beams"] = static_cast<double>(r.scan.ranges.size());
  state.counters["peak_MB"] = peakResidentMegabytes();
}

// Arguments: beams, threads.
void BM_Tracking(benchmark::State& state, Stage stage) {
  runStage(state, bench::tracking(static_cast<int>(state.range(0))), stage,
           static_cast<int>(state.range(1)));
}
// Real tracking: 100 consecutive updates of a bundled tracking run (after 1000 scans),
// replayed from the stored activity. Arguments: case (0 sim-maze-tracking, 1
// fr079-tracking), threads. Time per update; counters: the mean active
// cells and the mean of each stage (us) from the network's own stage timings.
void BM_TrackingReplay(benchmark::State& state) {
  constexpr std::size_t kWarmup = 1000;
  constexpr std::size_t kWindow = 100;
  static const char* const kCases[] = {"sim-maze-tracking", "fr079-tracking"};
  static std::unique_ptr<bench::TrackingReplay> replays[2];
  const char* const name = kCases[state.range(0)];
  auto& replay = replays[state.range(0)];
  if (!replay) {
    try {
      replay = bench::makeTrackingReplay(name, kWarmup, kWindow);
    } catch (const std::exception& e) {
      state.SkipWithError((std::string(e.what()) + " (set BIOLOC_DATA_DIR)").c_str());
      return;
    }
  }
  state.SetLabel(name);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(state.range(1)));
  bioloc::PoseCellNetwork& net = *replay->network;
  double stages[5] = {};
  for (auto _ : state) {
    net.activity() = replay->start;
    const auto begin = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < kWindow; ++k) {
      net.step(replay->motions[k], &replay->scans[k]);
      const bioloc::PoseCellStageTimings& t = net.timings();
      stages[0] += t.path_integration_ms;
      stages[1] += t.observation_ms;
      stages[2] += t.excitation_ms + t.inhibition_ms;
      stages[3] += t.global_inhibition_ms + t.normalization_ms + t.pruning_ms;
      stages[4] += t.estimate_ms;
    }
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() /
        static_cast<double>(kWindow));
  }
  const double steps = static_cast<double>(state.iterations()) * static_cast<double>(kWindow);
  const char* const names[5] = {"path_us", "observe_us", "excite_us", "global_norm_prune_us",
                                "estimate_us"};
  for (int i = 0; i < 5; ++i) state.counters[names[i]] = 1e3 * stages[i] / steps;
  state.counters["cells"] = replay->mean_cells;
  state.counters["beams"] = static_cast<double>(net.params().max_beams);
}

void BM_GlobalMaze(benchmark::State& state, Stage stage) {
  runStage(state, bench::global(static_cast<int>(state.range(0)), false), stage,
           static_cast<int>(state.range(1)));
}
void BM_GlobalOpen(benchmark::State& state, Stage stage) {
  runStage(state, bench::global(static_cast<int>(state.range(0)), true), stage,
           static_cast<int>(state.range(1)));
}
// Arguments: active cells, beams, threads.
void BM_Scaled(benchmark::State& state, Stage stage) {
  runStage(state,
           bench::scaled(static_cast<double>(state.range(0)), static_cast<int>(state.range(1))),
           stage, static_cast<int>(state.range(2)));
}

void trackingArgs(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{30, 90, 360, 1080}, {1, 2}})->Unit(benchmark::kMicrosecond)->UseManualTime();
}
void stageArgs(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{90}, {1, 2}})->Unit(benchmark::kMicrosecond)->UseManualTime();
}
// 1080 beams over 1.29 M cells would take seconds per iteration: capped at 360.
void globalArgs(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{30, 90, 360}, {1, 2}})
      ->Unit(benchmark::kMillisecond)
      ->Iterations(5)
      ->UseManualTime();
}
void globalStageArgs(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{90}, {1, 2}})->Unit(benchmark::kMillisecond)->Iterations(5)->UseManualTime();
}
// 10^7 cells take about a second per full step and ~0.5 GB: one iteration per repetition.
void scaledArgs(benchmark::internal::Benchmark* b) {
  for (const std::int64_t cells : {1000, 10000, 100000, 1000000, 10000000}) {
    for (const std::int64_t threads : {1, 2}) b->Args({cells, 90, threads});
  }
  b->Unit(benchmark::kMillisecond)->Iterations(2)->UseManualTime();
}

BENCHMARK_CAPTURE(BM_Tracking, full, Stage::kFull)->Apply(trackingArgs);
BENCHMARK_CAPTURE(BM_Tracking, path, Stage::kPath)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, observe, Stage::kObserve)->Apply(trackingArgs);
BENCHMARK_CAPTURE(BM_Tracking, excite, Stage::kExcite)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, inhibit, Stage::kInhibit)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, global_norm_prune, Stage::kGlobalNormPrune)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, estimate, Stage::kEstimate)->Apply(stageArgs);

// 20 windows of 100 updates per repetition (the manual time is per update).
BENCHMARK(BM_TrackingReplay)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Iterations(20)
    ->Unit(benchmark::kMicrosecond)
    ->UseManualTime();

BENCHMARK_CAPTURE(BM_GlobalMaze, full, Stage::kFull)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, path, Stage::kPath)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, observe, Stage::kObserve)->Apply(globalArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, excite, Stage::kExcite)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, inhibit, Stage::kInhibit)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, global_norm_prune, Stage::kGlobalNormPrune)
    ->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, estimate, Stage::kEstimate)->Apply(globalStageArgs);

BENCHMARK_CAPTURE(BM_GlobalOpen, full, Stage::kFull)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalOpen, observe, Stage::kObserve)->Apply(globalStageArgs);

BENCHMARK_CAPTURE(BM_Scaled, full, Stage::kFull)->Apply(scaledArgs);
BENCHMARK_CAPTURE(BM_Scaled, path, Stage::kPath)->Apply(scaledArgs);
BENCHMARK_CAPTURE(BM_Scaled, observe, Stage::kObserve)->Apply(scaledArgs);
BENCHMARK_CAPTURE(BM_Scaled, excite, Stage::kExcite)->Apply(scaledArgs);
BENCHMARK_CAPTURE(BM_Scaled, inhibit, Stage::kInhibit)->Apply(scaledArgs);
BENCHMARK_CAPTURE(BM_Scaled, global_norm_prune, Stage::kGlobalNormPrune)->Apply(scaledArgs);
BENCHMARK_CAPTURE(BM_Scaled, estimate, Stage::kEstimate)->Apply(scaledArgs);

// Storage choice: one 7-tap x pass (the default excitation kernel) on bricks vs on a
// tsl::robin_map of single cells keyed by packed (x', y', theta'), as a gather into a
// fresh map. Same cells, same kernel.
std::uint64_t packKey(int x, int y, int t) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t)) << 42) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 21) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(x));
}

void BM_StorageBricksXPass(benchmark::State& state) {
  Regime& r = state.range(0) != 0 ? bench::global(90, false) : bench::tracking(90);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  const std::vector<float> w = pc::GaussianSpread::taps(1.0, 3.0);
  pc::AxisKernel k;
  k.setUniform(-3, w);
  pc::BrickField out(r.start.geometry());
  pc::PassWorkspace ws;
  for (auto _ : state) {
    pc::applyAxisPass(r.start, out, pc::Axis::kX, k, ws);
    benchmark::DoNotOptimize(out.size());
  }
  state.counters["cells"] = static_cast<double>(r.start.activeCellCount());
}
BENCHMARK(BM_StorageBricksXPass)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// std::hash of an integer is the identity, and robin_map indexes buckets by the low bits:
// with x in the low bits every (y, theta) would collide. Mix the bits first.
struct MixHash {
  std::size_t operator()(std::uint64_t k) const {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    k *= 0xc4ceb9fe1a85ec53ULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
};

void BM_StorageCellHashXPass(benchmark::State& state) {
  Regime& r = state.range(0) != 0 ? bench::global(90, false) : bench::tracking(90);
  const std::vector<float> w = pc::GaussianSpread::taps(1.0, 3.0);
  tsl::robin_map<std::uint64_t, float, MixHash> in;
  r.start.forEachActive([&](int x, int y, int t, float v) { in[packKey(x, y, t)] = v; });
  // Output cells: the dilation along x, then a gather per output cell.
  tsl::robin_map<std::uint64_t, float, MixHash> out;
  out.reserve(in.size() * 2);
  const int nx = r.start.geometry().nx;
  for (auto _ : state) {
    out.clear();
    for (const auto& [key, v] : in) {
      const int x = static_cast<int>(key & 0x1FFFFF);
      for (int d = -3; d <= 3; ++d) {
        if (x + d >= 0 && x + d < nx)
          out.try_emplace(key - static_cast<std::uint64_t>(x) + static_cast<std::uint64_t>(x + d),
                          0.0f);
      }
    }
    for (auto it = out.begin(); it != out.end(); ++it) {
      const std::uint64_t key = it->first;
      const int x = static_cast<int>(key & 0x1FFFFF);
      float s = 0.0f;
      for (int d = -3; d <= 3; ++d) {
        const auto src =
            in.find(key - static_cast<std::uint64_t>(x) + static_cast<std::uint64_t>(x + d));
        if (src != in.end()) s += w[static_cast<std::size_t>(d + 3)] * src->second;
      }
      it.value() = s;
    }
    benchmark::DoNotOptimize(out.size());
  }
  state.counters["cells"] = static_cast<double>(in.size());
}
BENCHMARK(BM_StorageCellHashXPass)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
