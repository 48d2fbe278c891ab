#include "bioloc/maps/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

/// Farthest distance from (x, y) to a corner of the grid: no part of the grid lies beyond it.
double farthestCornerDistance(const GridGeometry& g, double x, double y) {
  const double dx = std::max(std::abs(x - g.origin_x), std::abs(x - (g.origin_x + g.sizeX())));
  const double dy = std::max(std::abs(y - g.origin_y), std::abs(y - (g.origin_y + g.sizeY())));
  return std::hypot(dx, dy);
}

}  // namespace

double castRay(const OccupancyGrid& map, double x, double y, double angle, double max_range) {
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(angle))) {
    throw ConfigError("castRay: the ray's start and angle must be finite");
  }
  if (!(max_range >= 0.0)) {
    throw ConfigError("castRay: max_range must be >= 0, got " + std::to_string(max_range));
  }
  const GridGeometry& g = map.geometry();
  if (g.size() == 0) {
    return max_range;
  }
  // A little beyond the farthest corner, so the traversal always runs off the grid before its
  // end when max_range is longer (or infinite): the result is the same, the segment finite.
  const double length = std::min(max_range, farthestCornerDistance(g, x, y) + g.resolution);
  const double x1 = x + length * std::cos(angle);
  const double y1 = y + length * std::sin(angle);
  const std::vector<Occupancy>& cells = map.cells().cells;
  double hit = -1.0;
  detail::traverseSegmentTimed(g, x, y, x1, y1, [&](CellIndex c, double t) {
    if (cells[g.offset(c)] != Occupancy::Occupied) {
      return true;
    }
    hit = t * length;
    return false;
  });
  return hit < 0.0 ? max_range : std::min(hit, max_range);
}

}  // namespace bioloc
