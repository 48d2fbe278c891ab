#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bioloc {

/// @brief Integer cell coordinates of a 2D grid (column ix, row iy; row 0 at the origin).
struct CellIndex {
  int ix = 0;
  int iy = 0;
  bool operator==(const CellIndex&) const = default;
};

/// @brief Placement of a regular 2D grid in the world: axis-aligned, square cells.
///
/// Cell (0, 0) has its lower-left corner at (origin_x, origin_y), as in ROS maps. Rows
/// grow with y, so row 0 is the *bottom* row (image files store the top row first).
struct GridGeometry {
  double origin_x = 0.0;    ///< metres, world x of the lower-left corner
  double origin_y = 0.0;    ///< metres, world y of the lower-left corner
  double resolution = 0.0;  ///< metres per cell
  int width = 0;            ///< cells along x
  int height = 0;           ///< cells along y

  /// @brief Number of cells.
  [[nodiscard]] std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// @brief The cell containing a world point (may lie outside the grid).
  [[nodiscard]] CellIndex worldToCell(double x, double y) const {
    return {static_cast<int>(std::floor((x - origin_x) / resolution)),
            static_cast<int>(std::floor((y - origin_y) / resolution))};
  }
  /// @brief World x of a cell's centre.
  [[nodiscard]] double cellCenterX(int ix) const { return origin_x + (ix + 0.5) * resolution; }
  /// @brief World y of a cell's centre.
  [[nodiscard]] double cellCenterY(int iy) const { return origin_y + (iy + 0.5) * resolution; }
  /// @brief Whether a cell lies inside the grid.
  [[nodiscard]] bool contains(CellIndex c) const {
    return c.ix >= 0 && c.iy >= 0 && c.ix < width && c.iy < height;
  }
  /// @brief Row-major offset of a cell that lies inside the grid.
  [[nodiscard]] std::size_t offset(CellIndex c) const {
    return static_cast<std::size_t>(c.iy) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(c.ix);
  }
  /// @brief Extent in metres along x.
  [[nodiscard]] double sizeX() const { return width * resolution; }
  /// @brief Extent in metres along y.
  [[nodiscard]] double sizeY() const { return height * resolution; }
};

/// @brief A dense 2D raster of T over a GridGeometry, row-major, row 0 at the bottom.
template <typename T>
struct Grid2D {
  GridGeometry geometry;
  std::vector<T> cells;

  Grid2D() = default;
  /// @brief A grid of the given geometry with every cell set to fill.
  explicit Grid2D(const GridGeometry& g, T fill = T{}) : geometry(g), cells(g.size(), fill) {}

  /// @brief The cell at (ix, iy); the cell must lie inside the grid.
  [[nodiscard]] T& at(int ix, int iy) { return cells[geometry.offset({ix, iy})]; }
  /// @brief The cell at (ix, iy); the cell must lie inside the grid.
  [[nodiscard]] const T& at(int ix, int iy) const { return cells[geometry.offset({ix, iy})]; }
};

}  // namespace bioloc
