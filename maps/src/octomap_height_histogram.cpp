#include "bioloc/maps/octomap_height_histogram.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "octomap_tree_dispatch.hpp"

namespace bioloc {
namespace {

// Voxels per bin: the smallest round width (1, 2, 5 x 10^k metres) that covers the span
// in max_bins bins, in whole voxels.
int roundBinVoxels(int span_voxels, double res, int max_bins) {
  const double wanted = span_voxels * res / std::max(max_bins, 1);
  double width = res;
  for (double decade = 1e-3; decade < 1e6; decade *= 10.0) {
    for (const double m : {1.0, 2.0, 5.0}) {
      if (m * decade >= wanted) {
        width = m * decade;
        decade = 1e7;  // done
        break;
      }
    }
  }
  return std::max(1, static_cast<int>(std::ceil(width / res - 1e-9)));
}

template <typename Tree>
HeightHistogram histogram(const Tree& tree, double bin_width, int max_bins) {
  const double res = tree.getResolution();
  const unsigned finest = tree.getTreeDepth();
  struct Leaf {
    int z0, size;
  };
  std::vector<Leaf> occupied;
  int lo = INT_MAX, hi = INT_MIN;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const int z0 = static_cast<int>(it.getIndexKey()[2]) - detail::kKeyOrigin;
    const int size = 1 << (finest - it.getDepth());
    occupied.push_back({z0, size});
    lo = std::min(lo, z0);
    hi = std::max(hi, z0 + size);
  }
  HeightHistogram h;
  if (occupied.empty()) return h;
  const int per_bin = bin_width > 0.0 ? std::max(1, static_cast<int>(std::lround(bin_width / res)))
                                      : roundBinVoxels(hi - lo, res, max_bins);
  // Bins aligned to multiples of their width, so the edges are round numbers.
  const int first = static_cast<int>(std::floor(static_cast<double>(lo) / per_bin));
  const int last = static_cast<int>(std::floor(static_cast<double>(hi - 1) / per_bin));
  h.z0 = first * per_bin * res;
  h.bin = per_bin * res;
  h.voxels.assign(static_cast<std::size_t>(last - first + 1), 0);
  for (const Leaf& l : occupied) {
    const std::size_t columns = static_cast<std::size_t>(l.size) * static_cast<std::size_t>(l.size);
    for (int z = l.z0; z < l.z0 + l.size; ++z) {
      const int b = static_cast<int>(std::floor(static_cast<double>(z) / per_bin)) - first;
      h.voxels[static_cast<std::size_t>(b)] += columns;
    }
  }
  return h;
}

}  // namespace

HeightHistogram occupiedHeightHistogram(const octomap::AbstractOccupancyOcTree& tree,
                                        double bin_width, int max_bins) {
  return detail::visitOccupancyTree(
      tree, [&](const auto& t) { return histogram(t, bin_width, max_bins); });
}

}  // namespace bioloc
