#include <random>

#include <gtest/gtest.h>

#include "bioloc/core/posecell/detail/activity_ops.hpp"
#include "core/posecell/dense_reference.hpp"

namespace bioloc::posecell {
namespace {

namespace ref = reference;

TEST(GlobalInhibition, MatchesDenseThenNormalizesToOne) {
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(41);
  for (const double threshold : {0.0, 0.05, 0.4}) {
    ref::DenseVolume dense = ref::randomActivity(g, rng);
    BrickField field;
    ref::toField(dense, field);
    PassWorkspace ws;
    inhibitGlobally(field, static_cast<float>(threshold), ws);
    ref::inhibitGlobally(dense, threshold);
    ref::expectMatches(field, dense, 1e-6);
    const double before = normalizeActivity(field);
    EXPECT_NEAR(before, dense.sum(), 1e-4 * dense.sum());
    ref::normalize(dense);
    ref::expectMatches(field, dense, 1e-5);
    EXPECT_NEAR(field.sum(), 1.0, 1e-5);
  }
}

TEST(GlobalInhibition, ThresholdAboveEverythingKillsAllAndNormalizeKeepsItEmpty) {
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(43);
  BrickField field;
  ref::toField(ref::randomActivity(g, rng), field);
  PassWorkspace ws;
  inhibitGlobally(field, 10.0f, ws);
  EXPECT_TRUE(field.empty());
  EXPECT_EQ(normalizeActivity(field), 0.0);
  EXPECT_TRUE(field.empty());
}

TEST(Pruning, MatchesDenseAndDropsEmptyBricks) {
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(47);
  for (const double fraction : {0.0, 0.01, 0.3, 0.9}) {
    ref::DenseVolume dense = ref::randomActivity(g, rng);
    BrickField field;
    ref::toField(dense, field);
    PassWorkspace ws;
    pruneActivity(field, static_cast<float>(fraction), ws);
    ref::prune(dense, fraction);
    ref::expectMatches(field, dense, 1e-6);
    for (std::size_t i = 0; i < field.size(); ++i) {
      bool any = false;
      for (int k = 0; k < kBrickCells; ++k) any = any || field.data(i)[k] != 0.0f;
      EXPECT_TRUE(any) << "an all-zero brick was kept";
    }
    EXPECT_EQ(field.activeCellCount(), dense.nonzero());
  }
}

}  // namespace
}  // namespace bioloc::posecell
