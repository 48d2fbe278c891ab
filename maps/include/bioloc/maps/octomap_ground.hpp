#pragma once

#include <filesystem>

#include "bioloc/maps/ground_surface.hpp"
#include "bioloc/maps/octomap_tree.hpp"

namespace bioloc {

/// @brief Estimates the ground under an OcTree or ColorOcTree, one value per voxel column.
///
/// The raw height of a column is the top of its lowest run of occupied voxels that has a
/// known free voxel directly above it: the floor, even under a bridge or a table, and never
/// the underside of an overhang. estimateGroundSurface then drops the tops of objects, fills
/// holes and smooths, with a tolerance of at least one voxel edge (the quantization of the
/// tree). The grid's cells are the tree's voxel columns over the xy bounding box of its
/// leaves: origin on the voxel grid, resolution the tree's.
/// @returns an empty surface (no cells) for a tree without leaves.
/// @throws ConfigError for bad parameters; InputError for a box beyond the map size limit;
/// std::invalid_argument for another tree type.
GroundSurface estimateOctomapGround(const octomap::AbstractOccupancyOcTree& tree,
                                    const GroundSurfaceParams& params = {});

/// @brief Heights of a ground surface, for a user choosing a band (`bioloc info`).
struct GroundRange {
  std::size_t cells = 0;  ///< cells with a ground estimate
  double min = 0.0, p05 = 0.0, median = 0.0, p95 = 0.0, max = 0.0;  ///< metres
};

/// @brief The distribution of the ground heights (NaN cells left out); all zero without any.
GroundRange groundRange(const GroundSurface& surface);

}  // namespace bioloc
