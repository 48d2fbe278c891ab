#pragma once

#include <cstddef>

#include "bioloc/core/detail/parallel_loops.hpp"

namespace bioloc::posecell {

/// @brief Below this many bricks a light stage (a few operations per cell) runs on the
/// calling thread: waking TBB workers costs more than the work.
inline constexpr std::size_t kSerialBricks = 48;

/// @brief Calls body(begin, end) over brick indices [0, n), in parallel when n exceeds
/// serial_below (heavy stages, microseconds per brick, pass 1). Each brick's result must
/// depend on that brick alone, so the split never changes the result.
template <typename Body>
void forBricks(std::size_t n, Body&& body, std::size_t serial_below = kSerialBricks) {
  if (n <= serial_below) {
    body(std::size_t{0}, n);
    return;
  }
  const std::size_t grain = serial_below > 1 ? 4 : 1;
  parallelFor(n, grain, body);
}

}  // namespace bioloc::posecell
