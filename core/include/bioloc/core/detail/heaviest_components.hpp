#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace bioloc::detail {

/// @brief Ranks union-find components by mass for the summaries that want the k heaviest
/// (pose-cell packets, MCL clusters). Buffers are kept, so a warmed-up ranking does not
/// allocate.
class ComponentRanking {
 public:
  /// @brief Keeps the `k` heaviest of the components (indices i with isComponent(i)),
  /// heaviest first; ties go to the lower index, so the order depends on the masses alone.
  template <typename IsComponent>
  void rank(std::span<const double> mass, std::size_t k, IsComponent isComponent) {
    order_.clear();
    for (std::size_t i = 0; i < mass.size(); ++i) {
      if (isComponent(i)) order_.push_back(static_cast<std::uint32_t>(i));
    }
    const auto heavier = [&](std::uint32_t a, std::uint32_t b) {
      return mass[a] > mass[b] || (mass[a] == mass[b] && a < b);
    };
    const std::size_t keep = std::min(k, order_.size());
    std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(keep),
                      order_.end(), heavier);
    order_.resize(keep);
    rank_.assign(mass.size(), -1);
    for (std::size_t r = 0; r < keep; ++r) rank_[order_[r]] = static_cast<std::int32_t>(r);
  }
  /// @brief Room for ranking up to `components` components without reallocation.
  void reserve(std::size_t components) {
    order_.reserve(components);
    rank_.reserve(components);
  }
  /// @brief The kept components, heaviest first.
  [[nodiscard]] std::span<const std::uint32_t> kept() const { return order_; }
  /// @brief A component's rank among the kept, or -1: one pass over the members can then
  /// accumulate every kept component at once.
  [[nodiscard]] std::int32_t rankOf(std::size_t component) const { return rank_[component]; }

 private:
  std::vector<std::uint32_t> order_;
  std::vector<std::int32_t> rank_;
};

}  // namespace bioloc::detail
