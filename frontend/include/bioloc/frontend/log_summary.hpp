#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/frontend/carmen_reader.hpp"

namespace bioloc {

/// @brief An overview of a CARMEN log (what `bioloc info LOG` prints).
///
/// Stamps and beam counts are over the laser messages only: PARAM and ODOM stamps of
/// real logs are often on another clock or zero. All scan fields are 0 when the log
/// holds no scan.
struct LogSummary {
  carmen::ReaderStats stats;     ///< the reader's counts after the whole log
  double first_stamp = 0.0;      ///< seconds, ipc stamp of the first scan
  double last_stamp = 0.0;       ///< seconds, ipc stamp of the last scan
  std::size_t beams_min = 0;     ///< fewest beams in a scan
  std::size_t beams_max = 0;     ///< most beams in a scan
  double angle_min = 0.0;        ///< radians, bearing of the first scan's first beam
  double angle_max = 0.0;        ///< radians, bearing of the first scan's last beam
  double angle_increment = 0.0;  ///< radians, the first scan's beam spacing
  double range_max = 0.0;        ///< metres, the first scan's maximum range
  /// "FLASER", "RLASER", "ROBOTLASER1": the laser lines present, in order of appearance.
  std::vector<std::string> laser_types_seen;
};

/// @brief Reads a whole CARMEN log (streaming) and summarizes it; throws InputError.
LogSummary summarizeLog(const std::filesystem::path& log);

}  // namespace bioloc
