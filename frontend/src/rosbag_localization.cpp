// runBagLocalization: the run loop of runLocalization, fed by a BagScanReader.
#include "bioloc/frontend/rosbag_localization.hpp"

#include <chrono>
#include <memory>

#include "bioloc/core/error.hpp"
#include "bioloc/core/localization_driver.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/frontend/view_cell_attachment.hpp"

namespace bioloc {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The checks runLocalization makes before it touches the map.
void checkOptions(const LocalizationRunOptions& options) {
  if (options.method == LocalizationMethod::Mcl) {
    validateMclParams(options.config.mcl);
  } else {
    validate(options.config.posecell);
  }
  if (options.initial_pose) {
    checkGaussianPrior(*options.initial_pose, options.initial_sigma[0], options.initial_sigma[1]);
  }
}

}  // namespace

BagLocalizationResult runBagLocalization(const OccupancyGrid& map, const std::filesystem::path& bag,
                                         const BagSource& source,
                                         const LocalizationRunOptions& options) {
  const auto start = Clock::now();
  checkOptions(options);
  validateBagSource(source);
  BagScanReader reader(bag, source);  // reads the odometry: a bad bag fails before the setup
  if (map.count(Occupancy::Free) == 0) throw InputError("map", "has no free cell to localize in");
  const std::unique_ptr<MapLocalizer> localizer =
      makeLocalizer(options.method, options.config, map);
  if (options.landmarks) {
    attachViewCells(*localizer, *options.landmarks, options.config.posecell.viewcells);
  }
  if (options.initial_pose) {
    localizer->initializeGaussian(*options.initial_pose, options.initial_sigma[0],
                                  options.initial_sigma[1]);
  } else {
    localizer->initializeGlobal();
  }
  const PoseCellLocalizer* posecell = localizer->poseCells();
  BagLocalizationResult out;
  LocalizationRunResult& result = out.run;
  result.setup_seconds = secondsSince(start);
  result.odometry_messages = reader.odometry().size();

  LocalizationDriver driver(*localizer, localizer->gate());
  double first_stamp = 0.0;
  double next_report = options.progress_interval;
  while (auto scan = reader.next()) {
    if (result.trajectory.empty()) first_stamp = scan->scan.stamp;
    const std::size_t updates_before = driver.updates();
    try {
      result.trajectory.push_back(driver.processScan(scan->odometry, scan->scan));
    } catch (const InputError& e) {
      throw InputError(bag.string(),
                       "scan " + std::to_string(reader.stats().scan_messages) + ": " + e.what());
    }
    if (posecell != nullptr && driver.updates() != updates_before) {
      const auto& injected = posecell->lastInjections();
      result.injections.insert(result.injections.end(), injected.begin(), injected.end());
    }
    if (options.progress && secondsSince(start) >= next_report) {
      const double wall = secondsSince(start);
      options.progress({driver.scans(), driver.updates(), scan->scan.stamp - first_stamp, wall});
      next_report = wall + options.progress_interval;
    }
  }
  out.bag = reader.stats();
  if (result.trajectory.empty()) {
    throw InputError(bag.string(), "no scan to localize: " + std::to_string(out.bag.scan_messages) +
                                       " messages on the scan topic, " +
                                       std::to_string(out.bag.without_odometry) +
                                       " of them outside the odometry's time span");
  }
  result.scans = driver.scans();
  result.updates = driver.updates();
  result.update_seconds = driver.updateSeconds();
  result.wall_seconds = secondsSince(start);
  result.reinitializations = localizer->reinitializations();
  if (posecell != nullptr) {
    if (const ViewCellRelocalizer* v = posecell->viewCells()) {
      result.view_cells = v->cells().size();
      result.view_cell_stats = v->stats();
    }
  }
  if (options.progress) {
    options.progress({result.scans, result.updates, result.trajectory.back().stamp - first_stamp,
                      result.wall_seconds});
  }
  return out;
}

}  // namespace bioloc
