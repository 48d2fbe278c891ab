#pragma once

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
  [[nodiscard]] std::uint32_t bound(std::int64_t x, std::int64_t y, int h) const;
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
