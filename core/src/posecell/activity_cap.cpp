#include "activity_cap.hpp"

#include <bit>
#include <cstdint>

#include "bioloc/core/posecell/detail/parallel_bricks.hpp"

namespace bioloc::posecell {
namespace {

// Cells with activity >= threshold. Integer counts add exactly, so the split of the
// reduction never changes the total.
std::size_t countAtLeast(const BrickField& field, float threshold) {
  const auto count_range = [&](std::size_t begin, std::size_t end) {
    std::size_t n = 0;
    for (std::size_t i = begin; i != end; ++i) {
      const float* cells = field.data(i);
      for (int k = 0; k < kBrickCells; ++k) n += cells[k] >= threshold ? 1 : 0;
    }
    return n;
  };
  if (field.size() <= kSerialBricks) return count_range(0, field.size());
  return parallelReduce(field.size(), 4, std::size_t{0}, count_range,
                        [](std::size_t a, std::size_t b) { return a + b; });
}

}  // namespace

std::size_t capActiveCells(BrickField& field, std::size_t max_cells, PassWorkspace& workspace) {
  if (max_cells == 0) return 0;
  const std::size_t active = field.activeCellCount();
  if (active <= max_cells) return 0;
  // Non-negative floats order like their bit patterns. Invariant: count(>= lo) > max_cells
  // and count(>= hi) <= max_cells; lo starts at the smallest positive float, hi one past
  // the maximum (nothing reaches it).
  std::uint32_t lo = 1;
  std::uint32_t hi = std::bit_cast<std::uint32_t>(field.maxValue()) + 1;
  while (hi - lo > 1) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (countAtLeast(field, std::bit_cast<float>(mid)) > max_cells) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const float threshold = std::bit_cast<float>(hi);
  workspace.keep.resize(field.size());
  forBricks(field.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      float* cells = field.data(i);
      bool any = false;
      for (int k = 0; k < kBrickCells; ++k) {
        if (cells[k] < threshold) cells[k] = 0.0f;
        any |= cells[k] != 0.0f;
      }
      workspace.keep[i] = any ? 1 : 0;
    }
  });
  field.compact(workspace.keep);
  return active - field.activeCellCount();
}

}  // namespace bioloc::posecell
