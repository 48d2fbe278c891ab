#pragma once

/// @file
/// @brief bioloc's streaming API in one include: build a localizer on a map, initialize
/// it, and feed it (odometry motion, scan) pairs as they arrive.
///
///   bioloc::OccupancyGrid map = ...;   // bioloc/maps/map_loader.hpp loads ROS maps, OctoMaps
///   auto localizer = bioloc::makeLocalizer(bioloc::LocalizationMethod::PoseCell,
///                                          bioloc::localizationPreset("default"), map);
///   localizer->initializeGlobal();     // or initializeGaussian(pose, sigma_xy, sigma_theta)
///   for (each scan) {
///     bioloc::PoseEstimate e = localizer->update(motion_since_last_update, scan);
///   }
///
/// Only core types appear here (Eigen and TBB underneath); file formats live in
/// bioloc::maps and bioloc::frontend. docs/LIBRARY.md walks through a whole program.

#include "bioloc/core/error.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/localization_driver.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/localizer_config.hpp"
#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/update_gate.hpp"
