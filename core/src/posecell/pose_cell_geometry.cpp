#include "bioloc/core/posecell/pose_cell_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/map_limits.hpp"

namespace bioloc::posecell {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Each of the network's three brick fields keeps a directory of one int per 512 cells of
// the dense grid: 2^34 cells make 3 x 128 MiB of directory before any cell is active.
constexpr double kMaxCells = 17179869184.0;  // 2^34
// The x-y plane is also held densely (one byte per column, the free cells of a global
// start): 2^28 bytes.
constexpr double kMaxCellsXy = 268435456.0;  // 2^28

// Cells along one axis of a map extent, at least one; the tolerance keeps an exact multiple
// (e.g. 5 m / 0.1 m) from gaining a cell. A double, so that absurd sizes are caught before
// any int cast.
double cellsAlong(double extent, double cell_size) {
  return std::max(1.0, std::ceil(extent / cell_size - 1e-9));
}

[[noreturn]] void refuseSize(const GridGeometry& map, double cell_size_xy, double nx, double ny,
                             int ntheta) {
  char what[400];
  std::snprintf(what, sizeof what,
                "pose-cell grid of %.0f x %.0f x %d cells (%.3g cells) for a map of %.6g x %.6g m "
                "at cell_size_xy %.6g m exceeds the limit of %.0f cells (%.0f per heading); "
                "use larger cells or a smaller map",
                nx, ny, ntheta, nx * ny * ntheta, map.sizeX(), map.sizeY(), cell_size_xy, kMaxCells,
                kMaxCellsXy);
  throw ResourceLimitError(what);
}

}  // namespace

PoseCellGeometry PoseCellGeometry::covering(const GridGeometry& map, double cell_size_xy,
                                            double cell_size_theta) {
  checkMapGeometry(map, "pose cells");
  if (!(cell_size_xy > 0.0) || !(cell_size_theta > 0.0) || !std::isfinite(cell_size_xy) ||
      !std::isfinite(cell_size_theta)) {
    throw ConfigError("pose-cell sizes must be finite and > 0");
  }
  const double ntheta = std::round(kTwoPi / cell_size_theta);
  if (ntheta < 4.0) throw ConfigError("pose cells need at least 4 theta bins");
  const double nx = cellsAlong(map.sizeX(), cell_size_xy);
  const double ny = cellsAlong(map.sizeY(), cell_size_xy);
  if (!(ntheta <= kMaxCells) || !(nx * ny <= kMaxCellsXy) || !(nx * ny * ntheta <= kMaxCells)) {
    refuseSize(map, cell_size_xy, nx, ny, static_cast<int>(std::min(ntheta, 1e9)));
  }
  PoseCellGeometry g;
  g.origin_x = map.origin_x;
  g.origin_y = map.origin_y;
  g.cell_size_xy = cell_size_xy;
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  g.ntheta = static_cast<int>(ntheta);
  g.cell_size_theta = kTwoPi / g.ntheta;
  return g;
}

CellIndex3 PoseCellGeometry::cellOf(const Pose2D& pose) const {
  const double w = cellCoordTheta(pose.theta);
  return {static_cast<int>(std::floor((pose.x - origin_x) / cell_size_xy)),
          static_cast<int>(std::floor((pose.y - origin_y) / cell_size_xy)),
          wrapTheta(static_cast<int>(std::lround(w)))};
}

double PoseCellGeometry::centerTheta(int itheta) const {
  return normalizeAngle(wrapTheta(itheta) * cell_size_theta);
}

double PoseCellGeometry::cellCoordTheta(double theta) const {
  double w = std::fmod(theta / cell_size_theta, static_cast<double>(ntheta));
  if (w < 0.0) w += ntheta;
  if (w >= ntheta) w -= ntheta;  // fmod of a tiny negative can round up to ntheta
  return w;
}

}  // namespace bioloc::posecell
