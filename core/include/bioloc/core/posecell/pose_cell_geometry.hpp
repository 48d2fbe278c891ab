#pragma once

#include "bioloc/core/grid.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc::posecell {

/// @brief Integer coordinates of one pose cell (x', y', theta').
struct CellIndex3 {
  int ix = 0;
  int iy = 0;
  int itheta = 0;
  bool operator==(const CellIndex3&) const = default;
};

/// @brief Where the pose cells sit in the world (eq. 1 of the paper, with the map's origin
/// as the offset).
///
/// Cell (ix, iy, itheta) covers x in [origin_x + ix k_xy, origin_x + (ix + 1) k_xy), the
/// same in y, and headings within k_theta / 2 of itheta * k_theta. x' and y' are bounded
/// by the map (no wrap); theta' wraps over n_theta bins. "Cell coordinates" are the
/// continuous version in which cell centres are integers: u = (x - origin_x) / k_xy - 1/2,
/// w = theta / k_theta (taken modulo n_theta).
struct PoseCellGeometry {
  double origin_x = 0.0;         ///< metres, world x of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;         ///< metres, world y of the lower-left corner of cell (0, 0)
  double cell_size_xy = 0.1;     ///< k_xy, metres
  double cell_size_theta = 0.0;  ///< k_theta = 2 pi / n_theta, radians
  int nx = 0;                    ///< cells along x
  int ny = 0;                    ///< cells along y
  int ntheta = 0;                ///< N_theta, cells along theta (wrapping)

  /// @brief Cells covering the map's extent at the given sizes (n_theta = round(2 pi / k)).
  /// Throws ConfigError for a map outside checkMapGeometry's bounds or cell sizes that are
  /// not positive, ResourceLimitError (naming the sizes) for a network beyond 2^34 cells or
  /// 2^28 cells per heading; sizes are checked as doubles, before any conversion to int.
  static PoseCellGeometry covering(const GridGeometry& map, double cell_size_xy,
                                   double cell_size_theta);

  /// @brief Number of cells in the full (dense) network.
  [[nodiscard]] long long cellCount() const { return static_cast<long long>(nx) * ny * ntheta; }
  /// @brief Eq. 1: the cell containing a pose (may lie outside x/y bounds).
  [[nodiscard]] CellIndex3 cellOf(const Pose2D& pose) const;
  /// @brief Whether (ix, iy) lies inside the x/y bounds.
  [[nodiscard]] bool containsXY(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < nx && iy < ny;
  }
  /// @brief theta index modulo n_theta, in [0, n_theta).
  [[nodiscard]] int wrapTheta(int itheta) const {
    const int m = itheta % ntheta;
    return m < 0 ? m + ntheta : m;
  }
  /// @brief World x of a cell centre, metres.
  [[nodiscard]] double centerX(int ix) const { return origin_x + (ix + 0.5) * cell_size_xy; }
  /// @brief World y of a cell centre, metres.
  [[nodiscard]] double centerY(int iy) const { return origin_y + (iy + 0.5) * cell_size_xy; }
  /// @brief Heading of a theta bin's centre, radians in (-pi, pi].
  [[nodiscard]] double centerTheta(int itheta) const;
  /// @brief The pose at a cell's centre.
  [[nodiscard]] Pose2D centerPose(int ix, int iy, int itheta) const {
    return {centerX(ix), centerY(iy), centerTheta(itheta)};
  }
  /// @brief Continuous x cell coordinate of a world x (cell centres are integers).
  [[nodiscard]] double cellCoordX(double x) const { return (x - origin_x) / cell_size_xy - 0.5; }
  /// @brief Continuous y cell coordinate of a world y (cell centres are integers).
  [[nodiscard]] double cellCoordY(double y) const { return (y - origin_y) / cell_size_xy - 0.5; }
  /// @brief Continuous theta cell coordinate of a heading, in [0, n_theta).
  [[nodiscard]] double cellCoordTheta(double theta) const;
};

}  // namespace bioloc::posecell
