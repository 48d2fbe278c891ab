// libFuzzer target: applyConfigYaml (frontend/localization_config.hpp) on arbitrary text
// through a scratch file (the function takes a path).
//
// A rejected file must throw InputError naming it; an accepted one must leave a config
// that configToYaml prints and applyConfigYaml reads back to the very same text.

#include <cstddef>
#include <cstdint>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/localization_config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = bioloc::fuzz::scratch();
  const auto input = dir.write("params.yaml", bioloc::fuzz::asText(data, size));
  bioloc::LocalizationConfig config;
  try {
    bioloc::applyConfigYaml(input, config);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
    return 0;
  }
  const std::string printed = bioloc::configToYaml(config);
  const auto again_path = dir.write("again.yaml", printed);
  bioloc::LocalizationConfig again;
  bioloc::applyConfigYaml(again_path, again);
  BIOLOC_FUZZ_CHECK(bioloc::configToYaml(again) == printed);
  return 0;
}
