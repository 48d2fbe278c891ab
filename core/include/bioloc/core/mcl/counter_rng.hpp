#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace bioloc::mcl {

/// @brief What a random draw is for. Each purpose has its own counter space, so adding
/// draws to one stage never shifts the numbers another stage sees.
enum class RngStream : std::uint64_t {
  InitPose = 1,      ///< initial particle poses
  Motion = 2,        ///< motion-model noise
  ResampleSize = 3,  ///< the KLD size pass of resampling
  ResampleDraw = 4,  ///< the systematic-resampling offset
  RecoveryCoin = 5,  ///< whether a resampled slot becomes a random particle
  RecoveryPose = 6,  ///< the pose of a random (recovery) particle
};

/// @brief SplitMix64's step: adds the golden-ratio increment, then a bijective 64-bit
/// mixer with full avalanche.
[[nodiscard]] constexpr std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

/// @brief The draws of one index (one particle or slot) within one stream: draw d is
/// output d of a SplitMix64 sequence whose start is a hash of the whole key.
class IndexDraws {
 public:
  /// @brief Draws from a hashed key (see StreamDraws::at).
  explicit constexpr IndexDraws(std::uint64_t key) : key_(key) {}

  /// @brief 64 random bits.
  [[nodiscard]] constexpr std::uint64_t bits(std::uint64_t draw) const {
    return splitMix64(key_ + draw * 0x9E3779B97F4A7C15ULL);
  }
  /// @brief Uniform in [0, 1), 53 random bits.
  [[nodiscard]] double uniform(std::uint64_t draw) const {
    return static_cast<double>(bits(draw) >> 11U) * 0x1.0p-53;
  }
  /// @brief Two independent standard normals by Box–Muller from the uniform draws 2·draw
  /// and 2·draw+1.
  [[nodiscard]] std::pair<double, double> normalPair(std::uint64_t draw) const {
    // 1 - u lies in (0, 1], so the logarithm is finite.
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform(2 * draw)));
    const double angle = 2.0 * std::numbers::pi * uniform(2 * draw + 1);
    return {radius * std::cos(angle), radius * std::sin(angle)};
  }
  /// @brief One standard normal: the first of normalPair(draw).
  [[nodiscard]] double normal(std::uint64_t draw) const { return normalPair(draw).first; }

 private:
  std::uint64_t key_;
};

/// @brief The draws of one (seed, epoch, stream): hashed once, then cheap per index.
class StreamDraws {
 public:
  /// @brief A stream from its hashed key (see CounterRng::stream).
  explicit constexpr StreamDraws(std::uint64_t key) : key_(key) {}
  /// @brief The draws of one index.
  [[nodiscard]] constexpr IndexDraws at(std::uint64_t index) const {
    return IndexDraws(splitMix64(key_ ^ splitMix64(index)));
  }

 private:
  std::uint64_t key_;
};

/// @brief Counter-based random numbers: a pure hash of (seed, epoch, stream, index, draw).
///
/// There is no generator state to share or to advance, so particle i draws the same
/// numbers whichever thread handles it and in whatever order: results are bit-identical
/// for any thread count. The filter bumps the epoch once per randomised stage call.
class CounterRng {
 public:
  /// @brief A generator for one seed.
  explicit constexpr CounterRng(std::uint64_t seed) : key_(splitMix64(seed)) {}

  /// @brief The draws of one stage call.
  [[nodiscard]] constexpr StreamDraws stream(std::uint64_t epoch, RngStream stream) const {
    return StreamDraws(splitMix64(splitMix64(key_ ^ epoch) ^ static_cast<std::uint64_t>(stream)));
  }
  /// @brief 64 random bits for one (epoch, stream, index, draw).
  [[nodiscard]] constexpr std::uint64_t bits(std::uint64_t epoch, RngStream s, std::uint64_t index,
                                             std::uint64_t draw) const {
    return stream(epoch, s).at(index).bits(draw);
  }
  /// @brief Uniform in [0, 1) for one (epoch, stream, index, draw).
  [[nodiscard]] double uniform(std::uint64_t epoch, RngStream s, std::uint64_t index,
                               std::uint64_t draw) const {
    return stream(epoch, s).at(index).uniform(draw);
  }
  /// @brief Standard normal for one (epoch, stream, index, draw); uses uniform draws
  /// 2·draw and 2·draw+1.
  [[nodiscard]] double normal(std::uint64_t epoch, RngStream s, std::uint64_t index,
                              std::uint64_t draw) const {
    return stream(epoch, s).at(index).normal(draw);
  }

 private:
  std::uint64_t key_;
};

}  // namespace bioloc::mcl
