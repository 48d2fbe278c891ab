#pragma once

#include <cstddef>
#include <memory>
#include <utility>

#include "bioloc/core/grid.hpp"

namespace bioloc {

/// @brief A precomputed per-cell score of "a beam endpoint here matches the map".
///
/// Built once per map (see maps/likelihood_grid_builder.hpp) so that scoring a pose
/// hypothesis costs one read per beam. Values lie in [0, 1]; outside_value is the score
/// of an endpoint that falls off the map.
struct LikelihoodGrid {
  Grid2D<float> values;
  float outside_value = 0.0f;

  /// @brief Score of the cell containing world point (x, y).
  [[nodiscard]] float atWorld(double x, double y) const {
    const CellIndex c = values.geometry.worldToCell(x, y);
    return values.geometry.contains(c) ? values.cells[values.geometry.offset(c)] : outside_value;
  }
  /// @brief The grid's placement.
  [[nodiscard]] const GridGeometry& geometry() const { return values.geometry; }
};

/// @brief A likelihood grid as the localizers hold it: built once per map, shared by every
/// model that reads it (pose cells read the same field twice), never copied and never
/// dangling, whoever goes first.
using SharedLikelihoodGrid = std::shared_ptr<const LikelihoodGrid>;

/// @brief Moves `grid` into shared ownership.
[[nodiscard]] inline SharedLikelihoodGrid shareGrid(LikelihoodGrid grid) {
  return std::make_shared<const LikelihoodGrid>(std::move(grid));
}

}  // namespace bioloc
