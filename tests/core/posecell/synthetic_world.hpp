#pragma once

// A synthetic asymmetric L-shaped room for end-to-end tests: occupancy, brute-force
// likelihood fields, free mask and ray-marched scans.

#include <cstdint>
#include <random>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc::posecell::synthetic {

struct SyntheticWorld {
  Grid2D<std::uint8_t> occupied;  // 1 = wall
  Grid2D<std::uint8_t> free;      // 1 = free space inside the room
  LikelihoodGrid field;           // exp(-d^2 / 2 sigma^2), brute-force distances
};

/// An 8 m x 5 m grid at 0.05 m: an L-shaped room (the top-right corner is solid) with a
/// pillar and a wall stub, so no pose but the true one explains a scan.
SyntheticWorld makeLRoom(double field_sigma = 0.1);

/// A scan of `beams` beams over 360 degrees from `pose` (sensor at the robot origin),
/// ray-marched on the occupancy; Gaussian range noise of `noise` metres.
LaserScan simulateScan(const SyntheticWorld& world, const Pose2D& pose, int beams, double noise,
                       std::mt19937& rng);

}  // namespace bioloc::posecell::synthetic
