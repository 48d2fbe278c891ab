#pragma once

// Internal: an OctoMap as voxel columns. For each column of finest voxels in the xy bounding
// box of the tree's leaves, the z-intervals of the leaves over it, bottom up. The ground
// estimate and the ground-relative slice both read the tree this way.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace octomap {
class AbstractOccupancyOcTree;
}  // namespace octomap

namespace bioloc::detail {

/// @brief One leaf over a column: voxel indices [z0, z1) and whether it is occupied.
struct ColumnSpan {
  std::int32_t z0 = 0;
  std::int32_t z1 = 0;
  bool occupied = false;
};

/// @brief The leaves of a tree, column by column, at the tree's resolution.
struct OctomapColumns {
  double resolution = 0.0;  ///< metres, the tree's voxel edge
  int x0 = 0, y0 = 0;       ///< voxel indices of the first column (lower-left corner)
  int width = 0, height = 0;
  std::vector<std::size_t> offsets;  ///< width * height + 1 entries into spans
  std::vector<ColumnSpan> spans;     ///< per column, sorted by z0; leaves never overlap

  /// @brief The spans of column (ix, iy), bottom up.
  [[nodiscard]] std::span<const ColumnSpan> column(int ix, int iy) const {
    const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(width) +
                          static_cast<std::size_t>(ix);
    return {spans.data() + offsets[c], offsets[c + 1] - offsets[c]};
  }
};

/// @brief Builds the columns of an OcTree or ColorOcTree (empty for a tree without leaves).
/// @throws InputError("OctoMap columns", ...) when the box exceeds the map size limit;
/// std::invalid_argument for another tree type.
OctomapColumns octomapColumns(const octomap::AbstractOccupancyOcTree& tree);

/// @brief The top (voxel index) of the lowest run of occupied spans that has a free span
/// directly above it: the floor a robot could stand on, seen from above. -1 with found false
/// when there is none.
struct LowestSurface {
  bool found = false;
  std::int32_t top = 0;
};
LowestSurface lowestSurface(std::span<const ColumnSpan> column);

/// @brief The bottom (voxel index) of the lowest free span: the ground lies no higher.
LowestSurface lowestFree(std::span<const ColumnSpan> column);

}  // namespace bioloc::detail

namespace bioloc {
struct GroundSurface;
struct GroundSurfaceParams;
}  // namespace bioloc

namespace bioloc::detail {
/// @brief estimateOctomapGround on columns already built (octomap_ground.cpp).
GroundSurface groundOfColumns(const OctomapColumns& columns, GroundSurfaceParams params);
}  // namespace bioloc::detail
