#pragma once

// --z-reference and --max-slope, the same for every command that slices an OctoMap
// (map --octomap, localize --map FILE.bt, info FILE.bt); docs/OCTOMAP.md.

#include <CLI/CLI.hpp>
#include <string>

#include "bioloc/maps/map_loader.hpp"
#include "option_checks.hpp"

namespace bioloc::cli {

/// @brief Help shared by the commands: what the ground reference does.
inline const char* groundReferenceHelp() {
  return "--z-reference ground: --z-min/--z-max are heights above the ground, estimated from\n"
         "the OctoMap per voxel column (the top of the lowest occupied surface with free space\n"
         "above it; object tops dropped, holes filled, smoothed). Ground steeper than\n"
         "--max-slope degrees (steps too) is an obstacle; columns with no ground estimate stay\n"
         "unknown. `bioloc info MAP.bt` prints the ground's height range. absolute (default):\n"
         "heights in the OctoMap's frame, one flat band.\n";
}

/// @brief Adds --z-reference and --max-slope, writing into map; --max-slope is refused
/// unless --z-reference ground is given (it would have no effect).
inline void addGroundOptions(CLI::App* sub, MapLoadOptions& map) {
  sub->add_option_function<std::string>(
         "--z-reference", [&map](const std::string& v) { map.z_reference = parseZReference(v); },
         "OctoMap band heights: absolute (the map's frame) or ground (above the estimated "
         "ground)")
      ->check(CLI::IsMember({"absolute", "ground"}))
      ->default_str("absolute");
  CLI::Option* slope =
      sub->add_option("--max-slope", map.ground.max_slope_deg,
                      "With --z-reference ground: steeper ground is an obstacle, degrees")
          ->capture_default_str()
          ->check(finiteIn(0.0, 89.999, true, "a number of degrees in (0, 90)"));
  sub->parse_complete_callback([slope, &map] {
    if (slope->count() > 0 && map.z_reference != ZReference::Ground) {
      throw CLI::ValidationError("--max-slope", "applies with --z-reference ground only");
    }
  });
}

}  // namespace bioloc::cli
