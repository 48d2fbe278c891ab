#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief Per (ix, iy) of the network (row-major, nx * ny): 1 where the cell's centre lies
/// in a free cell (nonzero) of `free_mask`, else 0. Centres off the mask are not free.
/// When no centre lies in free space although the mask has free cells (free space finer
/// than the pose cells, e.g. one free 5 cm cell under 10 cm pose cells), the pose cells
/// holding a free map cell's centre are free instead, so every mask with a free cell on
/// the network gives at least one free pose cell.
[[nodiscard]] std::vector<std::uint8_t> freeCells(const PoseCellGeometry& geometry,
                                                  const Grid2D<std::uint8_t>& free_mask);

/// @brief Gaussian initialization: n poses drawn from N(mean, diag(sigma_xy^2, sigma_xy^2,
/// sigma_theta^2)) with a seeded generator; each adds 1/n to the cell containing it
/// (eq. 1). Draws off the map are dropped and the rest renormalized to sum 1.
void initializeGaussianActivity(BrickField& field, const Pose2D& mean, double sigma_xy,
                                double sigma_theta, std::size_t samples, std::uint64_t seed);

/// @brief Uniform initialization: every free cell (see freeCells()) at every theta gets
/// the same activity, summing to 1. Returns the number of cells set (0 leaves it empty).
std::size_t initializeUniformActivity(BrickField& field, const std::vector<std::uint8_t>& free);

/// @brief Adds `value` to each of `cells` (inside the network, no duplicates), keeping the
/// activity the field already holds: the uniform belief of a global start restricted to
/// the cells a coarse-to-fine search kept.
void seedActivity(BrickField& field, std::span<const CellIndex3> cells, float value);

/// @brief Adds `energy` at a continuous pose, split trilinearly over the 2x2x2 cells whose
/// centres surround it (theta wraps; parts off the x/y bounds are dropped).
void injectActivity(BrickField& field, const Pose2D& pose, double energy);

}  // namespace bioloc::posecell
