#include "bioloc/frontend/localization_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>
#include <type_traits>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

// One list of every parameter, used for reading, writing and validation alike, so the
// three can never disagree. visit(name, field) is called once per parameter.
template <typename Visit>
void forEachPoseCellField(PoseCellSetup& s, Visit&& visit) {
  PoseCellParams& p = s.network;
  visit("cell_size_xy", p.cell_size_xy);
  visit("cell_size_theta", p.cell_size_theta);
  visit("init_samples", p.init_samples);
  visit("seed", p.seed);
  visit("observation_gamma", p.observation_gamma);
  visit("max_beams", p.max_beams);
  visit("excitation_sigma_xy", p.excitation_sigma_xy);
  visit("excitation_sigma_theta", p.excitation_sigma_theta);
  visit("excitation_coefficient", p.excitation_coefficient);
  visit("inhibition_sigma_xy", p.inhibition_sigma_xy);
  visit("inhibition_sigma_theta", p.inhibition_sigma_theta);
  visit("inhibition_coefficient", p.inhibition_coefficient);
  visit("global_inhibition", p.global_inhibition);
  visit("global_inhibition_relative", p.global_inhibition_relative);
  visit("prune_fraction", p.prune_fraction);
  visit("max_active_cells", p.max_active_cells);
  visit("packet_threshold_fraction", p.packet_threshold_fraction);
  visit("kernel_truncation_sigmas", p.kernel_truncation_sigmas);
  visit("refinement", p.refinement);
  visit("refinement_iterations", p.refinement_iterations);
  visit("refinement_gate_xy", p.refinement_gate_xy);
  visit("refinement_gate_theta", p.refinement_gate_theta);
  visit("reinitialize_when_dead", p.reinitialize_when_dead);
  visit("field_sigma", s.field.sigma);
  visit("field_max_distance", s.field.max_distance);
  visit("observation", s.observation);
  visit("update_min_d", s.gate.min_distance);
  visit("update_min_a", s.gate.min_angle);
}

template <typename Visit>
void forEachViewCellField(ViewCellParams& p, Visit&& visit) {
  visit("enabled", p.enabled);
  visit("voxel_size", p.voxel_size);
  visit("curvature_neighbours", p.curvature_neighbours);
  visit("corner_curvature_min", p.corner_curvature_min);
  visit("corner_suppression_radius", p.corner_suppression_radius);
  visit("max_corners", p.max_corners);
  visit("break_distance", p.break_distance);
  visit("break_range_fraction", p.break_range_fraction);
  visit("refine_at_arm_intersection", p.refine_at_arm_intersection);
  visit("refine_max_arm_residual", p.refine_max_arm_residual);
  visit("occluding_edges", p.occluding_edges);
  visit("min_corners", p.min_corners);
  visit("candidates", p.candidates);
  visit("inlier_distance", p.inlier_distance);
  visit("min_inliers", p.min_inliers);
  visit("min_inlier_ratio", p.min_inlier_ratio);
  visit("ransac_iterations", p.ransac_iterations);
  visit("ransac_confidence", p.ransac_confidence);
  visit("pair_distance_tolerance", p.pair_distance_tolerance);
  visit("min_pair_distance", p.min_pair_distance);
  visit("signature_max_distance", p.signature_max_distance);
  visit("signature_count_weight", p.signature_count_weight);
  visit("seed", p.seed);
  visit("registration_spacing", p.registration_spacing);
  visit("registration_turn", p.registration_turn);
  visit("register_during_localization", p.register_during_localization);
  visit("register_min_confidence", p.register_min_confidence);
  visit("injection_energy", p.injection_energy);
  visit("inject_below_confidence", p.inject_below_confidence);
  visit("inject_below_fit", p.inject_below_fit);
  visit("max_injections", p.max_injections);
}

template <typename Visit>
void forEachMclField(MclParams& p, Visit&& visit) {
  visit("alpha1", p.alpha1);
  visit("alpha2", p.alpha2);
  visit("alpha3", p.alpha3);
  visit("alpha4", p.alpha4);
  visit("min_particles", p.min_particles);
  visit("max_particles", p.max_particles);
  visit("kld_err", p.kld_err);
  visit("kld_z", p.kld_z);
  visit("z_hit", p.z_hit);
  visit("z_rand", p.z_rand);
  visit("sigma_hit", p.sigma_hit);
  visit("likelihood_max_dist", p.likelihood_max_dist);
  visit("max_beams", p.max_beams);
  visit("sensor_model", p.sensor_model);
  visit("resample_interval", p.resample_interval);
  visit("recovery_alpha_slow", p.recovery_alpha_slow);
  visit("recovery_alpha_fast", p.recovery_alpha_fast);
  visit("update_min_d", p.update_min_d);
  visit("update_min_a", p.update_min_a);
  visit("seed", p.seed);
}

struct EnumName {
  int value;
  const char* name;
};
constexpr EnumName kSensorModels[] = {{static_cast<int>(MclSensorModel::Product), "product"},
                                      {static_cast<int>(MclSensorModel::AmclCube), "amcl_cube"}};
constexpr EnumName kObservations[] = {
    {static_cast<int>(PoseCellObservation::LikelihoodField), "likelihood_field"},
    {static_cast<int>(PoseCellObservation::OccupancyMax), "occupancy_max"}};

template <typename E>
const auto& enumNames() {
  if constexpr (std::is_same_v<E, MclSensorModel>) {
    return kSensorModels;
  } else {
    return kObservations;
  }
}

// The shortest text that reads back to exactly v, so dumped files stay readable.
std::string formatDouble(double v) {
  char buf[64];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

class YamlFieldReader {
 public:
  YamlFieldReader(const std::string& file, const YAML::Node& section)
      : file_(file), section_(section) {}

  template <typename T>
  void operator()(const char* name, T& field) {
    const YAML::Node node = section_[name];
    seen_.insert(name);
    if (!node) return;
    const std::size_t line = static_cast<std::size_t>(node.Mark().line + 1);
    try {
      if constexpr (std::is_enum_v<T>) {
        const std::string text = node.as<std::string>();
        for (const EnumName& e : enumNames<T>()) {
          if (text == e.name) {
            field = static_cast<T>(e.value);
            return;
          }
        }
        std::string options;
        for (const EnumName& e : enumNames<T>()) options += std::string(" ") + e.name;
        throw InputError(file_, line,
                         std::string(name) + ": '" + text + "' is not one of" + options);
      } else if constexpr (std::is_same_v<T, bool>) {
        field = node.as<bool>();
      } else if constexpr (std::is_floating_point_v<T>) {
        const double v = node.as<double>();
        if (!std::isfinite(v)) throw InputError(file_, line, std::string(name) + " must be finite");
        field = v;
      } else {
        const long long v = node.as<long long>();
        if (v < 0 && std::is_unsigned_v<T>) {
          throw InputError(file_, line, std::string(name) + " cannot be negative");
        }
        field = static_cast<T>(v);
      }
    } catch (const YAML::Exception&) {
      throw InputError(file_, line, std::string(name) + ": wrong type for this parameter");
    }
  }

  void rejectUnknownKeys(const char* section_name) const {
    for (const auto& kv : section_) {
      if (!kv.first.IsScalar()) {
        throw InputError(
            file_, static_cast<std::size_t>(kv.first.Mark().line + 1),
            std::string("a parameter name must be plain text, in section ") + section_name);
      }
      const std::string key = kv.first.as<std::string>();
      if (!seen_.count(key)) {
        throw InputError(file_, static_cast<std::size_t>(kv.first.Mark().line + 1),
                         std::string("unknown parameter '") + key + "' in section " + section_name +
                             " (see docs/PARAMETERS.md)");
      }
    }
  }

 private:
  std::string file_;
  YAML::Node section_;
  std::set<std::string> seen_;
};

class YamlFieldWriter {
 public:
  explicit YamlFieldWriter(std::ostringstream& out) : out_(out) {}
  template <typename T>
  void operator()(const char* name, T& field) {
    out_ << "  " << name << ": ";
    if constexpr (std::is_enum_v<T>) {
      for (const EnumName& e : enumNames<T>()) {
        if (static_cast<int>(field) == e.value) out_ << e.name;
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ << (field ? "true" : "false");
    } else if constexpr (std::is_floating_point_v<T>) {
      out_ << formatDouble(field);
    } else {
      out_ << field;
    }
    out_ << '\n';
  }

 private:
  std::ostringstream& out_;
};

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

void applyConfigYaml(const std::filesystem::path& path, LocalizationConfig& config) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file, "cannot open parameter file");
  } catch (const YAML::Exception& e) {
    throw InputError(file, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  if (root.IsNull()) return;  // an empty file changes nothing
  if (!root.IsMap()) throw InputError(file, 1, "expected a map with sections posecell: and mcl:");
  for (const auto& kv : root) {
    const std::size_t line = static_cast<std::size_t>(kv.first.Mark().line + 1);
    if (!kv.first.IsScalar()) throw InputError(file, line, "a section name must be plain text");
    const std::string section = kv.first.as<std::string>();
    if (!kv.second.IsMap() && !kv.second.IsNull()) {
      throw InputError(file, line, "section " + section + " must be a map of parameters");
    }
    if (section == "posecell") {
      YamlFieldReader reader(file, kv.second);
      forEachPoseCellField(config.posecell, reader);
      reader.rejectUnknownKeys("posecell");
    } else if (section == "viewcells") {
      YamlFieldReader reader(file, kv.second);
      forEachViewCellField(config.posecell.viewcells, reader);
      reader.rejectUnknownKeys("viewcells");
    } else if (section == "mcl") {
      YamlFieldReader reader(file, kv.second);
      forEachMclField(config.mcl, reader);
      reader.rejectUnknownKeys("mcl");
    } else {
      throw InputError(file, line,
                       "unknown section '" + section + "' (expected posecell, viewcells or mcl)");
    }
  }
  try {
    validate(config.posecell.network);
    validate(config.posecell.viewcells);
    validateMclParams(config.mcl);
  } catch (const ConfigError& e) {
    throw InputError(file, e.what());
  }
  if (!(config.posecell.field.sigma > 0.0) || !(config.posecell.field.max_distance > 0.0)) {
    throw InputError(file, "posecell field_sigma and field_max_distance must be positive");
  }
}

std::string configToYaml(const LocalizationConfig& config) {
  LocalizationConfig copy = config;  // the visitors take non-const references
  std::ostringstream out;
  YamlFieldWriter writer(out);
  out << "# bioloc localization parameters (docs/PARAMETERS.md)\n";
  out << "posecell:\n";
  forEachPoseCellField(copy.posecell, writer);
  out << "viewcells:\n";
  forEachViewCellField(copy.posecell.viewcells, writer);
  out << "mcl:\n";
  forEachMclField(copy.mcl, writer);
  return out.str();
}

}  // namespace bioloc
