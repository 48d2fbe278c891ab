#include "bioloc/core/mcl/mcl_params.hpp"

#include <cmath>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw ConfigError("MCL parameter " + what);
  }
}

bool finite(double v) { return std::isfinite(v); }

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
    return params;
  }
  throw ConfigError("unknown MCL preset '" + std::string(name) +
                    "' (known: amcl, augmented, amcl_literal)");
}

std::vector<std::string_view> mclPresetNames() { return {"amcl", "augmented", "amcl_literal"}; }

void validateMclParams(const MclParams& p) {
  require(finite(p.alpha1) && p.alpha1 >= 0.0, "alpha1 must be finite and >= 0");
  require(finite(p.alpha2) && p.alpha2 >= 0.0, "alpha2 must be finite and >= 0");
  require(finite(p.alpha3) && p.alpha3 >= 0.0, "alpha3 must be finite and >= 0");
  require(finite(p.alpha4) && p.alpha4 >= 0.0, "alpha4 must be finite and >= 0");
  require(p.min_particles >= 1, "min_particles must be >= 1");
  require(p.max_particles >= p.min_particles, "max_particles must be >= min_particles");
  // The filter holds about 150 bytes per particle from construction on (poses, weights,
  // resampling and clustering scratch): 10 million is 1.5 GB, far beyond any AMCL setting.
  require(p.max_particles <= kMaxParticles,
          "max_particles must be <= " + std::to_string(kMaxParticles) + " (memory bound)");
  require(finite(p.kld_err) && p.kld_err > 0.0, "kld_err must be finite and > 0");
  require(finite(p.kld_z), "kld_z must be finite");
  require(finite(p.z_hit) && p.z_hit >= 0.0, "z_hit must be finite and >= 0");
  require(finite(p.z_rand) && p.z_rand >= 0.0, "z_rand must be finite and >= 0");
  require(p.z_hit + p.z_rand > 0.0, "z_hit + z_rand must be > 0");
  require(finite(p.sigma_hit) && p.sigma_hit > 0.0, "sigma_hit must be finite and > 0");
  require(finite(p.likelihood_max_dist) && p.likelihood_max_dist > 0.0,
          "likelihood_max_dist must be finite and > 0");
  require(p.max_beams >= 1, "max_beams must be >= 1");
  require(p.sensor_model == MclSensorModel::Product || p.sensor_model == MclSensorModel::AmclCube,
          "sensor_model is not a known form");
  require(p.resample_interval >= 1, "resample_interval must be >= 1");
  require(
      finite(p.recovery_alpha_slow) && p.recovery_alpha_slow >= 0.0 && p.recovery_alpha_slow <= 1.0,
      "recovery_alpha_slow must lie in [0, 1]");
  require(
      finite(p.recovery_alpha_fast) && p.recovery_alpha_fast >= 0.0 && p.recovery_alpha_fast <= 1.0,
      "recovery_alpha_fast must lie in [0, 1]");
  require(finite(p.update_min_d) && p.update_min_d >= 0.0, "update_min_d must be finite and >= 0");
  require(finite(p.update_min_a) && p.update_min_a >= 0.0, "update_min_a must be finite and >= 0");
}

}  // namespace bioloc
