// The gather roofline of the observation stage: only its likelihood-grid reads, one per
// active cell and beam, through precomputed integer offsets into a padded grid, summed per
// cell with four independent accumulators (so the adds do not serialize the loads); no
// beam selection, no activity update. Same cells and beams as bench_posecell's observe
// benchmarks. "coherent" visits cells in brick order, as the stage does (neighbouring
// cells read neighbouring grid addresses); "random" visits the same cells in a shuffled
// order, so consecutive cells read unrelated cache lines.
//
//   bench_roofline --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "posecell_world.hpp"

namespace {

struct Lookups {
  std::vector<float> padded;
  std::vector<std::int32_t> offsets;  // layer x beam
  std::vector<std::int64_t> bases;    // per cell: its centre in the padded grid
  std::vector<std::int32_t> layers;   // per cell: theta layer
  int beams = 0;
};

Lookups makeLookups(const bench::Maze& m, const bench::Regime& r, bool shuffled) {
  Lookups l;
  const bench::pc::PoseCellGeometry& g = r.network.geometry();
  const bench::GridGeometry& mg = m.field.geometry();
  const int ratio = static_cast<int>(std::lround(g.cell_size_xy / mg.resolution));
  double reach = 0.0;
  for (const float range : r.scan.ranges) {
    if (std::isfinite(range)) reach = std::max(reach, static_cast<double>(range));
  }
  const int pad = static_cast<int>(std::ceil(reach / mg.resolution)) + 2 * ratio + 2;
  const int pw = mg.width + 2 * pad;
  l.padded.assign(static_cast<std::size_t>(pw) * (mg.height + 2 * pad), m.field.outside_value);
  for (int iy = 0; iy < mg.height; ++iy) {
    std::copy_n(m.field.values.cells.begin() + static_cast<std::ptrdiff_t>(iy) * mg.width, mg.width,
                l.padded.begin() + static_cast<std::ptrdiff_t>(iy + pad) * pw + pad);
  }
  l.beams = static_cast<int>(r.scan.ranges.size());
  l.offsets.resize(static_cast<std::size_t>(g.ntheta) * l.beams);
  for (int t = 0; t < g.ntheta; ++t) {
    for (int b = 0; b < l.beams; ++b) {
      const double a = t * g.cell_size_theta + r.scan.angle(static_cast<std::size_t>(b));
      const float range = r.scan.ranges[static_cast<std::size_t>(b)];
      const double rr = std::isfinite(range) ? range : 0.0;
      const double half = 0.5 * ratio;
      l.offsets[static_cast<std::size_t>(t) * l.beams + b] =
          static_cast<std::int32_t>(std::floor(half + rr * std::sin(a) / mg.resolution)) * pw +
          static_cast<std::int32_t>(std::floor(half + rr * std::cos(a) / mg.resolution));
    }
  }
  r.start.forEachActive([&](int x, int y, int t, float) {
    l.bases.push_back(static_cast<std::int64_t>(y * ratio + pad) * pw + x * ratio + pad);
    l.layers.push_back(t);
  });
  if (shuffled) {
    std::vector<std::size_t> order(l.bases.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), std::mt19937_64(7));
    std::vector<std::int64_t> bases(order.size());
    std::vector<std::int32_t> layers(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      bases[i] = l.bases[order[i]];
      layers[i] = l.layers[order[i]];
    }
    l.bases.swap(bases);
    l.layers.swap(layers);
  }
  return l;
}

float gatherCell(const float* base, const std::int32_t* off, int beams) {
  float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
  int b = 0;
  for (; b + 4 <= beams; b += 4) {
    s0 += base[off[b]];
    s1 += base[off[b + 1]];
    s2 += base[off[b + 2]];
    s3 += base[off[b + 3]];
  }
  for (; b < beams; ++b) s0 += base[off[b]];
  return (s0 + s1) + (s2 + s3);
}

void runGathers(benchmark::State& state, const bench::Maze& m, const bench::Regime& r,
                bool shuffled, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  const Lookups l = makeLookups(m, r, shuffled);
  std::vector<float> sums(l.bases.size());
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, l.bases.size(), 512),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) {
                          sums[i] = gatherCell(
                              l.padded.data() + l.bases[i],
                              l.offsets.data() + static_cast<std::size_t>(l.layers[i]) * l.beams,
                              l.beams);
                        }
                      });
    benchmark::DoNotOptimize(sums.data());
  }
  const double reads = static_cast<double>(l.bases.size()) * l.beams;
  state.counters["cells"] = static_cast<double>(l.bases.size());
  state.counters["beams"] = l.beams;
  state.counters["ns/read"] = benchmark::Counter(
      reads, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["reads/s"] =
      benchmark::Counter(reads, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["grid_MB"] = static_cast<double>(l.padded.size() * sizeof(float)) / 1e6;
}

// Arguments: beams, threads, shuffled.
void BM_RooflineTracking(benchmark::State& state) {
  runGathers(state, bench::maze(), bench::tracking(static_cast<int>(state.range(0))),
             state.range(2) != 0, static_cast<int>(state.range(1)));
}
void BM_RooflineGlobalMaze(benchmark::State& state) {
  runGathers(state, bench::maze(), bench::global(static_cast<int>(state.range(0)), false),
             state.range(2) != 0, static_cast<int>(state.range(1)));
}
void BM_RooflineGlobalOpen(benchmark::State& state) {
  runGathers(state, bench::openRoom(), bench::global(static_cast<int>(state.range(0)), true),
             state.range(2) != 0, static_cast<int>(state.range(1)));
}
// Arguments: active cells, beams, threads, shuffled.
void BM_RooflineScaled(benchmark::State& state) {
  runGathers(state, bench::bigRoom(),
             bench::scaled(static_cast<double>(state.range(0)), static_cast<int>(state.range(1))),
             state.range(3) != 0, static_cast<int>(state.range(2)));
}

BENCHMARK(BM_RooflineTracking)
    ->ArgsProduct({{30, 90, 360, 1080}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RooflineGlobalMaze)
    ->ArgsProduct({{30, 90, 360}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RooflineGlobalOpen)
    ->ArgsProduct({{90}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RooflineScaled)
    ->ArgsProduct({{1000, 10000, 100000, 1000000, 10000000}, {90}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
