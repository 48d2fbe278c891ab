#include "bioloc/frontend/sim/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

constexpr int kNeighbours = 8;
constexpr int kDx[kNeighbours] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[kNeighbours] = {0, 0, 1, -1, 1, -1, 1, -1};

// Keeps the largest 8-connected region of set cells and clears the others.
void keepLargestRegion(Grid2D<std::uint8_t>& mask) {
  const GridGeometry& g = mask.geometry;
  std::vector<int> label(g.size(), -1);
  std::vector<std::size_t> sizes;
  std::vector<int> stack;
  for (std::size_t start = 0; start < g.size(); ++start) {
    if (!mask.cells[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    label[start] = id;
    stack.assign(1, static_cast<int>(start));
    while (!stack.empty()) {
      const int cell = stack.back();
      stack.pop_back();
      ++sizes.back();
      const int cx = cell % g.width;
      const int cy = cell / g.width;
      for (int k = 0; k < kNeighbours; ++k) {
        const CellIndex n{cx + kDx[k], cy + kDy[k]};
        if (!g.contains(n)) continue;
        const std::size_t o = g.offset(n);
        if (mask.cells[o] && label[o] < 0) {
          label[o] = id;
          stack.push_back(static_cast<int>(o));
        }
      }
    }
  }
  if (sizes.empty()) return;
  const int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t i = 0; i < g.size(); ++i) mask.cells[i] = label[i] == keep ? 1 : 0;
}

// The step, a whole multiple of params.step, at which `bounds` needs at most kMaxPlannerNodes
// nodes; the clearance grows by half the extra diagonal, so that the middle of an edge between
// two nodes is as far from walls as at params.step.
PlannerParams scaledToWorld(PlannerParams params, const Box2& bounds) {
  const double area = (bounds.x1 - bounds.x0) * (bounds.y1 - bounds.y0);
  const double factor =
      std::max(1.0, std::ceil(std::sqrt(area / PathPlanner::kMaxPlannerNodes) / params.step));
  const double step = factor * params.step;
  params.min_clearance += 0.5 * std::numbers::sqrt2 * (step - params.step);
  params.step = step;
  return params;
}

}  // namespace

PathPlanner::PathPlanner(const World& world, const PlannerParams& requested) {
  if (!(requested.step > 0.0) || !(requested.min_clearance >= 0.0) ||
      !(requested.preferred_clearance > 0.0) || !(requested.clearance_weight >= 0.0)) {
    throw ConfigError("PathPlanner: step and preferred_clearance must be > 0, the rest >= 0");
  }
  const Box2 b = world.bounds();
  params_ = scaledToWorld(requested, b);
  const PlannerParams& params = params_;
  GridGeometry g;
  g.resolution = params.step;
  // Whole multiples of the step, so that node centres fall on half steps (the built-in worlds'
  // corridor centre lines).
  const double ix0 = std::floor(b.x0 / params.step + 1e-9);
  const double iy0 = std::floor(b.y0 / params.step + 1e-9);
  g.origin_x = ix0 * params.step;
  g.origin_y = iy0 * params.step;
  g.width = static_cast<int>(std::ceil(b.x1 / params.step - 1e-9) - ix0);
  g.height = static_cast<int>(std::ceil(b.y1 / params.step - 1e-9) - iy0);
  usable_ = Grid2D<std::uint8_t>(g, 0);
  cost_ = Grid2D<float>(g, 1.0f);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.cellCenterX(ix);
      const double y = g.cellCenterY(iy);
      if (!world.isFree(x, y)) continue;
      const double c = world.clearance(x, y);
      if (c < params.min_clearance) continue;
      usable_.at(ix, iy) = 1;
      const double shortfall =
          std::max(0.0, params.preferred_clearance - c) / params.preferred_clearance;
      cost_.at(ix, iy) = static_cast<float>(1.0 + params.clearance_weight * shortfall);
    }
  }
  keepLargestRegion(usable_);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (usable_.cells[i]) usable_list_.push_back(static_cast<int>(i));
  }
  if (usable_list_.empty()) {
    throw ConfigError("world '" + world.name() + "' has no free space with " +
                      std::to_string(params.min_clearance) + " m clearance");
  }
}

Point2 PathPlanner::centre(int index) const {
  const GridGeometry& g = usable_.geometry;
  return {g.cellCenterX(index % g.width), g.cellCenterY(index / g.width)};
}

Point2 PathPlanner::randomPoint(SimRandom& rng) const {
  const int pick = rng.uniformInt(0, static_cast<int>(usable_list_.size()) - 1);
  return centre(usable_list_[static_cast<std::size_t>(pick)]);
}

std::optional<Point2> PathPlanner::randomPointAtDistance(const Point2& from, double min_distance,
                                                         double max_distance,
                                                         SimRandom& rng) const {
  std::vector<int> candidates;
  for (const int index : usable_list_) {
    const Point2 c = centre(index);
    const double d = std::hypot(c.x - from.x, c.y - from.y);
    if (d >= min_distance && d <= max_distance) candidates.push_back(index);
  }
  if (candidates.empty()) return std::nullopt;
  const int pick = rng.uniformInt(0, static_cast<int>(candidates.size()) - 1);
  return centre(candidates[static_cast<std::size_t>(pick)]);
}

bool PathPlanner::isUsable(const Point2& p) const {
  const CellIndex c = usable_.geometry.worldToCell(p.x, p.y);
  return usable_.geometry.contains(c) && usable_.at(c.ix, c.iy) != 0;
}

std::optional<CellIndex> PathPlanner::nearestUsable(const Point2& p) const {
  const GridGeometry& g = usable_.geometry;
  const CellIndex c = g.worldToCell(p.x, p.y);
  if (g.contains(c) && usable_.at(c.ix, c.iy)) return c;
  std::optional<CellIndex> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const int index : usable_list_) {
    const Point2 q = centre(index);
    const double d = std::hypot(q.x - p.x, q.y - p.y);
    if (d < best_d) {
      best_d = d;
      best = CellIndex{index % g.width, index / g.width};
    }
  }
  return best;
}

std::vector<Point2> PathPlanner::plan(const Point2& from, const Point2& to) const {
  const GridGeometry& g = usable_.geometry;
  const auto start = nearestUsable(from);
  const auto goal = nearestUsable(to);
  const int s = static_cast<int>(g.offset(*start));
  const int t = static_cast<int>(g.offset(*goal));
  const Point2 goal_point = centre(t);

  std::vector<double> cost_so_far(g.size(), std::numeric_limits<double>::infinity());
  std::vector<int> came_from(g.size(), -1);
  // (priority, node): ties broken by node index, so the pop order is the same everywhere.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost_so_far[static_cast<std::size_t>(s)] = 0.0;
  open.push({0.0, s});
  while (!open.empty()) {
    const auto [priority, node] = open.top();
    open.pop();
    if (node == t) break;
    const Point2 here = centre(node);
    const double here_cost = cost_so_far[static_cast<std::size_t>(node)];
    if (priority - std::hypot(goal_point.x - here.x, goal_point.y - here.y) > here_cost + 1e-9) {
      continue;  // a stale entry
    }
    const int nx = node % g.width;
    const int ny = node / g.width;
    for (int k = 0; k < kNeighbours; ++k) {
      const CellIndex n{nx + kDx[k], ny + kDy[k]};
      if (!g.contains(n) || !usable_.at(n.ix, n.iy)) continue;
      const double length = (k < 4 ? 1.0 : std::numbers::sqrt2) * g.resolution;
      const double step_cost =
          length * 0.5 * (cost_.cells[static_cast<std::size_t>(node)] + cost_.at(n.ix, n.iy));
      const auto o = static_cast<int>(g.offset(n));
      const double candidate = here_cost + step_cost;
      if (candidate < cost_so_far[static_cast<std::size_t>(o)]) {
        cost_so_far[static_cast<std::size_t>(o)] = candidate;
        came_from[static_cast<std::size_t>(o)] = node;
        const Point2 p = centre(o);
        open.push({candidate + std::hypot(goal_point.x - p.x, goal_point.y - p.y), o});
      }
    }
  }
  std::vector<Point2> route;
  for (int node = t; node != -1; node = came_from[static_cast<std::size_t>(node)]) {
    route.push_back(centre(node));
    if (node == s) break;
  }
  std::reverse(route.begin(), route.end());
  return route;
}

}  // namespace bioloc::sim
