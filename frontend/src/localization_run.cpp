#include "bioloc/frontend/localization_run.hpp"

#include <cctype>
#include <optional>
#include <stdexcept>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/localization_run_loop.hpp"

namespace bioloc {
namespace {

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

[[noreturn]] void refuseLogWithoutScans(const std::filesystem::path& log,
                                        const LaserFilter& lasers) {
  if (lasers.skipped() == 0) {
    throw InputError(log.string(), "no laser message (FLASER, RLASER or ROBOTLASER1) in the log");
  }
  throw InputError(log.string(), "no " + std::string(carmen::laserTypeName(*lasers.chosen())) +
                                     " message in the log (" + std::to_string(lasers.skipped()) +
                                     " laser messages of other types)");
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
  const auto start = LocalizationRunLoop::Clock::now();
  checkRunOptions(options);
  carmen::LogReader reader(log);  // open first: a missing log fails before any heavy setup
  LocalizationRunLoop run(map, options, start);
  LaserFilter lasers(options.laser);
  while (auto message = reader.next()) {
    if (std::holds_alternative<carmen::OdomMessage>(*message)) {
      ++run.result().odometry_messages;
      continue;
    }
    const auto* laser = std::get_if<carmen::LaserMessage>(&*message);
    if (laser == nullptr || !lasers.accept(laser->type)) continue;
    try {
      run.feed(laser->robot_pose, laser->scan);
    } catch (const InputError& e) {
      // The localizer rejects a scan it cannot use (a non-finite sensor offset): name the
      // log line it came from.
      throw InputError(log.string(), reader.lineNumber(), e.what());
    }
  }
  if (run.scans() == 0) refuseLogWithoutScans(log, lasers);
  LocalizationRunResult& result = run.finish();
  result.laser_type = lasers.chosen();
  result.skipped_laser_messages = lasers.skipped();
  return std::move(result);
}

}  // namespace bioloc
