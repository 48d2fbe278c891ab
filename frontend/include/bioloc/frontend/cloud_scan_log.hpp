#pragma once

#include <filesystem>
#include <vector>

#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc {

/// @brief One scan of an OctoMap scan log: the sensor pose and the points in its frame.
struct ScanLogEntry {
  PoseRPY pose;    ///< sensor pose in the log's world frame (identity when the log has none)
  Cloud3D points;  ///< metres, sensor frame
};

/// @brief Reads an OctoMap plain-text scan log (the input of OctoMap's log2graph; its sample
/// `scan.dat` is one): lines `NODE x y z roll pitch yaw` start a scan at that sensor pose,
/// lines `x y z` are points of the current scan in the sensor frame. Points before any NODE
/// line form a scan at the identity pose (a plain point file). Empty lines and `#` comments
/// are skipped; gzip files are read transparently.
/// @throws InputError "file:line: what" for a line of another shape, a non-number or a
/// non-finite value; "file: what" when the log holds no point at all.
std::vector<ScanLogEntry> readScanLog(const std::filesystem::path& path);

}  // namespace bioloc
