#include "bioloc/frontend/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

bool isConvexCounterClockwise(const std::vector<Point2>& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    const Point2& c = polygon[(i + 2) % n];
    const double turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (turn < 0.0) return false;
  }
  return true;
}

Box2 boundsOf(const std::vector<Point2>& points) {
  Box2 box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Point2& p : points) {
    box.x0 = std::min(box.x0, p.x);
    box.y0 = std::min(box.y0, p.y);
    box.x1 = std::max(box.x1, p.x);
    box.y1 = std::max(box.y1, p.y);
  }
  return box;
}

// Slab test: whether the ray segment origin + t·dir, t in [0, t_max], can touch the box.
bool rayMayHitBox(const Point2& origin, const Point2& dir, double t_max, const Box2& box) {
  double t0 = 0.0;
  double t1 = t_max;
  const double lo[2] = {box.x0, box.y0};
  const double hi[2] = {box.x1, box.y1};
  const double o[2] = {origin.x, origin.y};
  const double d[2] = {dir.x, dir.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - o[axis]) / d[axis];
    double tb = (hi[axis] - o[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    // A small slack keeps rays that graze the box's border from being rejected by rounding.
    t0 = std::max(t0, ta - 1e-9);
    t1 = std::min(t1, tb + 1e-9);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

World::World(std::string name, std::vector<Point2> interior)
    : name_(std::move(name)), interior_(std::move(interior)) {
  if (interior_.size() < 3 || std::abs(signedArea(interior_)) <= 0.0) {
    throw ConfigError("world '" + name_ + "': the interior outline needs at least 3 vertices");
  }
}

void World::addWall(std::vector<Point2> polygon) {
  if (polygon.size() < 3) throw ConfigError("world '" + name_ + "': a wall needs 3 vertices");
  const double area = signedArea(polygon);
  if (std::abs(area) <= 1e-12) throw ConfigError("world '" + name_ + "': a wall has no area");
  if (area < 0.0) std::reverse(polygon.begin(), polygon.end());
  if (!isConvexCounterClockwise(polygon)) {
    throw ConfigError("world '" + name_ + "': walls must be convex polygons");
  }
  wall_bounds_.push_back(boundsOf(polygon));
  walls_.push_back(std::move(polygon));
}

void World::addBox(const Box2& box) {
  addWall({{box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}});
}

void World::addThickSegment(const Point2& a, const Point2& b, double thickness) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (length <= 0.0 || thickness <= 0.0) {
    throw ConfigError("world '" + name_ + "': a wall segment needs a length and a thickness");
  }
  const double h = 0.5 * thickness;
  const Point2 u{(b.x - a.x) / length, (b.y - a.y) / length};  // along the wall
  const Point2 n{-u.y, u.x};                                   // across it
  const Point2 s{a.x - h * u.x, a.y - h * u.y};
  const Point2 e{b.x + h * u.x, b.y + h * u.y};
  addWall({{s.x - h * n.x, s.y - h * n.y},
           {e.x - h * n.x, e.y - h * n.y},
           {e.x + h * n.x, e.y + h * n.y},
           {s.x + h * n.x, s.y + h * n.y}});
}

Box2 World::bounds() const {
  Box2 box = boundsOf(interior_);
  for (const Box2& w : wall_bounds_) {
    box.x0 = std::min(box.x0, w.x0);
    box.y0 = std::min(box.y0, w.y0);
    box.x1 = std::max(box.x1, w.x1);
    box.y1 = std::max(box.y1, w.y1);
  }
  return box;
}

bool World::isInterior(double x, double y) const { return pointInPolygon({x, y}, interior_); }

bool World::isInsideWall(double x, double y) const {
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const Box2& b = wall_bounds_[i];
    if (x < b.x0 || x > b.x1 || y < b.y0 || y > b.y1) continue;
    if (pointInConvexPolygon({x, y}, walls_[i])) return true;
  }
  return false;
}

void World::addCue(std::vector<Point2> polygon) {
  addWall(std::move(polygon));
  cue_walls_.push_back(walls_.size() - 1);
}

bool World::isCue(std::size_t wall) const {
  return std::find(cue_walls_.begin(), cue_walls_.end(), wall) != cue_walls_.end();
}

RayHit World::castRayHit(double x, double y, double angle, double max_range) const {
  if (isInsideWall(x, y)) return {0.0, std::nullopt};
  const Point2 origin{x, y};
  const Point2 dir{std::cos(angle), std::sin(angle)};
  RayHit hit{max_range, std::nullopt};
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    if (!rayMayHitBox(origin, dir, hit.range, wall_bounds_[i])) continue;
    const std::vector<Point2>& polygon = walls_[i];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const auto t = raySegmentDistance(origin, dir, polygon[k], polygon[(k + 1) % polygon.size()]);
      if (t && *t < hit.range) hit = {*t, i};
    }
  }
  return hit;
}

double World::clearance(double x, double y) const {
  if (isInsideWall(x, y)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    // No edge of a wall is nearer than its bounding box.
    const Box2& b = wall_bounds_[i];
    const double dx = std::max({b.x0 - x, 0.0, x - b.x1});
    const double dy = std::max({b.y0 - y, 0.0, y - b.y1});
    if (dx * dx + dy * dy >= best * best) continue;
    const std::vector<Point2>& polygon = walls_[i];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      best = std::min(best,
                      pointSegmentDistance({x, y}, polygon[k], polygon[(k + 1) % polygon.size()]));
    }
  }
  return best;
}

}  // namespace bioloc::sim
