#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace bioloc::mcl {

/// @brief Low-variance (systematic) resampling, Probabilistic Robotics Table 4.4.
///
/// Draws count indices with one random offset: the points (offset + j) / count · total,
/// j = 0 … count-1, are looked up in the cumulative weights. Index i is therefore chosen
/// ⌊count·wᵢ⌋ or ⌈count·wᵢ⌉ times (wᵢ normalised), never a zero-weight index. The indices
/// come out in ascending order.
/// @param cumulative running sums of the weights (cumulative[i] = w₀ + … + wᵢ); the last
///        entry is the total and must be positive.
/// @param offset a uniform number in [0, 1).
/// @param indices receives the chosen indices; must hold at least count entries.
void systematicResample(std::span<const double> cumulative, std::size_t count, double offset,
                        std::span<std::size_t> indices);

/// @brief The index whose cumulative interval [cumulative[i-1], cumulative[i]) holds
/// u · total (binary search), for draws that come one at a time.
[[nodiscard]] std::size_t drawFromCumulative(std::span<const double> cumulative, double u);

/// @brief Exact draws from cumulative weights in expected O(1) time: a guide table
/// (Chen & Asau 1974) of where each of n equal slices of [0, total) starts, then a short
/// linear walk. Same result as drawFromCumulative, without the binary search's cache misses.
class GuideTable {
 public:
  /// @brief Reserves room for tables over up to `capacity` weights.
  void reserve(std::size_t capacity) { guide_.reserve(capacity); }
  /// @brief Indexes `cumulative` (see systematicResample), which must outlive the table's use.
  void build(std::span<const double> cumulative);
  /// @brief The index whose interval holds u · total, u in [0, 1).
  [[nodiscard]] std::size_t draw(double u) const;

 private:
  std::span<const double> cumulative_;
  std::vector<std::size_t> guide_;
  std::size_t last_ = 0;
};

}  // namespace bioloc::mcl
