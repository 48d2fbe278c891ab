#include "bioloc/core/likelihood_grid_builder.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include "bioloc/core/distance_transform.hpp"
#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

void requirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw ConfigError(std::string("likelihood field: ") + name +
                      " must be a positive finite number of metres, got " + std::to_string(value));
  }
}

}  // namespace

LikelihoodGrid buildLikelihoodField(const OccupancyGrid& map, const LikelihoodFieldParams& params) {
  requirePositive(params.sigma, "sigma");
  requirePositive(params.max_distance, "max_distance");
  const Grid2D<float> distance = distanceToOccupied(map);
  const double scale = -1.0 / (2.0 * params.sigma * params.sigma);
  const auto max_distance = static_cast<float>(params.max_distance);

  LikelihoodGrid grid;
  grid.values = Grid2D<float>(map.geometry(), 0.0f);
  grid.outside_value =
      static_cast<float>(std::exp(scale * params.max_distance * params.max_distance));
  const std::size_t n = distance.cells.size();
  const float* d = distance.cells.data();
  float* out = grid.values.cells.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double di = d[i] < max_distance ? d[i] : params.max_distance;  // +inf clamps too
    out[i] = static_cast<float>(std::exp(scale * di * di));
  }
  return grid;
}

LikelihoodGrid buildOccupancyMaxGrid(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  GridGeometry shifted = g;
  shifted.origin_x = g.origin_x - 0.5 * g.resolution;
  shifted.origin_y = g.origin_y - 0.5 * g.resolution;
  shifted.width = g.size() == 0 ? 0 : g.width + 1;
  shifted.height = g.size() == 0 ? 0 : g.height + 1;

  LikelihoodGrid grid;
  grid.values = Grid2D<float>(shifted, 0.0f);
  grid.outside_value = 0.0f;
  const std::vector<Occupancy>& cells = map.cells().cells;
  const auto width = static_cast<std::size_t>(g.width);
  const auto shifted_width = static_cast<std::size_t>(shifted.width);
  // Scatter each occupied cell into the four shifted cells whose 2x2 windows contain it:
  // map cell (ix, iy) lies in the windows of shifted cells (ix..ix+1, iy..iy+1).
  for (std::size_t iy = 0; iy < static_cast<std::size_t>(g.height); ++iy) {
    for (std::size_t ix = 0; ix < width; ++ix) {
      if (cells[iy * width + ix] != Occupancy::Occupied) {
        continue;
      }
      float* base = grid.values.cells.data() + iy * shifted_width + ix;
      base[0] = 1.0f;
      base[1] = 1.0f;
      base[shifted_width] = 1.0f;
      base[shifted_width + 1] = 1.0f;
    }
  }
  return grid;
}

}  // namespace bioloc
