#pragma once

#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief Occupancy mapping with known poses: classic ray-cast log-odds (Moravec & Elfes).
struct LogOddsMapperParams {
  double resolution = 0.05;            ///< m per cell of the map built
  double max_range = 30.0;             ///< m; longer readings are not used for mapping
  double hit_log_odds = 0.85;          ///< added to the endpoint cell of each beam
  double miss_log_odds = -0.4;         ///< added to each cell a beam passes through
  double clamp_log_odds = 5.0;         ///< |log odds| is kept below this (stays revisable)
  double occupied_probability = 0.65;  ///< above: Occupied (ROS map_server's occupied_thresh)
  double free_probability = 0.196;     ///< below: Free (ROS map_server's free_thresh)
  double margin = 1.0;                 ///< m of unknown border around what was seen
};

/// @brief A scan taken at a known robot pose (world frame).
struct PosedScan {
  Pose2D robot_pose;
  LaserScan scan;
};

/// @brief Build an occupancy grid from scans at known poses.
///
/// The grid's extent is the bounding box of all sensor positions and used endpoints plus
/// the margin. Cells never crossed by a beam stay Unknown. Throws ConfigError on bad
/// parameters and InputError("scans", …) if there is no usable beam at all.
OccupancyGrid buildOccupancyMap(const std::vector<PosedScan>& scans,
                                const LogOddsMapperParams& params);

}  // namespace bioloc
