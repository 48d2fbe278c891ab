#include "bioloc/core/posecell/detail/activity_ops.hpp"

#include <algorithm>
#include <cmath>

#include "bioloc/core/posecell/detail/parallel_bricks.hpp"

namespace bioloc::posecell {
namespace {

// Applies op to every cell of every brick in parallel, then drops all-zero bricks.
template <typename Op>
void mapCells(BrickField& field, PassWorkspace& workspace, Op op) {
  workspace.keep.resize(field.size());
  forBricks(field.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      // Cells outside the box are 0 and op(0) is 0 for every op here; values only
      // shrink, so the box stays a superset.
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

}  // namespace

void inhibitGlobally(BrickField& field, float threshold, PassWorkspace& workspace) {
  if (!(threshold > 0.0f)) return;
  mapCells(field, workspace, [threshold](float v) { return v > threshold ? v - threshold : 0.0f; });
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
