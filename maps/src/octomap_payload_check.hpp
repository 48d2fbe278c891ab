#pragma once

// Internal: walks the node stream of an OctoMap file without building anything, so that a
// damaged file is rejected before OctoMap's readers (which do not check) see it.

#include <cstddef>
#include <string>
#include <string_view>

namespace bioloc::detail {

/// @brief Encodings of the node stream after an OctoMap header's `data` line.
enum class OctomapPayload {
  Binary,      ///< .bt: 2 bits per child (free leaf, occupied leaf, inner node, none)
  FullOcTree,  ///< .ot OcTree: per node a float log-odds and a byte of child flags
  FullColor,   ///< .ot ColorOcTree: float log-odds, 3 colour bytes, a byte of child flags
};

/// @brief Checks that `payload` encodes a tree of exactly `expected_nodes` nodes (an empty
/// payload for 0), no deeper than OctoMap's 16 levels, ending exactly at the end of the
/// payload, with finite log-odds (.ot).
/// @param source file name for error messages; data_offset the payload's offset in the file.
/// @throws InputError "source: what", naming the byte offset of the problem.
void checkOctomapPayload(std::string_view payload, OctomapPayload encoding,
                         std::size_t expected_nodes, const std::string& source,
                         std::size_t data_offset);

}  // namespace bioloc::detail
