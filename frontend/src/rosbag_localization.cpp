// runBagLocalization: the run loop of every localization run, fed by a BagScanReader.
#include "bioloc/frontend/rosbag_localization.hpp"

#include <string>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/localization_run_loop.hpp"

namespace bioloc {

BagLocalizationResult runBagLocalization(const OccupancyGrid& map, const std::filesystem::path& bag,
                                         const BagSource& source,
                                         const LocalizationRunOptions& options) {
  const auto start = LocalizationRunLoop::Clock::now();
  checkRunOptions(options);
  validateBagSource(source);
  BagScanReader reader(bag, source);  // reads the odometry: a bad bag fails before the setup
  LocalizationRunLoop run(map, options, start);
  run.result().odometry_messages = reader.odometry().size();
  while (auto scan = reader.next()) {
    try {
      run.feed(scan->odometry, scan->scan);
    } catch (const InputError& e) {
      throw InputError(bag.string(),
                       "scan " + std::to_string(reader.stats().scan_messages) + ": " + e.what());
    }
  }
  BagLocalizationResult out;
  out.bag = reader.stats();
  if (run.scans() == 0) {
    throw InputError(bag.string(), "no scan to localize: " + std::to_string(out.bag.scan_messages) +
                                       " messages on the scan topic, " +
                                       std::to_string(out.bag.without_odometry) +
                                       " of them outside the odometry's time span");
  }
  out.run = std::move(run.finish());
  return out;
}

}  // namespace bioloc
