#include "core/posecell/synthetic_world.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace bioloc::posecell::synthetic {

namespace {

// The L-room's walls, shifted `dx` metres along x, marked in `occupied`.
void markLRoom(Grid2D<std::uint8_t>& occupied, double dx) {
  const GridGeometry& geo = occupied.geometry;
  auto solid = [&](double x0, double y0, double x1, double y1) {
    for (int iy = 0; iy < geo.height; ++iy) {
      for (int ix = 0; ix < geo.width; ++ix) {
        const double x = geo.cellCenterX(ix) - dx;
        const double y = geo.cellCenterY(iy);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1) occupied.at(ix, iy) = 1;
      }
    }
  };
  solid(0.0, 0.0, 8.0, 0.1);  // outer walls
  solid(0.0, 4.9, 8.0, 5.0);
  solid(0.0, 0.0, 0.1, 5.0);
  solid(7.9, 0.0, 8.0, 5.0);
  solid(5.5, 3.0, 8.0, 5.0);  // the solid corner that makes the L
  solid(2.0, 1.4, 2.4, 2.0);  // pillar
  solid(4.0, 3.5, 4.1, 4.9);  // wall stub from the top
  solid(6.5, 0.1, 6.6, 1.0);  // stub from the bottom
}

// Free mask and brute-force likelihood field of the occupancy already in `w`.
void deriveFreeAndField(SyntheticWorld& w, double field_sigma) {
  const GridGeometry& geo = w.occupied.geometry;
  w.free = Grid2D<std::uint8_t>(geo, 0);
  std::vector<std::pair<double, double>> walls;
  for (int iy = 0; iy < geo.height; ++iy) {
    for (int ix = 0; ix < geo.width; ++ix) {
      if (w.occupied.at(ix, iy) != 0) {
        walls.emplace_back(geo.cellCenterX(ix), geo.cellCenterY(iy));
      } else {
        w.free.at(ix, iy) = 1;
      }
    }
  }
  w.field.values = Grid2D<float>(geo, 0.0f);
  w.field.outside_value = 0.0f;
  for (int iy = 0; iy < geo.height; ++iy) {
    for (int ix = 0; ix < geo.width; ++ix) {
      const double x = geo.cellCenterX(ix);
      const double y = geo.cellCenterY(iy);
      double d2 = std::numeric_limits<double>::infinity();
      for (const auto& [wx, wy] : walls)
        d2 = std::min(d2, (wx - x) * (wx - x) + (wy - y) * (wy - y));
      w.field.values.at(ix, iy) =
          static_cast<float>(std::exp(-d2 / (2.0 * field_sigma * field_sigma)));
    }
  }
}

}  // namespace

SyntheticWorld makeLRoom(double field_sigma) {
  GridGeometry geo;
  geo.resolution = 0.05;
  geo.width = 160;
  geo.height = 100;
  SyntheticWorld w;
  w.occupied = Grid2D<std::uint8_t>(geo, 0);
  markLRoom(w.occupied, 0.0);
  deriveFreeAndField(w, field_sigma);
  return w;
}

SyntheticWorld makeTwinLRooms(double field_sigma) {
  GridGeometry geo;
  geo.resolution = 0.05;
  geo.width = 360;  // 0.5 m, a room, 1 m, a room, 0.5 m
  geo.height = 100;
  SyntheticWorld w;
  w.occupied = Grid2D<std::uint8_t>(geo, 0);
  markLRoom(w.occupied, kTwinOffset);
  markLRoom(w.occupied, kTwinOffset + kTwinShift);
  deriveFreeAndField(w, field_sigma);
  return w;
}

LaserScan simulateScan(const SyntheticWorld& world, const Pose2D& pose, int beams, double noise,
                       std::mt19937& rng) {
  LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = 2.0 * std::numbers::pi / beams;
  scan.range_min = 0.05;
  scan.range_max = 12.0;
  std::normal_distribution<double> gauss(0.0, 1.0);
  const GridGeometry& g = world.occupied.geometry;
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta + scan.angle(static_cast<std::size_t>(i));
    float range = std::numeric_limits<float>::infinity();
    for (double r = 0.0; r < scan.range_max; r += 0.01) {
      const CellIndex c = g.worldToCell(pose.x + r * std::cos(a), pose.y + r * std::sin(a));
      if (!g.contains(c) || world.occupied.at(c.ix, c.iy) != 0) {
        range = static_cast<float>(r + noise * gauss(rng));
        break;
      }
    }
    scan.ranges.push_back(range);
  }
  return scan;
}

LikelihoodGrid flatGrid(double size_m) {
  GridGeometry geo;
  geo.resolution = 0.05;
  geo.width = static_cast<int>(size_m / geo.resolution);
  geo.height = geo.width;
  LikelihoodGrid grid;
  grid.values = Grid2D<float>(geo, 0.5f);
  return grid;
}

}  // namespace bioloc::posecell::synthetic
