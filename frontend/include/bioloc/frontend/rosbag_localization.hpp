#pragma once

#include <filesystem>

#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/rosbag_reader.hpp"
#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc {

/// @brief A localization run fed from a bag, and what the bag reader saw.
struct BagLocalizationResult {
  LocalizationRunResult run;  ///< as runLocalization's; laser_type and the laser counts unused
  BagReadStats bag;           ///< scans paired, scans skipped without odometry, the mount
};

/// @brief Localize along a bag's scans (BagScanReader) on a map: the same driver, localizer
/// and result as runLocalization over a CARMEN log, so a bag written from a log gives the
/// log's trajectory. `options.laser` does not apply (a bag topic is one stream).
/// @throws ConfigError for bad parameters or a bad BagSource, before the bag is read;
/// InputError for a bad bag (BagScanReader) or one with no scan paired with odometry.
BagLocalizationResult runBagLocalization(const OccupancyGrid& map, const std::filesystem::path& bag,
                                         const BagSource& source,
                                         const LocalizationRunOptions& options);

}  // namespace bioloc
