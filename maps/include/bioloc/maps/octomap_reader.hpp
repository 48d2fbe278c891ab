#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "bioloc/maps/octomap_tree.hpp"

namespace bioloc {

/// @brief The header of an OctoMap file.
struct OctomapFileHeader {
  bool binary = false;      ///< `.bt` (occupancy bits only) rather than `.ot` (full node data)
  std::string tree_type;    ///< the `id` line: "OcTree" or "ColorOcTree"
  std::size_t nodes = 0;    ///< the `size` line: nodes in the tree, inner ones included
  double resolution = 0.0;  ///< the `res` line: metres, edge of the finest voxels
};

/// @brief Parses an OctoMap file held in memory: a binary `.bt` file (first line
/// `# Octomap OcTree binary file`) or a full `.ot` file (`# Octomap OcTree file`); which one
/// is told by the first line, not by the file name.
///
/// The header is `#` comment lines and the keys `id`, `size` and `res`, ended by a `data`
/// line; the binary tree data follows. OctoMap's own readers print to std::cerr and may run
/// past the end of a damaged file, so the whole node stream is checked here first: it must
/// describe exactly `size` nodes, no deeper than OctoMap's 16 levels, end exactly at the end
/// of the file, and (`.ot`) hold finite log-odds. Only then is it handed to OctoMap.
/// Accepted tree types: OcTree and ColorOcTree (`.bt` files of either decode to occupancy;
/// colours are only in `.ot` files). A binary file without an `id` line is an OcTree.
/// @param source the file name used in error messages.
/// @param header if not null, receives the parsed header.
/// @throws InputError "source:line: what" for header lines, "source: what" for the data.
OctomapTree parseOctomap(std::string_view bytes, const std::string& source,
                         OctomapFileHeader* header = nullptr);

/// @brief Reads an OctoMap `.bt` or `.ot` file; see parseOctomap.
/// @throws InputError naming the file (also when it is missing or unreadable).
OctomapTree readOctomap(const std::filesystem::path& path, OctomapFileHeader* header = nullptr);

}  // namespace bioloc
