// Likelihood-grid precompute by map size (10 m ... 100 m square at 0.05 m): the exact
// Euclidean distance transform alone, the likelihood field built on it (the model of both
// localizers), and the paper's 2x2 occupancy-max grid. A once-per-map cost, not per scan.
//
//   bench_likelihood_grid --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>

#include "bioloc/core/distance_transform.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/occupancy_grid.hpp"

namespace {

using bioloc::Occupancy;

// A square map of side_m metres at 0.05 m: free inside, outer walls, and a 2 m lattice of
// wall segments with gaps, so the transform sees many nearby obstacles as in a building.
bioloc::OccupancyGrid makeMap(double side_m) {
  bioloc::GridGeometry g;
  g.resolution = 0.05;
  g.width = static_cast<int>(std::lround(side_m / g.resolution));
  g.height = g.width;
  bioloc::OccupancyGrid map(g, Occupancy::Free);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const bool border = ix < 2 || iy < 2 || ix >= g.width - 2 || iy >= g.height - 2;
      const int cx = ix % 40;
      const int cy = iy % 40;
      const bool wall_x = cx < 2 && cy > 8 && cy < 30 && (ix / 40 + iy / 40) % 3 != 0;
      const bool wall_y = cy < 2 && cx > 12 && (ix / 40 * 7 + iy / 40) % 4 != 1;
      if (border || wall_x || wall_y) map.set(ix, iy, Occupancy::Occupied);
    }
  }
  return map;
}

void setCounters(benchmark::State& state, const bioloc::OccupancyGrid& map) {
  const auto cells = static_cast<double>(map.geometry().size());
  state.counters["map_cells"] = cells;
  state.counters["ns/cell"] = benchmark::Counter(
      cells, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_DistanceTransform(benchmark::State& state) {
  const bioloc::OccupancyGrid map = makeMap(static_cast<double>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(bioloc::distanceToOccupied(map));
  setCounters(state, map);
}

void BM_LikelihoodField(benchmark::State& state) {
  const bioloc::OccupancyGrid map = makeMap(static_cast<double>(state.range(0)));
  const bioloc::LikelihoodFieldParams params;
  for (auto _ : state) benchmark::DoNotOptimize(bioloc::buildLikelihoodField(map, params));
  setCounters(state, map);
}

void BM_OccupancyMaxGrid(benchmark::State& state) {
  const bioloc::OccupancyGrid map = makeMap(static_cast<double>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(bioloc::buildOccupancyMaxGrid(map));
  setCounters(state, map);
}

void mapSizes(benchmark::internal::Benchmark* b) {
  for (const int side_m : {10, 20, 50, 100}) b->Arg(side_m);
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_DistanceTransform)->Apply(mapSizes);
BENCHMARK(BM_LikelihoodField)->Apply(mapSizes);
BENCHMARK(BM_OccupancyMaxGrid)->Apply(mapSizes);

}  // namespace

BENCHMARK_MAIN();
