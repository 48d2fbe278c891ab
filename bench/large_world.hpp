#pragma once

// A deterministic campus-sized map for the setup and tracking benchmarks (bench/large_map.cpp)
// and the end-to-end case they can write: 5500 x 5500 cells at 0.05 m (275 m square, 30 M
// cells), mostly free, with buildings, long walls and posts, built in memory from integer
// arithmetic only (the same bits on every machine), without the simulator.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/maps/ray_caster.hpp"

namespace bench {

/// @brief Cells along each side of the large map.
inline constexpr int kLargeMapCells = 5500;
/// @brief Metres per cell.
inline constexpr double kLargeMapResolution = 0.05;
/// @brief Cells per city block (25 m); streets run along the block boundaries.
inline constexpr int kBlockCells = 500;

/// @brief A small deterministic generator (SplitMix64), so the map is the same everywhere.
class LayoutRandom {
 public:
  explicit LayoutRandom(std::uint64_t seed) : state_(seed) {}
  /// @brief A value in [lo, hi] (inclusive).
  int uniform(int lo, int hi) {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    z ^= z >> 31U;
    return lo + static_cast<int>(z % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::uint64_t state_;
};

/// @brief Sets the cells [x0, x1) x [y0, y1), clipped to the map.
inline void fillCells(bioloc::OccupancyGrid& map, int x0, int y0, int x1, int y1,
                      bioloc::Occupancy value) {
  const bioloc::GridGeometry& g = map.geometry();
  for (int iy = std::max(0, y0); iy < std::min(g.height, y1); ++iy) {
    for (int ix = std::max(0, x0); ix < std::min(g.width, x1); ++ix) map.set(ix, iy, value);
  }
}

/// @brief A building: a 0.2 m thick outline with unknown inside (as a LiDAR map sees it),
/// with a door gap on its south side.
inline void addBuilding(bioloc::OccupancyGrid& map, int x0, int y0, int x1, int y1) {
  constexpr int kWall = 4;
  fillCells(map, x0, y0, x1, y1, bioloc::Occupancy::Occupied);
  fillCells(map, x0 + kWall, y0 + kWall, x1 - kWall, y1 - kWall, bioloc::Occupancy::Unknown);
  const int door = (x0 + x1) / 2;
  fillCells(map, door - 20, y0, door + 20, y0 + kWall, bioloc::Occupancy::Free);
}

/// @brief The large map: free streets every 25 m; in each block a building of 8..18 m a
/// side, except every fifth block, an open square with posts; every fourth street a long
/// wall with gaps; a 0.2 m outer wall.
inline bioloc::OccupancyGrid makeLargeMap() {
  bioloc::GridGeometry g;
  g.resolution = kLargeMapResolution;
  g.width = kLargeMapCells;
  g.height = kLargeMapCells;
  bioloc::OccupancyGrid map(g, bioloc::Occupancy::Free);
  LayoutRandom random(17);
  const int blocks = kLargeMapCells / kBlockCells;
  for (int by = 0; by < blocks; ++by) {
    for (int bx = 0; bx < blocks; ++bx) {
      const int x0 = bx * kBlockCells;
      const int y0 = by * kBlockCells;
      if ((bx * 7 + by * 3) % 5 == 0) {
        for (int k = 0; k < 12; ++k) {  // posts of 0.3 m in an open square
          const int px = x0 + random.uniform(100, 394);
          const int py = y0 + random.uniform(100, 394);
          fillCells(map, px, py, px + 6, py + 6, bioloc::Occupancy::Occupied);
        }
        continue;
      }
      // Streets keep 3.5 m on each side of the block boundary.
      const int w = random.uniform(160, 360);
      const int h = random.uniform(160, 360);
      const int ox = x0 + 70 + random.uniform(0, 360 - w);
      const int oy = y0 + 70 + random.uniform(0, 360 - h);
      addBuilding(map, ox, oy, ox + w, oy + h);
    }
  }
  // Long walls, 1.5 m north of every fourth street, with a 4 m gap every 30 m.
  for (int by = 4; by < blocks; by += 4) {
    const int y = by * kBlockCells + 30;
    for (int x = 0; x < kLargeMapCells; x += 600) {
      fillCells(map, x, y, x + 520, y + 4, bioloc::Occupancy::Occupied);
    }
  }
  fillCells(map, 0, 0, kLargeMapCells, 4, bioloc::Occupancy::Occupied);
  fillCells(map, 0, kLargeMapCells - 4, kLargeMapCells, kLargeMapCells,
            bioloc::Occupancy::Occupied);
  fillCells(map, 0, 0, 4, kLargeMapCells, bioloc::Occupancy::Occupied);
  fillCells(map, kLargeMapCells - 4, 0, kLargeMapCells, kLargeMapCells,
            bioloc::Occupancy::Occupied);
  return map;
}

/// @brief Where the robot drives: along the street at y = 125 m, heading +x, from x = 30 m
/// in steps of `step` metres.
inline bioloc::Pose2D streetPose(int k, double step) { return {30.0 + k * step, 125.0, 0.0}; }

/// @brief A 360-beam scan of the map from a pose (exact grid ray casts, no noise), up to
/// range_max metres; beams that hit nothing are invalid (range_max).
inline bioloc::LaserScan castScan(const bioloc::OccupancyGrid& map, const bioloc::Pose2D& pose,
                                  double range_max) {
  constexpr int kBeams = 360;
  bioloc::LaserScan scan;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = 2.0 * std::numbers::pi / kBeams;
  scan.range_min = 0.05;
  scan.range_max = range_max;
  scan.ranges.resize(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const double angle = pose.theta + scan.angle_min + i * scan.angle_increment;
    scan.ranges[static_cast<std::size_t>(i)] =
        static_cast<float>(bioloc::castRay(map, pose.x, pose.y, angle, range_max));
  }
  return scan;
}

}  // namespace bench
