#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bioloc {

/// @brief A greyscale raster as a PGM file holds it: top row first, samples in 0..maxval.
struct PgmImage {
  int width = 0;                       ///< columns
  int height = 0;                      ///< rows
  int maxval = 255;                    ///< largest sample value, 1..65535
  std::vector<std::uint16_t> samples;  ///< row-major, row 0 is the TOP of the image

  /// @brief Sample at column x of row y (row 0 at the top); must lie inside.
  [[nodiscard]] std::uint16_t at(int x, int y) const {
    return samples[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(x)];
  }
  /// @brief Sample at (x, y) rescaled to 0..255 with rounding (identity when maxval is 255).
  [[nodiscard]] std::uint8_t at8(int x, int y) const;
};

/// @brief Parses a binary (P5, 8- or 16-bit big-endian) or ASCII (P2) PGM image held in memory.
///
/// Follows the netpbm rules: whitespace-separated header fields, '#' comments up to the end of
/// the line anywhere in the header, and for P5 exactly one whitespace character between maxval
/// and the raster. Rejects a bad magic number, non-positive sizes, maxval outside 1..65535,
/// non-numbers, samples above maxval, and raster data shorter than the header promises, or
/// longer (trailing bytes in P5, trailing non-whitespace in P2).
/// @param source the file name used in error messages.
/// @throws InputError "source:line: what" (line 0 for errors not tied to a text line).
PgmImage parsePgm(std::string_view bytes, const std::string& source);

/// @brief Reads a PGM file; see parsePgm. The header is read and checked first, against
/// the file's length and kMaxMapCells, so a file whose header promises a huge raster is
/// refused before its bytes are read or anything of its size is allocated.
/// @throws InputError naming the file; ResourceLimitError naming it when the machine runs
///         out of memory for an image within the limit.
PgmImage readPgm(const std::filesystem::path& path);

/// @brief Writes a binary PGM (P5; two bytes per sample, big-endian, when maxval > 255).
/// @throws InputError naming the file when it cannot be written or the image is inconsistent.
void writePgm(const PgmImage& image, const std::filesystem::path& path);

}  // namespace bioloc
