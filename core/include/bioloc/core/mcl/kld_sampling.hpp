#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>

#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl {

/// @brief Edge of a KLD histogram bin in x and y, metres (AMCL's kd-tree leaf size).
inline constexpr double kKldBinXy = 0.5;
/// @brief Number of heading bins over a full turn: 10° each, as AMCL.
inline constexpr int kKldThetaBins = 36;
/// @brief Edge of a KLD histogram bin in heading, radians.
inline constexpr double kKldBinTheta = 2.0 * std::numbers::pi / kKldThetaBins;

/// @brief Integer coordinates of a KLD histogram bin; itheta lies in [0, kKldThetaBins).
struct KldBin {
  int ix = 0;
  int iy = 0;
  int itheta = 0;
  bool operator==(const KldBin&) const = default;
};

/// @brief The bin holding a pose (heading wrapped, so θ = π and θ = -π share a bin).
[[nodiscard]] KldBin kldBinOf(const Pose2D& pose);

/// @brief A bin packed into one integer, for hash sets. x and y must lie within about
/// ±5·10⁵ m of the origin (far beyond any map).
[[nodiscard]] std::uint64_t packKldBin(const KldBin& bin);

/// @brief The inverse of packKldBin.
[[nodiscard]] KldBin unpackKldBin(std::uint64_t key);

/// @brief packKldBin(kldBinOf(pose)).
[[nodiscard]] inline std::uint64_t kldBinKey(const Pose2D& pose) {
  return packKldBin(kldBinOf(pose));
}

/// @brief Hash for packed bins. The identity hash of std::hash would keep only the low
/// bits (heading and part of y) in a power-of-two table, piling every x into one bucket.
struct KldBinHash {
  /// @brief A well-mixed hash of a packed bin.
  [[nodiscard]] std::size_t operator()(std::uint64_t key) const {
    key = (key ^ (key >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    key = (key ^ (key >> 27U)) * 0x94D049BB133111EBULL;
    return static_cast<std::size_t>(key ^ (key >> 31U));
  }
};

/// @brief Fox's (2003) sample-size bound for k occupied bins, clamped to
/// [min_particles, max_particles]:
/// n = ⌈(k-1)/(2ε) · (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) · z)³⌉.
///
/// For k ≤ 1 the formula gives no bound and, as in AMCL, max_particles is returned.
[[nodiscard]] std::size_t kldSampleBound(std::size_t occupied_bins, double kld_err, double kld_z,
                                         std::size_t min_particles, std::size_t max_particles);

/// @brief The standard normal quantile Φ⁻¹(p), accurate to about 1e-15 relative.
/// @throws ConfigError unless 0 < p < 1.
[[nodiscard]] double inverseNormalCdf(double p);

/// @brief The kld_z that makes the KLD bound hold with probability p: Φ⁻¹(p).
///
/// This is the conversion nav2 omits when it feeds pf_z = 0.99 straight into the bound.
/// @throws ConfigError unless 0 < p < 1.
[[nodiscard]] inline double kldZFromProbability(double p) { return inverseNormalCdf(p); }

}  // namespace bioloc::mcl
