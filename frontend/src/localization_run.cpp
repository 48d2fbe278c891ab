#include "bioloc/frontend/localization_run.hpp"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/core/localization_driver.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/landmark_mapping.hpp"
#include "bioloc/frontend/landmarks/corner_extractor.hpp"
#include "bioloc/maps/likelihood_grid_builder.hpp"

namespace bioloc {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The grids and the localizer of one run; the localizer holds references into the grids.
struct LocalizerSetup {
  LikelihoodGrid field;
  LikelihoodGrid observation;  // pose cells in the paper preset only
  Grid2D<std::uint8_t> free_mask;
  std::unique_ptr<Localizer> localizer;
  PoseCellLocalizer* posecell = nullptr;
  UpdateGate gate;
};

std::unique_ptr<LocalizerSetup> makeLocalizer(const OccupancyGrid& map,
                                              const LocalizationRunOptions& options) {
  auto s = std::make_unique<LocalizerSetup>();
  s->free_mask = map.freeMask();
  if (options.method == LocalizationMethod::Mcl) {
    const MclParams& p = options.config.mcl;
    s->field = buildLikelihoodField(map, {p.sigma_hit, p.likelihood_max_dist});
    s->localizer = std::make_unique<MclLocalizer>(s->field, s->free_mask, p);
    s->gate = {p.update_min_d, p.update_min_a};
  } else {
    const PoseCellSetup& p = options.config.posecell;
    s->field = buildLikelihoodField(map, p.field);
    const LikelihoodGrid* observation = &s->field;
    if (p.observation == PoseCellObservation::OccupancyMax) {
      s->observation = buildOccupancyMaxGrid(map);
      observation = &s->observation;
    }
    auto loc = std::make_unique<PoseCellLocalizer>(*observation, s->field, s->free_mask, p.network);
    if (options.landmarks && p.viewcells.enabled) {
      const std::vector<StoredViewCell> cells = readLandmarksFile(*options.landmarks);
      std::shared_ptr<ViewCells> store;
      try {
        store = makeViewCellStore(cells, p.viewcells);
      } catch (const std::invalid_argument& e) {
        // e.g. more corners per cell than this configuration's max_corners allows
        throw InputError(options.landmarks->string(), e.what());
      }
      loc->attachViewCells(std::make_unique<ViewCellRelocalizer>(
          std::move(store), std::make_shared<CornerExtractor>(p.viewcells), p.viewcells));
    }
    s->posecell = loc.get();
    s->localizer = std::move(loc);
    s->gate = p.gate;
  }
  return s;
}

}  // namespace

LocalizationMethod parseLocalizationMethod(const std::string& name) {
  if (name == "posecell") return LocalizationMethod::PoseCell;
  if (name == "mcl") return LocalizationMethod::Mcl;
  throw ConfigError("unknown method '" + name + "' (expected posecell or mcl)");
}

LocalizationRunResult runLocalization(const OccupancyGrid& map, const std::filesystem::path& log,
                                      const LocalizationRunOptions& options) {
  const auto start = Clock::now();
  carmen::LogReader reader(log);  // open first: a missing log fails before any heavy setup
  if (map.count(Occupancy::Free) == 0) {
    throw InputError("map", "has no free cell to localize in");
  }
  std::unique_ptr<LocalizerSetup> setup = makeLocalizer(map, options);
  if (options.initial_pose) {
    setup->localizer->initializeGaussian(*options.initial_pose, options.initial_sigma[0],
                                         options.initial_sigma[1]);
  } else {
    setup->localizer->initializeGlobal();
  }
  LocalizationRunResult result;
  result.setup_seconds = secondsSince(start);

  LocalizationDriver driver(*setup->localizer, setup->gate);
  RunProgress progress;
  double first_stamp = 0.0;
  double next_report = options.progress_interval;
  while (auto message = reader.next()) {
    if (std::holds_alternative<carmen::OdomMessage>(*message)) {
      ++result.odometry_messages;
      continue;
    }
    const auto* laser = std::get_if<carmen::LaserMessage>(&*message);
    if (laser == nullptr) continue;
    if (result.trajectory.empty()) first_stamp = laser->scan.stamp;
    const std::size_t updates_before = driver.updates();
    result.trajectory.push_back(driver.processScan(laser->robot_pose, laser->scan));
    if (setup->posecell != nullptr && driver.updates() != updates_before) {
      const auto& injected = setup->posecell->lastInjections();
      result.injections.insert(result.injections.end(), injected.begin(), injected.end());
    }
    if (options.progress) {
      const double wall = secondsSince(start);
      if (wall >= next_report) {
        progress = {driver.scans(), driver.updates(), laser->scan.stamp - first_stamp, wall};
        options.progress(progress);
        next_report = wall + options.progress_interval;
      }
    }
  }
  result.scans = driver.scans();
  result.updates = driver.updates();
  result.update_seconds = driver.updateSeconds();
  result.wall_seconds = secondsSince(start);
  if (setup->posecell != nullptr) {
    result.reinitializations = setup->posecell->reinitializations();
    if (const ViewCellRelocalizer* v = setup->posecell->viewCells()) {
      result.view_cells = v->cells().size();
      result.view_cell_stats = v->stats();
    }
  }
  if (options.progress) {
    const double span =
        result.trajectory.empty() ? 0.0 : result.trajectory.back().stamp - first_stamp;
    options.progress({result.scans, result.updates, span, result.wall_seconds});
  }
  return result;
}

}  // namespace bioloc
