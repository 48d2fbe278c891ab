#include "bioloc/core/posecell/detail/pooled_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "bioloc/core/detail/parallel_loops.hpp"
#include "bioloc/core/error.hpp"

namespace bioloc::posecell {
namespace {

// Rows per task while pooling.
constexpr std::size_t kPoolRowGrain = 32;
constexpr int kQuanta = 255;

}  // namespace

int ceilLog2(std::int64_t n) {
  int h = 0;
  while ((std::int64_t{1} << h) < n) ++h;
  return h;
}

PooledLikelihood::PooledLikelihood(const LikelihoodGrid& grid, int first, int last) {
  if (first < 1 || last < first) {
    throw ConfigError("pooled likelihood: levels " + std::to_string(first) + " .. " +
                      std::to_string(last) + " are not 1 <= first <= last");
  }
  first_ = first;
  const GridGeometry& g = grid.geometry();
  width_ = g.width;
  height_ = g.height;
  float top = grid.outside_value;
  for (const float v : grid.values.cells) top = std::max(top, v);
  // A quantum a hair above top / 255, so that 255 quanta bound the largest value.
  quantum_ = top > 0.0f ? static_cast<double>(top) / kQuanta * (1.0 + 1e-7) : 1.0;
  outside_ = quantize(grid.outside_value);
  levels_.resize(static_cast<std::size_t>(last - first + 1));
  Level below;
  buildFirstLevel(grid, below);
  for (int h = 1; h <= last; ++h) {
    Level next;
    if (h < last) buildNextLevel(below, h, next);
    // Level h + 1 is built: level h is kept (moved) or dropped.
    if (h >= first) levels_[static_cast<std::size_t>(h - first)] = std::move(below);
    below = std::move(next);
  }
}

std::uint8_t PooledLikelihood::quantize(float value) const {
  if (!(value > 0.0f)) return 0;
  double q = std::ceil(static_cast<double>(value) / quantum_);
  if (q * quantum_ < static_cast<double>(value)) q += 1.0;
  return static_cast<std::uint8_t>(std::min(q, static_cast<double>(kQuanta)));
}

void PooledLikelihood::buildFirstLevel(const LikelihoodGrid& grid, Level& out) const {
  const auto w = static_cast<std::size_t>(width_);
  out.resize(w * static_cast<std::size_t>(height_));
  const float* values = grid.values.cells.data();
  parallelFor(
      static_cast<std::size_t>(height_), kPoolRowGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t y = begin; y != end; ++y) {
          const float* row0 = values + y * w;
          const float* row1 =
              y + 1 < static_cast<std::size_t>(height_) ? row0 + w : row0;  // clipped
          for (std::size_t x = 0; x < w; ++x) {
            const std::size_t x1 = x + 1 < w ? x + 1 : x;
            const float m = std::max(std::max(row0[x], row0[x1]), std::max(row1[x], row1[x1]));
            out[y * w + x] = quantize(m);
          }
        }
      });
}

void PooledLikelihood::buildNextLevel(const Level& below, int h_below, Level& out) const {
  // Window 2^(h+1) = the four windows 2^h at offsets {0, 2^h}^2; those
  // starting off the grid hold nothing of it (the window is clipped at the grid's end).
  const auto w = static_cast<std::size_t>(width_);
  const std::size_t step = std::size_t{1} << static_cast<unsigned>(h_below);
  out.resize(below.size());
  parallelFor(static_cast<std::size_t>(height_), kPoolRowGrain,
              [&](std::size_t begin, std::size_t end) {
                for (std::size_t y = begin; y != end; ++y) {
                  const std::uint8_t* row0 = below.data() + y * w;
                  const std::uint8_t* row1 =
                      y + step < static_cast<std::size_t>(height_) ? row0 + step * w : nullptr;
                  for (std::size_t x = 0; x < w; ++x) {
                    const bool right = x + step < w;
                    std::uint8_t m = row0[x];
                    if (right) m = std::max(m, row0[x + step]);
                    if (row1 != nullptr) {
                      m = std::max(m, row1[x]);
                      if (right) m = std::max(m, row1[x + step]);
                    }
                    out[y * w + x] = m;
                  }
                }
              });
}

}  // namespace bioloc::posecell
