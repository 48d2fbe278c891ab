#include "bioloc/core/mcl/systematic_resampler.hpp"

#include <algorithm>

namespace bioloc::mcl {

namespace {

// The last entry with positive weight: rounding may push a point to the very total, and
// it must not land on trailing zero-weight entries.
std::size_t lastPositive(std::span<const double> cumulative) {
  const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), cumulative.back());
  return static_cast<std::size_t>(it - cumulative.begin());
}

}  // namespace

void systematicResample(std::span<const double> cumulative, std::size_t count, double offset,
                        std::span<std::size_t> indices) {
  if (count == 0 || cumulative.empty()) {
    return;
  }
  const double total = cumulative.back();
  const double step = total / static_cast<double>(count);
  const std::size_t last = lastPositive(cumulative);
  std::size_t i = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double point = (offset + static_cast<double>(j)) * step;
    // Strict comparison skips zero-weight entries, whose interval is empty.
    while (i < last && cumulative[i] <= point) {
      ++i;
    }
    indices[j] = i;
  }
}

std::size_t drawFromCumulative(std::span<const double> cumulative, double u) {
  const double point = u * cumulative.back();
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), point);
  const auto i = static_cast<std::size_t>(it - cumulative.begin());
  return std::min(i, lastPositive(cumulative));
}

void GuideTable::build(std::span<const double> cumulative) {
  cumulative_ = cumulative;
  last_ = lastPositive(cumulative);
  const std::size_t n = cumulative.size();
  const double total = cumulative.back();
  guide_.resize(n);
  // guide_[k] = the first index whose cumulative weight exceeds k/n · total.
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double point = static_cast<double>(k) / static_cast<double>(n) * total;
    while (i < last_ && cumulative[i] <= point) {
      ++i;
    }
    guide_[k] = i;
  }
}

std::size_t GuideTable::draw(double u) const {
  const double point = u * cumulative_.back();
  const std::size_t n = guide_.size();
  const std::size_t k = std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
  std::size_t i = guide_[k];
  // Walk both ways, so rounding in k/n · total can never make the answer differ from a
  // binary search.
  while (i > 0 && cumulative_[i - 1] > point) {
    --i;
  }
  while (i < last_ && cumulative_[i] <= point) {
    ++i;
  }
  return i;
}

}  // namespace bioloc::mcl
