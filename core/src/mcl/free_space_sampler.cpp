#include "bioloc/core/mcl/free_space_sampler.hpp"

#include <algorithm>
#include <numbers>

#include "bioloc/core/detail/parallel_loops.hpp"
#include "bioloc/core/error.hpp"

namespace bioloc::mcl {
namespace {

// Mask rows per task when collecting the runs.
constexpr std::size_t kRowGrain = 64;

// Calls run(ix, length) for each maximal run of free cells of one mask row, left to right.
template <typename Run>
void forEachFreeRun(const std::uint8_t* row, int width, Run&& run) {
  for (int ix = 0; ix < width;) {
    if (row[ix] == 0) {
      ++ix;
      continue;
    }
    const int start = ix;
    while (ix < width && row[ix] != 0) ++ix;
    run(start, ix - start);
  }
}

}  // namespace

FreeSpaceSampler::FreeSpaceSampler(const Grid2D<std::uint8_t>& free_mask)
    : geometry_(free_mask.geometry) {
  const auto height = static_cast<std::size_t>(std::max(geometry_.height, 0));
  const auto width = static_cast<std::size_t>(std::max(geometry_.width, 0));
  auto row = [&](std::size_t iy) { return free_mask.cells.data() + iy * width; };
  // Two passes over the rows, each row on its own: count the runs and free cells of every
  // row, then write each row's runs at its offset. The list is in row-major order whatever
  // the thread count.
  std::vector<std::size_t> runs_before(height + 1, 0);
  std::vector<std::size_t> free_before(height + 1, 0);
  parallelFor(height, kRowGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t iy = begin; iy != end; ++iy) {
      forEachFreeRun(row(iy), geometry_.width, [&](int, int length) {
        ++runs_before[iy + 1];
        free_before[iy + 1] += static_cast<std::size_t>(length);
      });
    }
  });
  for (std::size_t iy = 0; iy < height; ++iy) {
    runs_before[iy + 1] += runs_before[iy];
    free_before[iy + 1] += free_before[iy];
  }
  free_count_ = free_before[height];
  runs_.resize(runs_before[height]);
  parallelFor(height, kRowGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t iy = begin; iy != end; ++iy) {
      std::size_t r = runs_before[iy];
      std::size_t rank = free_before[iy];
      forEachFreeRun(row(iy), geometry_.width, [&](int ix, int length) {
        runs_[r++] = FreeRun{rank, ix, static_cast<int>(iy)};
        rank += static_cast<std::size_t>(length);
      });
    }
  });
  if (free_count_ == 0 || !(geometry_.resolution > 0.0)) {
    throw ConfigError("MCL free-space mask has no free cell to place particles in");
  }
}

CellIndex FreeSpaceSampler::freeCell(std::size_t k) const {
  // The last run starting at or before rank k holds it.
  const auto after =
      std::upper_bound(runs_.begin(), runs_.end(), k,
                       [](std::size_t rank, const FreeRun& r) { return rank < r.first_rank; });
  const FreeRun& run = *(after - 1);
  return {run.ix + static_cast<int>(k - run.first_rank), run.iy};
}

Pose2D FreeSpaceSampler::sample(double u_cell, double u_x, double u_y, double u_theta) const {
  const std::size_t n = free_count_;
  const auto k = std::min(static_cast<std::size_t>(u_cell * static_cast<double>(n)), n - 1);
  const CellIndex c = freeCell(k);
  // Shrunk by a hair so that rounding never puts a point on the next cell's edge.
  constexpr double kInside = 1.0 - 1e-9;
  return {geometry_.origin_x + (c.ix + u_x * kInside) * geometry_.resolution,
          geometry_.origin_y + (c.iy + u_y * kInside) * geometry_.resolution,
          normalizeAngle((2.0 * u_theta - 1.0) * std::numbers::pi)};
}

}  // namespace bioloc::mcl
