#include "bioloc/core/occupancy_grid.hpp"

#include <algorithm>

namespace bioloc {

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry, Occupancy fill)
    : cells_(geometry, fill) {}

Occupancy OccupancyGrid::atWorld(double x, double y) const {
  const GridGeometry& g = cells_.geometry;
  // Compare in doubles before converting: a far-away or non-finite point must not
  // overflow the int conversion inside worldToCell.
  const double u = (x - g.origin_x) / g.resolution;
  const double v = (y - g.origin_y) / g.resolution;
  if (!(u >= 0.0 && v >= 0.0 && u < g.width && v < g.height)) {
    return Occupancy::Unknown;
  }
  const CellIndex c = g.worldToCell(x, y);
  return g.contains(c) ? cells_.cells[g.offset(c)] : Occupancy::Unknown;
}

std::size_t OccupancyGrid::count(Occupancy value) const {
  return static_cast<std::size_t>(std::count(cells_.cells.begin(), cells_.cells.end(), value));
}

Grid2D<std::uint8_t> OccupancyGrid::freeMask() const {
  Grid2D<std::uint8_t> mask(cells_.geometry, 0);
  std::transform(cells_.cells.begin(), cells_.cells.end(), mask.cells.begin(),
                 [](Occupancy o) { return static_cast<std::uint8_t>(o == Occupancy::Free); });
  return mask;
}

}  // namespace bioloc
