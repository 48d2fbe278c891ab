#include "bioloc/core/mcl/likelihood_field_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "bioloc/core/error.hpp"
#include "core/mcl/synthetic_world.hpp"

namespace bioloc::mcl {
namespace {

using mcl_test::castScan;
using mcl_test::makeRoom;
using mcl_test::SyntheticWorld;

// Independent evaluation of one beam, straight from the model's definition.
double referencePz(const SyntheticWorld& w, const Pose2D& robot, const LaserScan& scan,
                   std::size_t i, double z_hit, double z_rand) {
  const double r = scan.ranges[i];
  const double a = scan.angle(i);
  const Pose2D end =
      compose(compose(robot, scan.sensor_offset), {r * std::cos(a), r * std::sin(a), 0});
  return z_hit * w.field.atWorld(end.x, end.y) + z_rand / scan.range_max;
}

class LikelihoodFieldModelTest : public ::testing::Test {
 protected:
  SyntheticWorld world_ = makeRoom(4.0, 3.0, 0.05, {{2.5, 0.0, 4.0, 1.0}});
  Pose2D truth_{1.3, 1.6, 0.35};
  Pose2D offset_{0.15, -0.05, 0.2};
};

TEST_F(LikelihoodFieldModelTest, TruePoseScoresHighestAmongPerturbedPoses) {
  const LaserScan scan = castScan(world_, truth_, 181, 4.0, 8.0, offset_);
  for (MclSensorModel form : {MclSensorModel::Product, MclSensorModel::AmclCube}) {
    LikelihoodFieldModel model(world_.field, {0.5, 0.5, 60, form});
    ASSERT_EQ(model.setScan(scan), 60u);
    const double best = model.logLikelihood(truth_);
    for (double dx : {-0.2, -0.1, 0.0, 0.1, 0.2}) {
      for (double dy : {-0.2, -0.1, 0.0, 0.1, 0.2}) {
        for (double dt : {-0.1, -0.05, 0.0, 0.05, 0.1}) {
          if (dx == 0.0 && dy == 0.0 && dt == 0.0) {
            continue;
          }
          const Pose2D p{truth_.x + dx, truth_.y + dy, truth_.theta + dt};
          EXPECT_LT(model.logLikelihood(p), best) << dx << " " << dy << " " << dt;
        }
      }
    }
  }
}

TEST_F(LikelihoodFieldModelTest, ProductAndCubeFormsMatchTheirDefinitions) {
  const LaserScan scan = castScan(world_, truth_, 30, 3.0, 8.0, offset_);
  const Pose2D pose{1.1, 1.7, 0.3};
  double log_product = 0.0;
  double cube_sum = 1.0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    ASSERT_TRUE(scan.isValid(i));
    const double pz = referencePz(world_, pose, scan, i, 0.7, 0.3);
    log_product += std::log(pz);
    cube_sum += pz * pz * pz;
  }
  LikelihoodFieldModel product(world_.field, {0.7, 0.3, 60, MclSensorModel::Product});
  LikelihoodFieldModel cube(world_.field, {0.7, 0.3, 60, MclSensorModel::AmclCube});
  ASSERT_EQ(product.setScan(scan), 30u);
  ASSERT_EQ(cube.setScan(scan), 30u);
  EXPECT_NEAR(product.logLikelihood(pose), log_product, 1e-9 * std::abs(log_product));
  EXPECT_NEAR(cube.logLikelihood(pose), std::log(cube_sum), 1e-12);
}

TEST_F(LikelihoodFieldModelTest, SkipsNanInfiniteShortAndMaxRangeBeams) {
  LaserScan scan = castScan(world_, truth_, 40, 3.0, 8.0);
  LaserScan clean = scan;
  clean.ranges.clear();
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    switch (i % 5) {
      case 1:
        scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
        break;
      case 2:
        scan.ranges[i] = static_cast<float>(scan.range_max);
        break;
      case 3:
        scan.ranges[i] = std::numeric_limits<float>::infinity();
        break;
      case 4:
        scan.ranges[i] = 0.01f;
        break;  // below range_min
      default:
        kept.push_back(i);
    }
  }
  LikelihoodFieldModel model(world_.field, {0.5, 0.5, 60, MclSensorModel::Product});
  ASSERT_EQ(model.setScan(scan), kept.size());
  double expected = 0.0;
  for (std::size_t i : kept) {
    expected += std::log(referencePz(world_, truth_, scan, i, 0.5, 0.5));
  }
  EXPECT_NEAR(model.logLikelihood(truth_), expected, 1e-9 * std::abs(expected));
}

TEST_F(LikelihoodFieldModelTest, SubsamplesEvenlySpacedValidBeams) {
  const LaserScan scan = castScan(world_, truth_, 600, 4.0, 8.0, offset_);
  ASSERT_EQ(scan.validCount(), 600u);
  LikelihoodFieldModel model(world_.field, {0.5, 0.5, 60, MclSensorModel::Product});
  ASSERT_EQ(model.setScan(scan), 60u);
  std::vector<double> pz;
  model.beamLikelihoods(truth_, pz);
  ASSERT_EQ(pz.size(), 60u);
  for (std::size_t j = 0; j < 60; ++j) {
    EXPECT_NEAR(pz[j], referencePz(world_, truth_, scan, 10 * j, 0.5, 0.5), 1e-12) << j;
  }
}

TEST_F(LikelihoodFieldModelTest, OffMapEndpointScoresTheOutsideValue) {
  LaserScan scan;
  scan.angle_min = 0.0;
  scan.range_max = 20.0;
  scan.ranges = {10.0f};  // from x = 1 heading +x: lands at x = 11, far off the 4 m map
  LikelihoodFieldModel model(world_.field, {0.5, 0.5, 60, MclSensorModel::Product});
  ASSERT_EQ(model.setScan(scan), 1u);
  const double expected = 0.5 * world_.field.outside_value + 0.5 / 20.0;
  EXPECT_NEAR(model.logLikelihood({1.0, 1.0, 0.0}), std::log(expected), 1e-12);
}

TEST_F(LikelihoodFieldModelTest, ProductOfTinyLikelihoodsDoesNotUnderflow) {
  LikelihoodGrid dead = world_.field;
  for (float& v : dead.values.cells) {
    v = 1e-30f;
  }
  dead.outside_value = 1e-30f;
  const LaserScan scan = castScan(world_, truth_, 60, 3.0, 8.0);
  LikelihoodFieldModel model(dead, {1.0, 0.0, 60, MclSensorModel::Product});
  ASSERT_EQ(model.setScan(scan), 60u);
  const double expected = 60.0 * std::log(static_cast<double>(1e-30f));  // about -4145
  EXPECT_NEAR(model.logLikelihood(truth_), expected, 1e-9 * std::abs(expected));
}

TEST_F(LikelihoodFieldModelTest, BeamsThroughWallsCountReadingsTheMapRulesOut) {
  LaserScan scan = castScan(world_, truth_, 90, 2.0 * std::numbers::pi, 8.0, offset_);
  LikelihoodFieldModel model(world_.field, {0.5, 0.5, 90, MclSensorModel::Product});
  ASSERT_EQ(model.setScan(scan), 90u);
  // At the pose the scan was cast from, every beam ends at the first wall it meets.
  EXPECT_EQ(model.beamsThroughWalls(truth_, 0.5), 0u);
  // 1 m east (beside the block at x >= 2.5), the westward beams cross the room's west
  // wall and the eastward ones the block.
  const std::size_t shifted =
      model.beamsThroughWalls({truth_.x + 1.0, truth_.y, truth_.theta}, 0.5);
  EXPECT_GT(shifted, 9u);
  // A covered sensor: every reading 6 cm, far short of any wall, crosses nothing.
  for (float& r : scan.ranges) r = 0.06f;
  ASSERT_EQ(model.setScan(scan), 90u);
  EXPECT_EQ(model.beamsThroughWalls({truth_.x + 1.0, truth_.y, truth_.theta}, 0.5), 0u);
}

TEST_F(LikelihoodFieldModelTest, ScanWithoutUsableBeamsSelectsNothing) {
  LaserScan scan = castScan(world_, truth_, 10, 1.0, 8.0);
  for (float& r : scan.ranges) {
    r = std::numeric_limits<float>::quiet_NaN();
  }
  LikelihoodFieldModel model(world_.field, {0.5, 0.5, 60, MclSensorModel::Product});
  EXPECT_EQ(model.setScan(scan), 0u);
  EXPECT_EQ(model.logLikelihood(truth_), 0.0);
}

TEST_F(LikelihoodFieldModelTest, InfiniteRangeMaxIsRejected) {
  LaserScan scan = castScan(world_, truth_, 10, 1.0, 8.0);
  scan.range_max = std::numeric_limits<double>::infinity();
  LikelihoodFieldModel model(world_.field, {0.5, 0.5, 60, MclSensorModel::Product});
  EXPECT_THROW(model.setScan(scan), InputError);
}

}  // namespace
}  // namespace bioloc::mcl
