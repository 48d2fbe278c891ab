#pragma once

#include <filesystem>

#include "bioloc/core/trajectory.hpp"

namespace bioloc {

/// @brief Reads a TUM trajectory: lines `stamp x y z qx qy qz qw`, '#' comments allowed.
///
/// Keeps the planar part: x, y and the yaw of the quaternion; z is ignored. Throws
/// InputError "file:line: what" for a wrong field count, a non-number, a non-finite value,
/// a quaternion whose norm is not 1 within 1e-3, a non-planar pose (body z axis tilted by
/// more than 1° from the world z axis) or a stamp lower than the previous one. A ".gz"
/// file is read transparently.
Trajectory readTum(const std::filesystem::path& path);

/// @brief Writes a TUM trajectory atomically (temp file + rename): stamp, x and y with 6
/// decimals, z = 0, and the quaternion (0, 0, sin(yaw/2), cos(yaw/2)) with 9 decimals.
///
/// Throws std::invalid_argument for non-finite values or decreasing stamps (what readTum
/// would reject) and std::runtime_error on I/O failure.
void writeTum(const std::filesystem::path& path, const Trajectory& trajectory);

}  // namespace bioloc
