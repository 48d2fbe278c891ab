// What the reported covariance costs per update (docs/CONFIDENCE.md, "The covariance"):
// the fit's curvature at the pose and poseCovariance, on the endpoints the status fit has
// already placed, over the first 100 scans of a bundled case at their true poses. The fit
// itself (ScanFit, paid before this rule existed) is timed beside it for scale.
//
//   bench_covariance --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "bench_data.hpp"
#include "bioloc/core/fit_curvature.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/localizer_config.hpp"
#include "bioloc/core/pose_covariance.hpp"
#include "bioloc/core/scan_fit.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace {

const char* const kCases[] = {"sim-maze-tracking", "fr079-tracking"};
constexpr std::size_t kScans = 100;

// The pose cells' field of a case, its first scans and their true poses, and the status
// fit's endpoints of each (the default parameters).
struct Scans {
  bioloc::SharedLikelihoodGrid field;
  std::unique_ptr<bioloc::ScanFit> fit;
  std::vector<bioloc::LaserScan> scans;
  std::vector<bioloc::Pose2D> poses;
  std::vector<std::vector<double>> end_x, end_y;
};

std::unique_ptr<Scans> load(const std::string& name) {
  const bioloc::CaseDirectory dir{bench::dataDirectory() / name};
  if (!std::filesystem::exists(dir.meta())) return nullptr;
  const bioloc::LocalizationConfig config = bioloc::localizationPreset("default");
  auto s = std::make_unique<Scans>();
  s->field = bioloc::shareGrid(
      bioloc::buildLikelihoodField(bioloc::loadMap(dir.mapYaml()), config.posecell.field));
  s->fit = std::make_unique<bioloc::ScanFit>(
      s->field, config.posecell.field.sigma, config.posecell.field.max_distance,
      config.status.inlier_distance, config.status.fit_beams);
  const bioloc::Trajectory truth = bioloc::readTum(dir.groundTruth());
  bioloc::carmen::LogReader reader(dir.runLog());
  while (auto message = reader.next()) {
    const auto* laser = std::get_if<bioloc::carmen::LaserMessage>(&*message);
    if (laser == nullptr) continue;
    const bioloc::Pose2D pose = truth[s->scans.size()].pose;
    (void)(*s->fit)(pose, laser->scan);
    s->scans.push_back(laser->scan);
    s->poses.push_back(pose);
    s->end_x.emplace_back(s->fit->endpointsX().begin(), s->fit->endpointsX().end());
    s->end_y.emplace_back(s->fit->endpointsY().begin(), s->fit->endpointsY().end());
    if (s->scans.size() == kScans || s->scans.size() == truth.size()) break;
  }
  return s;
}

// Per scan: the curvature and the covariance (the rule's whole cost).
void BM_PoseCovariance(benchmark::State& state) {
  const std::unique_ptr<Scans> s = load(kCases[state.range(0)]);
  if (!s) {
    state.SkipWithError("no case (set BIOLOC_DATA_DIR)");
    return;
  }
  const bioloc::HypothesisList one;
  for (auto _ : state) {
    for (std::size_t k = 0; k < s->scans.size(); ++k) {
      const bioloc::FitCurvature c =
          bioloc::fitCurvature(*s->field, s->poses[k], s->end_x[k], s->end_y[k]);
      benchmark::DoNotOptimize(bioloc::poseCovariance(c, 0.1, s->poses[k], one, 0.05));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s->scans.size()));
  state.SetLabel(kCases[state.range(0)]);
}

// Per scan: the status fit, which every update already paid.
void BM_ScanFit(benchmark::State& state) {
  const std::unique_ptr<Scans> s = load(kCases[state.range(0)]);
  if (!s) {
    state.SkipWithError("no case (set BIOLOC_DATA_DIR)");
    return;
  }
  for (auto _ : state) {
    for (std::size_t k = 0; k < s->scans.size(); ++k) {
      benchmark::DoNotOptimize((*s->fit)(s->poses[k], s->scans[k]));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s->scans.size()));
  state.SetLabel(kCases[state.range(0)]);
}

BENCHMARK(BM_PoseCovariance)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanFit)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
