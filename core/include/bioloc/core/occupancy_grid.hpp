#pragma once

#include <cstddef>
#include <cstdint>

#include "bioloc/core/grid.hpp"

namespace bioloc {

/// @brief The state of one map cell, as a trinary occupancy grid stores it.
enum class Occupancy : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

/// @brief A 2D trinary occupancy map: one byte per cell, row-major, row 0 at the bottom.
class OccupancyGrid {
 public:
  /// @brief An empty map (no cells).
  OccupancyGrid() = default;
  /// @brief A map of the given geometry with every cell set to fill.
  explicit OccupancyGrid(const GridGeometry& geometry, Occupancy fill = Occupancy::Unknown);

  /// @brief The map's placement in the world.
  [[nodiscard]] const GridGeometry& geometry() const { return cells_.geometry; }
  /// @brief The state of cell (ix, iy); the cell must lie inside the grid.
  [[nodiscard]] Occupancy at(int ix, int iy) const { return cells_.at(ix, iy); }
  /// @brief Sets cell (ix, iy); the cell must lie inside the grid.
  void set(int ix, int iy, Occupancy value) { cells_.at(ix, iy) = value; }
  /// @brief The state of the cell containing world point (x, y); Unknown off the map.
  [[nodiscard]] Occupancy atWorld(double x, double y) const;
  /// @brief How many cells hold the given state.
  [[nodiscard]] std::size_t count(Occupancy value) const;
  /// @brief 1 where the cell is Free, else 0, over the same geometry.
  [[nodiscard]] Grid2D<std::uint8_t> freeMask() const;
  /// @brief The raw cell raster.
  [[nodiscard]] const Grid2D<Occupancy>& cells() const { return cells_; }

 private:
  Grid2D<Occupancy> cells_;
};

}  // namespace bioloc
