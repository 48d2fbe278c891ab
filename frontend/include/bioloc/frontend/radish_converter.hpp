#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/maps/log_odds_mapper.hpp"

namespace bioloc {

/// @brief How a SLAM-corrected Radish log becomes a localization case.
struct RadishConversionParams {
  LogOddsMapperParams mapping;        ///< the map is built from the corrected poses
  int kidnaps = 0;                    ///< 0: a tracking case; N > 0: a kidnap case with N splices
  double first_kidnap_time = 50.0;    ///< s after the first scan (output clock)
  double kidnap_spacing = 100.0;      ///< s between kidnaps (output clock)
  double short_kidnap_min = 1.0;      ///< m; even-numbered kidnaps jump 1–3 m
  double short_kidnap_max = 3.0;      ///< m
  double long_kidnap_min = 5.0;       ///< m; odd-numbered kidnaps jump further than this
  double min_skip_time = 20.0;        ///< s of the source log a splice skips at least
  double initial_sigma_xy = 0.3;      ///< m, written to meta.json for tracking cases
  double initial_sigma_yaw = 0.2;     ///< rad
  double fallback_scan_period = 0.2;  ///< s between scans when the log's stamps are unusable
  std::string source_name;            ///< e.g. "Radish, Freiburg building 079" (for meta.json)
  bool compress_log = false;          ///< write run.log.gz instead of run.log
  /// Some corrected logs keep odometry increments without the sign of reverse motion
  /// (their odometry never goes backwards). Mirror an increment's translation when the
  /// corrected step clearly goes backwards and the increment forwards.
  bool repair_reverse_motion = true;
  /// Keep every Nth laser scan of the run (1 = all). The scans in between are dropped from
  /// run.log and groundtruth.tum, but their odometry is not: each becomes an ODOM line at
  /// its stamp, and every ODOM line of the source is kept. The map still comes from every
  /// scan. Makes sparse-scan cases (large odometry steps between scans) from a dense log.
  std::size_t keep_every = 1;
};

/// @brief What a conversion produced, with the sanity figures worth printing.
struct RadishConversionReport {
  std::size_t source_scans = 0;            ///< FLASER scans in the source log
  std::size_t output_scans = 0;            ///< scans written to run.log
  std::size_t output_odometry = 0;         ///< ODOM lines written
  double duration = 0.0;                   ///< s covered by run.log
  double path_length = 0.0;                ///< m travelled by the ground truth (jumps excluded)
  std::vector<double> kidnap_stamps;       ///< output stamps of the splices
  std::vector<double> kidnap_distances;    ///< m jumped at each splice
  std::string timestamp_note;              ///< how the source stamps were treated
  double odometry_drift_final = 0.0;       ///< m between odometry and truth at the end (no kidnaps)
  double odometry_drift_max = 0.0;         ///< m, largest such gap over the run (no kidnaps)
  double truth_in_free_fraction = 0.0;     ///< share of scans whose true pose lies on a Free cell
  int map_width = 0, map_height = 0;       ///< cells
  std::size_t reverse_steps_repaired = 0;  ///< scan intervals whose odometry was mirrored
  std::size_t dropped_scans = 0;           ///< scans left out by keep_every (as ODOM lines)
};

/// @brief Convert a SLAM-corrected Radish CARMEN log into a case directory.
///
/// In such logs every FLASER line carries the corrected pose, and each ODOM line is the
/// last corrected pose composed with the raw odometry increment since that scan. So the
/// raw odometry is rebuilt by chaining, scan to scan, the increment from the corrected
/// pose to the last ODOM before the next scan. Writes map.yaml/.pgm (log-odds mapping on
/// the corrected poses), run.log (ODOM + ROBOTLASER1 + TRUEPOS, odometry poses),
/// groundtruth.tum (corrected poses) and meta.json. A kidnap splices the log: the run
/// jumps forward to a scan whose pose is the wanted distance away while odometry reports
/// no motion, and the clock continues without a gap. keep_every > 1 thins the scans.
/// @throws ConfigError for negative kidnaps or keep_every = 0; InputError for a log
///         without two scans or without a place to splice a kidnap to.
RadishConversionReport convertRadish(const std::filesystem::path& corrected_log,
                                     const std::filesystem::path& output_dir,
                                     const RadishConversionParams& params);

}  // namespace bioloc
