#include "bioloc/maps/octomap_slicer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "maps/map_test_support.hpp"
#include "maps/octomap_test_trees.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
constexpr Occupancy O = Occupancy::Occupied;
constexpr Occupancy F = Occupancy::Free;
constexpr Occupancy U = Occupancy::Unknown;

// Voxel indices at 0.1 m (voxel i spans [0.1 i, 0.1 (i + 1))); the band is [0.4, 1.0].
octomap::OcTree knownTree() {
  octomap::OcTree tree(0.1);
  test::setBlock(tree, 0, 0, 5, 1, true);   // occupied voxel in the band
  test::setBlock(tree, 3, 0, 5, 1, false);  // free voxel in the band
  test::setBlock(tree, 6, 0, 5, 1, false);  // free in the band ...
  test::setBlock(tree, 6, 0, 2, 1, true);   // ... over an occupied voxel below it
  test::setBlock(tree, 4, 2, 6, 2, true);   // a pruned 2x2x2 occupied block
  test::setBlock(tree, 8, 0, 4, 4, false);  // a pruned 4x4x4 free block (z 0.4 .. 0.8)
  test::setBlock(tree, 0, 2, 10, 1, true);  // occupied, z [1.0, 1.1): touches the band only
  test::setBlock(tree, 1, 3, 3, 1, true);   // occupied, z [0.3, 0.4): touches the band only
  test::setBlock(tree, 10, 2, 8, 2, true);  // occupied block z [0.8, 1.0) over the free one
  return tree;
}

TEST(OctomapSlicer, HandBuiltTreeGivesTheExpectedCells) {
  const octomap::OcTree tree = knownTree();
  ASSERT_GE(test::coarseLeafCount(tree), 3);
  const OccupancyGrid grid = sliceOctomap(tree, {0.4, 1.0, 0.0});
  const GridGeometry& g = grid.geometry();
  EXPECT_NEAR(g.origin_x, 0.0, 1e-12);
  EXPECT_NEAR(g.origin_y, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.resolution, 0.1);
  ASSERT_EQ(g.width, 12);  // x voxels 0 .. 11 (the free block ends at 12)
  ASSERT_EQ(g.height, 4);  // y voxels 0 .. 3
  const Occupancy expected[4][12] = {
      // x:0 1  2  3  4  5  6  7  8  9  10 11
      {O, U, U, F, U, U, F, U, F, F, F, F},  // y = 0
      {U, U, U, U, U, U, U, U, F, F, F, F},  // y = 1
      {U, U, U, U, O, O, U, U, F, F, O, O},  // y = 2 (the voxel at x 0 is above the band)
      {U, U, U, U, O, O, U, U, F, F, O, O},  // y = 3 (the voxel at x 1 is below the band)
  };
  for (int iy = 0; iy < 4; ++iy) {
    for (int ix = 0; ix < 12; ++ix) {
      EXPECT_EQ(grid.at(ix, iy), expected[iy][ix]) << ix << "," << iy;
    }
  }
}

TEST(OctomapSlicer, PartOfACoarseLeafInTheBandCountsForAllItsCells) {
  octomap::OcTree tree(0.1);
  test::setBlock(tree, 0, 0, 0, 4, true);  // z [0, 0.4)
  ASSERT_EQ(test::coarseLeafCount(tree), 1);
  const OccupancyGrid grid = sliceOctomap(tree, {0.35, 2.0, 0.0});
  ASSERT_EQ(grid.geometry().width, 4);
  ASSERT_EQ(grid.geometry().height, 4);
  EXPECT_EQ(grid.count(O), 16u);
  EXPECT_EQ(sliceOctomap(tree, {0.4, 2.0, 0.0}).geometry().size(), 0u);   // touches only
  EXPECT_EQ(sliceOctomap(tree, {-1.0, 0.0, 0.0}).geometry().size(), 0u);  // touches only
}

TEST(OctomapSlicer, ChosenResolutionsCoverEveryOverlappedCell) {
  octomap::OcTree tree(0.1);
  test::setBlock(tree, 0, 0, 0, 1, true);   // x, y in [0, 0.1)
  test::setBlock(tree, 2, 0, 0, 1, false);  // x in [0.2, 0.3)
  // Finer than the tree: each voxel covers 2 x 2 cells.
  const OccupancyGrid fine = sliceOctomap(tree, {0.0, 0.1, 0.05});
  ASSERT_EQ(fine.geometry().width, 6);
  ASSERT_EQ(fine.geometry().height, 2);
  const Occupancy fine_row[6] = {O, O, U, U, F, F};
  for (int iy = 0; iy < 2; ++iy) {
    for (int ix = 0; ix < 6; ++ix) EXPECT_EQ(fine.at(ix, iy), fine_row[ix]) << ix;
  }
  // Coarser and not a multiple: cell [0, 0.25) overlaps both voxels, occupied wins;
  // cell [0.25, 0.5) overlaps the free voxel's [0.25, 0.3).
  const OccupancyGrid coarse = sliceOctomap(tree, {0.0, 0.1, 0.25});
  ASSERT_EQ(coarse.geometry().width, 2);
  ASSERT_EQ(coarse.geometry().height, 1);
  EXPECT_EQ(coarse.at(0, 0), O);
  EXPECT_EQ(coarse.at(1, 0), F);
}

// The definition, applied cell by leaf: overlap with positive area in xy and positive
// thickness in z, computed from OctoMap's metric leaf centres and sizes.
OccupancyGrid bruteForceSlice(const octomap::OcTree& tree, const GridGeometry& g, double z_min,
                              double z_max) {
  constexpr double kEps = 1e-6;
  OccupancyGrid grid(g, U);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double half = it.getSize() / 2.0;
    const double cx = it.getX(), cy = it.getY(), cz = it.getZ();
    if (std::min(cz + half, z_max) - std::max(cz - half, z_min) <= kEps) continue;
    const bool occupied = tree.isNodeOccupied(*it);
    for (int iy = 0; iy < g.height; ++iy) {
      const double y0 = g.origin_y + iy * g.resolution;
      if (std::min(cy + half, y0 + g.resolution) - std::max(cy - half, y0) <= kEps) continue;
      for (int ix = 0; ix < g.width; ++ix) {
        const double x0 = g.origin_x + ix * g.resolution;
        if (std::min(cx + half, x0 + g.resolution) - std::max(cx - half, x0) <= kEps) continue;
        if (occupied) {
          grid.set(ix, iy, O);
        } else if (grid.at(ix, iy) == U) {
          grid.set(ix, iy, F);
        }
      }
    }
  }
  return grid;
}

octomap::OcTree randomTree(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coordinate(-12, 12);
  std::bernoulli_distribution occupied(0.4);
  octomap::OcTree tree(0.1);
  for (int i = 0; i < 400; ++i) {
    test::setBlock(tree, coordinate(rng), coordinate(rng), coordinate(rng), 1, occupied(rng));
  }
  for (int i = 0; i < 12; ++i) {  // aligned blocks, pruned to coarse leaves
    const int n = i % 2 == 0 ? 2 : 4;
    test::setBlock(tree, coordinate(rng) / n * n, coordinate(rng) / n * n, coordinate(rng) / n * n,
                   n, occupied(rng));
  }
  return tree;
}

TEST(OctomapSlicer, MatchesTheDefinitionOnRandomTrees) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const octomap::OcTree tree = randomTree(seed);
    ASSERT_GT(test::coarseLeafCount(tree), 0);
    for (const double resolution : {0.0, 0.1, 0.05, 0.25, 0.3, 0.17}) {
      const double z_min = -0.45 + 0.1 * seed, z_max = z_min + 0.37;
      const OccupancyGrid grid = sliceOctomap(tree, {z_min, z_max, resolution});
      const GridGeometry& g = grid.geometry();
      ASSERT_GT(g.size(), 0u);
      // The grid spans the band's leaves: a band leaf on each side, none beyond.
      double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
      for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
        const double half = it.getSize() / 2.0;
        if (std::min(it.getZ() + half, z_max) - std::max(it.getZ() - half, z_min) <= 1e-6) {
          continue;
        }
        lo_x = std::min(lo_x, it.getX() - half);
        lo_y = std::min(lo_y, it.getY() - half);
        hi_x = std::max(hi_x, it.getX() + half);
        hi_y = std::max(hi_y, it.getY() + half);
      }
      EXPECT_NEAR(g.origin_x, lo_x, 1e-6);
      EXPECT_NEAR(g.origin_y, lo_y, 1e-6);
      EXPECT_EQ(g.width, static_cast<int>(std::ceil((hi_x - lo_x) / g.resolution - 1e-6)));
      EXPECT_EQ(g.height, static_cast<int>(std::ceil((hi_y - lo_y) / g.resolution - 1e-6)));
      const OccupancyGrid expected = bruteForceSlice(tree, g, z_min, z_max);
      EXPECT_EQ(grid.cells().cells, expected.cells().cells)
          << "seed " << seed << " resolution " << resolution;
    }
  }
}

TEST(OctomapSlicer, ColorTreesSliceLikePlainOnes) {
  octomap::ColorOcTree color(0.1);
  octomap::OcTree plain(0.1);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(-6, 6);
  for (int i = 0; i < 150; ++i) {
    const int x = coordinate(rng), y = coordinate(rng), z = coordinate(rng);
    const bool occupied = i % 3 == 0;
    test::setBlock(color, x, y, z, 1, occupied);
    test::setBlock(plain, x, y, z, 1, occupied);
  }
  const OctomapSliceParams band{-0.2, 0.3, 0.0};
  EXPECT_EQ(sliceOctomap(color, band).cells().cells, sliceOctomap(plain, band).cells().cells);
}

// Real maps, checked at the tree's resolution against OctoMap's own point queries: a cell
// is occupied if a query at any voxel-layer centre of the band finds an occupied node.
TEST(OctomapSlicer, RealMapsMatchPointQueriesOfTheTree) {
  struct Case {
    const char* file;
    double z_min, z_max;
  };
  for (const Case c : {Case{"geb079.bt", 0.16, 1.6}, Case{"fr_078_tidyup.bt", 0.2, 1.5}}) {
    const OctomapTree read = readOctomap(fs::path(BIOLOC_DATA_DIR) / "octomap" / c.file);
    const auto& tree = dynamic_cast<const octomap::OcTree&>(*read);
    const OccupancyGrid grid = sliceOctomap(tree, {c.z_min, c.z_max, 0.0});
    const GridGeometry& g = grid.geometry();
    const double res = tree.getResolution();
    const int layers = static_cast<int>(std::lround((c.z_max - c.z_min) / res));
    std::vector<Occupancy> expected(g.size(), U);
    for (int iy = 0; iy < g.height; ++iy) {
      for (int ix = 0; ix < g.width; ++ix) {
        Occupancy& e = expected[g.offset({ix, iy})];
        for (int layer = 0; layer < layers && e != O; ++layer) {
          const octomap::OcTreeNode* node =
              tree.search(g.cellCenterX(ix), g.cellCenterY(iy), c.z_min + (layer + 0.5) * res);
          if (node != nullptr) e = tree.isNodeOccupied(node) ? O : F;
        }
      }
    }
    EXPECT_EQ(grid.cells().cells, expected) << c.file;
    EXPECT_GT(grid.count(O), 1000u) << c.file;
    EXPECT_GT(grid.count(F), 10000u) << c.file;
  }
}

TEST(OctomapSlicer, BadBandsAreConfigErrors) {
  const octomap::OcTree tree = knownTree();
  EXPECT_THROW(sliceOctomap(tree, {}), ConfigError);
  EXPECT_THROW(sliceOctomap(tree, {1.0, 0.5, 0.0}), ConfigError);
  EXPECT_THROW(sliceOctomap(tree, {0.5, 0.5, 0.0}), ConfigError);
  EXPECT_THROW(sliceOctomap(tree, {0.0, 1.0, -0.1}), ConfigError);
  EXPECT_THROW(sliceOctomap(tree, {0.0, INFINITY, 0.0}), ConfigError);
}

TEST(OctomapSlicer, LoadingABandWithoutLeavesNamesTheFile) {
  const fs::path path = fs::path(BIOLOC_DATA_DIR) / "octomap" / "geb079.bt";
  try {
    loadOctomapSlice(path, {50.0, 60.0, 0.0});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
  }
  const OccupancyGrid grid = loadOctomapSlice(path, {0.16, 1.6, 0.2});
  EXPECT_DOUBLE_EQ(grid.geometry().resolution, 0.2);
}

}  // namespace
}  // namespace bioloc
