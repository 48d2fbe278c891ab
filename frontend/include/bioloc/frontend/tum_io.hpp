#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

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

/// @brief Puts a trajectory in stamp order for writeTum: a stable sort, so poses with
/// equal stamps keep their order and a sorted trajectory is left as it is. Returns how many
/// poses were out of order (stamp lower than an earlier pose's), 0 when none moved.
///
/// For runs on a log whose clock goes backwards: each pose keeps its own stamp, none is
/// dropped, and the file stays valid TUM (readTum, evo and the TUM tools match poses by
/// stamp, so the order in the file carries no information). The caller should warn with
/// the count (sortByStampWarning does both). Throws std::invalid_argument for a non-finite
/// stamp.
std::size_t sortByStamp(Trajectory& trajectory);

/// @brief sortByStamp for a run's trajectory about to be written, warning on stderr when
/// poses moved: "bioloc: warning: [RUN: ]the log's clock goes backwards; N poses written
/// in stamp order instead of log order". `run` names the run among several (a comparison
/// study's "posecell run 2"); empty for a single run. Returns sortByStamp's count.
std::size_t sortByStampWarning(Trajectory& trajectory, std::string_view run = {});

/// @brief Writes a TUM trajectory atomically (temp file + rename): stamp, x and y with 6
/// decimals, z = 0, and the quaternion (0, 0, sin(yaw/2), cos(yaw/2)) with 9 decimals.
///
/// Throws std::invalid_argument for non-finite values or decreasing stamps (what readTum
/// would reject) and OutputPathError or WriteError on I/O failure.
void writeTum(const std::filesystem::path& path, const Trajectory& trajectory);

}  // namespace bioloc
