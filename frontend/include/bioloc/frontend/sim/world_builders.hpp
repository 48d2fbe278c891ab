#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bioloc/frontend/sim/world.hpp"

namespace bioloc::sim {

/// @brief Wall thickness of the built-in worlds, metres. Wall faces fall on 0.05 m borders so
/// that a 0.05 m raster of the world has no half-covered cells.
inline constexpr double kWallThickness = 0.1;

/// @brief The maze, after the paper's simulated maze: 15 m × 12 m of 1.5 m maze cells
/// (corridors 1.4 m wide between 0.1 m walls), generated from `seed` (Kruskal on the cells,
/// then some extra openings so that there are loops).
///
/// Fixed features, whatever the seed: two identical 3 m × 3 m rooms with a pillar in the
/// middle and one door at the same place (a translated copy, so a LiDAR cannot tell them
/// apart from inside), a 4.5 m × 3 m hall with a square and a round pillar, and a room whose
/// outer corner is cut by a diagonal wall. The seed also moves an alcove along the top wall.
World makeMazeWorld(std::uint64_t seed);

/// @brief An office floor: 20 m × 10 m, a corridor 1.4 m wide through the middle with rooms of
/// 3–6 m width on both sides, each with a 1 m door at a seeded place and sometimes a desk
/// against its back wall.
World makeOfficeWorld(std::uint64_t seed);

/// @brief A symmetric hall: 14 m × 14 m with 4-fold rotational symmetry about its centre, so
/// that a LiDAR cannot tell four rotated poses apart, but for one cue.
///
/// One quadrant is turned by 0°, 90°, 180° and 270°: a 4 m × 4 m corner room with a 1 m door
/// in the wall that faces along the side and a 0.6 m × 1.2 m desk against the outer wall, a
/// 1.5 m stub wall off the side wall and a 0.3 m square pillar 1.5–2.7 m from the centre. The
/// seed moves the door, the desk, the stub wall and the pillar (alike in all four copies).
/// The cue, a 0.4 m box (World::addCue) inside one room against the wall with the door, is the
/// only asymmetric object: it is seen from that room and from just outside its door. The seed
/// picks its room and its place beside the door.
World makeHallWorld(std::uint64_t seed);

/// @brief The smallest free area makeCampusWorld() accepts, m².
inline constexpr double kMinCampusArea = 1e2;
/// @brief The largest free area makeCampusWorld() accepts, m².
inline constexpr double kMaxCampusArea = 1e5;
/// @brief The campus's free area when none is given, m².
inline constexpr double kDefaultCampusArea = 1e4;

/// @brief A campus outdoors: a fenced square of buildings, open squares, long walls and
/// small obstacles (poles, tree trunks), plus an open field along the top, whose free area
/// is `free_area` m² (to the nearest 0.1 m strip of the field).
///
/// Everything is drawn from `seed`: buildings of varied sizes (rectangles, L shapes and
/// ring-shaped ones around a courtyard with one entrance), one to four open squares that no
/// building enters, free-standing walls 0.3 m thick, and poles 0.4 m square. Building sizes,
/// the gaps between obstacles and the squares scale with the map, so that a 10 m × 10 m
/// campus is a yard with kiosks and a 10⁵ m² one has buildings of up to 45 m between passages
/// of 6 m. All faces lie on multiples of 0.1 m. Throws ConfigError unless free_area is in
/// [kMinCampusArea, kMaxCampusArea].
World makeCampusWorld(std::uint64_t seed, double free_area = kDefaultCampusArea);

/// @brief The names makeWorld() accepts.
std::vector<std::string> worldNames();

/// @brief The built-in world called `name`; throws ConfigError for an unknown name, or for
/// a `free_area` given for another world than the campus (the only one whose size varies).
World makeWorld(std::string_view name, std::uint64_t seed,
                std::optional<double> free_area = std::nullopt);

}  // namespace bioloc::sim
