#include "bioloc/frontend/sim/geometry2d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "bioloc/frontend/sim/sim_random.hpp"

namespace bioloc::sim {
namespace {

const Point2 kEast{1.0, 0.0};

TEST(RaySegmentDistance, HitsASegmentAcrossTheRay) {
  const auto t = raySegmentDistance({0, 0}, kEast, {2, -1}, {2, 1});
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(*t, 2.0);
}

TEST(RaySegmentDistance, HitsAnEndpointExactly) {
  const auto t = raySegmentDistance({0, 0}, kEast, {2, 0}, {2, 3});
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(*t, 2.0);
}

TEST(RaySegmentDistance, MissesBesideBehindAndParallel) {
  EXPECT_FALSE(raySegmentDistance({0, 0}, kEast, {2, 0.5}, {2, 3}).has_value());
  EXPECT_FALSE(raySegmentDistance({0, 0}, kEast, {-2, -1}, {-2, 1}).has_value());
  EXPECT_FALSE(raySegmentDistance({0, 0}, kEast, {1, 1}, {5, 1}).has_value());
}

TEST(RaySegmentDistance, DiagonalRayOnDiagonalSegment) {
  const Point2 dir{std::numbers::sqrt2 / 2, std::numbers::sqrt2 / 2};
  const auto t = raySegmentDistance({0, 0}, dir, {0, 2}, {2, 0});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, std::numbers::sqrt2, 1e-15);  // at (1, 1)
}

TEST(RaySegmentDistance, CollinearSegmentIsHitAtItsNearEnd) {
  EXPECT_DOUBLE_EQ(*raySegmentDistance({0, 0}, kEast, {5, 0}, {3, 0}), 3.0);
  EXPECT_DOUBLE_EQ(*raySegmentDistance({0, 0}, kEast, {-1, 0}, {1, 0}), 0.0);
  EXPECT_FALSE(raySegmentDistance({0, 0}, kEast, {-3, 0}, {-1, 0}).has_value());
}

TEST(RaySegmentDistance, OriginOnTheSegmentGivesZero) {
  EXPECT_DOUBLE_EQ(*raySegmentDistance({0, 0}, kEast, {0, -1}, {0, 1}), 0.0);
}

// Against an independent formulation: the segment's line parametrised, the ray's line as
// n·(p - o) = 0, the hit distance as the projection on the ray.
TEST(RaySegmentDistance, MatchesImplicitLineIntersectionOnRandomCases) {
  SimRandom rng(11);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point2 o{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    const double angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const Point2 d{std::cos(angle), std::sin(angle)};
    const Point2 a{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    const Point2 b{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    const Point2 n{-d.y, d.x};
    const double na = n.x * (a.x - o.x) + n.y * (a.y - o.y);
    const double nb = n.x * (b.x - o.x) + n.y * (b.y - o.y);
    const auto t = raySegmentDistance(o, d, a, b);
    if (na * nb > 0.0) {  // both ends strictly on one side of the ray's line
      EXPECT_FALSE(t.has_value());
      continue;
    }
    const double s = na / (na - nb);
    const Point2 q{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
    const double along = d.x * (q.x - o.x) + d.y * (q.y - o.y);
    if (along < -1e-9) {
      EXPECT_FALSE(t.has_value());
    } else if (along > 1e-9) {
      ASSERT_TRUE(t.has_value());
      EXPECT_NEAR(*t, along, 1e-9 * (1.0 + along));
      ++hits;
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(PointSegmentDistance, FootInsideAndBeyondTheEnds) {
  EXPECT_DOUBLE_EQ(pointSegmentDistance({1, 2}, {0, 0}, {3, 0}), 2.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance({-3, 4}, {0, 0}, {3, 0}), 5.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance({6, -4}, {0, 0}, {3, 0}), 5.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance({1, 1}, {2, 2}, {2, 2}), std::numbers::sqrt2);
}

TEST(PointInPolygon, NonConvexLShape) {
  // An L: the unit-2 square minus its top-right quarter.
  const std::vector<Point2> l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(pointInPolygon({0.5, 0.5}, l));
  EXPECT_TRUE(pointInPolygon({1.5, 0.5}, l));
  EXPECT_TRUE(pointInPolygon({0.5, 1.5}, l));
  EXPECT_FALSE(pointInPolygon({1.5, 1.5}, l));
  EXPECT_FALSE(pointInPolygon({-0.5, 0.5}, l));
  EXPECT_FALSE(pointInPolygon({0.5, 2.5}, l));
}

TEST(PointInConvexPolygon, InsideBorderAndOutside) {
  const std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(pointInConvexPolygon({0.5, 0.5}, square));
  EXPECT_TRUE(pointInConvexPolygon({1.0, 0.5}, square));
  EXPECT_FALSE(pointInConvexPolygon({1.01, 0.5}, square));
  EXPECT_FALSE(pointInConvexPolygon({0.5, -0.01}, square));
}

TEST(SignedArea, PositiveCounterClockwise) {
  const std::vector<Point2> ccw{{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  const std::vector<Point2> cw{{0, 0}, {0, 3}, {2, 3}, {2, 0}};
  EXPECT_DOUBLE_EQ(signedArea(ccw), 6.0);
  EXPECT_DOUBLE_EQ(signedArea(cw), -6.0);
}

TEST(ConvexPolygonOverlapsBox, TouchingIsNotOverlapping) {
  const std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_FALSE(convexPolygonOverlapsBox(square, 1.0, 0.0, 2.0, 1.0));
  EXPECT_FALSE(convexPolygonOverlapsBox(square, 1.0, 1.0, 2.0, 2.0));
  EXPECT_TRUE(convexPolygonOverlapsBox(square, 0.999, 0.0, 2.0, 1.0));
  EXPECT_TRUE(convexPolygonOverlapsBox(square, 0.2, 0.2, 0.4, 0.4));    // box inside
  EXPECT_TRUE(convexPolygonOverlapsBox(square, -1.0, -1.0, 2.0, 2.0));  // polygon inside
}

TEST(ConvexPolygonOverlapsBox, DiagonalEdgeSeparatesACornerBox) {
  // The triangle below the line x + y = 1; the box's corner (0.55, 0.55) lies above it.
  const std::vector<Point2> triangle{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_FALSE(convexPolygonOverlapsBox(triangle, 0.55, 0.55, 1.0, 1.0));
  EXPECT_TRUE(convexPolygonOverlapsBox(triangle, 0.45, 0.45, 1.0, 1.0));
}

// Area of the polygon clipped to the box (Sutherland–Hodgman): an independent overlap test.
double clippedArea(std::vector<Point2> poly, double x0, double y0, double x1, double y1) {
  auto clip = [&poly](auto inside, auto intersect) {
    std::vector<Point2> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Point2& cur = poly[i];
      const Point2& prev = poly[(i + poly.size() - 1) % poly.size()];
      if (inside(cur)) {
        if (!inside(prev)) out.push_back(intersect(prev, cur));
        out.push_back(cur);
      } else if (inside(prev)) {
        out.push_back(intersect(prev, cur));
      }
    }
    poly = out;
  };
  auto atX = [](double x) {
    return [x](const Point2& a, const Point2& b) {
      return Point2{x, a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x)};
    };
  };
  auto atY = [](double y) {
    return [y](const Point2& a, const Point2& b) {
      return Point2{a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y), y};
    };
  };
  clip([x0](const Point2& p) { return p.x >= x0; }, atX(x0));
  if (!poly.empty()) clip([x1](const Point2& p) { return p.x <= x1; }, atX(x1));
  if (!poly.empty()) clip([y0](const Point2& p) { return p.y >= y0; }, atY(y0));
  if (!poly.empty()) clip([y1](const Point2& p) { return p.y <= y1; }, atY(y1));
  return poly.size() < 3 ? 0.0 : std::abs(signedArea(poly));
}

TEST(ConvexPolygonOverlapsBox, AgreesWithClippedAreaOnRandomQuads) {
  SimRandom rng(12);
  int overlaps = 0;
  for (int i = 0; i < 5000; ++i) {
    // A random rotated rectangle (convex, counter-clockwise) and a random box.
    const double cx = rng.uniform(-1, 1), cy = rng.uniform(-1, 1);
    const double hw = rng.uniform(0.05, 1.0), hh = rng.uniform(0.02, 0.3);
    const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const double c = std::cos(a), s = std::sin(a);
    std::vector<Point2> quad;
    const std::pair<double, double> corners[4] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
    for (const auto& [u, v] : corners) {
      quad.push_back({cx + c * u - s * v, cy + s * u + c * v});
    }
    const double bx = rng.uniform(-1.5, 1.5), by = rng.uniform(-1.5, 1.5);
    const double size = rng.uniform(0.01, 0.5);
    const double area = clippedArea(quad, bx, by, bx + size, by + size);
    const bool sat = convexPolygonOverlapsBox(quad, bx, by, bx + size, by + size);
    if (area > 1e-7) {
      EXPECT_TRUE(sat) << "case " << i;
      ++overlaps;
    } else if (area == 0.0) {
      EXPECT_FALSE(sat) << "case " << i;
    }
  }
  EXPECT_GT(overlaps, 300);
}

}  // namespace
}  // namespace bioloc::sim
