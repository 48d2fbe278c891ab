// The office world: rooms off one corridor (see world_builders.hpp).
#include <algorithm>
#include <cstddef>
#include <vector>

#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc::sim {
namespace {

constexpr double kWidth = 20.0;
constexpr double kHeight = 10.0;
constexpr double kCorridorLow = 4.25;   // centre line of the corridor's lower wall
constexpr double kCorridorHigh = 5.75;  // centre line of its upper wall
constexpr double kDoorWidth = 1.1;      // between the wall centre lines: 1 m clear
constexpr double kDeskChance = 0.6;
constexpr std::uint64_t kLayoutStream = 2;

// Splits [0, kWidth] into rooms 3–4.5 m wide in 0.5 m steps; the last one takes the rest
// (3–6 m).
std::vector<double> roomBorders(SimRandom& rng) {
  std::vector<double> borders{0.0};
  for (;;) {
    const double rest = kWidth - borders.back();
    const int max_halves = std::min(9, static_cast<int>((rest - 3.0) / 0.5 + 1e-9));
    if (rest <= 4.5 || max_halves < 6) break;
    borders.push_back(borders.back() + 0.5 * rng.uniformInt(6, max_halves));
  }
  borders.push_back(kWidth);
  return borders;
}

// One row of rooms between y = wall_y (the corridor wall) and y = back_y (the outer wall).
void addRoomRow(World& world, SimRandom& rng, double wall_y, double back_y) {
  const std::vector<double> borders = roomBorders(rng);
  const double h = 0.5 * kWallThickness;
  double wall_start = 0.0;  // where the corridor wall's current piece starts
  for (std::size_t i = 0; i + 1 < borders.size(); ++i) {
    const double x0 = borders[i];
    const double x1 = borders[i + 1];
    if (i > 0) world.addThickSegment({x0, wall_y}, {x0, back_y}, kWallThickness);
    // A door at least 0.4 m from the room's side walls, on a 0.05 m step.
    const int slots = static_cast<int>((x1 - x0 - kDoorWidth - 0.8) / 0.05 + 0.5);
    const double door_x0 = x0 + 0.4 + 0.05 * rng.uniformInt(0, slots);
    world.addThickSegment({wall_start, wall_y}, {door_x0, wall_y}, kWallThickness);
    wall_start = door_x0 + kDoorWidth;
    if (rng.bernoulli(kDeskChance)) {
      // A 1.2 m × 0.6 m desk against the back wall, clear of the side walls.
      const int desk_slots = static_cast<int>((x1 - x0 - 1.2 - 0.6) / 0.05 + 0.5);
      const double dx0 = x0 + 0.3 + 0.05 * rng.uniformInt(0, desk_slots);
      const double inner = back_y > wall_y ? back_y - h : back_y + h;
      const double outer = back_y > wall_y ? inner - 0.6 : inner + 0.6;
      world.addBox({dx0, std::min(inner, outer), dx0 + 1.2, std::max(inner, outer)});
    }
  }
  world.addThickSegment({wall_start, wall_y}, {kWidth, wall_y}, kWallThickness);
}

}  // namespace

World makeOfficeWorld(std::uint64_t seed) {
  SimRandom rng = SimRandom::forStream(seed, kLayoutStream);
  World world("office", {{0.0, 0.0}, {kWidth, 0.0}, {kWidth, kHeight}, {0.0, kHeight}});
  world.addThickSegment({0.0, 0.0}, {kWidth, 0.0}, kWallThickness);
  world.addThickSegment({kWidth, 0.0}, {kWidth, kHeight}, kWallThickness);
  world.addThickSegment({0.0, kHeight}, {kWidth, kHeight}, kWallThickness);
  world.addThickSegment({0.0, 0.0}, {0.0, kHeight}, kWallThickness);
  addRoomRow(world, rng, kCorridorLow, 0.0);
  addRoomRow(world, rng, kCorridorHigh, kHeight);
  return world;
}

}  // namespace bioloc::sim
