#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "bioloc/core/posecell/detail/gaussian_spread.hpp"
#include "core/posecell/dense_reference.hpp"

namespace bioloc::posecell {
namespace {

namespace ref = reference;

TEST(GaussianSpread, TapsAreANormalizedTruncatedGaussian) {
  const std::vector<float> w = GaussianSpread::taps(1.3, 3.0);
  ASSERT_EQ(w.size(), 2u * 4u + 1u);  // ceil(3.9) = 4
  double sum = 0.0, var = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double m = static_cast<double>(i) - 4.0;
    sum += w[i];
    var += w[i] * m * m;
    EXPECT_NEAR(w[i], w[w.size() - 1 - i], 1e-7);  // symmetric
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_NEAR(var, 1.3 * 1.3, 0.02);  // truncation at 3 sigma loses little variance
  EXPECT_EQ(GaussianSpread::taps(0.0, 3.0), std::vector<float>{1.0f});
}

struct SpreadCase {
  double sigma_xy;     // metres
  double sigma_theta;  // radians
  double coefficient;
};

class ExcitationMatchesDense : public ::testing::TestWithParam<SpreadCase> {};

TEST_P(ExcitationMatchesDense, OnRandomActivity) {
  const SpreadCase c = GetParam();
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(21);
  const ref::DenseVolume dense = ref::randomActivity(g, rng);
  BrickField field;
  ref::toField(dense, field);
  BrickField t1(g), t2(g);
  PassWorkspace ws;
  const GaussianSpread spread(g, c.sigma_xy, c.sigma_theta, c.coefficient, 3.0,
                              SpreadSign::kExcite);
  spread.apply(field, t1, t2, ws);
  ref::expectMatches(field,
                     ref::excite(dense, c.sigma_xy / g.cell_size_xy,
                                 c.sigma_theta / g.cell_size_theta, c.coefficient, 3.0),
                     1e-5);
}

INSTANTIATE_TEST_SUITE_P(Kernels, ExcitationMatchesDense,
                         ::testing::Values(SpreadCase{0.1, 0.3, 1.0}, SpreadCase{0.23, 0.1, 0.5},
                                           SpreadCase{0.0, 0.5, 2.0}, SpreadCase{0.12, 0.0, 1.0},
                                           // theta kernel wider than the 20 bins: wraps on itself
                                           SpreadCase{0.05, 3.0, 1.0}));

TEST(GaussianSpread, ExcitationScalesMassByOnePlusCoefficientAwayFromEdges) {
  GridGeometry map;
  map.resolution = 0.1;
  map.width = 60;
  map.height = 60;
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, 0.1);
  BrickField field(g), t1(g), t2(g);
  field.addValue(30, 30, 5, 0.7f);
  field.addValue(31, 29, 6, 0.3f);
  PassWorkspace ws;
  const GaussianSpread spread(g, 0.2, 0.15, 0.8, 3.0, SpreadSign::kExcite);
  spread.apply(field, t1, t2, ws);
  EXPECT_NEAR(field.sum(), 1.8, 1e-5);
  // The kernel spreads activity: more cells are active than before.
  EXPECT_GT(field.activeCellCount(), 100u);
}

}  // namespace
}  // namespace bioloc::posecell
