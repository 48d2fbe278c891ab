#include <random>

#include <gtest/gtest.h>

#include "bioloc/core/posecell/detail/gaussian_spread.hpp"
#include "core/posecell/dense_reference.hpp"

namespace bioloc::posecell {
namespace {

namespace ref = reference;

TEST(LocalInhibition, MatchesDenseOnRandomActivity) {
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(31);
  for (const double s : {0.3, 0.9, 1.5}) {
    const ref::DenseVolume dense = ref::randomActivity(g, rng);
    BrickField field;
    ref::toField(dense, field);
    BrickField t1(g), t2(g);
    PassWorkspace ws;
    const GaussianSpread spread(g, 0.2, 0.6, s, 3.0, SpreadSign::kInhibit);
    spread.apply(field, t1, t2, ws);
    SCOPED_TRACE(testing::Message() << "coefficient " << s);
    ref::expectMatches(
        field, ref::inhibit(dense, 0.2 / g.cell_size_xy, 0.6 / g.cell_size_theta, s, 3.0), 1e-5);
  }
}

TEST(LocalInhibition, NeverGoesNegativeAndRemovesIsolatedLowCells) {
  const PoseCellGeometry g = ref::smallGeometry();
  BrickField field(g), t1(g), t2(g);
  field.addValue(10, 10, 4, 1.0f);
  field.addValue(11, 10, 4, 0.01f);  // a weak neighbour of a strong cell
  PassWorkspace ws;
  const GaussianSpread spread(g, 0.1, 0.3, 1.0, 3.0, SpreadSign::kInhibit);
  spread.apply(field, t1, t2, ws);
  float min_value = 1.0f;
  field.forEachActive([&](int, int, int, float v) { min_value = std::min(min_value, v); });
  EXPECT_GT(min_value, 0.0f);
  EXPECT_EQ(field.value(11, 10, 4), 0.0f);  // inhibited by its strong neighbour
  EXPECT_GT(field.value(10, 10, 4), 0.0f);
}

}  // namespace
}  // namespace bioloc::posecell
