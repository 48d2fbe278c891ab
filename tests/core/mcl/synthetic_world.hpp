#pragma once

// Test fixtures for the MCL tests: a small occupancy map, its likelihood field computed
// by brute force (every cell against every occupied cell), and scans ray-cast in it.

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl_test {

/// An axis-aligned block of wall, world metres.
struct Box {
  double x0, y0, x1, y1;
};

struct SyntheticWorld {
  Grid2D<std::uint8_t> occupied;   // 1 = wall
  Grid2D<std::uint8_t> free_mask;  // 1 = free
  LikelihoodGrid field;            // exp(-d²/2σ²), d capped at max_dist
};

/// A width × height room (origin at 0, 0) with a one-cell wall all round and the given
/// blocks inside.
inline SyntheticWorld makeRoom(double width, double height, double resolution,
                               const std::vector<Box>& boxes, double sigma = 0.2,
                               double max_dist = 2.0) {
  GridGeometry g;
  g.resolution = resolution;
  g.width = static_cast<int>(std::lround(width / resolution));
  g.height = static_cast<int>(std::lround(height / resolution));
  SyntheticWorld w{Grid2D<std::uint8_t>(g, 0), Grid2D<std::uint8_t>(g, 0), {}};
  std::vector<CellIndex> walls;
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.cellCenterX(ix);
      const double y = g.cellCenterY(iy);
      bool wall = ix == 0 || iy == 0 || ix == g.width - 1 || iy == g.height - 1;
      for (const Box& b : boxes) {
        wall = wall || (x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1);
      }
      w.occupied.at(ix, iy) = wall ? 1 : 0;
      w.free_mask.at(ix, iy) = wall ? 0 : 1;
      if (wall) {
        walls.push_back({ix, iy});
      }
    }
  }
  const auto fieldOf = [&](double d) {
    d = std::min(d, max_dist);
    return static_cast<float>(std::exp(-d * d / (2.0 * sigma * sigma)));
  };
  w.field.values = Grid2D<float>(g, 0.0f);
  w.field.outside_value = fieldOf(max_dist);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      double best = std::numeric_limits<double>::infinity();
      for (const CellIndex& c : walls) {
        best = std::min(best, std::hypot(c.ix - ix, c.iy - iy) * resolution);
      }
      w.field.values.at(ix, iy) = fieldOf(best);
    }
  }
  return w;
}

/// The asymmetric room of the localizer tests: 8 m × 5 m at 0.05 m with three blocks.
/// Built once per test binary: the brute-force field takes a moment.
inline const SyntheticWorld& asymmetricRoom() {
  static const SyntheticWorld world =
      makeRoom(8.0, 5.0, 0.05, {{1.5, 1.0, 2.5, 1.8}, {5.0, 3.0, 5.6, 5.0}, {6.2, 0.0, 8.0, 1.2}});
  return world;
}

/// The LiDAR of the MCL tests: 181 beams over 270°, reaching 10 m.
inline constexpr std::size_t kBeams = 181;
inline constexpr double kFov = 1.5 * std::numbers::pi;
inline constexpr double kRangeMax = 10.0;

/// A scan ray-cast from `robot` ⊕ `sensor_offset`: `beams` beams over `fov` radians,
/// marching 1/10 of a cell until a wall. Beams that reach range_max read range_max.
inline LaserScan castScan(const SyntheticWorld& w, const Pose2D& robot, std::size_t beams,
                          double fov, double range_max, const Pose2D& sensor_offset = {}) {
  LaserScan scan;
  scan.angle_min = -fov / 2.0;
  scan.angle_increment = beams > 1 ? fov / static_cast<double>(beams - 1) : 0.0;
  scan.range_min = 0.05;
  scan.range_max = range_max;
  scan.sensor_offset = sensor_offset;
  const Pose2D sensor = compose(robot, sensor_offset);
  const GridGeometry& g = w.occupied.geometry;
  const double step = g.resolution / 10.0;
  for (std::size_t i = 0; i < beams; ++i) {
    const double a = sensor.theta + scan.angle(i);
    double r = 0.0;
    for (; r < range_max; r += step) {
      const CellIndex c = g.worldToCell(sensor.x + r * std::cos(a), sensor.y + r * std::sin(a));
      if (!g.contains(c) || w.occupied.at(c.ix, c.iy) != 0) {
        break;
      }
    }
    scan.ranges.push_back(static_cast<float>(std::min(r, range_max)));
  }
  return scan;
}

/// Distance between two poses' positions.
inline double positionError(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/// Absolute heading difference, wrapped.
inline double headingError(const Pose2D& a, const Pose2D& b) {
  return std::abs(normalizeAngle(a.theta - b.theta));
}

}  // namespace bioloc::mcl_test
