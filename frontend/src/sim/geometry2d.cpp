#include "bioloc/frontend/sim/geometry2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace bioloc::sim {
namespace {

double cross(const Point2& a, const Point2& b) { return a.x * b.y - a.y * b.x; }
double dot(const Point2& a, const Point2& b) { return a.x * b.x + a.y * b.y; }
Point2 minus(const Point2& a, const Point2& b) { return {a.x - b.x, a.y - b.y}; }

// Overlaps shorter than this (metres) count as touching: wall faces are built on the raster's
// cell borders, and rounding must not decide whether the neighbouring row is a wall.
constexpr double kTouchTolerance = 1e-9;

struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

bool separatedAlong(const Point2& axis, const std::vector<Point2>& polygon, const Point2 box[4]) {
  Interval a;
  Interval b;
  for (const Point2& p : polygon) a.add(dot(axis, p));
  for (int i = 0; i < 4; ++i) b.add(dot(axis, box[i]));
  const double norm = std::hypot(axis.x, axis.y);
  return std::min(a.hi, b.hi) - std::max(a.lo, b.lo) <= kTouchTolerance * norm;
}

}  // namespace

std::optional<double> raySegmentDistance(const Point2& origin, const Point2& direction,
                                         const Point2& a, const Point2& b) {
  const Point2 edge = minus(b, a);
  const Point2 to_a = minus(a, origin);
  const double denom = cross(direction, edge);
  const double scale = std::abs(edge.x) + std::abs(edge.y) + std::abs(to_a.x) + std::abs(to_a.y);
  if (std::abs(denom) <= 1e-15 * scale) {
    // Parallel: only a collinear segment can be hit, at its nearer end (or at once if the
    // origin lies on it).
    if (std::abs(cross(to_a, direction)) > 1e-12 * (scale + 1.0)) return std::nullopt;
    const double ta = dot(to_a, direction);
    const double tb = dot(minus(b, origin), direction);
    if (ta < 0.0 && tb < 0.0) return std::nullopt;
    if (ta <= 0.0 || tb <= 0.0) return 0.0;
    return std::min(ta, tb);
  }
  const double t = cross(to_a, edge) / denom;
  const double s = cross(to_a, direction) / denom;
  if (t < 0.0 || s < 0.0 || s > 1.0) return std::nullopt;
  return t;
}

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 edge = minus(b, a);
  const double length2 = dot(edge, edge);
  double s = length2 > 0.0 ? dot(minus(p, a), edge) / length2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(p.x - (a.x + s * edge.x), p.y - (a.y + s * edge.y));
}

bool pointInPolygon(const Point2& p, const std::vector<Point2>& polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool pointInConvexPolygon(const Point2& p, const std::vector<Point2>& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    if (cross(minus(b, a), minus(p, a)) < 0.0) return false;
  }
  return n >= 3;
}

bool convexPolygonOverlapsBox(const std::vector<Point2>& polygon, double x0, double y0, double x1,
                              double y1) {
  const Point2 box[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (separatedAlong({1.0, 0.0}, polygon, box)) return false;
  if (separatedAlong({0.0, 1.0}, polygon, box)) return false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 edge = minus(polygon[(i + 1) % n], polygon[i]);
    if (separatedAlong({-edge.y, edge.x}, polygon, box)) return false;
  }
  return true;
}

double signedArea(const std::vector<Point2>& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) twice += cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twice;
}

}  // namespace bioloc::sim
