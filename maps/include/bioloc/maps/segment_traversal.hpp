#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "bioloc/core/grid.hpp"

namespace bioloc {

namespace detail {

/// @brief Calls visit(cell) and reads a bool result as "continue"; a void visitor never stops.
template <typename Visit, typename... Args>
bool visitAndContinue(Visit& visit, Args&&... args) {
  if constexpr (std::is_void_v<std::invoke_result_t<Visit&, Args...>>) {
    visit(std::forward<Args>(args)...);
    return true;
  } else {
    return static_cast<bool>(visit(std::forward<Args>(args)...));
  }
}

/// @brief Amanatides–Woo traversal that also reports where the segment enters each cell.
///
/// visit(CellIndex, double t) gets t in [0, 1], the segment parameter of the cell's entry
/// point (p(t) = p0 + t (p1 - p0)); see traverseSegment for which cells are visited.
template <typename Visit>
void traverseSegmentTimed(const GridGeometry& g, double x0, double y0, double x1, double y1,
                          Visit&& visit) {
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))) {
    return;
  }
  if (g.width <= 0 || g.height <= 0 || !(g.resolution > 0.0)) {
    return;
  }
  // Cell units: cell (i, j) is [i, i+1) x [j, j+1).
  const double u0 = (x0 - g.origin_x) / g.resolution;
  const double v0 = (y0 - g.origin_y) / g.resolution;
  const double du = (x1 - g.origin_x) / g.resolution - u0;
  const double dv = (y1 - g.origin_y) / g.resolution - v0;
  if (!(std::isfinite(u0) && std::isfinite(v0) && std::isfinite(du) && std::isfinite(dv))) {
    return;  // coordinates too large to express in cells
  }
  const double w = g.width;
  const double h = g.height;

  // Liang–Barsky clip of the start against the closed box [0, w] x [0, h]. A line along the
  // (excluded) right or top edge never lies in a cell, hence the half-open test when d = 0.
  double t_enter = 0.0;
  double t_leave = 1.0;
  auto clip = [&](double p0, double d, double extent) {
    if (d == 0.0) {
      return p0 >= 0.0 && p0 < extent;
    }
    double ta = -p0 / d;
    double tb = (extent - p0) / d;
    if (d < 0.0) {
      std::swap(ta, tb);
    }
    if (ta > t_enter) {
      t_enter = ta;
    }
    if (tb < t_leave) {
      t_leave = tb;
    }
    return t_enter <= t_leave;
  };
  if (!clip(u0, du, w) || !clip(v0, dv, h)) {
    return;
  }

  const double u_enter = u0 + t_enter * du;
  const double v_enter = v0 + t_enter * dv;
  if (t_enter == t_leave) {
    // The segment only touches the box at one point: it is in a cell only if that point is.
    if (!(u_enter >= 0.0 && u_enter < w && v_enter >= 0.0 && v_enter < h)) {
      return;
    }
    const CellIndex only{static_cast<int>(std::floor(u_enter)),
                         static_cast<int>(std::floor(v_enter))};
    visitAndContinue(visit, only, t_enter);
    return;
  }
  // The entry point lies on the box; clamping places a point on the right or top edge (or one
  // rounded just outside) in the cell the segment enters right after it.
  auto clampCell = [](double p, int n) {
    const double f = std::floor(p);
    return f < 0.0 ? 0 : (f > n - 1 ? n - 1 : static_cast<int>(f));
  };
  CellIndex cell{clampCell(u_enter, g.width), clampCell(v_enter, g.height)};
  const int step_x = du > 0.0 ? 1 : -1;
  const int step_y = dv > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  // Parameter of the next cell boundary on each axis, recomputed from p0 rather than
  // accumulated so that long rays do not drift.
  auto nextX = [&]() { return du == 0.0 ? kNever : ((cell.ix + (step_x > 0)) - u0) / du; };
  auto nextY = [&]() { return dv == 0.0 ? kNever : ((cell.iy + (step_y > 0)) - v0) / dv; };
  double t_x = nextX();
  double t_y = nextY();
  double t_entry = t_enter;

  // A point on a boundary belongs to the cell above it (floor), so moving up a cell happens AT
  // the boundary (allowed up to t = 1) while moving down happens just AFTER it (t < 1). For a
  // tie, the upward axis therefore steps first, and both step together if both go the same way.
  while (visitAndContinue(visit, cell, t_entry)) {
    bool move_x = false;
    bool move_y = false;
    if (t_x < t_y) {
      move_x = true;
    } else if (t_y < t_x) {
      move_y = true;
    } else if (t_x == kNever) {
      return;
    } else if (step_x == step_y) {
      move_x = move_y = true;
    } else {
      (step_x > 0 ? move_x : move_y) = true;
    }
    const double t_event = move_x ? t_x : t_y;
    const bool upward = move_x ? step_x > 0 : step_y > 0;
    if (upward ? t_event > 1.0 : t_event >= 1.0) {
      return;
    }
    if (move_x) {
      cell.ix += step_x;
      t_x = nextX();
    }
    if (move_y) {
      cell.iy += step_y;
      t_y = nextY();
    }
    if (!g.contains(cell)) {
      return;  // a straight segment never comes back into the box
    }
    t_entry = t_event;
  }
}

}  // namespace detail

/// @brief Visits, in order from (x0, y0), every grid cell the segment to (x1, y1) passes
/// through, exactly (Amanatides–Woo), and only cells inside the grid.
///
/// A point on a cell boundary belongs to the cell GridGeometry::worldToCell gives it, so the
/// visited cells are exactly { worldToCell(p) : p on the segment, inside the grid }; a segment
/// through a cell corner steps diagonally. visit(CellIndex) may return bool: false stops the
/// traversal. A segment with a non-finite coordinate visits nothing.
template <typename Visit>
void traverseSegment(const GridGeometry& geometry, double x0, double y0, double x1, double y1,
                     Visit&& visit) {
  detail::traverseSegmentTimed(geometry, x0, y0, x1, y1, [&visit](CellIndex cell, double /*t*/) {
    return detail::visitAndContinue(visit, cell);
  });
}

}  // namespace bioloc
