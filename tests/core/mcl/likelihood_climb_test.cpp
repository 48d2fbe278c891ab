#include "bioloc/core/mcl/likelihood_climb.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mcl/synthetic_world.hpp"

namespace bioloc::mcl {
namespace {

using mcl_test::castScan;
using mcl_test::headingError;
using mcl_test::positionError;

TEST(LikelihoodClimb, MovesAPoseNearTheTruthIntoItsBasin) {
  const mcl_test::SyntheticWorld& world = mcl_test::asymmetricRoom();
  const Pose2D truth{3.2, 2.4, 0.4};
  LikelihoodFieldModel model(world.field, {0.5, 0.5, 60, MclSensorModel::Product});
  ASSERT_EQ(
      model.setScan(castScan(world, truth, mcl_test::kBeams, mcl_test::kFov, mcl_test::kRangeMax)),
      60u);
  for (const Pose2D& offset :
       {Pose2D{0.2, -0.1, 0.08}, Pose2D{-0.15, 0.2, -0.1}, Pose2D{0.1, 0.1, 0.12}}) {
    const Pose2D start{truth.x + offset.x, truth.y + offset.y, truth.theta + offset.theta};
    const double start_ll = model.logLikelihood(start);
    const ClimbedPose climbed = climbLikelihood(model, start, start_ll);
    EXPECT_LT(positionError(climbed.pose, truth), 0.05) << offset.x << " " << offset.y;
    EXPECT_LT(headingError(climbed.pose, truth), 0.03) << offset.theta;
    EXPECT_GT(climbed.log_likelihood, start_ll + 10.0);
    EXPECT_EQ(climbed.log_likelihood, model.logLikelihood(climbed.pose));
  }
}

TEST(LikelihoodClimb, NeverReturnsALessLikelyPose) {
  const mcl_test::SyntheticWorld& world = mcl_test::asymmetricRoom();
  LikelihoodFieldModel model(world.field, {0.5, 0.5, 60, MclSensorModel::Product});
  ASSERT_GT(model.setScan(castScan(world, {3.2, 2.4, 0.4}, mcl_test::kBeams, mcl_test::kFov,
                                   mcl_test::kRangeMax)),
            0u);
  // At the true pose there is nothing to climb; far off, only a local optimum.
  for (const Pose2D& start : {Pose2D{3.2, 2.4, 0.4}, Pose2D{6.0, 3.5, -2.0}}) {
    const double start_ll = model.logLikelihood(start);
    const ClimbedPose climbed = climbLikelihood(model, start, start_ll);
    EXPECT_GE(climbed.log_likelihood, start_ll);
  }
}

}  // namespace
}  // namespace bioloc::mcl
