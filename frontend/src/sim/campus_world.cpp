// The campus world: buildings, open squares, walls and poles outdoors (see world_builders.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc::sim {
namespace {

// The layout is drawn in whole decimetres, so that every face falls on a 0.1 m border: a map
// at 0.1 m or 0.05 m has no half-covered cell, and the free area is a sum of rectangles.
constexpr int kUnitsPerMetre = 10;
constexpr double kBuildingCover = 0.25;  // share of the square the obstacles aim to cover
constexpr int kFenceHalf = 1;            // the fence is 0.2 m thick and straddles the outline
constexpr int kFreeWallThickness = 3;    // free-standing walls: 0.3 m
constexpr int kPoleSide = 4;             // poles and tree trunks: 0.4 m square
constexpr double kPolesPerSquareMetre = 1.0 / 800.0;
constexpr int kBuildingAttempts = 6000;
constexpr int kAttemptsPerPole = 20;
constexpr int kAttemptsPerWall = 200;
constexpr double kShrink = 0.95;  // the square's side, when its obstacles fell short
constexpr std::uint64_t kLayoutStream = 4;

// An axis-aligned rectangle in units: [x0, x1] × [y0, y1].
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] double area() const { return static_cast<double>(x1 - x0) * (y1 - y0); }
};

// Whether a and b come closer than `gap` to each other (or overlap).
bool closerThan(const Rect& a, const Rect& b, int gap) {
  return a.x0 < b.x1 + gap && b.x0 < a.x1 + gap && a.y0 < b.y1 + gap && b.y0 < a.y1 + gap;
}

int units(double metres) { return static_cast<int>(std::lround(metres * kUnitsPerMetre)); }

// Sizes, in units, that scale with the square's side: a small campus is a yard with kiosks,
// a large one has big buildings, wide passages and large squares.
struct Scale {
  int gap = 0;  // between any two obstacles, and between an obstacle and the fence
  int building_min = 0, building_max = 0;
  int square_min = 0, square_max = 0;
  int squares = 0;
  int wall_min = 0, wall_max = 0;
  int walls = 0;
  int pole_gap = 0;
  int poles = 0;
};

Scale scaleFor(int side) {
  const double metres = static_cast<double>(side) / kUnitsPerMetre;
  Scale s;
  s.gap = units(std::clamp(metres / 15.0, 1.5, 6.0));
  s.building_min = units(std::clamp(metres / 12.0, 1.5, 8.0));
  s.building_max = units(std::clamp(metres / 4.0, 3.0, 45.0));
  s.square_min = units(std::clamp(metres / 8.0, 2.0, 30.0));
  s.square_max = units(std::clamp(metres / 4.0, 3.0, 55.0));
  s.squares = std::clamp(static_cast<int>(std::lround(metres / 80.0)), 1, 4);
  s.wall_min = units(std::clamp(metres / 6.0, 2.0, 20.0));
  s.wall_max = units(std::clamp(metres / 2.0, 3.0, 80.0));
  s.walls = metres < 30.0 ? 0 : std::clamp(static_cast<int>(std::lround(metres / 50.0)), 1, 8);
  s.pole_gap = units(1.5);
  s.poles = std::max(1, static_cast<int>(std::lround(metres * metres * kPolesPerSquareMetre)));
  return s;
}

// A building's pieces are drawn in a local frame and then turned into place, so that one
// drawing gives all four notch corners of an L and all four sides of a courtyard's entrance.
struct Orientation {
  bool transpose = false;
  bool flip_x = false;
  bool flip_y = false;
};

Rect place(Rect r, int local_w, int local_d, const Orientation& o, int x0, int y0) {
  if (o.transpose) {
    r = {r.y0, r.x0, r.y1, r.x1};
    std::swap(local_w, local_d);
  }
  if (o.flip_x) r = {local_w - r.x1, r.y0, local_w - r.x0, r.y1};
  if (o.flip_y) r = {r.x0, local_d - r.y1, r.x1, local_d - r.y0};
  return {r.x0 + x0, r.y0 + y0, r.x1 + x0, r.y1 + y0};
}

// An L: the full width along the bottom, and a narrower wing up the left (local frame).
std::vector<Rect> lShape(SimRandom& rng, int w, int d) {
  const int notch_w = rng.uniformInt(w / 3, 2 * w / 3);
  const int notch_d = rng.uniformInt(d / 3, 2 * d / 3);
  return {{0, 0, w, d - notch_d}, {0, d - notch_d, w - notch_w, d}};
}

// A ring of wings around a courtyard, entered through one gap in the bottom wing (local
// frame); empty when the footprint is too small for a courtyard 1.5 passages wide.
std::vector<Rect> courtyard(SimRandom& rng, const Scale& s, int w, int d) {
  const int wing = std::max(units(1.5), std::min(w, d) / 6);
  const int entrance = std::max(s.gap, units(3.0));
  const int inner = std::max(3 * s.gap / 2, entrance);
  if (w - 2 * wing < inner || d - 2 * wing < inner) return {};
  const int door = rng.uniformInt(wing, w - wing - entrance);
  return {{0, 0, door, wing},
          {door + entrance, 0, w, wing},
          {0, d - wing, w, d},
          {0, wing, wing, d - wing},
          {w - wing, wing, w, d - wing}};
}

// What has been laid out so far, in units.
struct Layout {
  int side = 0;                  // the square [0, side]²; the field lies above it
  std::vector<Rect> squares;     // open squares: no building or wall enters them
  std::vector<Rect> footprints;  // each obstacle's bounding box, for the gaps
  std::vector<Rect> solids;      // the pieces that become walls
  double covered = 0.0;          // units² of solids

  [[nodiscard]] bool isClear(const Rect& r, int gap, bool may_enter_squares) const {
    if (r.x0 < gap || r.y0 < gap || r.x1 > side - gap || r.y1 > side - gap) return false;
    for (const Rect& f : footprints) {
      if (closerThan(r, f, gap)) return false;
    }
    if (may_enter_squares) return true;
    return std::none_of(squares.begin(), squares.end(),
                        [&r](const Rect& q) { return closerThan(r, q, 0); });
  }
  void add(const Rect& footprint, const std::vector<Rect>& pieces) {
    footprints.push_back(footprint);
    for (const Rect& p : pieces) {
      solids.push_back(p);
      covered += p.area();
    }
  }
};

int uniformIn(SimRandom& rng, int lo, int hi) { return hi <= lo ? lo : rng.uniformInt(lo, hi); }

void drawSquares(Layout& l, const Scale& s, SimRandom& rng) {
  for (int k = 0; k < s.squares; ++k) {
    const int w = uniformIn(rng, s.square_min, s.square_max);
    const int d = uniformIn(rng, s.square_min, s.square_max);
    const int x0 = uniformIn(rng, s.gap, l.side - s.gap - w);
    const int y0 = uniformIn(rng, s.gap, l.side - s.gap - d);
    l.squares.push_back({x0, y0, x0 + w, y0 + d});
  }
}

void drawWalls(Layout& l, const Scale& s, SimRandom& rng) {
  for (int k = 0; k < s.walls; ++k) {
    for (int attempt = 0; attempt < kAttemptsPerWall; ++attempt) {
      const int length = uniformIn(rng, s.wall_min, s.wall_max);
      const bool along_x = rng.bernoulli(0.5);
      const int w = along_x ? length : kFreeWallThickness;
      const int d = along_x ? kFreeWallThickness : length;
      const int x0 = uniformIn(rng, s.gap, l.side - s.gap - w);
      const int y0 = uniformIn(rng, s.gap, l.side - s.gap - d);
      const Rect wall{x0, y0, x0 + w, y0 + d};
      if (!l.isClear(wall, s.gap, false)) continue;
      l.add(wall, {wall});
      break;
    }
  }
}

// Buildings at random places until they and the rest cover `target` units². The largest size
// drawn shrinks with the attempts, so that late buildings fill the gaps that big ones left.
void drawBuildings(Layout& l, const Scale& s, SimRandom& rng, double target) {
  for (int attempt = 0; attempt < kBuildingAttempts && l.covered < target; ++attempt) {
    const double late = static_cast<double>(attempt) / kBuildingAttempts;
    const int largest =
        s.building_min + static_cast<int>((s.building_max - s.building_min) * (1.0 - late));
    const int w = uniformIn(rng, s.building_min, largest);
    const int d = uniformIn(rng, s.building_min, largest);
    if (w > l.side - 2 * s.gap || d > l.side - 2 * s.gap) continue;
    const int x0 = rng.uniformInt(s.gap, l.side - s.gap - w);
    const int y0 = rng.uniformInt(s.gap, l.side - s.gap - d);
    const Rect where{x0, y0, x0 + w, y0 + d};
    if (!l.isClear(where, s.gap, false)) continue;
    const double kind = rng.uniform();
    Orientation o;
    o.flip_x = rng.bernoulli(0.5);
    o.flip_y = rng.bernoulli(0.5);
    std::vector<Rect> local;
    int local_w = w;
    int local_d = d;
    if (kind < 0.35) {
      local = lShape(rng, w, d);
    } else if (kind < 0.6) {
      o.transpose = rng.bernoulli(0.5);  // the entrance on any of the four sides
      if (o.transpose) std::swap(local_w, local_d);
      local = courtyard(rng, s, local_w, local_d);
    }
    if (local.empty()) local = {{0, 0, local_w, local_d}};  // a plain block
    std::vector<Rect> pieces;
    for (const Rect& r : local) pieces.push_back(place(r, local_w, local_d, o, x0, y0));
    l.add(where, pieces);
  }
}

// Poles and tree trunks anywhere but the field, squares included.
void drawPoles(Layout& l, const Scale& s, SimRandom& rng) {
  for (int k = 0; k < s.poles; ++k) {
    for (int attempt = 0; attempt < kAttemptsPerPole; ++attempt) {
      const int x0 = uniformIn(rng, s.gap, l.side - s.gap - kPoleSide);
      const int y0 = uniformIn(rng, s.gap, l.side - s.gap - kPoleSide);
      const Rect pole{x0, y0, x0 + kPoleSide, y0 + kPoleSide};
      if (!l.isClear(pole, s.pole_gap, true)) continue;
      l.add(pole, {pole});
      break;
    }
  }
}

// The whole campus's height (units), so that the free area inside the fence is `free_units`:
// the square's free part plus a field of the remaining area above it. The fence's inner half
// covers 2·side + 2·height − 4 units² of the outline.
int heightFor(const Layout& l, double free_units) {
  const double side = l.side;
  return static_cast<int>(std::lround((free_units + l.covered + 2.0 * side - 4.0) / (side - 2.0)));
}

}  // namespace

World makeCampusWorld(std::uint64_t seed, double free_area) {
  if (!(free_area >= kMinCampusArea && free_area <= kMaxCampusArea)) {
    throw ConfigError("campus free area must be in [100, 100000] m², got " +
                      std::to_string(free_area));
  }
  SimRandom rng = SimRandom::forStream(seed, kLayoutStream);
  const double free_units = free_area * kUnitsPerMetre * kUnitsPerMetre;
  double side_units = std::sqrt(free_units / (1.0 - kBuildingCover));
  Layout layout;
  int height = 0;
  // A square whose obstacles fall short of the cover would leave more free area than asked;
  // a smaller square needs less cover, and one below the free area needs none.
  for (;;) {
    layout = Layout{};
    layout.side = static_cast<int>(std::lround(side_units));
    const Scale scale = scaleFor(layout.side);
    drawSquares(layout, scale, rng);
    drawWalls(layout, scale, rng);
    const double poles_area = scale.poles * kPoleSide * kPoleSide;
    const double target = static_cast<double>(layout.side) * layout.side - free_units - poles_area;
    drawBuildings(layout, scale, rng, target);
    drawPoles(layout, scale, rng);
    height = heightFor(layout, free_units);
    if (height >= layout.side) break;
    side_units *= kShrink;
  }

  constexpr double u = kUnitsPerMetre;
  const double w = layout.side / u;
  const double h = height / u;
  World world("campus", {{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}});
  const double f = kFenceHalf / u;
  world.addBox({-f, -f, w + f, f});
  world.addBox({-f, h - f, w + f, h + f});
  world.addBox({-f, f, f, h - f});
  world.addBox({w - f, f, w + f, h - f});
  for (const Rect& r : layout.solids) world.addBox({r.x0 / u, r.y0 / u, r.x1 / u, r.y1 / u});
  return world;
}

}  // namespace bioloc::sim
