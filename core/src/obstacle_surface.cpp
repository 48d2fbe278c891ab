#include "bioloc/core/obstacle_surface.hpp"

#include <cstddef>

#include "bioloc/core/detail/parallel_loops.hpp"

namespace bioloc {
namespace {

constexpr std::size_t kRowGrain = 64;

bool occupied(const OccupancyGrid& map, int ix, int iy) {
  const GridGeometry& g = map.geometry();
  return ix >= 0 && iy >= 0 && ix < g.width && iy < g.height &&
         map.at(ix, iy) == Occupancy::Occupied;
}

bool enclosed(const OccupancyGrid& map, int ix, int iy) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx != 0 || dy != 0) && !occupied(map, ix + dx, iy + dy)) return false;
    }
  }
  return true;
}

}  // namespace

OccupancyGrid obstacleSurface(const OccupancyGrid& map) {
  OccupancyGrid surface = map;
  const GridGeometry& g = map.geometry();
  // Each task writes only its own rows of the copy and reads only the original.
  parallelFor(static_cast<std::size_t>(g.height), kRowGrain,
              [&](std::size_t begin, std::size_t end) {
                for (auto iy = static_cast<int>(begin); iy != static_cast<int>(end); ++iy) {
                  for (int ix = 0; ix < g.width; ++ix) {
                    if (map.at(ix, iy) == Occupancy::Occupied && enclosed(map, ix, iy)) {
                      surface.set(ix, iy, Occupancy::Unknown);
                    }
                  }
                }
              });
  return surface;
}

}  // namespace bioloc
