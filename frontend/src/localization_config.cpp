#include "bioloc/frontend/localization_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/core/parameter_range.hpp"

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
  visit("global_inhibition_reach", p.global_inhibition_reach);
  visit("global_inhibition_floor", p.global_inhibition_floor);
  visit("prune_fraction", p.prune_fraction);
  visit("max_active_cells", p.max_active_cells);
  visit("global_start_floor", p.global_start_floor);
  visit("global_start_search_above", p.global_start_search_above);
  visit("packet_threshold_fraction", p.packet_threshold_fraction);
  visit("kernel_truncation_sigmas", p.kernel_truncation_sigmas);
  visit("refinement", p.refinement);
  visit("refinement_iterations", p.refinement_iterations);
  visit("refinement_gate_xy", p.refinement_gate_xy);
  visit("refinement_gate_theta", p.refinement_gate_theta);
  visit("relocalize_below_fit", p.relocalize_below_fit);
  visit("relocalize_after", p.relocalize_after);
  visit("relocalize_places", p.relocalize_places);
  visit("relocalize_energy", p.relocalize_energy);
  visit("reinitialize_when_dead", p.reinitialize_when_dead);
  visit("field_sigma", s.field.sigma);
  visit("field_max_distance", s.field.max_distance);
  visit("field_from_surfaces", s.field.from_surfaces);
  visit("observation_field_sigma", s.observation_field_sigma);
  visit("observation_field_min_resolutions", s.observation_field_min_resolutions);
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
  visit("known_hypothesis_distance", p.known_hypothesis_distance);
  visit("known_hypothesis_angle", p.known_hypothesis_angle);
}

template <typename Visit>
void forEachMclField(MclParams& p, Visit&& visit) {
  visit("alpha1", p.alpha1);
  visit("alpha2", p.alpha2);
  visit("alpha3", p.alpha3);
  visit("alpha4", p.alpha4);
  visit("max_motion_step_d", p.max_motion_step_d);
  visit("max_motion_step_a", p.max_motion_step_a);
  visit("min_particles", p.min_particles);
  visit("max_particles", p.max_particles);
  visit("kld_err", p.kld_err);
  visit("kld_z", p.kld_z);
  visit("kld_predicted", p.kld_predicted);
  visit("z_hit", p.z_hit);
  visit("z_rand", p.z_rand);
  visit("sigma_hit", p.sigma_hit);
  visit("likelihood_max_dist", p.likelihood_max_dist);
  visit("field_from_surfaces", p.field_from_surfaces);
  visit("max_beams", p.max_beams);
  visit("sensor_model", p.sensor_model);
  visit("global_particles", p.global_particles);
  visit("global_tempering_ess", p.global_tempering_ess);
  visit("global_settle_updates", p.global_settle_updates);
  visit("global_climb_particles", p.global_climb_particles);
  visit("relocalize_drop", p.relocalize_drop);
  visit("relocalize_after", p.relocalize_after);
  visit("relocalize_through_share", p.relocalize_through_share);
  visit("relocalize_margin", p.relocalize_margin);
  visit("relocalize_from_prior", p.relocalize_from_prior);
  visit("resample_interval", p.resample_interval);
  visit("recovery_alpha_slow", p.recovery_alpha_slow);
  visit("recovery_alpha_fast", p.recovery_alpha_fast);
  visit("update_min_d", p.gate.min_distance);
  visit("update_min_a", p.gate.min_angle);
  visit("seed", p.seed);
}

template <typename Visit>
void forEachStatusField(StatusParams& p, Visit&& visit) {
  visit("min_share", p.min_share);
  visit("merge_distance", p.merge_distance);
  visit("merge_angle", p.merge_angle);
  visit("top_k", p.top_k);
  visit("fit_drop_ratio", p.fit_drop_ratio);
  visit("min_fit", p.min_fit);
  visit("lost_after", p.lost_after);
  visit("confirm_after", p.confirm_after);
  visit("jump_distance", p.jump_distance);
  visit("jump_angle", p.jump_angle);
  visit("baseline_rate", p.baseline_rate);
  visit("fit_beams", p.fit_beams);
  visit("inlier_distance", p.inlier_distance);
  visit("covariance_temperature", p.covariance_temperature);
  visit("odometry_xy_noise", p.odometry_xy_noise);
  visit("odometry_yaw_noise", p.odometry_yaw_noise);
  visit("max_tracking_sigma", p.max_tracking_sigma);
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

std::size_t lineOf(const YAML::Node& node) {
  return static_cast<std::size_t>(node.Mark().line + 1);
}

// Where each `section.key` of a parameter file was set, to point a range error at its line.
using KeyLines = std::map<std::string, std::size_t>;

// yaml-cpp keeps every entry of a mapping but node[key] finds only the first, so a key
// given twice would silently ignore the second value: reject it where it is repeated.
void rejectDuplicateKeys(const std::string& file, const YAML::Node& map, const std::string& noun,
                         const std::string& where) {
  std::map<std::string, std::size_t> first_line;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) continue;  // reported by the caller with its own wording
    const std::string key = kv.first.Scalar();
    const auto [it, inserted] = first_line.emplace(key, lineOf(kv.first));
    if (!inserted) {
      throw InputError(file, lineOf(kv.first),
                       "duplicate " + noun + " '" + key + "'" + where + " (first given at line " +
                           std::to_string(it->second) + ")");
    }
  }
}

class YamlFieldReader {
 public:
  YamlFieldReader(const std::string& file, const YAML::Node& section, std::string section_name,
                  KeyLines& key_lines)
      : file_(file),
        section_(section),
        section_name_(std::move(section_name)),
        key_lines_(key_lines) {
    checkKeys();
  }

  template <typename T>
  void operator()(const char* name, T& field) {
    const YAML::Node node = section_[name];
    seen_.insert(name);
    if (!node) return;
    const std::size_t line = lineOf(node);
    const std::string key = section_name_ + "." + name;
    key_lines_[key] = line;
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
        throw InputError(file_, line, key + ": '" + text + "' is not one of" + options);
      } else if constexpr (std::is_same_v<T, bool>) {
        field = node.as<bool>();
      } else if constexpr (std::is_floating_point_v<T>) {
        const double v = node.as<double>();
        if (!std::isfinite(v)) throw InputError(file_, line, key + " must be finite");
        field = v;
      } else {
        field = integer<T>(node, key, line);
      }
    } catch (const YAML::Exception&) {
      throw InputError(file_, line, key + ": wrong type for this parameter");
    }
  }

  void rejectUnknownKeys() const {
    for (const auto& kv : section_) {
      const std::string key = kv.first.Scalar();
      if (!seen_.count(key)) {
        throw InputError(file_, lineOf(kv.first),
                         "unknown parameter '" + key + "' in section " + section_name_ +
                             " (see docs/PARAMETERS.md)");
      }
    }
  }

 private:
  void checkKeys() const {
    for (const auto& kv : section_) {
      if (!kv.first.IsScalar()) {
        throw InputError(file_, lineOf(kv.first),
                         "a parameter name must be plain text, in section " + section_name_);
      }
    }
    rejectDuplicateKeys(file_, section_, "parameter", " in section " + section_name_);
  }

  // Read wide and checked against T's own limits: a plain cast would wrap 4294967301 to 5.
  template <typename T>
  T integer(const YAML::Node& node, const std::string& key, std::size_t line) const {
    if constexpr (std::is_unsigned_v<T>) {
      if (!node.Scalar().empty() && node.Scalar().front() == '-') {
        throw InputError(file_, line, key + " cannot be negative");
      }
      const auto v = node.as<unsigned long long>();
      if (v > std::numeric_limits<T>::max()) {
        throw InputError(file_, line, key + " = " + node.Scalar() + " is too large");
      }
      return static_cast<T>(v);
    } else {
      const long long v = node.as<long long>();
      if (v < std::numeric_limits<T>::min() || v > std::numeric_limits<T>::max()) {
        throw InputError(file_, line, key + " = " + node.Scalar() + " is out of range");
      }
      return static_cast<T>(v);
    }
  }

  std::string file_;
  YAML::Node section_;
  std::string section_name_;
  KeyLines& key_lines_;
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

namespace {

void readSection(const std::string& file, const std::string& section, const YAML::Node& node,
                 LocalizationConfig& config, KeyLines& key_lines) {
  YamlFieldReader reader(file, node, section, key_lines);
  if (section == "posecell") {
    forEachPoseCellField(config.posecell, reader);
  } else if (section == "viewcells") {
    forEachViewCellField(config.posecell.viewcells, reader);
  } else if (section == "status") {
    forEachStatusField(config.status, reader);
  } else {
    forEachMclField(config.mcl, reader);
  }
  reader.rejectUnknownKeys();
}

}  // namespace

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
  KeyLines key_lines;
  for (const auto& kv : root) {
    const std::size_t line = lineOf(kv.first);
    if (!kv.first.IsScalar()) throw InputError(file, line, "a section name must be plain text");
    const std::string section = kv.first.as<std::string>();
    if (section != "posecell" && section != "viewcells" && section != "mcl" &&
        section != "status") {
      throw InputError(
          file, line,
          "unknown section '" + section + "' (expected posecell, viewcells, mcl or status)");
    }
    if (!kv.second.IsMap() && !kv.second.IsNull()) {
      throw InputError(file, line, "section " + section + " must be a map of parameters");
    }
  }
  rejectDuplicateKeys(file, root, "section", "");
  for (const auto& kv : root) {
    readSection(file, kv.first.as<std::string>(), kv.second, config, key_lines);
  }
  try {
    validate(config);
  } catch (const ParameterError& e) {
    // At the line that set the value; a value from the preset has no line in this file.
    const auto it = key_lines.find(e.key());
    throw InputError(file, it == key_lines.end() ? 0 : it->second, e.what());
  } catch (const ConfigError& e) {
    throw InputError(file, e.what());  // two values that disagree: the file as a whole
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
  out << "status:\n";
  forEachStatusField(copy.status, writer);
  return out.str();
}

}  // namespace bioloc
