#include "bioloc/frontend/localization_run.hpp"

#include <cctype>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/core/localization_driver.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/view_cell_attachment.hpp"

namespace bioloc {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The run's filter on laser messages: one stream only, the others counted.
class LaserFilter {
 public:
  explicit LaserFilter(LaserChoice choice) {
    if (choice == LaserChoice::FLaser) chosen_ = carmen::LaserType::FLaser;
    if (choice == LaserChoice::RLaser) chosen_ = carmen::LaserType::RLaser;
    if (choice == LaserChoice::RobotLaser1) chosen_ = carmen::LaserType::RobotLaser1;
  }

  /// Whether to use a message of this type; the first type seen is chosen under Auto.
  bool accept(carmen::LaserType type) {
    if (!chosen_) chosen_ = type;
    if (type == *chosen_) return true;
    ++skipped_;
    return false;
  }

  [[nodiscard]] const std::optional<carmen::LaserType>& chosen() const { return chosen_; }
  [[nodiscard]] std::size_t skipped() const { return skipped_; }

 private:
  std::optional<carmen::LaserType> chosen_;
  std::size_t skipped_ = 0;
};

// Everything about the options that can be wrong, before the map is touched.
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

[[noreturn]] void refuseLogWithoutScans(const std::filesystem::path& log,
                                        const LaserFilter& lasers) {
  if (lasers.skipped() == 0) {
    throw InputError(log.string(), "no laser message (FLASER, RLASER or ROBOTLASER1) in the log");
  }
  throw InputError(log.string(), "no " + std::string(carmen::laserTypeName(*lasers.chosen())) +
                                     " message in the log (" + std::to_string(lasers.skipped()) +
                                     " laser messages of other types)");
}

// The method's localizer on the map, with its view cells, at the run's start.
std::unique_ptr<MapLocalizer> startLocalizer(const OccupancyGrid& map,
                                             const LocalizationRunOptions& options) {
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

// What the run's counters and the view cells say once the log is done.
void summarize(const LocalizationDriver& driver, const MapLocalizer& localizer,
               LocalizationRunResult& result) {
  result.scans = driver.scans();
  result.updates = driver.updates();
  result.update_seconds = driver.updateSeconds();
  result.reinitializations = localizer.reinitializations();
  if (const PoseCellLocalizer* posecell = localizer.poseCells()) {
    if (const ViewCellRelocalizer* v = posecell->viewCells()) {
      result.view_cells = v->cells().size();
      result.view_cell_stats = v->stats();
    }
  }
}

}  // namespace

LaserChoice parseLaserChoice(const std::string& name) {
  std::string upper = name;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "AUTO") return LaserChoice::Auto;
  if (upper == "FLASER") return LaserChoice::FLaser;
  if (upper == "RLASER") return LaserChoice::RLaser;
  if (upper == "ROBOTLASER1") return LaserChoice::RobotLaser1;
  throw ConfigError("unknown laser '" + name + "' (expected auto, FLASER, RLASER or ROBOTLASER1)");
}

LocalizationRunResult runLocalization(const OccupancyGrid& map, const std::filesystem::path& log,
                                      const LocalizationRunOptions& options) {
  const auto start = Clock::now();
  checkOptions(options);
  carmen::LogReader reader(log);  // open first: a missing log fails before any heavy setup
  if (map.count(Occupancy::Free) == 0) {
    throw InputError("map", "has no free cell to localize in");
  }
  const std::unique_ptr<MapLocalizer> localizer = startLocalizer(map, options);
  LocalizationRunResult result;
  result.setup_seconds = secondsSince(start);

  LocalizationDriver driver(*localizer, localizer->gate());
  LaserFilter lasers(options.laser);
  RunProgress progress;
  double first_stamp = 0.0;
  double next_report = options.progress_interval;
  while (auto message = reader.next()) {
    if (std::holds_alternative<carmen::OdomMessage>(*message)) {
      ++result.odometry_messages;
      continue;
    }
    const auto* laser = std::get_if<carmen::LaserMessage>(&*message);
    if (laser == nullptr || !lasers.accept(laser->type)) continue;
    if (result.trajectory.empty()) first_stamp = laser->scan.stamp;
    const std::size_t updates_before = driver.updates();
    try {
      result.trajectory.push_back(driver.processScan(laser->robot_pose, laser->scan));
    } catch (const InputError& e) {
      // The localizer rejects a scan it cannot use (a non-finite sensor offset): name the
      // log line it came from.
      throw InputError(log.string(), reader.lineNumber(), e.what());
    }
    const PoseCellLocalizer* posecell = localizer->poseCells();
    if (posecell != nullptr && driver.updates() != updates_before) {
      const auto& injected = posecell->lastInjections();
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
  if (result.trajectory.empty()) refuseLogWithoutScans(log, lasers);
  result.laser_type = lasers.chosen();
  result.skipped_laser_messages = lasers.skipped();
  summarize(driver, *localizer, result);
  result.wall_seconds = secondsSince(start);
  if (options.progress) {
    const double span =
        result.trajectory.empty() ? 0.0 : result.trajectory.back().stamp - first_stamp;
    options.progress({result.scans, result.updates, span, result.wall_seconds});
  }
  return result;
}

}  // namespace bioloc
