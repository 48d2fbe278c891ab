#include "bioloc/maps/octomap_ground.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "octomap_columns.hpp"

namespace bioloc {

namespace detail {

GroundSurface groundOfColumns(const OctomapColumns& columns, GroundSurfaceParams params) {
  checkGroundSurfaceParams(params);
  if (columns.width == 0) return {};
  GridGeometry g;
  g.origin_x = columns.x0 * columns.resolution;
  g.origin_y = columns.y0 * columns.resolution;
  g.resolution = columns.resolution;
  g.width = columns.width;
  g.height = columns.height;
  Grid2D<float> lowest(g, std::numeric_limits<float>::quiet_NaN());
  Grid2D<float> free_bottom(g, std::numeric_limits<float>::quiet_NaN());
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const LowestSurface s = lowestSurface(columns.column(ix, iy));
      if (s.found) lowest.at(ix, iy) = static_cast<float>(s.top * columns.resolution);
      const LowestSurface f = lowestFree(columns.column(ix, iy));
      if (f.found) free_bottom.at(ix, iy) = static_cast<float>(f.top * columns.resolution);
    }
  }
  // A voxel map cannot tell heights closer than one voxel apart.
  params.tolerance = std::max(params.tolerance, columns.resolution);
  return estimateGroundSurface(lowest, params, &free_bottom);
}

}  // namespace detail

GroundSurface estimateOctomapGround(const octomap::AbstractOccupancyOcTree& tree,
                                    const GroundSurfaceParams& params) {
  checkGroundSurfaceParams(params);
  return detail::groundOfColumns(detail::octomapColumns(tree), params);
}

GroundRange groundRange(const GroundSurface& surface) {
  std::vector<float> z;
  for (const float v : surface.height.cells) {
    if (!std::isnan(v)) z.push_back(v);
  }
  GroundRange r;
  if (z.empty()) return r;
  std::sort(z.begin(), z.end());
  const auto at = [&](double q) {
    return static_cast<double>(
        z[static_cast<std::size_t>(std::lround(q * static_cast<double>(z.size() - 1)))]);
  };
  r.cells = z.size();
  r.min = z.front();
  r.p05 = at(0.05);
  r.median = at(0.5);
  r.p95 = at(0.95);
  r.max = z.back();
  return r;
}

}  // namespace bioloc
