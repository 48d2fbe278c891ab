#pragma once

#include <cstdint>
#include <random>

namespace bioloc::sim {

/// @brief The simulator's random source: std::mt19937_64 with distributions implemented here.
///
/// std::mt19937_64's output sequence is fixed by the C++ standard, but the standard library's
/// distributions (std::normal_distribution and friends) are not, so each is written out here
/// and the simulator's files come out byte-identical with any standard library.
class SimRandom {
 public:
  /// @brief A generator seeded with `seed` directly.
  explicit SimRandom(std::uint64_t seed) : engine_(seed) {}

  /// @brief An independent generator for one part of the simulation (trajectory, LiDAR,
  /// odometry...), so that changing one part's settings leaves the others' draws unchanged.
  static SimRandom forStream(std::uint64_t seed, std::uint64_t stream);

  /// @brief 64 raw bits.
  std::uint64_t bits() { return engine_(); }
  /// @brief Uniform in [0, 1), from the top 53 bits of one draw.
  double uniform();
  /// @brief Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// @brief Uniform integer in [lo, hi] (inclusive), without modulo bias.
  int uniformInt(int lo, int hi);
  /// @brief Standard normal, by the Box–Muller transform (each pair of uniforms gives two).
  double gaussian();
  /// @brief Normal with the given mean and standard deviation.
  double gaussian(double mean, double sigma) { return mean + sigma * gaussian(); }
  /// @brief true with probability p.
  bool bernoulli(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace bioloc::sim
