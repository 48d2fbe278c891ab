// FieldSampler: interpolateField() at a scan's endpoints in vectorized stages must give
// the bits of interpolateField() point by point, on the grid, at its edges, off it and
// absurdly far off it.
#include "bioloc/core/field_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace bioloc {
namespace {

LikelihoodGrid randomField(std::mt19937& rng) {
  LikelihoodGrid field;
  field.values = Grid2D<float>(GridGeometry{-1.3, 0.7, 0.05, 37, 23}, 0.0f);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  for (float& v : field.values.cells) v = value(rng);
  field.outside_value = 0.05f;
  return field;
}

TEST(FieldSampler, GivesTheBitsOfInterpolateFieldAtEveryEndpoint) {
  std::mt19937 rng(7);
  const LikelihoodGrid field = randomField(rng);
  // Endpoints over the grid and a margin around it (edge cells read the outside value),
  // plus a few absurd ones (outside, flat).
  std::uniform_real_distribution<double> ex(-1.0, 3.0), ey(-1.0, 2.0);
  std::vector<double> end_x, end_y;
  for (int k = 0; k < 301; ++k) {
    end_x.push_back(ex(rng));
    end_y.push_back(ey(rng));
  }
  end_x.insert(end_x.end(), {1e12, -3e10, 0.5});
  end_y.insert(end_y.end(), {0.0, 1.0, -4e11});
  FieldSampler sampler;
  int off_grid = 0;
  for (const Pose2D pose : {Pose2D{-0.4, 1.1, 0.3}, Pose2D{0.2, 0.9, -2.9}, Pose2D{}}) {
    sampler.sample(field, pose, end_x, end_y);
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    for (std::size_t k = 0; k < end_x.size(); ++k) {
      const double x = pose.x + c * end_x[k] - s * end_y[k];
      const double y = pose.y + s * end_x[k] + c * end_y[k];
      double gx = -1.0, gy = -1.0;
      const double f = interpolateField(field, x, y, gx, gy);
      EXPECT_EQ(sampler.value(k), f) << k;
      EXPECT_EQ(sampler.gradX(k), gx) << k;
      EXPECT_EQ(sampler.gradY(k), gy) << k;
      off_grid += f == static_cast<double>(field.outside_value) ? 1 : 0;
    }
  }
  EXPECT_GT(off_grid, 9);  // the off-grid branches were taken
}

}  // namespace
}  // namespace bioloc
