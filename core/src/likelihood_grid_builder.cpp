#include "bioloc/core/likelihood_grid_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "bioloc/core/detail/default_init_allocator.hpp"
#include "bioloc/core/detail/parallel_loops.hpp"
#include "bioloc/core/distance_transform.hpp"
#include "bioloc/core/error.hpp"
#include "bioloc/core/obstacle_surface.hpp"

namespace bioloc {
namespace {

/// Squared distances (in cells) tabulated up to this many entries; a larger clamp (a coarse
/// map with a long max_distance) evaluates the Gaussian per cell instead.
constexpr double kMaxTableEntries = 1 << 22;
/// Rows per task of the occupancy-max grid.
constexpr std::size_t kRowGrain = 16;

void requirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw ConfigError(std::string("likelihood field: ") + name +
                      " must be a positive finite number of metres, got " + std::to_string(value));
  }
}

/// Sizes a grid's cells, in huge pages when the grid is large: every update reads it at
/// scattered beam endpoints, which would otherwise miss the TLB on almost every read.
void allocateCells(std::vector<float>& cells, std::size_t n) {
  cells.reserve(n);  // allocated, not yet touched
  detail::adviseHugePages(cells.data(), n * sizeof(float));
  cells.resize(n);
}

/// The field value of a cell from its squared distance in cells: the distance as
/// distanceToOccupied stores it (float metres), clamped to max_distance, through the
/// Gaussian. Every path below computes exactly this, so the field has the same bits
/// whichever way a cell's value is found.
class FieldValue {
 public:
  FieldValue(const LikelihoodFieldParams& params, double resolution)
      : scale_(-1.0 / (2.0 * params.sigma * params.sigma)),
        max_distance_(params.max_distance),
        max_distance_f_(static_cast<float>(params.max_distance)),
        resolution_(resolution) {}

  [[nodiscard]] float operator()(double squared_cells) const {
    const auto d = static_cast<float>(std::sqrt(squared_cells) * resolution_);
    const double di = d < max_distance_f_ ? d : max_distance_;  // +inf clamps too
    return static_cast<float>(std::exp(scale_ * di * di));
  }
  /// @brief Whether a squared distance (in cells) is clamped to max_distance.
  [[nodiscard]] bool clamped(double squared_cells) const {
    return !(static_cast<float>(std::sqrt(squared_cells) * resolution_) < max_distance_f_);
  }
  /// @brief The value of every clamped distance.
  [[nodiscard]] float far() const {
    return static_cast<float>(std::exp(scale_ * max_distance_ * max_distance_));
  }

 private:
  double scale_;
  double max_distance_;
  float max_distance_f_;
  double resolution_;
};

/// The smallest integer squared distance (in cells) that clamps: every larger one clamps
/// too (the stored distance grows with it), so the transform may drop sites from there on.
double firstClampedSquare(const FieldValue& value, double max_distance, double resolution) {
  const double estimate = std::floor(std::pow(max_distance / resolution, 2.0));
  if (!(estimate < kMaxTableEntries)) return estimate;  // no table: an estimate is enough
  double s = std::max(0.0, estimate - 2.0);
  while (s > 0.0 && value.clamped(s)) s -= 1.0;  // step back below the float rounding
  while (!value.clamped(s)) s += 1.0;
  return s;
}

}  // namespace

LikelihoodGrid buildLikelihoodField(const OccupancyGrid& map, const LikelihoodFieldParams& params) {
  requirePositive(params.sigma, "sigma");
  requirePositive(params.max_distance, "max_distance");
  const GridGeometry& g = map.geometry();
  const FieldValue value(params, g.resolution);

  LikelihoodGrid grid;
  grid.outside_value = value.far();
  grid.values.geometry = g;
  allocateCells(grid.values.cells, g.size());
  const double limit = firstClampedSquare(value, params.max_distance, g.resolution);
  // Squared distances are integers: below the clamp, one table entry per integer.
  std::vector<float> table;
  if (limit < kMaxTableEntries) {
    table.resize(static_cast<std::size_t>(limit));
    for (std::size_t s = 0; s < table.size(); ++s) table[s] = value(static_cast<double>(s));
  }
  const float far = grid.outside_value;
  const auto width = static_cast<std::size_t>(g.width);
  // The transform ignores sites that clamp anyway, so cells far from any wall cost little.
  const double site_limit = table.empty() ? std::numeric_limits<double>::infinity() : limit;
  const OccupancyGrid surface = params.from_surfaces ? obstacleSurface(map) : OccupancyGrid{};
  const OccupancyGrid& sites = params.from_surfaces ? surface : map;
  forEachSquaredDistanceRow(sites, site_limit, [&](std::size_t iy, const double* squared) {
    float* out = grid.values.cells.data() + iy * width;
    if (table.empty()) {
      for (std::size_t ix = 0; ix < width; ++ix) out[ix] = value(squared[ix]);
      return;
    }
    for (std::size_t ix = 0; ix < width; ++ix) {
      out[ix] = squared[ix] < limit ? table[static_cast<std::size_t>(squared[ix])] : far;
    }
  });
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
  grid.values.geometry = shifted;
  allocateCells(grid.values.cells, shifted.size());
  grid.outside_value = 0.0f;
  const Occupancy* cells = map.cells().cells.data();
  const auto width = static_cast<std::size_t>(g.width);
  const auto height = static_cast<std::size_t>(g.height);
  const auto shifted_width = static_cast<std::size_t>(shifted.width);
  // Scatter each occupied cell into the four shifted cells whose 2x2 windows contain it:
  // map cell (ix, iy) lies in the windows of shifted cells (ix..ix+1, iy..iy+1). A task
  // owns a band of shifted rows and scatters the map rows that reach it, writing only its
  // own rows, so bands are independent (and every write stores the same 1).
  const std::size_t shifted_height = shifted.size() == 0 ? 0 : height + 1;
  parallelFor(shifted_height, kRowGrain, [&](std::size_t begin, std::size_t end) {
    const std::size_t first_row = begin == 0 ? 0 : begin - 1;
    const std::size_t last_row = std::min(end, height);  // exclusive
    for (std::size_t iy = first_row; iy < last_row; ++iy) {
      const Occupancy* row = cells + iy * width;
      const bool lower_in = iy >= begin;   // shifted row iy
      const bool upper_in = iy + 1 < end;  // shifted row iy + 1
      float* lower = grid.values.cells.data() + iy * shifted_width;
      float* upper = lower + shifted_width;
      for (std::size_t ix = 0; ix < width; ++ix) {
        if (row[ix] != Occupancy::Occupied) continue;
        if (lower_in) lower[ix] = lower[ix + 1] = 1.0f;
        if (upper_in) upper[ix] = upper[ix + 1] = 1.0f;
      }
    }
  });
  return grid;
}

}  // namespace bioloc
