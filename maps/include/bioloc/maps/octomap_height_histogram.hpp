#pragma once

#include <cstddef>
#include <vector>

#include "bioloc/maps/octomap_tree.hpp"

namespace bioloc {

/// @brief Occupied volume by height: bin i spans [z0 + i * bin, z0 + (i + 1) * bin).
struct HeightHistogram {
  double z0 = 0.0;                  ///< metres, lower edge of the first bin
  double bin = 0.0;                 ///< metres, bin width (a multiple of the voxel edge)
  std::vector<std::size_t> voxels;  ///< finest-level occupied voxels per bin
};

/// @brief Counts the occupied voxels of an OcTree or ColorOcTree by height, so that a user
/// sees where the floors, tables and ceilings are before choosing a band. A pruned leaf
/// counts as the finest voxels it stands for, each in the bin of its centre.
/// @param bin_width metres; 0 picks a round width (1, 2 or 5 times a power of ten, at least
/// one voxel, rounded to whole voxels) giving at most max_bins bins.
/// @returns no bins for a tree without occupied leaves.
/// @throws std::invalid_argument for another tree type.
HeightHistogram occupiedHeightHistogram(const octomap::AbstractOccupancyOcTree& tree,
                                        double bin_width = 0.0, int max_bins = 24);

}  // namespace bioloc
