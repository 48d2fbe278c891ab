// End-to-end throughput: scans per second of runLocalization (reading the CARMEN log,
// every localizer update, the trajectory) on the bundled tracking cases, both methods, 1
// and 2 threads. The map is loaded once; likelihood grids are built inside each run (its
// setup), as the CLI does. Counters: scans/s over the whole run, and ms per update
// (inside Localizer::update only).
//
//   bench_throughput --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include <tbb/global_control.h>

#include "bench_data.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace {

const char* const kCases[] = {"sim-maze-tracking", "fr079-tracking"};

// Arguments: case (index into kCases), method (0 posecell, 1 mcl), threads.
void BM_Localize(benchmark::State& state) {
  const bioloc::CaseDirectory dir{bench::dataDirectory() / kCases[state.range(0)]};
  if (!std::filesystem::exists(dir.meta())) {
    state.SkipWithError(("no case at " + dir.root.string() + " (set BIOLOC_DATA_DIR)").c_str());
    return;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(state.range(2)));
  const bioloc::OccupancyGrid map = bioloc::loadMap(dir.mapYaml());
  const bioloc::CaseMeta meta = bioloc::readCaseMeta(dir.meta());
  bioloc::LocalizationRunOptions options;
  options.method =
      state.range(1) == 0 ? bioloc::LocalizationMethod::PoseCell : bioloc::LocalizationMethod::Mcl;
  options.config = bioloc::localizationPreset("default");
  options.initial_pose = meta.initial_pose;
  if (meta.initial_sigma) options.initial_sigma = *meta.initial_sigma;
  double scans = 0.0, wall = 0.0, updates = 0.0, update_seconds = 0.0;
  for (auto _ : state) {
    const bioloc::LocalizationRunResult r = bioloc::runLocalization(map, dir.runLog(), options);
    scans += static_cast<double>(r.scans);
    wall += r.wall_seconds;
    updates += static_cast<double>(r.updates);
    update_seconds += r.update_seconds;
  }
  state.counters["scans/s"] = wall > 0.0 ? scans / wall : 0.0;
  state.counters["ms/update"] = updates > 0.0 ? 1e3 * update_seconds / updates : 0.0;
  state.counters["scans"] = scans / static_cast<double>(state.iterations());
  state.SetLabel(std::string(kCases[state.range(0)]) +
                 (state.range(1) == 0 ? " posecell" : " mcl"));
}

BENCHMARK(BM_Localize)
    ->ArgsProduct({{0, 1}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
