#include "bioloc/maps/octomap_tree.hpp"

#include <algorithm>
#include <limits>

#include "octomap_tree_dispatch.hpp"

namespace bioloc {

void OctomapTreeDeleter::operator()(octomap::AbstractOccupancyOcTree* tree) const { delete tree; }

OctomapSummary summarizeOctomap(const octomap::AbstractOccupancyOcTree& tree) {
  return detail::visitOccupancyTree(tree, [](const auto& t) {
    OctomapSummary s;
    s.tree_type = t.getTreeType();
    s.resolution = t.getResolution();
    s.nodes = t.size();
    s.occupancy_threshold = t.getOccupancyThres();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::array<double, 3> lo{kInf, kInf, kInf};
    std::array<double, 3> hi{-kInf, -kInf, -kInf};
    const unsigned finest = t.getTreeDepth();
    for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
      (t.isNodeOccupied(*it) ? s.occupied_leaves : s.free_leaves) += 1;
      if (it.getDepth() < finest) ++s.coarse_leaves;
      const double half = it.getSize() / 2.0;
      const octomap::point3d c = it.getCoordinate();
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], static_cast<double>(c(a)) - half);
        hi[a] = std::max(hi[a], static_cast<double>(c(a)) + half);
      }
    }
    if (s.occupied_leaves + s.free_leaves > 0) {
      s.min = lo;
      s.max = hi;
    }
    return s;
  });
}

}  // namespace bioloc
