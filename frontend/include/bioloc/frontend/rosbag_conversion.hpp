#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "bioloc/frontend/rosbag_reader.hpp"

namespace bioloc {

/// @brief What convertBag wrote.
struct BagConversionReport {
  BagReadStats bag;                ///< scans paired, skipped without odometry, the mount
  std::size_t odometry_lines = 0;  ///< ODOM lines: every odometry sample of the bag
  double duration = 0.0;           ///< s from the first to the last scan written
  bool case_directory = false;     ///< a case directory (else a bare CARMEN log)
};

/// @brief Whether convertBag writes `output` as a bare CARMEN log (.log, .clf, .log.gz,
/// .clf.gz) rather than as a case directory.
bool isCarmenLogPath(const std::filesystem::path& output);

/// @brief A bag's scans as a CARMEN log: one ROBOTLASER1 line per scan paired with
/// odometry (BagScanReader), whose robot pose is the odometry interpolated at the scan and
/// whose laser pose is that pose composed with the mount, and one ODOM line per odometry
/// sample, in stamp order. `bioloc localize --log` on it gives the trajectory of
/// runBagLocalization on the bag.
///
/// `output` is that log (isCarmenLogPath) or a case directory: run.log plus meta.json
/// (scenario "global": a bag has no initial pose to give; the source topics in its extra
/// keys). The directory has no map: copy or `bioloc map` one into it as map.yaml.
/// Everything is written through the output module (atomic file or directory).
/// @throws ConfigError, InputError (BagScanReader; nothing is written then), OutputPathError
/// or WriteError.
BagConversionReport convertBag(const std::filesystem::path& bag, const BagSource& source,
                               const std::filesystem::path& output);

}  // namespace bioloc
