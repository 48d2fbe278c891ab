#pragma once
// Synthetic worlds and activity regimes shared by bench_posecell and bench_roofline, so
// that the roofline's reads are exactly the observation stage's (same cells, same beams).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/posecell/activity_init.hpp"
#include "bioloc/core/posecell/pose_cell_network.hpp"

namespace bench {

using bioloc::Grid2D;
using bioloc::GridGeometry;
using bioloc::LaserScan;
using bioloc::LikelihoodGrid;
using bioloc::Pose2D;
using bioloc::PoseCellNetwork;
using bioloc::PoseCellParams;
namespace pc = bioloc::posecell;

/// @brief A map at 0.05 m: outer walls and, optionally, a 2 m lattice of wall segments.
struct Maze {
  Grid2D<std::uint8_t> occupied;
  Grid2D<std::uint8_t> free;
  LikelihoodGrid field;
};

inline Maze makeMaze(double width_m, double height_m, bool inner_walls) {
  GridGeometry geo;
  geo.resolution = 0.05;
  geo.width = static_cast<int>(std::lround(width_m / geo.resolution));
  geo.height = static_cast<int>(std::lround(height_m / geo.resolution));
  Maze m;
  m.occupied = Grid2D<std::uint8_t>(geo, 0);
  for (int iy = 0; iy < geo.height; ++iy) {
    for (int ix = 0; ix < geo.width; ++ix) {
      const bool border = ix < 2 || iy < 2 || ix >= geo.width - 2 || iy >= geo.height - 2;
      const int cx = ix % 40;  // 2 m lattice
      const int cy = iy % 40;
      const bool wall_x =
          inner_walls && cx < 2 && cy > 8 && cy < 30 && (ix / 40 + iy / 40) % 3 != 0;
      const bool wall_y = inner_walls && cy < 2 && cx > 12 && (ix / 40 * 7 + iy / 40) % 4 != 1;
      m.occupied.at(ix, iy) = border || wall_x || wall_y ? 1 : 0;
    }
  }
  m.free = Grid2D<std::uint8_t>(geo, 0);
  for (std::size_t i = 0; i < m.free.cells.size(); ++i) {
    m.free.cells[i] = m.occupied.cells[i] ? 0 : 1;
  }
  // Likelihood field exp(-d^2 / 2 sigma^2), sigma 0.1 m, distances within 1 m (beyond,
  // the value is below 1e-21 anyway).
  const double sigma = 0.1;
  const int reach = 20;
  std::vector<float> d2(geo.size(), 1e30f);
  for (int iy = 0; iy < geo.height; ++iy) {
    for (int ix = 0; ix < geo.width; ++ix) {
      if (m.occupied.at(ix, iy) == 0) continue;
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          const int x = ix + dx;
          const int y = iy + dy;
          if (x < 0 || y < 0 || x >= geo.width || y >= geo.height) continue;
          float& v = d2[geo.offset({x, y})];
          v = std::min(v,
                       static_cast<float>((dx * dx + dy * dy) * geo.resolution * geo.resolution));
        }
      }
    }
  }
  m.field.values = Grid2D<float>(geo, 0.0f);
  for (std::size_t i = 0; i < d2.size(); ++i) {
    m.field.values.cells[i] = static_cast<float>(std::exp(-d2[i] / (2.0 * sigma * sigma)));
  }
  return m;
}

/// @brief The 16 m x 12 m maze of the tracking and global regimes.
inline const Maze& maze() {
  static const Maze m = makeMaze(16.0, 12.0, true);
  return m;
}

/// @brief An open 16.1 m x 12.5 m room: 161 x 125 x 72 = 1.449 million free cells.
inline const Maze& openRoom() {
  static const Maze m = makeMaze(16.1 + 0.2, 12.5 + 0.2, false);
  return m;
}

/// @brief An open 38 m x 38 m room: room for 10^7 active cells (373 x 373 x 72).
inline const Maze& bigRoom() {
  static const Maze m = makeMaze(38.0, 38.0, false);
  return m;
}

/// @brief A 360-degree scan of `beams` beams, ray-marched at 2 cm on the occupancy.
inline LaserScan simulateScan(const Maze& m, const Pose2D& pose, int beams) {
  LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = 2.0 * std::numbers::pi / beams;
  scan.range_min = 0.05;
  scan.range_max = 30.0;
  const GridGeometry& g = m.occupied.geometry;
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta + scan.angle(static_cast<std::size_t>(i));
    float range = std::numeric_limits<float>::infinity();
    for (double r = 0.0; r < scan.range_max; r += 0.02) {
      const bioloc::CellIndex c = g.worldToCell(pose.x + r * std::cos(a), pose.y + r * std::sin(a));
      if (!g.contains(c) || m.occupied.at(c.ix, c.iy) != 0) {
        range = static_cast<float>(r);
        break;
      }
    }
    scan.ranges.push_back(range);
  }
  return scan;
}

inline const Pose2D kTruth{5.1, 3.3, 0.4};

inline PoseCellParams benchParams(int beams) {
  PoseCellParams p;
  p.max_beams = static_cast<std::size_t>(beams);
  return p;
}

/// @brief The default parameters with the paper preset's local inhibition (s_i = 0.9; off
/// by default), to time that stage.
inline PoseCellParams inhibitingParams(int beams) {
  PoseCellParams p = benchParams(beams);
  p.inhibition_coefficient = 0.9;
  return p;
}

/// @brief A network (default parameters), the same with local inhibition on, the
/// activity to restore before each iteration (a step changes it) and the scan.
struct Regime {
  PoseCellNetwork network;
  PoseCellNetwork inhibiting;
  pc::BrickField start;
  LaserScan scan;
};

inline std::unique_ptr<Regime> makeRegime(const Maze& m, int beams, const pc::BrickField& start,
                                          const LaserScan& scan) {
  auto r = std::make_unique<Regime>(Regime{PoseCellNetwork(m.field, benchParams(beams)),
                                           PoseCellNetwork(m.field, inhibitingParams(beams)), start,
                                           scan});
  return r;
}

/// @brief Tracking: a converged packet of 1 017 cells (an ellipsoid of semi-axes 7, 7, 5
/// cells, peak at the true pose) on the maze.
inline Regime& tracking(int beams) {
  static std::vector<std::unique_ptr<Regime>> cache(2048);
  auto& slot = cache[static_cast<std::size_t>(beams)];
  if (!slot) {
    PoseCellNetwork net(maze().field, benchParams(beams));
    pc::BrickField f(net.geometry());
    const pc::CellIndex3 c = net.geometry().cellOf(kTruth);
    for (int t = -5; t <= 5; ++t) {
      for (int y = -7; y <= 7; ++y) {
        for (int x = -7; x <= 7; ++x) {
          const double d2 = (x * x + y * y) / 49.0 + t * t / 25.0;
          if (d2 < 1.0) {
            f.addValue(c.ix + x, c.iy + y, c.itheta + t, static_cast<float>(std::exp(-4.5 * d2)));
          }
        }
      }
    }
    net.activity() = f;
    net.normalize();
    slot = makeRegime(maze(), beams, net.activity(), simulateScan(maze(), kTruth, beams));
  }
  return *slot;
}

/// @brief Global start: uniform over the free space of the maze (1.29 M cells) or of the
/// open 16.1 m x 12.5 m room (1.449 M cells).
inline Regime& global(int beams, bool open) {
  static std::vector<std::unique_ptr<Regime>> cache(4096);
  auto& slot = cache[static_cast<std::size_t>(beams) * 2 + (open ? 1 : 0)];
  if (!slot) {
    const Maze& m = open ? openRoom() : maze();
    PoseCellNetwork net(m.field, benchParams(beams));
    net.initializeUniform(pc::freeCells(net.geometry(), m.free));
    slot = makeRegime(m, beams, net.activity(), simulateScan(m, kTruth, beams));
  }
  return *slot;
}

/// @brief Side in cells of the square block (all 72 headings) of about `cells` cells.
inline int blockSide(double cells) {
  return std::max(1, static_cast<int>(std::lround(std::sqrt(cells / 72.0))));
}

/// @brief Scaling: uniform activity over a centred square block of the 38 m room at every
/// heading, s x s x 72 cells with s = blockSide(cells); the scan from the room's centre.
inline Regime& scaled(double cells, int beams) {
  struct Entry {
    double cells;
    int beams;
    std::unique_ptr<Regime> regime;
  };
  static std::vector<Entry> cache;
  for (Entry& e : cache) {
    if (e.cells == cells && e.beams == beams) return *e.regime;
  }
  const Maze& m = bigRoom();
  PoseCellNetwork net(m.field, benchParams(beams));
  const pc::PoseCellGeometry& g = net.geometry();
  const int s = std::min({blockSide(cells), g.nx - 4, g.ny - 4});
  std::vector<std::uint8_t> block(static_cast<std::size_t>(g.nx) * g.ny, 0);
  const int x0 = (g.nx - s) / 2;
  const int y0 = (g.ny - s) / 2;
  for (int y = y0; y < y0 + s; ++y) {
    for (int x = x0; x < x0 + s; ++x) block[static_cast<std::size_t>(y) * g.nx + x] = 1;
  }
  net.initializeUniform(block);
  const Pose2D centre{g.centerX(g.nx / 2), g.centerY(g.ny / 2), 0.4};
  cache.push_back(
      {cells, beams, makeRegime(m, beams, net.activity(), simulateScan(m, centre, beams))});
  return *cache.back().regime;
}

}  // namespace bench
