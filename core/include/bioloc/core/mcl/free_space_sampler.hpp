#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl {

/// @brief Uniform poses over the free cells of a map (global initialisation and
/// Augmented MCL's random particles).
class FreeSpaceSampler {
 public:
  /// @brief Collects the cells of free_mask that are non-zero.
  /// @throws ConfigError if there is none.
  explicit FreeSpaceSampler(const Grid2D<std::uint8_t>& free_mask);

  /// @brief A pose from four uniforms in [0, 1): one picks the cell, two the point inside
  /// it, one the heading (uniform over (-π, π]).
  [[nodiscard]] Pose2D sample(double u_cell, double u_x, double u_y, double u_theta) const;

  /// @brief Number of free cells.
  [[nodiscard]] std::size_t freeCellCount() const { return free_cells_.size(); }

 private:
  GridGeometry geometry_;
  std::vector<CellIndex> free_cells_;
};

}  // namespace bioloc::mcl
