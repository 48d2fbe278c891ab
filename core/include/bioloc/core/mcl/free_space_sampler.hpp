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
  /// @brief Collects the cells of free_mask that are non-zero, as runs along the rows (a
  /// few bytes per run of free cells, not per free cell), in parallel.
  /// @throws ConfigError if there is none.
  explicit FreeSpaceSampler(const Grid2D<std::uint8_t>& free_mask);

  /// @brief A pose from four uniforms in [0, 1): one picks the cell, two the point inside
  /// it, one the heading (uniform over (-π, π]).
  [[nodiscard]] Pose2D sample(double u_cell, double u_x, double u_y, double u_theta) const;

  /// @brief Number of free cells.
  [[nodiscard]] std::size_t freeCellCount() const { return free_count_; }

  /// @brief The k-th free cell in row-major order (row 0 first), k < freeCellCount().
  [[nodiscard]] CellIndex freeCell(std::size_t k) const;

 private:
  /// Free cells (ix .. ix + length - 1, iy); its first cell is the first_rank-th free cell.
  struct FreeRun {
    std::size_t first_rank = 0;
    int ix = 0;
    int iy = 0;
  };

  GridGeometry geometry_;
  std::vector<FreeRun> runs_;  // in row-major order, so first_rank ascends
  std::size_t free_count_ = 0;
};

}  // namespace bioloc::mcl
