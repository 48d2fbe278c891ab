#pragma once

#include <filesystem>

#include "bioloc/frontend/cloud_types.hpp"

namespace bioloc {

/// @brief Reads a KITTI Velodyne scan: little-endian float32 records (x, y, z, intensity);
/// the intensity is dropped.
/// @throws InputError naming the file when it is missing, unreadable, or its size is not a
/// multiple of 16 bytes (a truncated or foreign file).
Cloud3D readKittiBin(const std::filesystem::path& path);

/// @brief Writes a cloud as a KITTI `.bin` file (intensity 0).
/// @throws OutputPathError (a refused path) or WriteError naming the file.
void writeKittiBin(const std::filesystem::path& path, const Cloud3D& cloud);

/// @brief Reads the x, y, z fields of a PCD file (ascii, binary or binary_compressed; any point
/// type that has x, y and z). The VIEWPOINT is not applied.
///
/// bioloc decodes all three encodings itself (PCL's reader crashed on some malformed files,
/// and linking it loads VTK): the header is checked first (known keywords, consistent
/// FIELDS/SIZE/TYPE/COUNT, WIDTH * HEIGHT = POINTS, x, y and z fields), then the body
/// against it (ascii: rows of numbers; binary: the promised bytes; binary_compressed: an LZF
/// stream that unpacks to exactly the promised bytes, checked on every read and write).
/// @throws InputError naming the file, and the line where there is one, when the file is
/// malformed.
Cloud3D readPcd(const std::filesystem::path& path);

/// @brief Writes a cloud as a binary PCD file of PointXYZ.
/// @throws std::invalid_argument for an empty cloud (PCL reads none back); OutputPathError or WriteError
/// naming the file when it cannot be written.
void writePcd(const std::filesystem::path& path, const Cloud3D& cloud);

/// @brief Reads one cloud, by extension (case-insensitive): `.pcd` (readPcd), `.bin`
/// (readKittiBin), or an OctoMap scan log `.dat` or `.txt`, optionally `.gz` (readScanLog; it
/// must hold one scan, whose points are returned in its sensor frame).
/// @throws InputError naming the file.
Cloud3D readCloud(const std::filesystem::path& path);

}  // namespace bioloc
