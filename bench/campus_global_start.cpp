// The bundled campus's global start (data/sim-campus-global: 20 000 m² free at 0.1 m, 180
// beams reaching 20 m) with the default parameters: from initializeGlobal() (and the map's
// setup, not timed) through the first scans until the estimate is within 0.3 m and 0.1 rad
// of the true pose, at 1 and 2 threads. Counters: the scans that took, and what the
// coarse-to-fine search of the first scan did (cells bounded, scored, kept).
//
//   BIOLOC_DATA_DIR=$PWD/data bench_campus_global_start --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true   (one command line)

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bench_data.hpp"
#include "bioloc/core/localizer_config.hpp"
#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace {

constexpr std::size_t kMaxScans = 50;  // the campus converges in 3 (0.4 s of log)
constexpr double kConvergedXy = 0.3;   // metres
constexpr double kConvergedTheta = 0.1;

struct CampusStart {
  bioloc::OccupancyGrid map;
  std::vector<bioloc::Pose2D> motions;  // odometry since the previous scan
  std::vector<bioloc::LaserScan> scans;
  std::vector<bioloc::Pose2D> truth;  // the true pose at each scan
};

// The case's first kMaxScans scans with their motions and true poses (each ROBOTLASER1 is
// followed by its TRUEPOS); empty without the data.
const CampusStart* campus() {
  static const std::optional<CampusStart> data = []() -> std::optional<CampusStart> {
    const bioloc::CaseDirectory dir{bench::dataDirectory() / "sim-campus-global"};
    if (!std::filesystem::exists(dir.mapYaml())) return std::nullopt;
    CampusStart c{bioloc::loadMap(dir.mapYaml()), {}, {}, {}};
    bioloc::carmen::LogReader reader(dir.runLog());
    std::optional<bioloc::Pose2D> odometry;
    while (c.truth.size() < kMaxScans) {
      const std::optional<bioloc::carmen::Message> m = reader.next();
      if (!m) break;
      if (const auto* laser = std::get_if<bioloc::carmen::LaserMessage>(&*m)) {
        c.motions.push_back(odometry ? bioloc::between(*odometry, laser->robot_pose)
                                     : bioloc::Pose2D{});
        odometry = laser->robot_pose;
        c.scans.push_back(laser->scan);
      } else if (const auto* t = std::get_if<bioloc::carmen::TruePosMessage>(&*m)) {
        if (c.truth.size() < c.scans.size()) c.truth.push_back(t->true_pose);
      }
    }
    c.scans.resize(c.truth.size());
    c.motions.resize(c.truth.size());
    return c;
  }();
  return data ? &*data : nullptr;
}

bool closeTo(const bioloc::Pose2D& estimate, const bioloc::Pose2D& truth) {
  return std::hypot(estimate.x - truth.x, estimate.y - truth.y) < kConvergedXy &&
         std::abs(bioloc::wrapAngle(estimate.theta - truth.theta)) < kConvergedTheta;
}

void BM_CampusGlobalStartToConvergence(benchmark::State& state) {
  const CampusStart* c = campus();
  if (c == nullptr) {
    state.SkipWithError("no data/sim-campus-global (set BIOLOC_DATA_DIR)");
    return;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(state.range(0)));
  double scans = 0.0;
  bioloc::posecell::GlobalStartStats stats;
  for (auto _ : state) {
    state.PauseTiming();
    auto localizer = bioloc::makeLocalizer(bioloc::LocalizationMethod::PoseCell,
                                           bioloc::localizationPreset("default"), c->map);
    localizer->initializeGlobal();
    state.ResumeTiming();
    scans = -1.0;  // not within kMaxScans
    for (std::size_t k = 0; k < c->scans.size(); ++k) {
      if (closeTo(localizer->update(c->motions[k], c->scans[k]).pose, c->truth[k])) {
        scans = static_cast<double>(k + 1);
        break;
      }
    }
    state.PauseTiming();
    stats = localizer->poseCells()->network().globalStartStats();
    localizer.reset();  // freed untimed
    state.ResumeTiming();
  }
  state.counters["scans"] = scans;
  state.counters["bounded"] = static_cast<double>(stats.bounded);
  state.counters["scored"] = static_cast<double>(stats.scored);
  state.counters["kept"] = static_cast<double>(stats.kept);
}

BENCHMARK(BM_CampusGlobalStartToConvergence)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
