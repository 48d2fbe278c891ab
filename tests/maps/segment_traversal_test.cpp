#include "bioloc/maps/segment_traversal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace bioloc {
namespace {

using Cells = std::vector<CellIndex>;

Cells traverse(const GridGeometry& g, double x0, double y0, double x1, double y1) {
  Cells cells;
  traverseSegment(g, x0, y0, x1, y1, [&](CellIndex c) { cells.push_back(c); });
  return cells;
}

// Unit cells with the origin at 0 make the expected cells easy to read off a sketch.
const GridGeometry kUnit{0.0, 0.0, 1.0, 5, 4};

TEST(SegmentTraversalTest, AlongARowInBothDirections) {
  EXPECT_EQ(traverse(kUnit, 0.5, 0.5, 3.5, 0.5), (Cells{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(traverse(kUnit, 3.5, 2.5, 0.5, 2.5), (Cells{{3, 2}, {2, 2}, {1, 2}, {0, 2}}));
  EXPECT_EQ(traverse(kUnit, 1.5, 0.2, 1.5, 3.9), (Cells{{1, 0}, {1, 1}, {1, 2}, {1, 3}}));
}

TEST(SegmentTraversalTest, GeneralSlopeVisitsEveryCrossedCell) {
  // y = 0.3 + 0.4 x from x = 0.2 to 4.8: crosses x = 1, 2, 3, 4 and y = 1 at x = 1.75, y = 2
  // at x = 4.25.
  EXPECT_EQ(traverse(kUnit, 0.2, 0.38, 4.8, 2.22),
            (Cells{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 1}, {4, 2}}));
}

TEST(SegmentTraversalTest, ThroughCornersStepsDiagonally) {
  EXPECT_EQ(traverse(kUnit, 0.5, 0.5, 2.5, 2.5), (Cells{{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_EQ(traverse(kUnit, 2.5, 2.5, 0.5, 0.5), (Cells{{2, 2}, {1, 1}, {0, 0}}));
  // Going right and down through the corner (1, 1): the corner point itself belongs to cell
  // (1, 1), which the segment touches in passing.
  EXPECT_EQ(traverse(kUnit, 0.5, 1.5, 1.5, 0.5), (Cells{{0, 1}, {1, 1}, {1, 0}}));
  EXPECT_EQ(traverse(kUnit, 1.5, 0.5, 0.5, 1.5), (Cells{{1, 0}, {1, 1}, {0, 1}}));
}

TEST(SegmentTraversalTest, EndpointsOnCellBoundaries) {
  // A boundary point belongs to the cell above it: worldToCell uses floor.
  EXPECT_EQ(traverse(kUnit, 2.0, 0.5, 0.5, 0.5), (Cells{{2, 0}, {1, 0}, {0, 0}}));
  EXPECT_EQ(traverse(kUnit, 2.0, 0.5, 3.5, 0.5), (Cells{{2, 0}, {3, 0}}));
  EXPECT_EQ(traverse(kUnit, 0.5, 0.5, 2.0, 0.5), (Cells{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(traverse(kUnit, 2.5, 0.5, 1.0, 0.5), (Cells{{2, 0}, {1, 0}}));
  // Along a cell boundary line: the cells above it.
  EXPECT_EQ(traverse(kUnit, 0.5, 1.0, 2.5, 1.0), (Cells{{0, 1}, {1, 1}, {2, 1}}));
}

TEST(SegmentTraversalTest, ClipsToTheGrid) {
  EXPECT_EQ(traverse(kUnit, -3.0, 0.5, 1.5, 0.5), (Cells{{0, 0}, {1, 0}}));
  EXPECT_EQ(traverse(kUnit, 3.5, 3.5, 9.0, 3.5), (Cells{{3, 3}, {4, 3}}));
  EXPECT_EQ(traverse(kUnit, 7.0, 1.5, -2.0, 1.5), (Cells{{4, 1}, {3, 1}, {2, 1}, {1, 1}, {0, 1}}));
  EXPECT_EQ(traverse(kUnit, 2.5, 9.0, 2.5, -9.0), (Cells{{2, 3}, {2, 2}, {2, 1}, {2, 0}}));
  EXPECT_TRUE(traverse(kUnit, -1.0, -1.0, -1.0, 9.0).empty());
  EXPECT_TRUE(traverse(kUnit, -1.0, 5.0, 7.0, 4.5).empty());
  // The right and top edges belong to cells off the grid.
  EXPECT_TRUE(traverse(kUnit, 0.5, 4.0, 4.5, 4.0).empty());
  EXPECT_TRUE(traverse(kUnit, 5.0, 0.5, 5.0, 3.5).empty());
  EXPECT_EQ(traverse(kUnit, 0.0, 0.5, 0.0, 2.5), (Cells{{0, 0}, {0, 1}, {0, 2}}));
  // Touching the grid at one point only.
  EXPECT_EQ(traverse(kUnit, -1.0, 1.0, 0.0, 0.0), (Cells{{0, 0}}));
  EXPECT_TRUE(traverse(kUnit, 6.0, 3.0, 5.0, 4.0).empty());
}

TEST(SegmentTraversalTest, ZeroLengthSegment) {
  EXPECT_EQ(traverse(kUnit, 1.3, 2.7, 1.3, 2.7), (Cells{{1, 2}}));
  EXPECT_TRUE(traverse(kUnit, -1.3, 2.7, -1.3, 2.7).empty());
}

TEST(SegmentTraversalTest, StopsWhenTheVisitorSaysSo) {
  Cells cells;
  traverseSegment(kUnit, 0.5, 0.5, 4.5, 0.5, [&](CellIndex c) {
    cells.push_back(c);
    return cells.size() < 2;
  });
  EXPECT_EQ(cells, (Cells{{0, 0}, {1, 0}}));
}

TEST(SegmentTraversalTest, NonFiniteInputVisitsNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(traverse(kUnit, nan, 0.5, 1.0, 1.0).empty());
  EXPECT_TRUE(traverse(kUnit, 0.5, 0.5, inf, 0.5).empty());
  EXPECT_TRUE(traverse(GridGeometry{}, 0.5, 0.5, 1.0, 1.0).empty());
  // Finite in metres but not in cells.
  EXPECT_TRUE(traverse({0.0, 0.0, 1e-300, 5, 4}, 1e10, 0.0, -1e10, 0.0).empty());
}

/// Whether the segment meets the closed cell square, grown by tol (slab test in world units).
bool segmentMeetsCell(const GridGeometry& g, CellIndex c, double x0, double y0, double x1,
                      double y1, double tol) {
  const double lo[2] = {g.origin_x + c.ix * g.resolution - tol,
                        g.origin_y + c.iy * g.resolution - tol};
  const double hi[2] = {lo[0] + g.resolution + 2 * tol, lo[1] + g.resolution + 2 * tol};
  const double p[2] = {x0, y0};
  const double d[2] = {x1 - x0, y1 - y0};
  double t0 = 0.0;
  double t1 = 1.0;
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) {
      if (p[a] < lo[a] || p[a] > hi[a]) {
        return false;
      }
      continue;
    }
    const double ta = (lo[a] - p[a]) / d[a];
    const double tb = (hi[a] - p[a]) / d[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 <= t1;
}

TEST(SegmentTraversalTest, MatchesDenseSamplingOnRandomSegments) {
  const GridGeometry g{-1.3, 2.7, 0.25, 23, 17};
  std::mt19937 rng(2024);
  // Endpoints up to two metres beyond the grid, so segments also enter and leave it.
  std::uniform_real_distribution<double> px(g.origin_x - 2.0, g.origin_x + g.sizeX() + 2.0);
  std::uniform_real_distribution<double> py(g.origin_y - 2.0, g.origin_y + g.sizeY() + 2.0);
  constexpr int kSamples = 20000;
  int non_empty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double x0 = px(rng), y0 = py(rng), x1 = px(rng), y1 = py(rng);
    const Cells visited = traverse(g, x0, y0, x1, y1);
    non_empty += !visited.empty();
    SCOPED_TRACE(::testing::Message()
                 << "segment (" << x0 << ", " << y0 << ") -> (" << x1 << ", " << y1 << ")");
    Cells sampled;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = static_cast<double>(i) / kSamples;
      const CellIndex c = g.worldToCell(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
      if (g.contains(c) && (sampled.empty() || !(sampled.back() == c))) {
        sampled.push_back(c);
      }
    }
    // Every sampled cell is visited, in the same order...
    std::size_t next = 0;
    for (const CellIndex& c : sampled) {
      while (next < visited.size() && !(visited[next] == c)) {
        ++next;
      }
      ASSERT_LT(next, visited.size()) << "missed cell " << c.ix << "," << c.iy;
    }
    // ...and every visited cell is inside, met by the segment, once, next to the previous one.
    for (std::size_t i = 0; i < visited.size(); ++i) {
      const CellIndex& c = visited[i];
      ASSERT_TRUE(g.contains(c));
      ASSERT_TRUE(segmentMeetsCell(g, c, x0, y0, x1, y1, 1e-9)) << c.ix << "," << c.iy;
      ASSERT_EQ(std::count(visited.begin(), visited.end(), c), 1);
      if (i > 0) {
        ASSERT_LE(std::abs(c.ix - visited[i - 1].ix), 1);
        ASSERT_LE(std::abs(c.iy - visited[i - 1].iy), 1);
      }
    }
  }
  EXPECT_GT(non_empty, 100);
}

}  // namespace
}  // namespace bioloc
