#pragma once

// Test terrains: OcTrees of known ground, with known objects on it, and the obstacle map a
// ground-relative slice of them must give. The tree holds, per voxel column, the ground as
// two occupied voxels under the surface, known free space above it, and boxes of occupied
// voxels (walls, posts, a bridge deck) that replace the free ones.

#include <octomap/OcTree.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc::test {

/// A box of occupied voxels over [x0, x1) x [y0, y1); its heights are above the ground of
/// each column when on_ground, else in the tree's frame.
struct TerrainBox {
  double x0, x1, y0, y1;
  double bottom, top;
  bool on_ground = true;
};

struct Terrain {
  double resolution = 0.1;
  double size_x = 12.0, size_y = 12.0;           ///< metres, from the origin
  double free_above = 2.5;                       ///< metres of known free space above the ground
  std::function<double(double, double)> ground;  ///< height of the surface at (x, y)
  /// Slope of the surface at (x, y), degrees; NaN where it is a step (not differentiable).
  std::function<double(double, double)> slope_deg;
  std::vector<TerrainBox> boxes;

  [[nodiscard]] int columnsX() const { return static_cast<int>(std::lround(size_x / resolution)); }
  [[nodiscard]] int columnsY() const { return static_cast<int>(std::lround(size_y / resolution)); }
  /// The voxel index just above the ground surface of column (ix, iy).
  [[nodiscard]] int groundTop(int ix, int iy) const {
    return static_cast<int>(
        std::lround(ground((ix + 0.5) * resolution, (iy + 0.5) * resolution) / resolution));
  }
  /// Voxel indices [first, last) of a box over a column whose ground top is `top`.
  [[nodiscard]] bool boxVoxels(const TerrainBox& b, int ix, int iy, int top, int* first,
                               int* last) const {
    const double x = (ix + 0.5) * resolution, y = (iy + 0.5) * resolution;
    if (x < b.x0 || x >= b.x1 || y < b.y0 || y >= b.y1) return false;
    const double base = b.on_ground ? top * resolution : 0.0;
    *first = static_cast<int>(std::lround((base + b.bottom) / resolution));
    *last = static_cast<int>(std::lround((base + b.top) / resolution));
    return *last > *first;
  }
};

/// The terrain as an OcTree.
inline octomap::OcTree terrainTree(const Terrain& t) {
  octomap::OcTree tree(t.resolution);
  const float occupied = tree.getClampingThresMaxLog();
  const float free = tree.getClampingThresMinLog();
  const int free_voxels = static_cast<int>(std::lround(t.free_above / t.resolution));
  std::vector<char> column;
  for (int iy = 0; iy < t.columnsY(); ++iy) {
    for (int ix = 0; ix < t.columnsX(); ++ix) {
      const int top = t.groundTop(ix, iy);
      const int lo = top - 2, hi = top + free_voxels;
      column.assign(static_cast<std::size_t>(hi - lo), 0);  // 1 occupied, 0 free
      column[0] = column[1] = 1;
      int extra_hi = hi;
      for (const TerrainBox& b : t.boxes) {
        int first = 0, last = 0;
        if (!t.boxVoxels(b, ix, iy, top, &first, &last)) continue;
        extra_hi = std::max(extra_hi, last);
      }
      column.resize(static_cast<std::size_t>(extra_hi - lo), 0);
      for (int k = hi; k < extra_hi; ++k) column[static_cast<std::size_t>(k - lo)] = 2;  // unknown
      for (const TerrainBox& b : t.boxes) {
        int first = 0, last = 0;
        if (!t.boxVoxels(b, ix, iy, top, &first, &last)) continue;
        for (int k = std::max(first, lo); k < last; ++k)
          column[static_cast<std::size_t>(k - lo)] = 1;
      }
      for (int k = lo; k < extra_hi; ++k) {
        const char v = column[static_cast<std::size_t>(k - lo)];
        if (v == 2) continue;
        const octomap::OcTreeKey key = tree.coordToKey(
            (ix + 0.5) * t.resolution, (iy + 0.5) * t.resolution, (k + 0.5) * t.resolution);
        tree.setNodeValue(key, v == 1 ? occupied : free);
      }
    }
  }
  tree.prune();
  return tree;
}

/// The obstacle map of the terrain for the band [z_min, z_max] above the ground, at the
/// tree's resolution over [0, size_x) x [0, size_y): a column is Occupied where the ground
/// slopes more than max_slope_deg, where it stands higher than an 8-neighbour by more than
/// one voxel plus what that slope allows (the top of a step), or where an object's voxel
/// overlaps the band above the true ground; Free otherwise.
inline OccupancyGrid terrainObstacles(const Terrain& t, double z_min, double z_max,
                                      double max_slope_deg) {
  GridGeometry g;
  g.resolution = t.resolution;
  g.width = t.columnsX();
  g.height = t.columnsY();
  OccupancyGrid map(g, Occupancy::Free);
  const double k = std::tan(max_slope_deg * std::numbers::pi / 180.0);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const int top = t.groundTop(ix, iy);
      bool obstacle = false;
      const double slope = t.slope_deg((ix + 0.5) * t.resolution, (iy + 0.5) * t.resolution);
      if (!std::isnan(slope) && slope > max_slope_deg) obstacle = true;
      for (int dy = -1; dy <= 1 && !obstacle; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = ix + dx, ny = iy + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= g.width || ny >= g.height) {
            continue;
          }
          const double d = std::hypot(dx, dy);
          if ((top - t.groundTop(nx, ny)) * t.resolution > t.resolution * (1.0 + k * d) + 1e-9) {
            obstacle = true;
          }
        }
      }
      const double base = top * t.resolution;
      for (const TerrainBox& b : t.boxes) {
        int first = 0, last = 0;
        if (!t.boxVoxels(b, ix, iy, top, &first, &last)) continue;
        if (first * t.resolution < base + z_max && last * t.resolution > base + z_min) {
          obstacle = true;
        }
      }
      if (obstacle) map.set(ix, iy, Occupancy::Occupied);
    }
  }
  return map;
}

/// The share of the known map's cells that a slice gives the same state (by cell centre).
inline double matchingShare(const OccupancyGrid& known, const OccupancyGrid& slice) {
  const GridGeometry& g = known.geometry();
  std::size_t same = 0;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      same += slice.atWorld(g.cellCenterX(ix), g.cellCenterY(iy)) == known.at(ix, iy) ? 1 : 0;
    }
  }
  return static_cast<double>(same) / static_cast<double>(g.size());
}

}  // namespace bioloc::test
