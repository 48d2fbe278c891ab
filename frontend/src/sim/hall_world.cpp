// The hall world: four rotated copies of one quadrant and one cue (see world_builders.hpp).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc::sim {
namespace {

// The layout is drawn in whole units of 0.05 m and rotated in units, so the four copies get
// bit-identical coordinates (a rotation in metres would round differently per copy) and
// every face falls on a multiple of 0.05 m.
constexpr int kUnitsPerMetre = 20;
constexpr int kSide = 280;            // the hall: 14 m × 14 m
constexpr int kHalfWall = 1;          // walls 0.1 m thick
constexpr int kRoom = 80;             // corner rooms: 4 m × 4 m between wall centres
constexpr int kDoor = 20;             // 1 m clear
constexpr int kDesk[2] = {12, 24};    // 0.6 m × 1.2 m, against the room's outer wall
constexpr int kPartitionLength = 30;  // 1.5 m stub wall off each side wall
constexpr int kPillarHalf = 3;        // 0.3 m square pillars round the centre
constexpr int kCueSize = 8;           // the cue: a 0.4 m box in one room
constexpr int kCueDoorGap = 10;       // 0.5 m between the cue and the door
constexpr int kCueCornerGap = 4;      // 0.2 m between the cue and the room's corner
constexpr std::uint64_t kLayoutStream = 3;

struct UnitBox {
  int x0, y0, x1, y1;
};

// A quarter turn counter-clockwise about the hall's centre: (x, y) -> (side - y, x).
UnitBox quarterTurn(const UnitBox& b) { return {kSide - b.y1, b.x0, kSide - b.y0, b.x1}; }

UnitBox turned(UnitBox b, int quarter_turns) {
  for (int k = 0; k < quarter_turns; ++k) b = quarterTurn(b);
  return b;
}

Box2 inMetres(const UnitBox& b) {
  constexpr double u = kUnitsPerMetre;
  return {b.x0 / u, b.y0 / u, b.x1 / u, b.y1 / u};
}

std::vector<Point2> polygonOf(const Box2& b) {
  return {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
}

// What the seed draws; everything but the cue is repeated in all four quadrants.
struct HallLayout {
  int door = 0;       // lower jamb of the room's door, in its wall facing +x
  int desk = 0;       // lower end of the desk along the room's outer wall x = 0
  int partition = 0;  // x of the stub wall off the side wall y = 0
  int pillar_x = 0;   // pillar centre relative to the hall's centre
  int pillar_y = 0;
  int cue_room = 0;  // 0..3: quarter turns from the bottom-left room
  int cue_y = 0;     // lower end of the cue, against the inside of the door's wall
};

HallLayout drawLayout(SimRandom& rng) {
  HallLayout l;
  l.door = rng.uniformInt(10, kRoom - kHalfWall - kDoor - 10);
  l.desk = rng.uniformInt(30, kRoom - kHalfWall - kDesk[1] - 4);
  l.partition = rng.uniformInt(110, 170);
  l.pillar_x = rng.uniformInt(30, 50);
  l.pillar_y = rng.uniformInt(0, 20);
  l.cue_room = rng.uniformInt(0, 3);
  // Beside the door, inside: rays from the hall would have to come in nearly along the wall,
  // so the cue is seen from its room and just outside the door only. It keeps 0.5 m from the
  // door and 0.2 m from the corner, below or above the door, wherever there is room.
  const int first_below = kHalfWall + kCueCornerGap;
  const int below = std::max(0, l.door - kCueDoorGap - kCueSize - first_below + 1);
  const int first_above = l.door + kDoor + kCueDoorGap;
  const int above = std::max(0, kRoom - kHalfWall - kCueCornerGap - kCueSize - first_above + 1);
  const int slot = rng.uniformInt(0, below + above - 1);
  l.cue_y = slot < below ? first_below + slot : first_above + (slot - below);
  return l;
}

// One quadrant: the bottom side wall, the bottom-left room with its door and desk, the stub
// wall and one pillar.
std::vector<UnitBox> quadrant(const HallLayout& l) {
  const int h = kHalfWall;
  const int c = kSide / 2;
  return {
      {-h, -h, kSide + h, h},                                   // side wall y = 0
      {0, kRoom - h, kRoom + h, kRoom + h},                     // room wall y = 4 m
      {kRoom - h, 0, kRoom + h, l.door},                        // room wall x = 4 m, below the door
      {kRoom - h, l.door + kDoor, kRoom + h, kRoom + h},        // ...and above it
      {h, l.desk, h + kDesk[0], l.desk + kDesk[1]},             // desk against the side wall x = 0
      {l.partition - h, 0, l.partition + h, kPartitionLength},  // stub wall
      {c + l.pillar_x - kPillarHalf, c + l.pillar_y - kPillarHalf, c + l.pillar_x + kPillarHalf,
       c + l.pillar_y + kPillarHalf},
  };
}

}  // namespace

World makeHallWorld(std::uint64_t seed) {
  SimRandom rng = SimRandom::forStream(seed, kLayoutStream);
  const HallLayout layout = drawLayout(rng);
  const double side = static_cast<double>(kSide) / kUnitsPerMetre;
  World world("hall", {{0.0, 0.0}, {side, 0.0}, {side, side}, {0.0, side}});
  for (int turn = 0; turn < 4; ++turn) {
    for (const UnitBox& box : quadrant(layout)) world.addBox(inMetres(turned(box, turn)));
  }
  const UnitBox cue{kRoom - kHalfWall - kCueSize, layout.cue_y, kRoom - kHalfWall,
                    layout.cue_y + kCueSize};
  world.addCue(polygonOf(inMetres(turned(cue, layout.cue_room))));
  return world;
}

}  // namespace bioloc::sim
