#include "bioloc/core/mcl/mcl_params.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "bioloc/core/error.hpp"
#include "bioloc/core/mcl/kld_sampling.hpp"

namespace bioloc {
namespace {

TEST(MclParams, DefaultsAreNav2Amcl) {
  const MclParams p;
  EXPECT_EQ(p.alpha1, 0.2);
  EXPECT_EQ(p.alpha2, 0.2);
  EXPECT_EQ(p.alpha3, 0.2);
  EXPECT_EQ(p.alpha4, 0.2);
  // Beyond nav2: long motions are sampled in arcs of at most 0.5 m and 0.5 rad.
  EXPECT_EQ(p.max_motion_step_d, 0.5);
  EXPECT_EQ(p.max_motion_step_a, 0.5);
  EXPECT_FALSE(p.kld_predicted);  // AMCL: KLD on the resampled set only
  EXPECT_EQ(p.min_particles, 500u);
  EXPECT_EQ(p.max_particles, 2000u);
  EXPECT_EQ(p.kld_err, 0.05);
  EXPECT_EQ(p.z_hit, 0.5);
  EXPECT_EQ(p.z_rand, 0.5);
  EXPECT_EQ(p.sigma_hit, 0.2);
  EXPECT_EQ(p.likelihood_max_dist, 2.0);
  EXPECT_EQ(p.max_beams, 60u);
  EXPECT_EQ(p.resample_interval, 1u);
  EXPECT_EQ(p.recovery_alpha_slow, 0.0);
  EXPECT_EQ(p.recovery_alpha_fast, 0.0);
  EXPECT_EQ(p.gate.min_distance, 0.25);
  EXPECT_EQ(p.gate.min_angle, 0.2);
  // nav2's pf_z = 0.99, read as the probability it is documented to be.
  EXPECT_NEAR(p.kld_z, mcl::kldZFromProbability(0.99), 1e-12);
  EXPECT_NO_THROW(validateMclParams(p));
}

TEST(MclParams, Presets) {
  const MclParams amcl = mclPreset("amcl");
  EXPECT_EQ(amcl.kld_z, MclParams{}.kld_z);
  EXPECT_EQ(amcl.recovery_alpha_fast, 0.0);

  const MclParams augmented = mclPreset("augmented");
  EXPECT_EQ(augmented.recovery_alpha_slow, 0.001);
  EXPECT_EQ(augmented.recovery_alpha_fast, 0.1);
  EXPECT_EQ(augmented.max_particles, amcl.max_particles);

  const MclParams literal = mclPreset("amcl_literal");
  EXPECT_EQ(literal.kld_z, 0.99);
  EXPECT_EQ(literal.sensor_model, MclSensorModel::AmclCube);
  EXPECT_EQ(literal.max_motion_step_d, 0.0);  // nav2 samples every motion in one step
  EXPECT_EQ(literal.max_motion_step_a, 0.0);
  EXPECT_FALSE(literal.kld_predicted);
  EXPECT_EQ(literal.global_particles, 0u);  // nav2 starts globally with max_particles
  EXPECT_EQ(literal.global_tempering_ess, 0.0);
  EXPECT_EQ(literal.relocalize_drop, 0.0);  // nav2 stays lost
  EXPECT_FALSE(literal.relocalize_from_prior);
  EXPECT_TRUE(MclParams{}.relocalize_from_prior);  // the through-wall test guards it

  for (std::string_view name : mclPresetNames()) {
    EXPECT_NO_THROW(validateMclParams(mclPreset(name)));
  }
  EXPECT_THROW((void)mclPreset("amlc"), ConfigError);
  EXPECT_THROW((void)mclPreset(""), ConfigError);
}

TEST(MclParams, ValidationRejectsEachBadField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::function<void(MclParams&)>> breakers = {
      [](MclParams& p) { p.alpha1 = -0.1; },
      [=](MclParams& p) { p.alpha2 = nan; },
      [](MclParams& p) { p.alpha3 = -1.0; },
      [](MclParams& p) { p.alpha4 = std::numeric_limits<double>::infinity(); },
      [](MclParams& p) { p.max_motion_step_d = -0.5; },
      [=](MclParams& p) { p.max_motion_step_a = nan; },
      [](MclParams& p) { p.max_motion_step_a = 7.0; },
      [](MclParams& p) { p.min_particles = 0; },
      [](MclParams& p) { p.max_particles = p.min_particles - 1; },
      [](MclParams& p) { p.kld_err = 0.0; },
      [=](MclParams& p) { p.kld_z = nan; },
      [](MclParams& p) { p.z_hit = -0.5; },
      [](MclParams& p) { p.z_rand = -0.5; },
      [](MclParams& p) { p.z_hit = p.z_rand = 0.0; },
      [](MclParams& p) { p.sigma_hit = 0.0; },
      [](MclParams& p) { p.likelihood_max_dist = -2.0; },
      [](MclParams& p) { p.max_beams = 0; },
      [](MclParams& p) { p.resample_interval = 0; },
      [](MclParams& p) { p.recovery_alpha_slow = 1.5; },
      [](MclParams& p) { p.recovery_alpha_fast = -0.1; },
      [](MclParams& p) { p.global_particles = kMaxParticles + 1; },
      [](MclParams& p) { p.global_tempering_ess = 1.5; },
      [=](MclParams& p) { p.global_tempering_ess = nan; },
      [](MclParams& p) { p.global_settle_updates = 0; },
      [](MclParams& p) { p.relocalize_drop = -0.5; },
      [](MclParams& p) { p.relocalize_after = 0; },
      [](MclParams& p) { p.gate.min_distance = -1.0; },
      [=](MclParams& p) { p.gate.min_angle = nan; },
  };
  for (std::size_t i = 0; i < breakers.size(); ++i) {
    MclParams p;
    breakers[i](p);
    EXPECT_THROW(validateMclParams(p), ConfigError) << "breaker " << i;
  }
}

}  // namespace
}  // namespace bioloc
