#pragma once

#include "bioloc/frontend/sim/world.hpp"

namespace bioloc::sim::test {

/// @brief Whether two worlds have the same walls, vertex for vertex, in the same order:
/// what "the same world" means for a seed.
inline bool sameWalls(const World& a, const World& b) {
  if (a.walls().size() != b.walls().size()) return false;
  for (std::size_t i = 0; i < a.walls().size(); ++i) {
    const auto& pa = a.walls()[i];
    const auto& pb = b.walls()[i];
    if (pa.size() != pb.size()) return false;
    for (std::size_t k = 0; k < pa.size(); ++k) {
      if (pa[k].x != pb[k].x || pa[k].y != pb[k].y) return false;
    }
  }
  return true;
}

}  // namespace bioloc::sim::test
