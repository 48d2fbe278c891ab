// Pose-cell network: per-stage and full-step timings in the two regimes that matter (a
// converged packet of ~10^3 cells while tracking; the free space of a maze after a global
// start), the raw likelihood-grid reads alone (the gather roofline), and the storage
// comparison (bricks vs a hash of single cells). Thread count is the last argument.
//
//   bench_posecell --benchmark_filter=Global --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tsl/robin_map.h>

#include "bioloc/core/posecell/activity_init.hpp"
#include "bioloc/core/posecell/axis_pass.hpp"
#include "bioloc/core/posecell/gaussian_spread.hpp"
#include "bioloc/core/posecell/observation_model.hpp"
#include "bioloc/core/posecell/pose_cell_network.hpp"

namespace {

using bioloc::Grid2D;
using bioloc::GridGeometry;
using bioloc::LaserScan;
using bioloc::LikelihoodGrid;
using bioloc::Pose2D;
using bioloc::PoseCellNetwork;
using bioloc::PoseCellParams;
namespace pc = bioloc::posecell;

// A 16 m x 12 m maze at 0.05 m: outer walls, a 2 m lattice of wall segments with gaps.
struct Maze {
  Grid2D<std::uint8_t> occupied;
  Grid2D<std::uint8_t> free;
  LikelihoodGrid field;
};

Maze makeMaze(double width_m, double height_m, bool inner_walls) {
  GridGeometry geo;
  geo.resolution = 0.05;
  geo.width = static_cast<int>(std::lround(width_m / geo.resolution));
  geo.height = static_cast<int>(std::lround(height_m / geo.resolution));
  Maze m;
  m.occupied = Grid2D<std::uint8_t>(geo, 0);
  for (int iy = 0; iy < geo.height; ++iy) {
    for (int ix = 0; ix < geo.width; ++ix) {
      const bool border = ix < 2 || iy < 2 || ix >= geo.width - 2 || iy >= geo.height - 2;
      const int cx = ix % 40;  // 2 m lattice
      const int cy = iy % 40;
      const bool wall_x =
          inner_walls && cx < 2 && cy > 8 && cy < 30 && (ix / 40 + iy / 40) % 3 != 0;
      const bool wall_y = inner_walls && cy < 2 && cx > 12 && (ix / 40 * 7 + iy / 40) % 4 != 1;
      m.occupied.at(ix, iy) = border || wall_x || wall_y ? 1 : 0;
    }
  }
  m.free = Grid2D<std::uint8_t>(geo, 0);
  for (std::size_t i = 0; i < m.free.cells.size(); ++i)
    m.free.cells[i] = m.occupied.cells[i] ? 0 : 1;
  // Likelihood field exp(-d^2 / 2 sigma^2), sigma 0.1 m, distances within 1 m (beyond,
  // the value is below 1e-21 anyway).
  const double sigma = 0.1;
  const int reach = 20;
  std::vector<float> d2(geo.size(), 1e30f);
  for (int iy = 0; iy < geo.height; ++iy) {
    for (int ix = 0; ix < geo.width; ++ix) {
      if (m.occupied.at(ix, iy) == 0) continue;
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          const int x = ix + dx;
          const int y = iy + dy;
          if (x < 0 || y < 0 || x >= geo.width || y >= geo.height) continue;
          float& v = d2[geo.offset({x, y})];
          v = std::min(v,
                       static_cast<float>((dx * dx + dy * dy) * geo.resolution * geo.resolution));
        }
      }
    }
  }
  m.field.values = Grid2D<float>(geo, 0.0f);
  for (std::size_t i = 0; i < d2.size(); ++i) {
    m.field.values.cells[i] = static_cast<float>(std::exp(-d2[i] / (2.0 * sigma * sigma)));
  }
  return m;
}

const Maze& maze() {
  static const Maze m = makeMaze(16.0, 12.0, true);
  return m;
}

// An open 16.1 m x 12.5 m room: 161 x 125 x 72 = 1.449 million free cells.
const Maze& openRoom() {
  static const Maze m = makeMaze(16.1 + 0.2, 12.5 + 0.2, false);
  return m;
}

LaserScan simulateScan(const Maze& m, const Pose2D& pose, int beams) {
  LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = 2.0 * std::numbers::pi / beams;
  scan.range_min = 0.05;
  scan.range_max = 20.0;
  const GridGeometry& g = m.occupied.geometry;
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta + scan.angle(static_cast<std::size_t>(i));
    float range = std::numeric_limits<float>::infinity();
    for (double r = 0.0; r < scan.range_max; r += 0.02) {
      const bioloc::CellIndex c = g.worldToCell(pose.x + r * std::cos(a), pose.y + r * std::sin(a));
      if (!g.contains(c) || m.occupied.at(c.ix, c.iy) != 0) {
        range = static_cast<float>(r);
        break;
      }
    }
    scan.ranges.push_back(range);
  }
  return scan;
}

const Pose2D kTruth{5.1, 3.3, 0.4};

// The two regimes, prepared once: the network and its activity to restore before each
// iteration (a step changes it).
struct Regime {
  PoseCellNetwork network;
  pc::BrickField start;
  LaserScan scan;
};

PoseCellParams benchParams(int beams) {
  PoseCellParams p;
  p.max_beams = static_cast<std::size_t>(beams);
  return p;
}

Regime& tracking(int beams) {
  static std::vector<std::unique_ptr<Regime>> cache(512);
  auto& slot = cache[static_cast<std::size_t>(beams)];
  if (!slot) {
    PoseCellNetwork net(maze().field, benchParams(beams));
    // A converged packet of ~10^3 cells: sigma 0.12 m, 0.06 rad around the true pose.
    pc::BrickField f(net.geometry());
    const pc::PoseCellGeometry& g = net.geometry();
    const pc::CellIndex3 c = g.cellOf(kTruth);
    // An ellipsoid of semi-axes 7, 7, 5 cells: about 10^3 cells.
    for (int t = -5; t <= 5; ++t) {
      for (int y = -7; y <= 7; ++y) {
        for (int x = -7; x <= 7; ++x) {
          const double d2 = (x * x + y * y) / 49.0 + t * t / 25.0;
          if (d2 < 1.0) {
            f.addValue(c.ix + x, c.iy + y, c.itheta + t, static_cast<float>(std::exp(-4.5 * d2)));
          }
        }
      }
    }
    net.activity() = f;
    net.normalize();
    slot =
        std::make_unique<Regime>(Regime{std::move(net), {}, simulateScan(maze(), kTruth, beams)});
    slot->start = slot->network.activity();
  }
  return *slot;
}

Regime& global(int beams, bool open) {
  static std::vector<std::unique_ptr<Regime>> cache(1024);
  auto& slot = cache[static_cast<std::size_t>(beams) * 2 + (open ? 1 : 0)];
  if (!slot) {
    const Maze& m = open ? openRoom() : maze();
    PoseCellNetwork net(m.field, benchParams(beams));
    net.initializeUniform(pc::freeCells(net.geometry(), m.free));
    slot = std::make_unique<Regime>(Regime{std::move(net), {}, simulateScan(m, kTruth, beams)});
    slot->start = slot->network.activity();
  }
  return *slot;
}

enum class Stage { kFull, kPath, kObserve, kExcite, kInhibit, kGlobalNormPrune, kEstimate };

void runStage(benchmark::State& state, Regime& r, Stage stage) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(state.range(1)));
  const Pose2D motion{0.1, 0.0, 0.03};
  PoseCellNetwork& net = r.network;
  std::size_t cells = 0;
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
  cells = r.start.activeCellCount();
  state.counters["cells"] = static_cast<double>(cells);
}

void BM_Tracking(benchmark::State& state, Stage stage) {
  runStage(state, tracking(static_cast<int>(state.range(0))), stage);
}
void BM_GlobalMaze(benchmark::State& state, Stage stage) {
  runStage(state, global(static_cast<int>(state.range(0)), false), stage);
}
void BM_GlobalOpen(benchmark::State& state, Stage stage) {
  runStage(state, global(static_cast<int>(state.range(0)), true), stage);
}

// Beams x threads.
void trackingArgs(benchmark::internal::Benchmark* b) {
  for (const int beams : {30, 90, 360}) {
    for (const int threads : {1, 2}) b->Args({beams, threads});
  }
  b->Unit(benchmark::kMicrosecond)->UseManualTime();
}
void globalArgs(benchmark::internal::Benchmark* b) {
  for (const int beams : {30, 90}) {
    for (const int threads : {1, 2}) b->Args({beams, threads});
  }
  b->Unit(benchmark::kMillisecond)->Iterations(5)->UseManualTime();
}
void stageArgs(benchmark::internal::Benchmark* b) {
  for (const int threads : {1, 2}) b->Args({90, threads});
  b->Unit(benchmark::kMicrosecond)->UseManualTime();
}
void globalStageArgs(benchmark::internal::Benchmark* b) {
  for (const int threads : {1, 2}) b->Args({90, threads});
  b->Unit(benchmark::kMillisecond)->Iterations(5)->UseManualTime();
}

BENCHMARK_CAPTURE(BM_Tracking, full, Stage::kFull)->Apply(trackingArgs);
BENCHMARK_CAPTURE(BM_Tracking, path, Stage::kPath)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, observe, Stage::kObserve)->Apply(trackingArgs);
BENCHMARK_CAPTURE(BM_Tracking, excite, Stage::kExcite)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, inhibit, Stage::kInhibit)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, global_norm_prune, Stage::kGlobalNormPrune)->Apply(stageArgs);
BENCHMARK_CAPTURE(BM_Tracking, estimate, Stage::kEstimate)->Apply(stageArgs);

BENCHMARK_CAPTURE(BM_GlobalMaze, full, Stage::kFull)->Apply(globalArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, path, Stage::kPath)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, observe, Stage::kObserve)->Apply(globalArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, excite, Stage::kExcite)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, inhibit, Stage::kInhibit)->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, global_norm_prune, Stage::kGlobalNormPrune)
    ->Apply(globalStageArgs);
BENCHMARK_CAPTURE(BM_GlobalMaze, estimate, Stage::kEstimate)->Apply(globalStageArgs);

BENCHMARK_CAPTURE(BM_GlobalOpen, full, Stage::kFull)->Apply(globalArgs);
BENCHMARK_CAPTURE(BM_GlobalOpen, observe, Stage::kObserve)->Apply(globalArgs);

// The gather roofline: only the grid reads of the observation (same cells, same beams,
// precomputed integer offsets into a padded grid), summed per cell; no activity update.
void BM_GatherRoofline(benchmark::State& state) {
  const auto beams = static_cast<int>(state.range(0));
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(state.range(1)));
  const bool is_global = state.range(2) != 0;
  Regime& r = is_global ? global(beams, false) : tracking(beams);
  const pc::PoseCellGeometry& g = r.network.geometry();
  const GridGeometry& mg = maze().field.geometry();
  const int ratio = static_cast<int>(std::lround(g.cell_size_xy / mg.resolution));
  const int pad = 20 * 20 + 9 * ratio + 2;  // 20 m range
  const int pw = mg.width + 2 * pad;
  std::vector<float> padded(static_cast<std::size_t>(pw) * (mg.height + 2 * pad), 0.0f);
  for (int iy = 0; iy < mg.height; ++iy) {
    std::copy_n(maze().field.values.cells.begin() + static_cast<std::ptrdiff_t>(iy) * mg.width,
                mg.width, padded.begin() + static_cast<std::ptrdiff_t>(iy + pad) * pw + pad);
  }
  std::vector<std::int32_t> offsets(static_cast<std::size_t>(g.ntheta) * beams);
  for (int t = 0; t < g.ntheta; ++t) {
    for (int b = 0; b < beams; ++b) {
      const double a = t * g.cell_size_theta + r.scan.angle(static_cast<std::size_t>(b));
      const double rr = std::isfinite(r.scan.ranges[static_cast<std::size_t>(b)])
                            ? r.scan.ranges[static_cast<std::size_t>(b)]
                            : 0.0;
      offsets[static_cast<std::size_t>(t * beams + b)] =
          static_cast<std::int32_t>(std::floor(rr * std::sin(a) / mg.resolution)) * pw +
          static_cast<std::int32_t>(std::floor(rr * std::cos(a) / mg.resolution));
    }
  }
  std::vector<std::int64_t> bases;  // one per active cell
  std::vector<int> layers;
  r.start.forEachActive([&](int x, int y, int t, float) {
    bases.push_back(static_cast<std::int64_t>(y * ratio + pad) * pw + x * ratio + pad);
    layers.push_back(t);
  });
  std::vector<float> sums(bases.size());
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bases.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) {
                          const float* base = padded.data() + bases[i];
                          const std::int32_t* off =
                              offsets.data() + static_cast<std::size_t>(layers[i]) * beams;
                          float s = 0.0f;
                          for (int b = 0; b < beams; ++b) s += base[off[b]];
                          sums[i] = s;
                        }
                      });
    benchmark::DoNotOptimize(sums.data());
  }
  state.counters["cells"] = static_cast<double>(bases.size());
  state.counters["reads/s"] = benchmark::Counter(static_cast<double>(bases.size()) * beams,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GatherRoofline)
    ->ArgsProduct({{30, 90, 360}, {1, 2}, {0}})
    ->ArgsProduct({{90}, {1, 2}, {1}})
    ->Unit(benchmark::kMicrosecond);

// Storage choice: one 7-tap x pass (the default excitation kernel) on bricks vs on a
// tsl::robin_map of single cells keyed by packed (x', y', theta'), as a gather into a
// fresh map. Same cells, same kernel.
std::uint64_t packKey(int x, int y, int t) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t)) << 42) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 21) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(x));
}

void BM_StorageBricksXPass(benchmark::State& state) {
  Regime& r = state.range(0) != 0 ? global(90, false) : tracking(90);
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
  Regime& r = state.range(0) != 0 ? global(90, false) : tracking(90);
  const std::vector<float> w = pc::GaussianSpread::taps(1.0, 3.0);
  tsl::robin_map<std::uint64_t, float, MixHash> in;
  std::vector<std::uint64_t> keys;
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
