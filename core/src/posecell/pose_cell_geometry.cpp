#include "bioloc/core/posecell/pose_cell_geometry.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc::posecell {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Beyond this the dense brick directory (one int per 512 cells) stops being small.
constexpr long long kMaxCells = 1LL << 36;

}  // namespace

PoseCellGeometry PoseCellGeometry::covering(const GridGeometry& map, double cell_size_xy,
                                            double cell_size_theta) {
  if (!(map.resolution > 0.0) || map.width <= 0 || map.height <= 0) {
    throw ConfigError("pose cells need a non-empty map grid");
  }
  if (!(cell_size_xy > 0.0) || !(cell_size_theta > 0.0)) {
    throw ConfigError("pose-cell sizes must be > 0");
  }
  PoseCellGeometry g;
  g.origin_x = map.origin_x;
  g.origin_y = map.origin_y;
  g.cell_size_xy = cell_size_xy;
  // The small tolerance keeps an exact multiple (e.g. 5 m / 0.1 m) from gaining a cell.
  g.nx = static_cast<int>(std::ceil(map.sizeX() / cell_size_xy - 1e-9));
  g.ny = static_cast<int>(std::ceil(map.sizeY() / cell_size_xy - 1e-9));
  g.ntheta = static_cast<int>(std::lround(kTwoPi / cell_size_theta));
  if (g.ntheta < 4) throw ConfigError("pose cells need at least 4 theta bins");
  g.cell_size_theta = kTwoPi / g.ntheta;
  if (g.nx <= 0 || g.ny <= 0 || g.cellCount() > kMaxCells) {
    throw ConfigError("pose-cell grid of " + std::to_string(g.nx) + " x " + std::to_string(g.ny) +
                      " cells is empty or too large");
  }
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
