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

/// Where the first room of makeTwinLRooms() starts along x, metres.
inline constexpr double kTwinOffset = 0.5;
/// How far the second room lies from the first along x, metres: a whole number of pose
/// cells at the default 0.1 m.
inline constexpr double kTwinShift = 9.0;

/// An 18 m x 5 m grid at 0.05 m holding two closed copies of the L-room side by side
/// (kTwinOffset from the left edge, kTwinShift apart, 1 m of open space between them):
/// every scan in one fits the other equally well, also beyond the walls, where a room
/// at the grid's edge would read the outside value and its twin the other room's wall.
SyntheticWorld makeTwinLRooms(double field_sigma = 0.1);

/// A scan of `beams` beams over 360 degrees from `pose` (sensor at the robot origin),
/// ray-marched on the occupancy; Gaussian range noise of `noise` metres.
LaserScan simulateScan(const SyntheticWorld& world, const Pose2D& pose, int beams, double noise,
                       std::mt19937& rng);

/// A square likelihood grid of side size_m at 0.05 m, 0.5 everywhere: scans cannot tell
/// any pose from another, so only the network's own dynamics move the activity.
LikelihoodGrid flatGrid(double size_m);

}  // namespace bioloc::posecell::synthetic
