#include "bioloc/core/posecell/detail/activity_ops.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "bioloc/core/posecell/detail/parallel_bricks.hpp"

namespace bioloc::posecell {
namespace {

// Applies op_for_brick(i) to every cell of brick i, bricks in parallel, then drops
// all-zero bricks.
template <typename OpForBrick>
void mapCellsPerBrick(BrickField& field, PassWorkspace& workspace, OpForBrick op_for_brick) {
  workspace.keep.resize(field.size());
  forBricks(field.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      // Cells outside the box are 0 and op(0) is 0 for every op here; values only
      // shrink, so the box stays a superset.
      const auto op = op_for_brick(i);
      float* cells = field.data(i);
      const BrickBox& box = field.box(i);
      bool any = false;
      for (int lt = box.lo[2]; lt <= box.hi[2]; ++lt) {
        for (int ly = box.lo[1]; ly <= box.hi[1]; ++ly) {
          float* row = cells + brickLocal(0, ly, lt);
          for (int lx = 0; lx < kBrickEdge; ++lx) {
            row[lx] = op(row[lx]);
            any |= row[lx] != 0.0f;
          }
        }
      }
      workspace.keep[i] = any ? 1 : 0;
    }
  });
  field.compact(workspace.keep);
}

// Applies op to every cell of every brick in parallel, then drops all-zero bricks.
template <typename Op>
void mapCells(BrickField& field, PassWorkspace& workspace, Op op) {
  mapCellsPerBrick(field, workspace, [&op](std::size_t) { return op; });
}

// Subtracts the threshold from every cell, clamped at 0 (the paper's global inhibition).
auto subtractClamped(float threshold) {
  return [threshold](float v) { return v > threshold ? v - threshold : 0.0f; };
}

// The largest cell of brick i (over its box; the rest is 0).
float brickMaximum(const BrickField& field, std::size_t i) {
  const float* cells = field.data(i);
  const BrickBox& box = field.box(i);
  float m = 0.0f;
  for (int lt = box.lo[2]; lt <= box.hi[2]; ++lt) {
    for (int ly = box.lo[1]; ly <= box.hi[1]; ++ly) {
      const float* row = cells + brickLocal(0, ly, lt);
      for (int lx = 0; lx < kBrickEdge; ++lx) m = std::max(m, row[lx]);
    }
  }
  return m;
}

// Whether brick theta index b lies within `reach` of a (both in [0, nbt)), theta wrapping
// over nbt bricks (a reach spanning every theta brick takes them all).
bool thetaWithinReach(int a, int b, int reach, int nbt) {
  if (2 * reach + 1 >= nbt) return true;
  const int d = b >= a ? b - a : b - a + nbt;  // (b - a) mod nbt, without a division
  return d <= reach || d >= nbt - reach;
}

// The largest brick maximum within `reach` bricks of brick i (x, y bounded, theta wraps),
// from the brick directory: (2 reach + 1)^3 look-ups.
float regionalMaximumByLookUp(const BrickField& field, std::span<const float> brick_max,
                              const BrickCoord& c, int reach) {
  const int nbt = field.bricksTheta();
  const int t_span = std::min(2 * reach + 1, nbt);
  const int x0 = std::max(0, c.bx - reach);
  const int x1 = std::min(field.bricksX() - 1, c.bx + reach);
  const int y0 = std::max(0, c.by - reach);
  const int y1 = std::min(field.bricksY() - 1, c.by + reach);
  float m = 0.0f;
  for (int k = 0; k < t_span; ++k) {
    const int bt = ((c.btheta - reach + k) % nbt + nbt) % nbt;
    for (int by = y0; by <= y1; ++by) {
      for (int bx = x0; bx <= x1; ++bx) {
        const std::int32_t j = field.indexOf(field.brickId(bx, by, bt));
        if (j >= 0) m = std::max(m, brick_max[static_cast<std::size_t>(j)]);
      }
    }
  }
  return m;
}

// The same maximum from the held bricks' coordinates, one test per held brick: cheaper
// than the look-ups while the field holds fewer bricks than a region has (a tracking
// packet's dozen). The same set of bricks, and a maximum does not depend on the order.
float regionalMaximumByScan(std::span<const BrickCoord> coords, std::span<const float> brick_max,
                            const BrickCoord& c, int reach, int nbt) {
  float m = 0.0f;
  for (std::size_t j = 0; j < coords.size(); ++j) {
    const BrickCoord& o = coords[j];
    if (std::abs(o.bx - c.bx) <= reach && std::abs(o.by - c.by) <= reach &&
        thetaWithinReach(c.btheta, o.btheta, reach, nbt)) {
      m = std::max(m, brick_max[j]);
    }
  }
  return m;
}

}  // namespace

bool regionalMaximaByScan(std::size_t bricks, int reach) {
  const auto side = static_cast<std::size_t>(2 * reach + 1);
  return bricks <= side * side * side;
}

void inhibitRegionally(BrickField& field, float fraction, int reach, float floor,
                       PassWorkspace& workspace) {
  if (!(fraction > 0.0f) || field.empty()) return;
  const std::size_t n = field.size();
  workspace.brick_max.resize(n);
  workspace.thresholds.resize(n);
  workspace.coords.resize(n);
  forBricks(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      workspace.brick_max[i] = brickMaximum(field, i);
      workspace.coords[i] = field.brickCoord(field.id(i));
    }
  });
  // A maximum is exact in any order, so the serial scan is thread-count independent.
  const float lowest_reference =
      floor * *std::max_element(workspace.brick_max.begin(), workspace.brick_max.end());
  const bool by_scan = regionalMaximaByScan(n, reach);
  forBricks(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      const BrickCoord& c = workspace.coords[i];
      const float nearby = by_scan ? regionalMaximumByScan(workspace.coords, workspace.brick_max, c,
                                                           reach, field.bricksTheta())
                                   : regionalMaximumByLookUp(field, workspace.brick_max, c, reach);
      workspace.thresholds[i] = fraction * std::max(nearby, lowest_reference);
    }
  });
  mapCellsPerBrick(field, workspace,
                   [&](std::size_t i) { return subtractClamped(workspace.thresholds[i]); });
}

void inhibitGlobally(BrickField& field, float threshold, PassWorkspace& workspace) {
  if (!(threshold > 0.0f)) return;
  mapCells(field, workspace, subtractClamped(threshold));
}

double normalizeActivity(BrickField& field) {
  const double total = field.sum();
  if (!(total > 0.0) || !std::isfinite(total)) {
    field.clear();
    return total;
  }
  const auto scale = static_cast<float>(1.0 / total);
  forBricks(field.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      float* cells = field.data(i);
      const BrickBox& box = field.box(i);
      for (int lt = box.lo[2]; lt <= box.hi[2]; ++lt) {
        for (int ly = box.lo[1]; ly <= box.hi[1]; ++ly) {
          float* row = cells + brickLocal(0, ly, lt);
          for (int lx = 0; lx < kBrickEdge; ++lx) row[lx] *= scale;
        }
      }
    }
  });
  return total;
}

void pruneActivity(BrickField& field, float fraction, PassWorkspace& workspace) {
  const float threshold = fraction * field.maxValue();
  if (!(threshold > 0.0f)) return;
  mapCells(field, workspace, [threshold](float v) { return v < threshold ? 0.0f : v; });
}

}  // namespace bioloc::posecell
