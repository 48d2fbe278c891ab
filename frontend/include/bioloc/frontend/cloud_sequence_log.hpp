#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "bioloc/core/trajectory.hpp"
#include "bioloc/frontend/cloud_projection.hpp"
#include "bioloc/frontend/cloud_sequence.hpp"

namespace bioloc {

/// @brief What writeCloudSequenceLog did.
struct CloudLogReport {
  std::size_t clouds = 0;            ///< frames given
  std::size_t written = 0;           ///< frames written as ODOM + ROBOTLASER1
  std::size_t without_odometry = 0;  ///< frames skipped: stamp outside the odometry's span
  ProjectionStats totals;            ///< summed over the written frames
};

/// @brief Turns a 3D sequence into a planar CARMEN log that runLocalization reads: for each
/// cloud, its projection (projectCloud) as a ROBOTLASER1 line whose robot and laser poses are
/// the odometry pose at the cloud's stamp (odometryAt), preceded by an ODOM line of that pose.
/// Both lines carry the cloud's stamp. The scan is in the robot frame, so the laser pose
/// equals the robot pose.
/// @param progress if set, called after each frame with (frames done, frames total).
/// @throws InputError from the cloud readers, ConfigError for bad projection parameters,
/// OutputPathError or WriteError when the log cannot be written (nothing is left behind then).
CloudLogReport writeCloudSequenceLog(
    const std::vector<CloudFrame>& frames, const Trajectory& odometry,
    const CloudProjectionParams& projection, const std::filesystem::path& log,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace bioloc
