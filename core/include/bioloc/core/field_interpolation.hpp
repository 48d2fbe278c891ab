#pragma once

#include <cmath>
#include <cstddef>

#include "bioloc/core/likelihood_grid.hpp"

namespace bioloc {

/// @brief Bilinear value of `field` at world point (x, y), its values sitting at cell
/// centres, and the value's gradient (per metre) into gx, gy. Cells off the grid read as
/// the field's outside value; a point absurdly far off (|index| ≥ 1e9) is outside and flat.
///
/// Inline: the scan refiner and the fit's curvature call it once per endpoint.
[[nodiscard]] inline double interpolateField(const LikelihoodGrid& field, double x, double y,
                                             double& gx, double& gy) {
  const GridGeometry& g = field.geometry();
  // Values sit at cell centres: continuous index u has centres at integers.
  const double u = (x - g.origin_x) / g.resolution - 0.5;
  const double v = (y - g.origin_y) / g.resolution - 0.5;
  if (!(std::abs(u) < 1e9 && std::abs(v) < 1e9)) {
    // Far off the map (an absurd range): outside, flat; also keeps the int casts defined.
    gx = 0.0;
    gy = 0.0;
    return field.outside_value;
  }
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int i = static_cast<int>(fu);
  const int j = static_cast<int>(fv);
  const double a = u - fu;
  const double b = v - fv;
  double v00, v10, v01, v11;
  if (i >= 0 && j >= 0 && i + 1 < g.width && j + 1 < g.height) {
    // All four inside (nearly every endpoint): two rows, no per-read bounds checks.
    const float* row = field.values.cells.data() + static_cast<std::ptrdiff_t>(j) * g.width + i;
    v00 = row[0];
    v10 = row[1];
    v01 = row[g.width];
    v11 = row[g.width + 1];
  } else {
    const auto cell = [&](int ix, int iy) -> double {
      const CellIndex c{ix, iy};
      return g.contains(c) ? field.values.cells[g.offset(c)] : field.outside_value;
    };
    v00 = cell(i, j);
    v10 = cell(i + 1, j);
    v01 = cell(i, j + 1);
    v11 = cell(i + 1, j + 1);
  }
  gx = ((1.0 - b) * (v10 - v00) + b * (v11 - v01)) / g.resolution;
  gy = ((1.0 - a) * (v01 - v00) + a * (v11 - v10)) / g.resolution;
  return (1.0 - b) * ((1.0 - a) * v00 + a * v10) + b * ((1.0 - a) * v01 + a * v11);
}

}  // namespace bioloc
