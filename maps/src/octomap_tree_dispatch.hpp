#pragma once

// Internal: calls a generic function with the concrete type of an occupancy tree, so that
// OctoMap's templated iterators and ray casting can be used on either supported type.

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <stdexcept>
#include <string>

namespace bioloc::detail {

/// @brief f(tree) with tree as const octomap::OcTree& or const octomap::ColorOcTree&.
/// @throws std::invalid_argument for any other tree type.
template <typename F>
decltype(auto) visitOccupancyTree(const octomap::AbstractOccupancyOcTree& tree, F&& f) {
  if (const auto* plain = dynamic_cast<const octomap::OcTree*>(&tree)) return f(*plain);
  if (const auto* color = dynamic_cast<const octomap::ColorOcTree*>(&tree)) return f(*color);
  throw std::invalid_argument("unsupported OctoMap tree type '" + tree.getTreeType() +
                              "' (expected OcTree or ColorOcTree)");
}

/// @brief OctoMap's key of the coordinate origin: voxel index i has key i + kKeyOrigin.
inline constexpr int kKeyOrigin = 32768;

}  // namespace bioloc::detail
