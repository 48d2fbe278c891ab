#pragma once

// The localization parameters as YAML (the --config file and --dump-config); the
// structures, presets and range checks are core's (bioloc/core/localizer_config.hpp).

#include <filesystem>
#include <string>

#include "bioloc/core/localizer_config.hpp"

namespace bioloc {

/// @brief Override fields of `config` from a YAML file with top-level maps `posecell:`,
/// `viewcells:` and `mcl:` whose keys are the parameter names (docs/PARAMETERS.md). Unknown keys,
/// duplicated keys or sections, wrong types and out-of-range values are InputErrors naming the
/// file and line (a range error: the line of the key, or 0 when the value came from the
/// preset or two values disagree), with the key as `section.key`.
void applyConfigYaml(const std::filesystem::path& path, LocalizationConfig& config);

/// @brief The whole configuration as YAML (what `--dump-config` prints); applyConfigYaml
/// of this text reproduces `config` exactly.
std::string configToYaml(const LocalizationConfig& config);

}  // namespace bioloc
