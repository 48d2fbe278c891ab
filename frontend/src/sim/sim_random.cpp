#include "bioloc/frontend/sim/sim_random.hpp"

#include <cmath>
#include <numbers>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

// SplitMix64 finaliser: decorrelates nearby (seed, stream) pairs before seeding.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

SimRandom SimRandom::forStream(std::uint64_t seed, std::uint64_t stream) {
  return SimRandom(mix(mix(seed) ^ (stream * 0xd1b54a32d192ed03ULL)));
}

double SimRandom::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

int SimRandom::uniformInt(int lo, int hi) {
  if (hi < lo) throw ConfigError("SimRandom::uniformInt: empty range");
  const std::uint64_t span =
      static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - static_cast<std::int64_t>(lo)) + 1;
  // Reject the top partial block of 2^64 so that every value is equally likely.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t draw = engine_();
  while (draw >= limit) draw = engine_();
  return static_cast<int>(static_cast<std::int64_t>(lo) + static_cast<std::int64_t>(draw % span));
}

double SimRandom::gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1] keeps the logarithm finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double phase = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(phase);
  has_spare_ = true;
  return radius * std::cos(phase);
}

}  // namespace bioloc::sim
