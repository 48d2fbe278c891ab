#pragma once

// Helpers shared by the OctoMap tests: hand-built trees with known leaves, and a leaf list
// to compare trees by.

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace bioloc::test {

/// One leaf of a tree: its lower-corner key, depth, log-odds and (ColorOcTree) colour.
struct LeafRecord {
  unsigned kx = 0, ky = 0, kz = 0, depth = 0;
  float log_odds = 0.0f;
  bool occupied = false;
  unsigned char r = 0, g = 0, b = 0;
  bool operator==(const LeafRecord&) const = default;
  bool operator<(const LeafRecord& o) const {
    return std::tie(kx, ky, kz, depth) < std::tie(o.kx, o.ky, o.kz, o.depth);
  }
};

/// All leaves of a tree, sorted by key.
template <typename Tree>
std::vector<LeafRecord> leafRecords(const Tree& tree) {
  std::vector<LeafRecord> out;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getIndexKey();
    LeafRecord rec{k[0], k[1], k[2], it.getDepth(), it->getLogOdds(), tree.isNodeOccupied(*it)};
    if constexpr (std::is_same_v<Tree, octomap::ColorOcTree>) {
      const auto c = it->getColor();
      rec.r = c.r;
      rec.g = c.g;
      rec.b = c.b;
    }
    out.push_back(rec);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Sets every voxel of the block of voxel indices [x0, x0+n) x [y0, y0+n) x [z0, z0+n) to a
/// clamped occupied or free value; an aligned block (indices multiples of n, n a power of two)
/// is pruned into one coarse leaf.
template <typename Tree>
void setBlock(Tree& tree, int x0, int y0, int z0, int n, bool occupied) {
  const float value = occupied ? tree.getClampingThresMaxLog() : tree.getClampingThresMinLog();
  const double res = tree.getResolution();
  for (int x = x0; x < x0 + n; ++x) {
    for (int y = y0; y < y0 + n; ++y) {
      for (int z = z0; z < z0 + n; ++z) {
        tree.setNodeValue((x + 0.5) * res, (y + 0.5) * res, (z + 0.5) * res, value);
      }
    }
  }
  tree.prune();
}

/// How many leaves lie above the finest level.
template <typename Tree>
int coarseLeafCount(const Tree& tree) {
  int n = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    n += it.getDepth() < tree.getTreeDepth() ? 1 : 0;
  }
  return n;
}

/// The bytes of tree.writeBinaryConst (a .bt file).
template <typename Tree>
std::string binaryBytes(const Tree& tree) {
  std::ostringstream out;
  tree.writeBinaryConst(out);
  return out.str();
}

/// The bytes of tree.write (a .ot file).
template <typename Tree>
std::string fullBytes(const Tree& tree) {
  std::ostringstream out;
  tree.write(out);
  return out.str();
}

}  // namespace bioloc::test
