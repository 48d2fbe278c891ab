#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/trajectory.hpp"

namespace bioloc {

/// @brief One cloud of a sequence: its file and when it was taken.
struct CloudFrame {
  double stamp = 0.0;  ///< seconds
  std::filesystem::path file;
};

/// @brief The clouds of a sequence folder, in time order.
///
/// Layouts: `DIR/*.pcd`, `DIR/*.bin`, or the KITTI odometry layout `DIR/velodyne/*.bin`.
/// Stamps come from `DIR/times.txt` when it exists (KITTI: one stamp in seconds per line, for
/// the files in file-name order; '#' comments and blank lines allowed), else from each
/// file's name, which must then be a number of seconds (e.g. `1317384506.123456.pcd`).
/// Stamps must not decrease (times.txt) or repeat (file names).
/// @throws InputError naming the folder, times.txt (with the line) or a badly named file:
/// no clouds, .pcd and .bin mixed, a count mismatch, a bad or decreasing stamp.
std::vector<CloudFrame> listCloudSequence(const std::filesystem::path& dir);

/// @brief Reads an odometry stream: a CARMEN log's ODOM lines (files ending in .log, .clf,
/// .log.gz or .clf.gz) or a TUM trajectory (anything else; see readTum).
/// @throws InputError naming the file: a bad line, no odometry, or stamps that decrease.
Trajectory readOdometry(const std::filesystem::path& path);

/// @brief The odometry pose at `stamp`, linearly interpolated between the two readings
/// around it (heading along the shorter arc); nullopt before the first or after the last
/// reading. `odometry` must be sorted by stamp.
std::optional<Pose2D> odometryAt(const Trajectory& odometry, double stamp);

}  // namespace bioloc
