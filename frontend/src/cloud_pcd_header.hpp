#pragma once

// Internal: bioloc's own PCD reader, in parts: the strict header check
// (cloud_pcd_header.cpp), the body decoders (cloud_pcd_ascii.cpp, cloud_pcd_binary.cpp) and
// the LZF decompressor of binary_compressed bodies (cloud_pcd_lzf.cpp). PCL's reader is not
// used: it crashes on some malformed files instead of reporting them, and linking its io
// library loads VTK, Qt and OpenNI at every start of bioloc.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc::detail {

/// @brief How a PCD body stores its points (the DATA line).
enum class PcdData {
  kAscii,             ///< one text line per point, the fields' values in FIELDS order
  kBinary,            ///< packed point records of point_bytes, fields in FIELDS order
  kBinaryCompressed,  ///< LZF-compressed, each field's values of all points contiguous
};

/// @brief The layout a PCD header declares, validated.
struct PcdLayout {
  std::vector<std::string> fields;    ///< FIELDS names
  std::vector<int> sizes;             ///< SIZE bytes per element: 1, 2, 4 or 8
  std::vector<char> types;            ///< TYPE: 'I', 'U' or 'F' (F only with SIZE 4 or 8)
  std::vector<int> counts;            ///< COUNT elements per field (default 1)
  std::size_t points = 0;             ///< WIDTH * HEIGHT (and POINTS, when given)
  PcdData data = PcdData::kAscii;     ///< the DATA line
  std::size_t point_bytes = 0;        ///< sum of SIZE * COUNT (points * point_bytes is bounded)
  std::array<std::size_t, 3> axes{};  ///< indices in FIELDS of x, y and z (each of COUNT 1)
  std::size_t body_offset = 0;        ///< byte offset of the body (after the DATA line)
  std::size_t header_lines = 0;       ///< lines up to and including the DATA line
};

/// @brief Reads and checks a PCD header: known keywords only, consistent FIELDS, SIZE, TYPE
/// and COUNT, WIDTH * HEIGHT = POINTS, and fields x, y and z of COUNT 1.
/// @param bytes the whole file
/// @param source the file name for errors
/// @throws InputError "source:line: what" (line 0 for problems not tied to a text line).
PcdLayout parsePcdHeader(std::string_view bytes, const std::string& source);

/// @brief Decodes a DATA ascii body: exactly `points` non-blank lines of sum(COUNT) numbers
/// ("nan" and "inf" included), of which x, y and z are kept whatever their TYPE and SIZE.
/// @throws InputError at the file's line for a wrong number of values, a non-number, or too
/// many or too few lines.
Cloud3D decodePcdAscii(const PcdLayout& layout, std::string_view body, const std::string& source);

/// @brief Decodes a DATA binary body (at least points * point_bytes bytes; x, y and z float).
/// @throws InputError (line 0) for a short body or integer coordinates.
Cloud3D decodePcdBinary(const PcdLayout& layout, std::string_view body, const std::string& source);

/// @brief Decodes a DATA binary_compressed body: uint32 compressed size, uint32 uncompressed
/// size (must be points * point_bytes), then that many bytes of LZF data.
/// @throws InputError (line 0) for inconsistent sizes, a corrupt stream or integer coordinates.
Cloud3D decodePcdCompressed(const PcdLayout& layout, std::string_view body,
                            const std::string& source);

/// @brief Decompresses liblzf data (the format of PCD's binary_compressed) that must unpack
/// to exactly `size` bytes. Every read and write is bounds-checked; at most `size` bytes are
/// allocated, and only when the input is long enough to possibly unpack to that many.
/// @throws InputError naming `source` (line 0) for a corrupt or truncated stream.
std::string decompressLzf(std::string_view compressed, std::size_t size, const std::string& source);

/// @brief A double as the nearest float; beyond float's range it is infinite (the plain cast
/// would be undefined), a non-finite point that the projection skips and counts.
inline float narrowToFloat(double value) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
    return std::signbit(value) ? -kInf : kInf;
  }
  return static_cast<float>(value);
}

}  // namespace bioloc::detail
