#include "octomap_columns.hpp"

#include <algorithm>
#include <climits>
#include <utility>

#include "bioloc/maps/map_size_limit.hpp"
#include "octomap_tree_dispatch.hpp"

namespace bioloc::detail {
namespace {

struct Leaf {
  int x0, y0, z0, size;
  bool occupied;
};

template <typename Tree>
OctomapColumns columnsOf(const Tree& tree) {
  OctomapColumns c;
  c.resolution = tree.getResolution();
  const unsigned finest = tree.getTreeDepth();
  std::vector<Leaf> leaves;
  int x_lo = INT_MAX, y_lo = INT_MAX, x_hi = INT_MIN, y_hi = INT_MIN;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getIndexKey();
    const Leaf l{static_cast<int>(k[0]) - kKeyOrigin, static_cast<int>(k[1]) - kKeyOrigin,
                 static_cast<int>(k[2]) - kKeyOrigin, 1 << (finest - it.getDepth()),
                 tree.isNodeOccupied(*it)};
    x_lo = std::min(x_lo, l.x0);
    y_lo = std::min(y_lo, l.y0);
    x_hi = std::max(x_hi, l.x0 + l.size);
    y_hi = std::max(y_hi, l.y0 + l.size);
    leaves.push_back(l);
  }
  if (leaves.empty()) return c;
  checkMapSize(x_hi - x_lo, y_hi - y_lo, "OctoMap columns");
  c.x0 = x_lo;
  c.y0 = y_lo;
  c.width = x_hi - x_lo;
  c.height = y_hi - y_lo;
  const auto index = [&](int x, int y) {
    return static_cast<std::size_t>(y - y_lo) * static_cast<std::size_t>(c.width) +
           static_cast<std::size_t>(x - x_lo);
  };
  // Counting pass, then fill: one contiguous array (CSR) instead of a vector per column.
  std::vector<std::size_t> count(static_cast<std::size_t>(c.width) * c.height + 1, 0);
  for (const Leaf& l : leaves) {
    for (int y = l.y0; y < l.y0 + l.size; ++y) {
      for (int x = l.x0; x < l.x0 + l.size; ++x) ++count[index(x, y) + 1];
    }
  }
  for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
  c.spans.resize(count.back());
  for (const Leaf& l : leaves) {
    for (int y = l.y0; y < l.y0 + l.size; ++y) {
      for (int x = l.x0; x < l.x0 + l.size; ++x) {
        c.spans[count[index(x, y)]++] = {l.z0, l.z0 + l.size, l.occupied};
      }
    }
  }
  // Each cursor now sits at its column's end, the next column's start: shift them back.
  for (std::size_t i = count.size() - 1; i > 0; --i) count[i] = count[i - 1];
  count[0] = 0;
  c.offsets = std::move(count);
  for (std::size_t i = 0; i + 1 < c.offsets.size(); ++i) {
    std::sort(c.spans.begin() + static_cast<std::ptrdiff_t>(c.offsets[i]),
              c.spans.begin() + static_cast<std::ptrdiff_t>(c.offsets[i + 1]),
              [](const ColumnSpan& a, const ColumnSpan& b) { return a.z0 < b.z0; });
  }
  return c;
}

}  // namespace

OctomapColumns octomapColumns(const octomap::AbstractOccupancyOcTree& tree) {
  return visitOccupancyTree(tree, [](const auto& t) { return columnsOf(t); });
}

LowestSurface lowestSurface(std::span<const ColumnSpan> column) {
  std::size_t i = 0;
  while (i < column.size()) {
    if (!column[i].occupied) {
      ++i;
      continue;
    }
    // A run of occupied spans, each starting where the previous one ends.
    std::int32_t top = column[i].z1;
    ++i;
    while (i < column.size() && column[i].occupied && column[i].z0 == top) top = column[i++].z1;
    if (i < column.size() && !column[i].occupied && column[i].z0 == top) return {true, top};
  }
  return {};
}

LowestSurface lowestFree(std::span<const ColumnSpan> column) {
  for (const ColumnSpan& s : column) {
    if (!s.occupied) return {true, s.z0};
  }
  return {};
}

}  // namespace bioloc::detail
