#pragma once

#include <filesystem>
#include <limits>

#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/maps/ground_surface.hpp"
#include "bioloc/maps/octomap_tree.hpp"
#include "bioloc/maps/z_reference.hpp"

namespace bioloc {

/// @brief Which part of an OctoMap becomes a 2D map, and at what cell size.
struct OctomapSliceParams {
  double z_min = std::numeric_limits<double>::quiet_NaN();  ///< metres, tree frame; required
  double z_max = std::numeric_limits<double>::quiet_NaN();  ///< metres, tree frame; required
  double resolution = 0.0;  ///< metres per cell; 0 means the tree's own resolution
  /// Absolute: z_min, z_max are heights in the tree's frame. Ground: heights above the
  /// ground estimated under each voxel column (estimateOctomapGround).
  ZReference z_reference = ZReference::Absolute;
  GroundSurfaceParams ground = {};  ///< the ground estimate, with ZReference::Ground only
};

/// @brief Flattens the height band [z_min, z_max] of an OcTree or ColorOcTree into a 2D map.
///
/// A leaf is in the band when its cube overlaps the band with positive thickness (a leaf
/// that only touches z_min or z_max is not). A 2D cell is Occupied if an occupied leaf in
/// the band overlaps it (with positive area), Free if only free leaves do, and Unknown
/// otherwise. Leaves of any size count, so pruned blocks above the finest level cover all
/// the cells under them. The map spans the xy bounding box of the leaves in the band; its
/// origin is the lower-left corner of that box, which lies on the tree's voxel grid. At the
/// tree's resolution each cell is exactly one voxel column.
///
/// With ZReference::Ground the band of each voxel column is [g + z_min, g + z_max], g the
/// column's ground height (estimateOctomapGround). A column whose ground steps or slopes
/// more than ground.max_slope_deg is Occupied; a column without a ground estimate is
/// Unknown. The map then spans the bounding box of the columns that are not Unknown, and at
/// another resolution a cell is Occupied if a column overlapping it is, else Free if one is.
/// @returns an empty map (no cells) when no leaf lies in the band.
/// @throws ConfigError for a band that is missing, not finite or empty (z_min >= z_max), or
/// a negative or non-finite resolution; std::invalid_argument for another tree type.
OccupancyGrid sliceOctomap(const octomap::AbstractOccupancyOcTree& tree,
                           const OctomapSliceParams& params);

/// @brief Reads an OctoMap file (readOctomap) and slices it (sliceOctomap).
/// @throws InputError naming the file for a bad file or a band holding no leaf;
/// ConfigError for bad parameters.
OccupancyGrid loadOctomapSlice(const std::filesystem::path& path, const OctomapSliceParams& params);

}  // namespace bioloc
