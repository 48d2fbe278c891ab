#pragma once

#include <filesystem>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc {

/// @brief Writes a planar scan as CSV, atomically: a header `beam,angle,range,x,y` and one
/// row per beam (angle in radians, range and the endpoint x, y in metres in the scan's
/// frame); a beam without a valid reading has `nan` for range, x and y. Numbers are written
/// in their shortest round-trip form.
/// @throws OutputPathError (a refused path) or WriteError naming the file.
void writeScanCsv(const std::filesystem::path& path, const LaserScan& scan);

/// @brief Writes points as CSV, atomically: a header `x,y,z`, one row per point (metres).
/// @throws OutputPathError (a refused path) or WriteError naming the file.
void writeCloudCsv(const std::filesystem::path& path, const Cloud3D& cloud);

}  // namespace bioloc
