#include "bioloc/core/mcl/mcl_params.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/parameter_range.hpp"

namespace bioloc {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The documented ranges (docs/PARAMETERS.md, "Valid ranges"; a test compares the two).
constexpr ParameterRange kAlpha{0.0, 10.0};
// The filter holds about 150 bytes per particle from construction on (poses, weights,
// resampling and clustering scratch): 10 million is 1.5 GB, far beyond any AMCL setting.
constexpr ParameterRange kParticles{1.0, static_cast<double>(kMaxParticles)};
constexpr ParameterRange kKldErr{0.0, 1.0, true};
constexpr ParameterRange kKldZ{0.0, 10.0, true};
constexpr ParameterRange kMixtureWeight{0.0, 1.0};
constexpr ParameterRange kSigmaHit{0.0, 10.0, true};
constexpr ParameterRange kMaxDistance{0.0, 100.0, true};
constexpr ParameterRange kMaxBeams{1.0, 100000.0};  // the CARMEN reader's beam limit
constexpr ParameterRange kResampleInterval{1.0, 1000.0};
constexpr ParameterRange kGlobalParticles{0.0, static_cast<double>(kMaxParticles)};
constexpr ParameterRange kTemperingEss{0.0, 1.0};
constexpr ParameterRange kSettleUpdates{1.0, 1000.0};
constexpr ParameterRange kRelocalizeDrop{0.0, 100.0};
constexpr ParameterRange kRelocalizeAfter{1.0, 1000.0};
constexpr ParameterRange kThroughShare{0.0, 1.0};
constexpr ParameterRange kRecoveryAlpha{0.0, 1.0};
constexpr ParameterRange kUpdateMinD{0.0, 100.0};
constexpr ParameterRange kMotionStepD{0.0, 100.0};
constexpr ParameterRange kMotionStepA{0.0, kTwoPi};
constexpr ParameterRange kUpdateMinA{0.0, kTwoPi};

constexpr ParameterSection check{"mcl"};

}  // namespace

MclParams mclPreset(std::string_view name) {
  MclParams params;
  if (name == "amcl") {
    return params;
  }
  if (name == "augmented") {
    // The values Probabilistic Robotics and the AMCL documentation suggest.
    params.recovery_alpha_slow = 0.001;
    params.recovery_alpha_fast = 0.1;
    return params;
  }
  if (name == "amcl_literal") {
    params.kld_z = 0.99;
    params.sensor_model = MclSensorModel::AmclCube;
    params.max_motion_step_d = 0.0;
    params.max_motion_step_a = 0.0;
    params.kld_predicted = false;
    params.global_particles = 0;
    params.global_tempering_ess = 0.0;
    params.global_climb_particles = 0;
    params.relocalize_drop = 0.0;
    params.relocalize_from_prior = false;
    params.field_from_surfaces = false;
    return params;
  }
  throw ConfigError("unknown MCL preset '" + std::string(name) +
                    "' (known: amcl, augmented, amcl_literal)");
}

std::vector<std::string_view> mclPresetNames() { return {"amcl", "augmented", "amcl_literal"}; }

void validateMclParams(const MclParams& p) {
  check("alpha1", p.alpha1, kAlpha, "rad^2/rad^2");
  check("alpha2", p.alpha2, kAlpha, "rad^2/m^2");
  check("alpha3", p.alpha3, kAlpha, "m^2/m^2");
  check("alpha4", p.alpha4, kAlpha, "m^2/rad^2");
  check("max_motion_step_d", p.max_motion_step_d, kMotionStepD, "m");
  check("max_motion_step_a", p.max_motion_step_a, kMotionStepA, "rad");
  check("min_particles", static_cast<double>(p.min_particles), kParticles);
  check("max_particles", static_cast<double>(p.max_particles), kParticles);
  if (p.max_particles < p.min_particles) {
    throw ConfigError("mcl.max_particles = " + std::to_string(p.max_particles) +
                      " must be >= mcl.min_particles = " + std::to_string(p.min_particles));
  }
  check("kld_err", p.kld_err, kKldErr);
  check("kld_z", p.kld_z, kKldZ);
  check("z_hit", p.z_hit, kMixtureWeight);
  check("z_rand", p.z_rand, kMixtureWeight);
  if (!(p.z_hit + p.z_rand > 0.0)) {
    throw ConfigError("mcl.z_hit + mcl.z_rand must be > 0 (both are 0)");
  }
  check("sigma_hit", p.sigma_hit, kSigmaHit, "m");
  check("likelihood_max_dist", p.likelihood_max_dist, kMaxDistance, "m");
  check("max_beams", static_cast<double>(p.max_beams), kMaxBeams);
  if (p.sensor_model != MclSensorModel::Product && p.sensor_model != MclSensorModel::AmclCube) {
    throw ParameterError("mcl.sensor_model", "mcl.sensor_model is not a known form");
  }
  check("global_particles", static_cast<double>(p.global_particles), kGlobalParticles);
  check("global_tempering_ess", p.global_tempering_ess, kTemperingEss);
  check("global_settle_updates", static_cast<double>(p.global_settle_updates), kSettleUpdates);
  check("global_climb_particles", static_cast<double>(p.global_climb_particles), kGlobalParticles);
  check("relocalize_drop", p.relocalize_drop, kRelocalizeDrop, "nats/beam");
  check("relocalize_after", static_cast<double>(p.relocalize_after), kRelocalizeAfter);
  check("relocalize_through_share", p.relocalize_through_share, kThroughShare);
  check("relocalize_margin", p.relocalize_margin, kRelocalizeDrop, "nats/beam");
  check("resample_interval", static_cast<double>(p.resample_interval), kResampleInterval);
  check("recovery_alpha_slow", p.recovery_alpha_slow, kRecoveryAlpha);
  check("recovery_alpha_fast", p.recovery_alpha_fast, kRecoveryAlpha);
  check("update_min_d", p.gate.min_distance, kUpdateMinD, "m");
  check("update_min_a", p.gate.min_angle, kUpdateMinA, "rad");
}

}  // namespace bioloc
