#include "bioloc/frontend/sim/world_builders.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "bioloc/core/error.hpp"
#include "sim/world_comparison.hpp"

namespace bioloc::sim {
namespace {

using test::sameWalls;

TEST(MazeWorld, IsAboutFifteenByTwelveMetres) {
  const World maze = makeMazeWorld(1);
  EXPECT_EQ(maze.name(), "maze");
  const Box2 b = maze.bounds();
  EXPECT_GE(b.x1 - b.x0, 15.1 - 1e-9);  // plus the diagonal wall's corner
  EXPECT_LE(b.x1 - b.x0, 15.2);
  EXPECT_GE(b.y1 - b.y0, 12.1 - 1e-9);  // plus the alcove
  EXPECT_LE(b.y1 - b.y0, 12.8);
  EXPECT_GT(maze.walls().size(), 30u);
}

TEST(MazeWorld, SameSeedSameLayoutOtherSeedsOtherLayouts) {
  EXPECT_TRUE(sameWalls(makeMazeWorld(5), makeMazeWorld(5)));
  int different = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    different += sameWalls(makeMazeWorld(seed), makeMazeWorld(seed + 100)) ? 0 : 1;
  }
  EXPECT_EQ(different, 5);
}

// Corridors are 1.4 m wide: from the centre of any ordinary maze cell the nearest wall
// face is 0.7 m away (or more, where the cell has no wall on any side).
TEST(MazeWorld, CorridorsAreOnePointFourMetresWide) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const World maze = makeMazeWorld(seed);
    int exactly_half = 0;
    for (int r = 2; r < 5; ++r) {
      for (int c = 0; c < 10; ++c) {
        const double d = maze.clearance(0.75 + 1.5 * c, 0.75 + 1.5 * r);
        EXPECT_GE(d, 0.7 - 1e-9);
        exactly_half += std::abs(d - 0.7) < 1e-9 ? 1 : 0;
      }
    }
    EXPECT_GT(exactly_half, 20) << "seed " << seed;
  }
}

// The two twin rooms are translated copies 7.5 m apart: seen from the same spot in each,
// every beam that does not leave through the door reads the same.
TEST(MazeWorld, TwinRoomsLookTheSameFromInside) {
  for (const std::uint64_t seed : {1u, 9u}) {
    const World maze = makeMazeWorld(seed);
    int same = 0;
    const int beams = 360;
    for (int k = 0; k < beams; ++k) {
      const double a = -std::numbers::pi + k * 2.0 * std::numbers::pi / beams;
      const double ra = maze.castRay(3.8, 9.8, a, 20.0);
      const double rb = maze.castRay(3.8 + 7.5, 9.8, a, 20.0);
      same += std::abs(ra - rb) < 1e-9 ? 1 : 0;
    }
    EXPECT_GT(same, 0.85 * beams) << "seed " << seed;
    EXPECT_LT(same, beams) << "the doors should show different corridors";
  }
}

TEST(MazeWorld, HasADiagonalWallARoundPillarAndAnAlcove) {
  const World maze = makeMazeWorld(1);
  bool diagonal = false;
  bool round = false;
  for (const auto& wall : maze.walls()) {
    round = round || wall.size() >= 8;
    for (std::size_t k = 0; k < wall.size(); ++k) {
      const Point2& a = wall[k];
      const Point2& b = wall[(k + 1) % wall.size()];
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      if (length > 2.0 && std::abs(std::abs(b.x - a.x) - std::abs(b.y - a.y)) < 1e-9) {
        diagonal = true;
      }
    }
  }
  EXPECT_TRUE(diagonal);
  EXPECT_TRUE(round);
  const auto& outline = maze.interior();
  EXPECT_TRUE(
      std::any_of(outline.begin(), outline.end(), [](const Point2& p) { return p.y > 12.0; }));
}

TEST(OfficeWorld, RoomsOffOneCorridor) {
  const World office = makeOfficeWorld(1);
  EXPECT_EQ(office.name(), "office");
  const Box2 b = office.bounds();
  EXPECT_NEAR(b.x1 - b.x0, 20.1, 1e-9);
  EXPECT_NEAR(b.y1 - b.y0, 10.1, 1e-9);
  // Looking along the corridor's centre line, the walls are the far ends.
  EXPECT_NEAR(office.castRay(0.5, 5.0, 0.0, 30.0), 19.45, 1e-9);
  EXPECT_GE(office.clearance(10.0, 5.0), 0.7 - 1e-9);  // 1.4 m between the corridor walls
  EXPECT_LT(office.clearance(10.0, 5.0), 1.5);
  // Each side has at least four rooms: count side walls crossing y = 2 and y = 8.
  for (const double y : {2.0, 8.0}) {
    int crossings = 0;
    bool inside = false;
    for (double x = 0.2; x < 19.8; x += 0.01) {
      const bool wall = office.isInsideWall(x, y);
      crossings += wall && !inside ? 1 : 0;
      inside = wall;
    }
    EXPECT_GE(crossings, 3) << "y = " << y;
  }
  EXPECT_TRUE(sameWalls(makeOfficeWorld(3), makeOfficeWorld(3)));
  EXPECT_FALSE(sameWalls(makeOfficeWorld(3), makeOfficeWorld(4)));
}

TEST(MakeWorld, ByNameAndUnknownNames) {
  const auto names = worldNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "maze"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "office"), names.end());
  for (const std::string& name : names) EXPECT_EQ(makeWorld(name, 1).name(), name);
  EXPECT_THROW((void)makeWorld("castle", 1), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
