// The maze world: a braided grid maze with fixed landmark features (see world_builders.hpp).
#include <cmath>
#include <cstddef>
#include <numbers>
#include <numeric>
#include <utility>
#include <vector>

#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"

namespace bioloc::sim {
namespace {

constexpr int kCols = 10;
constexpr int kRows = 8;
constexpr double kPitch = 1.5;  // metres per maze cell
constexpr double kWidth = kCols * kPitch;
constexpr double kHeight = kRows * kPitch;
constexpr double kExtraOpening = 0.12;  // chance that a wall left by Kruskal is removed (loops)
constexpr std::uint64_t kLayoutStream = 1;

// The diagonal wall cuts the bottom-right corner from (kChamferX, 0) to (kWidth, kChamferY).
constexpr double kChamferX = 12.75;
constexpr double kChamferY = kWidth - kChamferX;

// Alcove in the top wall: its width and depth (metres) and its offset inside its maze column.
constexpr double kAlcoveWidth = 0.9;
constexpr double kAlcoveDepth = 0.6;
constexpr double kAlcoveOffset = 0.3;

struct CellRect {
  int c0, r0, c1, r1;  // inclusive
  [[nodiscard]] bool contains(int c, int r) const {
    return c >= c0 && c <= c1 && r >= r0 && r <= r1;
  }
};

// Two translated copies; each has one door in its bottom wall below its bottom-left cell.
constexpr CellRect kTwinA{1, 5, 2, 6};
constexpr CellRect kTwinB{6, 5, 7, 6};
constexpr CellRect kPillarHall{3, 0, 5, 1};
constexpr CellRect kDiagonalRoom{8, 0, 9, 1};
constexpr CellRect kOpenRegions[] = {kTwinA, kTwinB, kPillarHall, kDiagonalRoom};

// An edge between cell (c, r) and its right (horizontal == false) or upper neighbour.
struct Edge {
  int c, r;
  bool up;
  [[nodiscard]] int otherC() const { return up ? c : c + 1; }
  [[nodiscard]] int otherR() const { return up ? r + 1 : r; }
};

int cellId(int c, int r) { return r * kCols + c; }

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int a) {
    while (parent_[static_cast<std::size_t>(a)] != a) {
      a = parent_[static_cast<std::size_t>(a)] =
          parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(a)])];
    }
    return a;
  }
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[static_cast<std::size_t>(b)] = a;
    return true;
  }

 private:
  std::vector<int> parent_;
};

bool isTwinDoor(const Edge& e) {
  for (const CellRect& room : {kTwinA, kTwinB}) {
    if (e.up && e.c == room.c0 && e.r == room.r0 - 1) return true;
  }
  return false;
}

// Whether an edge lies inside one open region (no wall there, ever).
bool isInsideRegion(const Edge& e) {
  for (const CellRect& region : kOpenRegions) {
    if (region.contains(e.c, e.r) && region.contains(e.otherC(), e.otherR())) return true;
  }
  return false;
}

// Whether an edge is on a twin room's border: those stay walls (except the door) so that the
// two rooms look the same from inside.
bool isTwinBorder(const Edge& e) {
  for (const CellRect& room : {kTwinA, kTwinB}) {
    if (room.contains(e.c, e.r) != room.contains(e.otherC(), e.otherR())) return true;
  }
  return false;
}

// open[edge] after Kruskal and braiding, indexed by vertical/horizontal edge arrays.
struct MazeEdges {
  std::vector<bool> right_open;  // (c, r) to (c + 1, r), index r * (kCols - 1) + c
  std::vector<bool> up_open;     // (c, r) to (c, r + 1), index r * kCols + c
};

MazeEdges carveMaze(SimRandom& rng) {
  MazeEdges open{std::vector<bool>((kCols - 1) * kRows, false),
                 std::vector<bool>(kCols * (kRows - 1), false)};
  auto setOpen = [&open](const Edge& e) {
    if (e.up) {
      open.up_open[static_cast<std::size_t>(e.r * kCols + e.c)] = true;
    } else {
      open.right_open[static_cast<std::size_t>(e.r * (kCols - 1) + e.c)] = true;
    }
  };
  DisjointSets sets(kCols * kRows);
  std::vector<Edge> candidates;
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      for (const bool up : {false, true}) {
        if ((up && r + 1 >= kRows) || (!up && c + 1 >= kCols)) continue;
        const Edge e{c, r, up};
        if (isInsideRegion(e) || isTwinDoor(e)) {
          setOpen(e);
          sets.unite(cellId(e.c, e.r), cellId(e.otherC(), e.otherR()));
        } else if (!isTwinBorder(e)) {
          candidates.push_back(e);
        }
      }
    }
  }
  // Fisher–Yates with our own generator, then Kruskal: a random spanning tree of the cells.
  for (std::size_t i = candidates.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(i) - 1));
    std::swap(candidates[i - 1], candidates[j]);
  }
  std::vector<Edge> closed;
  for (const Edge& e : candidates) {
    if (sets.unite(cellId(e.c, e.r), cellId(e.otherC(), e.otherR()))) {
      setOpen(e);
    } else {
      closed.push_back(e);
    }
  }
  for (const Edge& e : closed) {
    if (rng.bernoulli(kExtraOpening)) setOpen(e);
  }
  return open;
}

// Adds the inner maze walls, merging runs of closed edges on one grid line into one wall.
void addMazeWalls(World& world, const MazeEdges& open) {
  // Vertical lines x = (c + 1) · pitch between columns c and c + 1.
  for (int c = 0; c + 1 < kCols; ++c) {
    int run_start = -1;
    for (int r = 0; r <= kRows; ++r) {
      const bool closed =
          r < kRows && !open.right_open[static_cast<std::size_t>(r * (kCols - 1) + c)];
      if (closed && run_start < 0) run_start = r;
      if (!closed && run_start >= 0) {
        const double x = (c + 1) * kPitch;
        world.addThickSegment({x, run_start * kPitch}, {x, r * kPitch}, kWallThickness);
        run_start = -1;
      }
    }
  }
  // Horizontal lines y = (r + 1) · pitch between rows r and r + 1.
  for (int r = 0; r + 1 < kRows; ++r) {
    int run_start = -1;
    for (int c = 0; c <= kCols; ++c) {
      const bool closed = c < kCols && !open.up_open[static_cast<std::size_t>(r * kCols + c)];
      if (closed && run_start < 0) run_start = c;
      if (!closed && run_start >= 0) {
        const double y = (r + 1) * kPitch;
        world.addThickSegment({run_start * kPitch, y}, {c * kPitch, y}, kWallThickness);
        run_start = -1;
      }
    }
  }
}

void addSquarePillar(World& world, double cx, double cy, double half) {
  world.addBox({cx - half, cy - half, cx + half, cy + half});
}

void addRoundPillar(World& world, double cx, double cy, double radius) {
  std::vector<Point2> polygon;
  constexpr int kSides = 12;
  for (int k = 0; k < kSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kSides;
    polygon.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
  }
  world.addWall(std::move(polygon));
}

}  // namespace

World makeMazeWorld(std::uint64_t seed) {
  SimRandom rng = SimRandom::forStream(seed, kLayoutStream);
  const MazeEdges open = carveMaze(rng);
  const int alcove_column = rng.uniformInt(0, kCols - 1);
  const double alcove_x0 = alcove_column * kPitch + kAlcoveOffset;
  const double alcove_x1 = alcove_x0 + kAlcoveWidth;
  const double top_y = kHeight + kAlcoveDepth;

  World world("maze", {{0.0, 0.0},
                       {kChamferX, 0.0},
                       {kWidth, kChamferY},
                       {kWidth, kHeight},
                       {alcove_x1, kHeight},
                       {alcove_x1, top_y},
                       {alcove_x0, top_y},
                       {alcove_x0, kHeight},
                       {0.0, kHeight}});
  // Outer walls straddle the interior outline.
  world.addThickSegment({0.0, 0.0}, {kChamferX, 0.0}, kWallThickness);
  world.addThickSegment({kChamferX, 0.0}, {kWidth, kChamferY}, kWallThickness);
  world.addThickSegment({kWidth, kChamferY}, {kWidth, kHeight}, kWallThickness);
  world.addThickSegment({alcove_x1, kHeight}, {kWidth, kHeight}, kWallThickness);
  world.addThickSegment({alcove_x1, kHeight}, {alcove_x1, top_y}, kWallThickness);
  world.addThickSegment({alcove_x0, top_y}, {alcove_x1, top_y}, kWallThickness);
  world.addThickSegment({alcove_x0, kHeight}, {alcove_x0, top_y}, kWallThickness);
  world.addThickSegment({0.0, kHeight}, {alcove_x0, kHeight}, kWallThickness);
  world.addThickSegment({0.0, 0.0}, {0.0, kHeight}, kWallThickness);
  addMazeWalls(world, open);

  // Landmarks: the same pillar in the middle of each twin room, two different ones in the hall.
  for (const CellRect& room : {kTwinA, kTwinB}) {
    addSquarePillar(world, (room.c0 + 1) * kPitch, (room.r0 + 1) * kPitch, 0.15);
  }
  addSquarePillar(world, 4 * kPitch, kPitch, 0.15);
  addRoundPillar(world, 5 * kPitch, kPitch, 0.2);
  return world;
}

}  // namespace bioloc::sim
