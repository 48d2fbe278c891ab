#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/viewcells/landmark.hpp"

namespace bioloc {

/// @brief One view cell as stored beside a map: its id, the robot pose it was registered at
/// (map frame) and its landmark (corners in the robot frame).
struct StoredViewCell {
  std::size_t id = 0;
  Pose2D pose;
  Landmark landmark;
};

/// @brief The format's limit on corners per view cell (an extractor keeps a few dozen).
inline constexpr std::size_t kMaxStoredCorners = 65536;

/// @brief Reads a landmarks file (docs/LANDMARKS.md), plain or gzip.
///
/// Format, version 1 (one record per line, fields separated by blanks):
/// ```
/// bioloc-landmarks 1
/// # comment lines (and blank lines) anywhere after the header
/// cells <N>
/// cell <id> <x> <y> <theta> <n>     then n lines
/// c <x> <y>
/// ```
/// Thetas are normalized to (-pi, pi].
/// @throws InputError "file:line: what" for a missing or unknown header or version, a
/// missing or repeated `cells` line, an unknown record, a wrong field count, a field that is
/// not a number (or not finite, or out of range: corners are floats), a negative or
/// duplicate id, more than kMaxStoredCorners corners, a corner line outside a cell, a cell
/// cut short by the next record or the end of the file, or a cell count that differs from N.
std::vector<StoredViewCell> readLandmarksFile(const std::filesystem::path& path);

/// @brief Writes a landmarks file atomically (temp file + rename; ".gz" is compressed).
///
/// Numbers are printed in their shortest exact form, so readLandmarksFile gives back the
/// same bits (thetas normalized to (-pi, pi]). Each line of `comment` becomes a `# ` line
/// after the header.
/// @throws std::invalid_argument for what the reader would reject (non-finite numbers,
/// duplicate ids, too many corners), std::runtime_error on I/O failure.
void writeLandmarksFile(const std::filesystem::path& path, const std::vector<StoredViewCell>& cells,
                        const std::string& comment);

}  // namespace bioloc
