#include "bioloc/frontend/cloud_local_ground.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/map_size_limit.hpp"

namespace bioloc {

void checkLocalGroundParams(const LocalGroundParams& params) {
  if (!(params.cell_size > 0.0 && std::isfinite(params.cell_size))) {
    throw ConfigError("the local ground's cell size must be a positive number of metres");
  }
  if (!(params.extent > 0.0 && std::isfinite(params.extent))) {
    throw ConfigError("the local ground's extent must be a positive number of metres");
  }
  checkGroundSurfaceParams(params.surface);
}

GroundSurface estimateLocalGround(const Cloud3D& cloud, const LocalGroundParams& params) {
  checkLocalGroundParams(params);
  // A square grid centred on the origin, with a cell edge on x = 0 and y = 0.
  const int half = static_cast<int>(std::ceil(params.extent / params.cell_size - 1e-9));
  checkMapSize(2.0 * half, 2.0 * half, "local ground grid");
  GridGeometry g;
  g.resolution = params.cell_size;
  g.origin_x = g.origin_y = -half * params.cell_size;
  g.width = g.height = 2 * half;
  Grid2D<float> lowest(g, std::numeric_limits<float>::quiet_NaN());
  bool any = false;
  for (const Eigen::Vector3f& p : cloud) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
    if (std::abs(p.x()) >= params.extent || std::abs(p.y()) >= params.extent) continue;
    const CellIndex c = g.worldToCell(p.x(), p.y());
    if (!g.contains(c)) continue;
    float& z = lowest.at(c.ix, c.iy);
    if (!(z <= p.z())) z = p.z();  // NaN (empty) or higher: keep the lower point
    any = true;
  }
  if (!any) return {};
  return estimateGroundSurface(lowest, params.surface);
}

double heightAboveGround(const GroundSurface& ground, const Eigen::Vector3f& point) {
  const GridGeometry& g = ground.height.geometry;
  if (g.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  const CellIndex c = g.worldToCell(point.x(), point.y());
  if (!g.contains(c)) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(point.z()) - ground.height.at(c.ix, c.iy);
}

}  // namespace bioloc
