#include "bioloc/core/localizer_config.hpp"

#include <algorithm>
#include <numbers>

#include "bioloc/core/parameter_range.hpp"

namespace bioloc {
namespace {

// The pose-cell keys that live outside PoseCellParams: the likelihood field and the gate.
constexpr ParameterRange kFieldSigma{0.0, 10.0, true};
constexpr ParameterRange kFieldMaxDistance{0.0, 100.0, true};
constexpr ParameterRange kObservationFieldSigma{0.0, 10.0};
constexpr ParameterRange kObservationFieldMinResolutions{0.0, 100.0};
constexpr ParameterRange kUpdateMinD{0.0, 100.0};
constexpr ParameterRange kUpdateMinA{0.0, 2.0 * std::numbers::pi};

}  // namespace

LocalizationConfig localizationPreset(const std::string& name) {
  LocalizationConfig c;
  if (name == "default") return c;
  if (name == "paper") {
    c.posecell.network = poseCellPreset("paper");
    c.posecell.observation = PoseCellObservation::OccupancyMax;
    return c;
  }
  c.mcl = mclPreset(name);  // throws ConfigError for unknown names
  return c;
}

void validate(const PoseCellSetup& setup) {
  validate(setup.network);
  requireInRange("posecell.field_sigma", setup.field.sigma, kFieldSigma, "m");
  requireInRange("posecell.field_max_distance", setup.field.max_distance, kFieldMaxDistance, "m");
  requireInRange("posecell.observation_field_sigma", setup.observation_field_sigma,
                 kObservationFieldSigma, "m");
  requireInRange("posecell.observation_field_min_resolutions",
                 setup.observation_field_min_resolutions, kObservationFieldMinResolutions, "");
  requireInRange("posecell.update_min_d", setup.gate.min_distance, kUpdateMinD, "m");
  requireInRange("posecell.update_min_a", setup.gate.min_angle, kUpdateMinA, "rad");
  validate(setup.viewcells);
}

double observationFieldSigma(const PoseCellSetup& setup, double map_resolution) {
  if (setup.observation_field_sigma > 0.0) return setup.observation_field_sigma;
  return std::max(setup.field.sigma, setup.observation_field_min_resolutions * map_resolution);
}

void validate(const LocalizationConfig& config) {
  validate(config.posecell);
  validateMclParams(config.mcl);
  validate(config.status);
}

}  // namespace bioloc
