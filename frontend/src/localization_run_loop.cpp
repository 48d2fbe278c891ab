#include "bioloc/frontend/localization_run_loop.hpp"

#include "bioloc/core/error.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/frontend/view_cell_attachment.hpp"

namespace bioloc {
namespace {

double secondsSince(LocalizationRunLoop::Clock::time_point start) {
  return std::chrono::duration<double>(LocalizationRunLoop::Clock::now() - start).count();
}

std::unique_ptr<MapLocalizer> startLocalizer(const OccupancyGrid& map,
                                             const LocalizationRunOptions& options) {
  if (map.count(Occupancy::Free) == 0) {
    throw InputError("map", "has no free cell to localize in");
  }
  std::unique_ptr<MapLocalizer> localizer = makeLocalizer(options.method, options.config, map);
  if (options.landmarks) {
    attachViewCells(*localizer, *options.landmarks, options.config.posecell.viewcells);
  }
  if (options.initial_pose) {
    localizer->initializeGaussian(*options.initial_pose, options.initial_sigma[0],
                                  options.initial_sigma[1]);
  } else {
    localizer->initializeGlobal();
  }
  return localizer;
}

}  // namespace

void checkRunOptions(const LocalizationRunOptions& options) {
  if (options.method == LocalizationMethod::Mcl) {
    validateMclParams(options.config.mcl);
  } else {
    validate(options.config.posecell);
  }
  validate(options.config.status);
  if (options.initial_pose) {
    checkGaussianPrior(*options.initial_pose, options.initial_sigma[0], options.initial_sigma[1]);
  }
}

LocalizationRunLoop::LocalizationRunLoop(const OccupancyGrid& map,
                                         const LocalizationRunOptions& options,
                                         Clock::time_point start)
    : options_(options),
      start_(start),
      localizer_(startLocalizer(map, options)),
      driver_(*localizer_, localizer_->gate(), localizer_->odometryNoise()),
      next_report_(options.progress_interval) {
  result_.setup_seconds = secondsSince(start_);
}

const StampedPose& LocalizationRunLoop::feed(const Pose2D& odometry, const LaserScan& scan) {
  if (result_.trajectory.empty()) first_stamp_ = scan.stamp;
  const std::size_t updates_before = driver_.updates();
  result_.trajectory.push_back(driver_.processScan(odometry, scan));
  if (options_.keep_estimates) {
    result_.estimates.push_back(driver_.currentEstimate());
  }
  const PoseCellLocalizer* posecell = localizer_->poseCells();
  if (posecell != nullptr && driver_.updates() != updates_before) {
    const auto& injected = posecell->lastInjections();
    result_.injections.insert(result_.injections.end(), injected.begin(), injected.end());
  }
  if (options_.progress) {
    const double wall = secondsSince(start_);
    if (wall >= next_report_) {
      options_.progress({driver_.scans(), driver_.updates(), scan.stamp - first_stamp_, wall});
      next_report_ = wall + options_.progress_interval;
    }
  }
  return result_.trajectory.back();
}

LocalizationRunResult& LocalizationRunLoop::finish() {
  result_.scans = driver_.scans();
  result_.updates = driver_.updates();
  result_.update_seconds = driver_.updateSeconds();
  result_.reinitializations = localizer_->reinitializations();
  if (const PoseCellLocalizer* posecell = localizer_->poseCells()) {
    result_.map_searches = posecell->mapSearches();
    result_.map_search_injections = posecell->mapSearchInjections();
    if (const ViewCellRelocalizer* v = posecell->viewCells()) {
      result_.view_cells = v->cells().size();
      result_.view_cell_stats = v->stats();
    }
  }
  result_.wall_seconds = secondsSince(start_);
  if (options_.progress) {
    const double span =
        result_.trajectory.empty() ? 0.0 : result_.trajectory.back().stamp - first_stamp_;
    options_.progress({result_.scans, result_.updates, span, result_.wall_seconds});
  }
  return result_;
}

}  // namespace bioloc
