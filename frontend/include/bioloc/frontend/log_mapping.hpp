#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/maps/log_odds_mapper.hpp"

namespace bioloc {

/// @brief Where the known poses of a mapping pass come from.
struct MappingPoseSource {
  enum class Kind {
    TruePos,    ///< the TRUEPOS line with the same timestamp as each scan (simulated logs)
    LaserPose,  ///< each laser message's own laser pose (corrected logs, e.g. Radish)
    TumFile,    ///< a TUM file, matched to each scan by the nearest stamp
  };
  Kind kind = Kind::LaserPose;
  std::filesystem::path trajectory;  ///< the TUM file, for Kind::TumFile
  double tolerance = 0.02;           ///< s, for TruePos and TumFile matching
};

/// @brief Parses the CLI's --poses value: "truepos", "laser" or a path to a TUM file.
MappingPoseSource parseMappingPoseSource(const std::string& text);

/// @brief What a mapping pass used.
struct LogMappingReport {
  std::size_t scans_used = 0;     ///< scans with a known pose
  std::size_t scans_skipped = 0;  ///< scans without one (no TRUEPOS / trajectory pose in time)
};

/// @brief Every scan of a CARMEN log that has a known pose, with that robot pose. Throws
/// InputError if no scan has one.
std::vector<PosedScan> posedScansFromLog(const std::filesystem::path& log,
                                         const MappingPoseSource& poses,
                                         LogMappingReport* report = nullptr);

/// @brief Build an occupancy grid from a CARMEN log whose poses are known, with the same
/// log-odds mapper as `bioloc convert radish`. Throws InputError if no scan has a pose.
OccupancyGrid mapFromLog(const std::filesystem::path& log, const MappingPoseSource& poses,
                         const LogOddsMapperParams& params, LogMappingReport* report = nullptr);

}  // namespace bioloc
