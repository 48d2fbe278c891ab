#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief One place the belief holds: a pose-cell packet or an MCL particle cluster.
struct Hypothesis {
  Pose2D pose;  ///< weighted mean (circular in theta)
  /// Covariance of (x, y, theta) over the packet or cluster, m² and rad².
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double weight = 0.0;  ///< its share of the whole belief, in [0, 1]
};

/// @brief Up to kCapacity hypotheses, heaviest first, held inline: an estimate that carries
/// them copies without touching the heap, so a warmed-up update never allocates.
class HypothesisList {
 public:
  /// @brief The most a list holds; push_back() beyond it drops the hypothesis.
  static constexpr std::size_t kCapacity = 16;

  /// @brief Appends `h` unless the list is full.
  void push_back(const Hypothesis& h) {
    if (size_ < kCapacity) items_[size_++] = h;
  }
  /// @brief Keeps the first min(n, size()) hypotheses.
  void truncate(std::size_t n) {
    if (n < size_) size_ = n;
  }
  void clear() { size_ = 0; }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] Hypothesis& operator[](std::size_t i) { return items_[i]; }
  [[nodiscard]] const Hypothesis& operator[](std::size_t i) const { return items_[i]; }
  [[nodiscard]] Hypothesis& front() { return items_[0]; }
  [[nodiscard]] const Hypothesis& front() const { return items_[0]; }
  [[nodiscard]] const Hypothesis& back() const { return items_[size_ - 1]; }
  [[nodiscard]] Hypothesis* begin() { return items_.data(); }
  [[nodiscard]] Hypothesis* end() { return items_.data() + size_; }
  [[nodiscard]] const Hypothesis* begin() const { return items_.data(); }
  [[nodiscard]] const Hypothesis* end() const { return items_.data() + size_; }

 private:
  std::array<Hypothesis, kCapacity> items_{};
  std::size_t size_ = 0;
};

}  // namespace bioloc
