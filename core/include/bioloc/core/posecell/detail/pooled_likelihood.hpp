#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bioloc/core/likelihood_grid.hpp"

namespace bioloc::posecell {

/// @brief Max-pooled copies of a likelihood grid: level h holds, for every grid cell (x, y),
/// an upper bound of the grid over the window [x, x + 2^h) x [y, y + 2^h), cells off the
/// grid counting as its outside value.
///
/// The precomputation grids of branch-and-bound scan matching (Olson 2009; Cartographer's
/// fast correlative matcher): one look-up bounds a beam's score over every pose of a block
/// of pose cells. Values are quantized upwards to bytes (a quarter of the floats' memory),
/// so a bound is a whole number of quanta, each quantum() of likelihood; a level costs one
/// byte per grid cell and is built from the one below in linear time.
class PooledLikelihood {
 public:
  PooledLikelihood() = default;
  /// @brief Levels `first` .. `last` of `grid` (1 <= first <= last), built in parallel (the
  /// same bytes for any thread count); the levels below `first` are built and dropped.
  PooledLikelihood(const LikelihoodGrid& grid, int first, int last);

  /// @brief The highest level built.
  [[nodiscard]] int levels() const { return first_ + static_cast<int>(levels_.size()) - 1; }
  /// @brief Likelihood per quantum (a bound of q quanta bounds the grid by q * quantum()).
  [[nodiscard]] double quantum() const { return quantum_; }
  /// @brief Quanta bounding the grid over [x, x + 2^h) x [y, y + 2^h), grid cells (any
  /// integers, on or off the grid), for h <= levels(); below the first level kept, that
  /// level's larger window bounds it.
  /// Inline: the search calls it once per beam and block, tens of millions of times.
  [[nodiscard]] std::uint32_t bound(std::int64_t x, std::int64_t y, int h) const {
    h = std::max(h, first_);
    const std::int64_t s = std::int64_t{1} << h;
    if (x + s <= 0 || y + s <= 0 || x >= width_ || y >= height_) return outside_;
    // The window's part on the grid starts at the clamped corner and ends no later than the
    // clamped corner's own window: that window's bound covers it.
    const bool clipped = x < 0 || y < 0 || x + s > width_ || y + s > height_;
    const std::int64_t cx = std::max<std::int64_t>(x, 0);
    const std::int64_t cy = std::max<std::int64_t>(y, 0);
    const std::uint8_t inside =
        levels_[static_cast<std::size_t>(h - first_)][static_cast<std::size_t>(cy * width_ + cx)];
    return clipped ? std::max(inside, outside_) : inside;
  }
  /// @brief The smallest whole number of quanta at or above a likelihood value.
  [[nodiscard]] std::uint8_t quantize(float value) const;

 private:
  using Level = std::vector<std::uint8_t>;
  void buildFirstLevel(const LikelihoodGrid& grid, Level& out) const;
  void buildNextLevel(const Level& below, int h_below, Level& out) const;

  int width_ = 0;
  int height_ = 0;
  double quantum_ = 1.0;
  std::uint8_t outside_ = 0;  // the outside value, quantized
  int first_ = 1;
  std::vector<Level> levels_;  // levels_[h - first_]: row-major, width_ x height_
};

/// @brief ceil(log2(n)) for n >= 1 (0 for n <= 1).
[[nodiscard]] int ceilLog2(std::int64_t n);

}  // namespace bioloc::posecell
