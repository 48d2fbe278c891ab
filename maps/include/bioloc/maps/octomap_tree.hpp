#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>

// Forward declaration only: OctoMap's headers stay inside maps/src.
namespace octomap {
class AbstractOccupancyOcTree;
}  // namespace octomap

namespace bioloc {

/// @brief Deletes an OctoMap tree. Defined where OctoMap's headers are visible, so code that
/// holds an OctomapTree needs none of them.
struct OctomapTreeDeleter {
  /// @brief Deletes the tree (null is fine).
  void operator()(octomap::AbstractOccupancyOcTree* tree) const;
};

/// @brief An owned OctoMap occupancy tree: an octomap::OcTree or an octomap::ColorOcTree.
using OctomapTree = std::unique_ptr<octomap::AbstractOccupancyOcTree, OctomapTreeDeleter>;

/// @brief What a tree holds, for a quick look (`bioloc info`).
struct OctomapSummary {
  std::string tree_type;               ///< "OcTree" or "ColorOcTree"
  double resolution = 0.0;             ///< metres, edge of the finest voxels
  std::size_t nodes = 0;               ///< all nodes, inner ones included
  std::size_t occupied_leaves = 0;     ///< leaves at or above the occupancy threshold
  std::size_t free_leaves = 0;         ///< leaves below it
  std::size_t coarse_leaves = 0;       ///< leaves above the finest level (pruned blocks)
  std::array<double, 3> min{0, 0, 0};  ///< metres, lower corner of the known volume
  std::array<double, 3> max{0, 0, 0};  ///< metres, upper corner of the known volume
  double occupancy_threshold = 0.5;    ///< probability at which a node counts as occupied
};

/// @brief Counts the leaves of an OcTree or ColorOcTree and finds their bounding box.
/// @throws std::invalid_argument for another tree type.
OctomapSummary summarizeOctomap(const octomap::AbstractOccupancyOcTree& tree);

}  // namespace bioloc
