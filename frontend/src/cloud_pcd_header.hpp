#pragma once

// Internal: a strict check of a PCD file before PCL reads it. PCL's reader crashes on some
// malformed files (e.g. a text file that is not a PCD at all) instead of reporting them.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace bioloc::detail {

/// @brief The layout a PCD header declares, validated.
struct PcdLayout {
  std::vector<std::string> fields;  ///< FIELDS names
  std::vector<int> sizes;           ///< SIZE bytes per element: 1, 2, 4 or 8
  std::vector<char> types;          ///< TYPE: 'I', 'U' or 'F'
  std::vector<int> counts;          ///< COUNT elements per field (default 1)
  std::size_t points = 0;           ///< WIDTH * HEIGHT (and POINTS, when given)
  std::string data;                 ///< DATA: "ascii", "binary" or "binary_compressed"
  std::size_t point_bytes = 0;      ///< sum of SIZE * COUNT
  /// DATA binary only: x, y, z of every point (3 floats each), decoded here rather than by
  /// PCL, whose binary reader crashes on some files that are valid up to here.
  std::vector<float> binary_xyz;
};

/// @brief Reads a PCD file's header and checks that its body holds what the header promises:
/// for ascii, `points` lines of `sum(COUNT)` numbers each; for binary, at least
/// points * point_bytes bytes; for binary_compressed, a size header consistent with both.
/// Requires fields x, y and z (for DATA binary: as float fields, which it decodes).
/// @throws InputError "file:line: what" (line 0 for problems not tied to a text line).
PcdLayout checkPcdFile(const std::filesystem::path& path);

}  // namespace bioloc::detail
