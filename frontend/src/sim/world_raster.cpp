#include "bioloc/frontend/sim/world_raster.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

// A whole number of cells, tolerant of the rounding in e.g. -0.3 / 0.05.
int floorCells(double v) { return static_cast<int>(std::floor(v + 1e-6)); }
int ceilCells(double v) { return static_cast<int>(std::ceil(v - 1e-6)); }

// Rounds to 1e-9 m so that the YAML shows -0.3, not -0.30000000000000004.
double tidy(double metres) { return std::round(metres * 1e9) / 1e9; }

}  // namespace

OccupancyGrid rasterizeWorld(const World& world, const WorldRasterParams& params) {
  if (!(params.resolution > 0.0) || !std::isfinite(params.resolution) || !(params.margin >= 0.0) ||
      !std::isfinite(params.margin)) {
    throw ConfigError("rasterizeWorld: resolution must be > 0 and margin >= 0");
  }
  const double res = params.resolution;
  const Box2 b = world.bounds();
  const int ix0 = floorCells((b.x0 - params.margin) / res);
  const int iy0 = floorCells((b.y0 - params.margin) / res);
  const int ix1 = ceilCells((b.x1 + params.margin) / res);
  const int iy1 = ceilCells((b.y1 + params.margin) / res);
  GridGeometry g;
  g.resolution = res;
  g.origin_x = tidy(ix0 * res);
  g.origin_y = tidy(iy0 * res);
  g.width = ix1 - ix0;
  g.height = iy1 - iy0;

  OccupancyGrid map(g, Occupancy::Unknown);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (world.isInterior(g.cellCenterX(ix), g.cellCenterY(iy))) map.set(ix, iy, Occupancy::Free);
    }
  }
  for (const std::vector<Point2>& wall : world.walls()) {
    double x0 = wall.front().x, x1 = x0, y0 = wall.front().y, y1 = y0;
    for (const Point2& p : wall) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
    const CellIndex lo = g.worldToCell(x0, y0);
    const CellIndex hi = g.worldToCell(x1, y1);
    for (int iy = std::max(lo.iy, 0); iy <= std::min(hi.iy, g.height - 1); ++iy) {
      for (int ix = std::max(lo.ix, 0); ix <= std::min(hi.ix, g.width - 1); ++ix) {
        const double cx0 = g.origin_x + ix * res;
        const double cy0 = g.origin_y + iy * res;
        if (convexPolygonOverlapsBox(wall, cx0, cy0, cx0 + res, cy0 + res)) {
          map.set(ix, iy, Occupancy::Occupied);
        }
      }
    }
  }
  return map;
}

}  // namespace bioloc::sim
