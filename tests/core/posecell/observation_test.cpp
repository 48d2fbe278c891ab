#include "bioloc/core/posecell/observation_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/posecell/dense_reference.hpp"

namespace bioloc::posecell {
namespace {

namespace ref = reference;

LaserScan randomScan(std::mt19937& rng, int beams) {
  LaserScan scan;
  // Offsets chosen so that no endpoint lies exactly on a grid line (where floor() of two
  // equal-in-theory sums may differ by rounding): no beam cancels the sensor's rotation.
  scan.angle_min = -1.9871;
  scan.angle_increment = 4.0 / beams;
  scan.range_min = 0.1;
  scan.range_max = 3.0;
  scan.sensor_offset = {0.1237, -0.0317, 0.2};
  std::uniform_real_distribution<float> range(0.0f, 3.4f);
  for (int i = 0; i < beams; ++i) scan.ranges.push_back(range(rng));  // some invalid
  scan.ranges[3] = std::numeric_limits<float>::quiet_NaN();
  return scan;
}

TEST(SelectBeams, KeepsValidBeamsEvenlySpread) {
  LaserScan scan;
  scan.range_min = 0.1;
  scan.range_max = 10.0;
  for (int i = 0; i < 100; ++i) scan.ranges.push_back(i % 10 == 0 ? 20.0f : 1.0f);  // 90 valid
  std::vector<std::size_t> beams;
  selectBeams(scan, 0, beams);
  EXPECT_EQ(beams.size(), 90u);
  selectBeams(scan, 30, beams);
  ASSERT_EQ(beams.size(), 30u);
  for (std::size_t k = 0; k < beams.size(); ++k) {
    EXPECT_TRUE(scan.isValid(beams[k]));
    if (k > 0) {
      EXPECT_GT(beams[k], beams[k - 1]);
      // 30 of 90 valid: every third valid beam, i.e. 3 to 4 raw indices apart.
      EXPECT_GE(beams[k] - beams[k - 1], 3u);
      EXPECT_LE(beams[k] - beams[k - 1], 4u);
    }
  }
  selectBeams(scan, 200, beams);
  EXPECT_EQ(beams.size(), 90u);
}

class ObservationMatchesDense : public ::testing::TestWithParam<double> {};

TEST_P(ObservationMatchesDense, OnRandomActivity) {
  const double resolution = GetParam();
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(11);
  const LikelihoodGrid grid = ref::randomLikelihood(resolution, rng);
  ObservationModel model(shareGrid(grid), g);
  EXPECT_EQ(model.usesIntegerOffsets(), std::abs(resolution - 0.05) < 1e-12);
  for (const double gamma : {1.0, 10.0, 2.5}) {
    for (const std::size_t max_beams : {std::size_t{0}, std::size_t{17}}) {
      const ref::DenseVolume dense = ref::randomActivity(g, rng);
      const LaserScan scan = randomScan(rng, 60);
      BrickField field;
      ref::toField(dense, field);
      const ObservationOutcome outcome = model.apply(scan, gamma, max_beams, field);
      std::vector<std::size_t> beams;
      selectBeams(scan, max_beams, beams);
      EXPECT_EQ(outcome.beams, beams.size());
      SCOPED_TRACE(testing::Message() << "gamma " << gamma << " max_beams " << max_beams);
      ref::expectMatches(field, ref::observe(dense, grid, scan, beams, gamma), 2e-5);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(GridResolutions, ObservationMatchesDense, ::testing::Values(0.05, 0.03));

TEST(ObservationModel, TruePoseKeepsTheMostActivity) {
  // A grid that is 1 on a ring of radius 1 m around (1, 1) and 0 elsewhere: a scan of
  // 1 m ranges matches only cells at the ring's centre.
  GridGeometry geo;
  geo.resolution = 0.05;
  geo.width = 40;
  geo.height = 40;
  LikelihoodGrid grid;
  grid.values = Grid2D<float>(geo, 0.0f);
  for (int iy = 0; iy < geo.height; ++iy) {
    for (int ix = 0; ix < geo.width; ++ix) {
      const double d = std::hypot(geo.cellCenterX(ix) - 1.05, geo.cellCenterY(iy) - 1.05);
      grid.values.at(ix, iy) = std::abs(d - 0.8) < 0.08 ? 1.0f : 0.0f;
    }
  }
  const PoseCellGeometry g = PoseCellGeometry::covering(geo, 0.1, std::numbers::pi / 18.0);
  BrickField field(g);
  for (int y = 0; y < g.ny; ++y) {
    for (int x = 0; x < g.nx; ++x) field.addValue(x, y, 0, 1.0f);
  }
  LaserScan scan;
  scan.angle_increment = 0.3;
  scan.range_max = 5.0;
  scan.ranges.assign(20, 0.8f);
  ObservationModel model(shareGrid(grid), g);
  model.apply(scan, 5.0, 0, field);
  int best_x = -1, best_y = -1;
  float best = 0.0f;
  field.forEachActive([&](int x, int y, int, float v) {
    if (v > best) {
      best = v;
      best_x = x;
      best_y = y;
    }
  });
  EXPECT_EQ(best_x, 10);  // centre 1.05 m lies in cell 10
  EXPECT_EQ(best_y, 10);
  EXPECT_FLOAT_EQ(best, 1.0f);  // (p / max p)^gamma is 1 at the best cell
}

TEST(ObservationModel, ScanMatchingNowhereKillsAllActivity) {
  std::mt19937 rng(5);
  const PoseCellGeometry g = ref::smallGeometry();
  LikelihoodGrid grid = ref::randomLikelihood(0.05, rng);
  grid.outside_value = 0.0f;
  BrickField field;
  ref::toField(ref::randomActivity(g, rng), field);
  LaserScan scan;
  scan.angle_increment = 0.1;
  scan.range_max = 100.0;
  scan.ranges.assign(30, 50.0f);  // every endpoint far off the map
  ObservationModel model(shareGrid(grid), g);
  const ObservationOutcome outcome = model.apply(scan, 10.0, 0, field);
  EXPECT_TRUE(outcome.activity_died);
  EXPECT_TRUE(field.empty());
}

TEST(ObservationModel, ScanWithoutValidBeamsChangesNothing) {
  std::mt19937 rng(5);
  const PoseCellGeometry g = ref::smallGeometry();
  const LikelihoodGrid grid = ref::randomLikelihood(0.05, rng);
  const ref::DenseVolume dense = ref::randomActivity(g, rng);
  BrickField field;
  ref::toField(dense, field);
  LaserScan scan;
  scan.range_max = 5.0;
  scan.ranges.assign(10, std::numeric_limits<float>::quiet_NaN());
  ObservationModel model(shareGrid(grid), g);
  const ObservationOutcome outcome = model.apply(scan, 10.0, 0, field);
  EXPECT_EQ(outcome.beams, 0u);
  EXPECT_FALSE(outcome.activity_died);
  ref::expectMatches(field, dense, 1e-7);
}

// On a grid large enough that the padded copy is capped below the LiDAR's reach, bricks in
// the middle read the copy unchecked and bricks at the edge check each read: both must
// score every beam as the grid does at its endpoint (the outside value off the grid).
TEST(ObservationModel, BeamsBeyondTheCappedPadScoreAsTheGridDoes) {
  GridGeometry geo;
  geo.origin_x = -10.0;
  geo.origin_y = 4.0;
  geo.resolution = 0.05;
  geo.width = 3000;  // 150 m: the pad is capped near 27 m, the beams reach 60 m
  geo.height = 3000;
  std::mt19937 rng(21);
  LikelihoodGrid grid;
  grid.values = Grid2D<float>(geo);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : grid.values.cells) v = unit(rng);
  grid.outside_value = 0.05f;
  const PoseCellGeometry g = PoseCellGeometry::covering(geo, 0.1, std::numbers::pi / 10.0);
  BrickField field(g);
  std::uniform_real_distribution<float> activity(0.5f, 1.0f);
  // Middle (unchecked), the four edges and a corner (checked).
  for (const auto& [x0, y0] : {std::pair{748, 752}, std::pair{0, 700}, std::pair{1494, 700},
                               std::pair{700, 0}, std::pair{700, 1495}, std::pair{1496, 1496}}) {
    for (int t = 0; t < 3; ++t) {
      for (int y = y0; y < y0 + 4; ++y) {
        for (int x = x0; x < x0 + 4; ++x) field.addValue(x, y, t, activity(rng));
      }
    }
  }
  std::vector<std::tuple<int, int, int, float>> before;
  field.forEachActive([&](int x, int y, int t, float v) { before.emplace_back(x, y, t, v); });
  LaserScan scan;
  scan.angle_min = -3.0871;
  scan.angle_increment = 6.2 / 40;
  scan.range_min = 0.1;
  scan.range_max = 100.0;
  scan.sensor_offset = {0.1237, -0.0317, 0.2};
  std::uniform_real_distribution<float> range(0.5f, 60.0f);
  for (int i = 0; i < 40; ++i) scan.ranges.push_back(range(rng));
  constexpr double kGamma = 2.5;
  ObservationModel model(shareGrid(grid), g);
  ASSERT_TRUE(model.usesIntegerOffsets());
  model.apply(scan, kGamma, 0, field);

  std::vector<double> p;
  for (const auto& [x, y, t, v] : before) {
    const Pose2D sensor = compose(g.centerPose(x, y, t), scan.sensor_offset);
    double s = 0.0;
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      const double r = scan.ranges[b];
      const Pose2D e =
          compose(sensor, {r * std::cos(scan.angle(b)), r * std::sin(scan.angle(b)), 0.0});
      s += grid.atWorld(e.x, e.y);
    }
    p.push_back(s / static_cast<double>(scan.ranges.size()));
  }
  const double max_p = *std::max_element(p.begin(), p.end());
  for (std::size_t i = 0; i < before.size(); ++i) {
    const auto& [x, y, t, v] = before[i];
    const double expected = v * std::pow(p[i] / max_p, kGamma);
    EXPECT_NEAR(field.value(x, y, t), expected, 2e-5 * expected) << x << " " << y << " " << t;
  }
}

}  // namespace
}  // namespace bioloc::posecell
