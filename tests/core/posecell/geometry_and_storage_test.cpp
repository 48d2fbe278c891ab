#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "bioloc/core/error.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"
#include "bioloc/core/posecell/pose_cell_geometry.hpp"
#include "bioloc/core/posecell/pose_cell_params.hpp"

namespace bioloc::posecell {
namespace {

TEST(PoseCellGeometry, CoversTheMapAndWrapsTheta) {
  GridGeometry map;
  map.origin_x = -1.0;
  map.origin_y = 2.0;
  map.resolution = 0.05;
  map.width = 101;   // 5.05 m: 51 cells of 0.1 m
  map.height = 100;  // exactly 50 cells
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, 0.0873);
  EXPECT_EQ(g.nx, 51);
  EXPECT_EQ(g.ny, 50);
  EXPECT_EQ(g.ntheta, 72);
  EXPECT_NEAR(g.cell_size_theta, 2.0 * std::numbers::pi / 72.0, 1e-15);
  // Eq. 1 with the map origin as offset; theta to the nearest bin centre, wrapped.
  EXPECT_EQ(g.cellOf({-1.0, 2.0, 0.0}), (CellIndex3{0, 0, 0}));
  EXPECT_EQ(g.cellOf({-0.951, 2.25, -0.01}), (CellIndex3{0, 2, 0}));
  EXPECT_EQ(g.cellOf({0.0, 0.0, -std::numbers::pi / 2}), (CellIndex3{10, -20, 54}));
  EXPECT_EQ(g.cellOf({0.0, 0.0, std::numbers::pi}), (CellIndex3{10, -20, 36}));
  EXPECT_EQ(g.wrapTheta(-1), 71);
  EXPECT_EQ(g.wrapTheta(72), 0);
  EXPECT_NEAR(g.centerX(0), -0.95, 1e-12);
  EXPECT_NEAR(g.centerTheta(71), -g.cell_size_theta, 1e-12);
  EXPECT_NEAR(g.cellCoordX(g.centerX(7)), 7.0, 1e-12);
  EXPECT_NEAR(g.cellCoordTheta(-g.cell_size_theta / 2), 71.5, 1e-9);
  EXPECT_THROW((void)PoseCellGeometry::covering(map, 0.1, 2.0), ConfigError);
  EXPECT_THROW((void)PoseCellGeometry::covering(GridGeometry{}, 0.1, 0.1), ConfigError);
}

TEST(BrickField, MatchesAMapOfCellsUnderRandomEdits) {
  GridGeometry map;
  map.resolution = 0.1;
  map.width = 37;
  map.height = 21;
  const PoseCellGeometry g = PoseCellGeometry::covering(map, 0.1, 2.0 * std::numbers::pi / 20);
  BrickField field(g);
  std::map<std::tuple<int, int, int>, float> truth;
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> x(-2, 38), y(-2, 22), t(-25, 45);
  for (int i = 0; i < 3000; ++i) {
    const int cx = x(rng), cy = y(rng), ct = t(rng);
    field.addValue(cx, cy, ct, 0.25f);
    if (g.containsXY(cx, cy)) truth[{cx, cy, g.wrapTheta(ct)}] += 0.25f;
  }
  double sum = 0.0;
  for (const auto& [key, v] : truth) {
    const auto& [cx, cy, ct] = key;
    ASSERT_EQ(field.value(cx, cy, ct), v);
    sum += v;
  }
  EXPECT_EQ(field.activeCellCount(), truth.size());
  EXPECT_NEAR(field.sum(), sum, 1e-6);
  for (std::size_t i = 1; i < field.size(); ++i) EXPECT_LT(field.id(i - 1), field.id(i));
  // Compaction keeps order and look-ups consistent.
  std::vector<std::uint8_t> keep(field.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = i % 3 == 0 ? 0 : 1;
  const std::uint32_t dropped = field.id(0);
  field.compact(keep);
  EXPECT_EQ(field.find(dropped), nullptr);
  for (std::size_t i = 0; i < field.size(); ++i) {
    EXPECT_EQ(field.indexOf(field.id(i)), static_cast<std::int32_t>(i));
  }
}

TEST(PoseCellParams, PresetsAndValidation) {
  const PoseCellParams d = poseCellPreset("default");
  EXPECT_NO_THROW(validate(d));
  EXPECT_GT(d.observation_gamma, 1.0);
  EXPECT_TRUE(d.refinement);
  const PoseCellParams p = poseCellPreset("paper");
  EXPECT_NO_THROW(validate(p));
  EXPECT_EQ(p.observation_gamma, 1.0);
  EXPECT_FALSE(p.refinement);
  EXPECT_FALSE(p.global_inhibition_relative);
  EXPECT_THROW((void)poseCellPreset("fast"), ConfigError);
  PoseCellParams bad = d;
  bad.cell_size_xy = 0.0;
  EXPECT_THROW(validate(bad), ConfigError);
  bad = d;
  bad.global_inhibition = 1.5;  // relative: must be a fraction
  EXPECT_THROW(validate(bad), ConfigError);
  bad = d;
  bad.observation_gamma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(bad), ConfigError);
  bad = d;
  bad.global_inhibition_reach = -1;
  EXPECT_THROW(validate(bad), ConfigError);
  bad.global_inhibition_reach = 17;
  EXPECT_THROW(validate(bad), ConfigError);
  bad.global_inhibition_reach = 0;  // the whole network, eq. 7 as printed
  EXPECT_NO_THROW(validate(bad));
}

}  // namespace
}  // namespace bioloc::posecell
