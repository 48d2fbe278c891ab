#include "bioloc/maps/octomap_slicer.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/map_size_limit.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "octomap_columns.hpp"
#include "octomap_tree_dispatch.hpp"

namespace bioloc {
namespace {

// A leaf whose cube overlaps the band, as a square of voxel columns: x0, y0 are voxel indices
// (key minus the origin key) of its lower-left corner, size its edge in voxels.
struct BandLeaf {
  int x0 = 0;
  int y0 = 0;
  int size = 1;
  bool occupied = false;
};

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void checkParams(const OctomapSliceParams& p) {
  if (!std::isfinite(p.z_min) || !std::isfinite(p.z_max)) {
    throw ConfigError("an OctoMap slice needs a finite height band (z_min and z_max, metres)");
  }
  if (p.z_min >= p.z_max) {
    throw ConfigError("the height band is empty: z_min (" + text(p.z_min) +
                      ") must be below z_max (" + text(p.z_max) + ")");
  }
  if (!std::isfinite(p.resolution) || p.resolution < 0.0) {
    throw ConfigError("the slice resolution must be 0 (the tree's) or a positive number of metres");
  }
  if (p.z_reference == ZReference::Ground) checkGroundSurfaceParams(p.ground);
}

template <typename Tree>
std::vector<BandLeaf> bandLeaves(const Tree& tree, double z_min, double z_max) {
  const double res = tree.getResolution();
  // Voxel faces are computed as index * res; a face meant to lie exactly on a band limit
  // may differ from it by rounding, so "touching" is judged with a tolerance.
  const double tolerance = 1e-6 * res;
  const unsigned finest = tree.getTreeDepth();
  std::vector<BandLeaf> leaves;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey corner = it.getIndexKey();
    const int size = 1 << (finest - it.getDepth());
    const int z0 = static_cast<int>(corner[2]) - detail::kKeyOrigin;
    const double bottom = z0 * res;
    const double top = (z0 + size) * res;
    if (bottom < z_max - tolerance && top > z_min + tolerance) {
      leaves.push_back({static_cast<int>(corner[0]) - detail::kKeyOrigin,
                        static_cast<int>(corner[1]) - detail::kKeyOrigin, size,
                        tree.isNodeOccupied(*it)});
    }
  }
  return leaves;
}

// Cells [first, last] of a grid with `ratio` cells per voxel whose interiors overlap voxels
// [v0, v0 + size) (indices relative to the grid's first voxel).
struct CellSpan {
  int first = 0;
  int last = -1;
};
CellSpan cellSpan(int v0, int size, double ratio) {
  constexpr double kEps = 1e-9;  // cells per voxel can be inexact (e.g. 0.05 / 0.1)
  return {static_cast<int>(std::floor(v0 * ratio + kEps)),
          static_cast<int>(std::ceil((v0 + size) * ratio - kEps)) - 1};
}

template <typename Tree>
OccupancyGrid slice(const Tree& tree, const OctomapSliceParams& params) {
  const std::vector<BandLeaf> leaves = bandLeaves(tree, params.z_min, params.z_max);
  if (leaves.empty()) return {};
  int x_lo = INT_MAX, y_lo = INT_MAX, x_hi = INT_MIN, y_hi = INT_MIN;
  for (const BandLeaf& l : leaves) {
    x_lo = std::min(x_lo, l.x0);
    y_lo = std::min(y_lo, l.y0);
    x_hi = std::max(x_hi, l.x0 + l.size);
    y_hi = std::max(y_hi, l.y0 + l.size);
  }
  const double res = tree.getResolution();
  const double cell = params.resolution > 0.0 ? params.resolution : res;
  const double ratio = params.resolution > 0.0 ? res / cell : 1.0;  // cells per voxel
  // A fine slice resolution over a wide tree is refused before cellSpan converts to int.
  checkMapSize((x_hi - x_lo) * ratio + 1.0, (y_hi - y_lo) * ratio + 1.0, "OctoMap slice");
  GridGeometry g;
  g.origin_x = x_lo * res;
  g.origin_y = y_lo * res;
  g.resolution = cell;
  g.width = cellSpan(0, x_hi - x_lo, ratio).last + 1;
  g.height = cellSpan(0, y_hi - y_lo, ratio).last + 1;
  OccupancyGrid grid(g, Occupancy::Unknown);
  // Free first, occupied second: any occupied leaf over a cell wins.
  for (const bool occupied_pass : {false, true}) {
    for (const BandLeaf& l : leaves) {
      if (l.occupied != occupied_pass) continue;
      const CellSpan xs = cellSpan(l.x0 - x_lo, l.size, ratio);
      const CellSpan ys = cellSpan(l.y0 - y_lo, l.size, ratio);
      for (int iy = std::max(ys.first, 0); iy <= std::min(ys.last, g.height - 1); ++iy) {
        for (int ix = std::max(xs.first, 0); ix <= std::min(xs.last, g.width - 1); ++ix) {
          grid.set(ix, iy, occupied_pass ? Occupancy::Occupied : Occupancy::Free);
        }
      }
    }
  }
  return grid;
}

// Ground reference: the state of each voxel column under its own band.
Grid2D<Occupancy> groundColumnStates(const detail::OctomapColumns& columns,
                                     const GroundSurface& ground, const OctomapSliceParams& p) {
  const double res = columns.resolution;
  const double tolerance = 1e-6 * res;  // as bandLeaves: a leaf touching a limit is outside
  Grid2D<Occupancy> states(ground.height.geometry, Occupancy::Unknown);
  for (int iy = 0; iy < columns.height; ++iy) {
    for (int ix = 0; ix < columns.width; ++ix) {
      const float g = ground.height.at(ix, iy);
      if (std::isnan(g)) continue;  // no ground estimate: unknown
      if (ground.steep.at(ix, iy) != 0) {
        states.at(ix, iy) = Occupancy::Occupied;
        continue;
      }
      const double z_min = g + p.z_min, z_max = g + p.z_max;
      Occupancy s = Occupancy::Unknown;
      for (const detail::ColumnSpan& span : columns.column(ix, iy)) {
        if (span.z0 * res < z_max - tolerance && span.z1 * res > z_min + tolerance) {
          if (span.occupied) {
            s = Occupancy::Occupied;
            break;
          }
          s = Occupancy::Free;
        }
      }
      states.at(ix, iy) = s;
    }
  }
  return states;
}

OccupancyGrid groundSlice(const octomap::AbstractOccupancyOcTree& tree,
                          const OctomapSliceParams& params) {
  const detail::OctomapColumns columns = detail::octomapColumns(tree);
  if (columns.width == 0) return {};
  const GroundSurface ground = detail::groundOfColumns(columns, params.ground);
  const Grid2D<Occupancy> states = groundColumnStates(columns, ground, params);
  int x_lo = INT_MAX, y_lo = INT_MAX, x_hi = INT_MIN, y_hi = INT_MIN;
  for (int iy = 0; iy < columns.height; ++iy) {
    for (int ix = 0; ix < columns.width; ++ix) {
      if (states.at(ix, iy) == Occupancy::Unknown) continue;
      x_lo = std::min(x_lo, ix);
      y_lo = std::min(y_lo, iy);
      x_hi = std::max(x_hi, ix + 1);
      y_hi = std::max(y_hi, iy + 1);
    }
  }
  if (x_lo == INT_MAX) return {};
  const double res = columns.resolution;
  const double cell = params.resolution > 0.0 ? params.resolution : res;
  const double ratio = params.resolution > 0.0 ? res / cell : 1.0;  // cells per voxel
  checkMapSize((x_hi - x_lo) * ratio + 1.0, (y_hi - y_lo) * ratio + 1.0, "OctoMap slice");
  GridGeometry g;
  g.origin_x = (columns.x0 + x_lo) * res;
  g.origin_y = (columns.y0 + y_lo) * res;
  g.resolution = cell;
  g.width = cellSpan(0, x_hi - x_lo, ratio).last + 1;
  g.height = cellSpan(0, y_hi - y_lo, ratio).last + 1;
  OccupancyGrid grid(g, Occupancy::Unknown);
  for (int iy = y_lo; iy < y_hi; ++iy) {
    for (int ix = x_lo; ix < x_hi; ++ix) {
      const Occupancy s = states.at(ix, iy);
      if (s == Occupancy::Unknown) continue;
      const CellSpan xs = cellSpan(ix - x_lo, 1, ratio);
      const CellSpan ys = cellSpan(iy - y_lo, 1, ratio);
      for (int cy = std::max(ys.first, 0); cy <= std::min(ys.last, g.height - 1); ++cy) {
        for (int cx = std::max(xs.first, 0); cx <= std::min(xs.last, g.width - 1); ++cx) {
          // Occupied wins over Free, Free over Unknown.
          if (s == Occupancy::Occupied || grid.at(cx, cy) == Occupancy::Unknown)
            grid.set(cx, cy, s);
        }
      }
    }
  }
  return grid;
}

}  // namespace

OccupancyGrid sliceOctomap(const octomap::AbstractOccupancyOcTree& tree,
                           const OctomapSliceParams& params) {
  checkParams(params);
  if (params.z_reference == ZReference::Ground) return groundSlice(tree, params);
  return detail::visitOccupancyTree(tree, [&](const auto& t) { return slice(t, params); });
}

OccupancyGrid loadOctomapSlice(const std::filesystem::path& path,
                               const OctomapSliceParams& params) {
  checkParams(params);
  const OctomapTree tree = readOctomap(path);
  OccupancyGrid grid;
  try {
    grid = sliceOctomap(*tree, params);
  } catch (const InputError& e) {
    throw InputError(path.string(), e.what());  // e.g. a slice too large: name the file
  }
  if (grid.geometry().size() == 0) {
    const bool ground = params.z_reference == ZReference::Ground;
    throw InputError(path.string(), "no known voxel lies in the height band [" +
                                        text(params.z_min) + ", " + text(params.z_max) + "] m" +
                                        (ground ? " above the estimated ground" : ""));
  }
  return grid;
}

}  // namespace bioloc
