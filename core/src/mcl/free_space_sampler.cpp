#include "bioloc/core/mcl/free_space_sampler.hpp"

#include <algorithm>
#include <numbers>

#include "bioloc/core/error.hpp"

namespace bioloc::mcl {

FreeSpaceSampler::FreeSpaceSampler(const Grid2D<std::uint8_t>& free_mask)
    : geometry_(free_mask.geometry) {
  for (int iy = 0; iy < geometry_.height; ++iy) {
    for (int ix = 0; ix < geometry_.width; ++ix) {
      if (free_mask.at(ix, iy) != 0) {
        free_cells_.push_back({ix, iy});
      }
    }
  }
  if (free_cells_.empty() || !(geometry_.resolution > 0.0)) {
    throw ConfigError("MCL free-space mask has no free cell to place particles in");
  }
}

Pose2D FreeSpaceSampler::sample(double u_cell, double u_x, double u_y, double u_theta) const {
  const auto n = free_cells_.size();
  const auto k = std::min(static_cast<std::size_t>(u_cell * static_cast<double>(n)), n - 1);
  const CellIndex c = free_cells_[k];
  // Shrunk by a hair so that rounding never puts a point on the next cell's edge.
  constexpr double kInside = 1.0 - 1e-9;
  return {geometry_.origin_x + (c.ix + u_x * kInside) * geometry_.resolution,
          geometry_.origin_y + (c.iy + u_y * kInside) * geometry_.resolution,
          normalizeAngle((2.0 * u_theta - 1.0) * std::numbers::pi)};
}

}  // namespace bioloc::mcl
