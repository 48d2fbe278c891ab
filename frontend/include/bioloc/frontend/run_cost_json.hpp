#pragma once

#include <nlohmann/json.hpp>

#include "bioloc/frontend/localization_run.hpp"

namespace bioloc {

/// @brief What a run cost and what its relocalization did, as `localize --summary-json`
/// and `compare`'s results.json write it: scans, updates, wall_s,
/// setup_s, update_s, ms_per_update, scans_per_s, reinitializations, view_cells,
/// landmark_extractions, landmark_recognitions, injections, map_searches and
/// map_search_injections.
inline nlohmann::json runCostToJson(const LocalizationRunResult& c) {
  const double updates = static_cast<double>(c.updates);
  return {{"scans", c.scans},
          {"updates", c.updates},
          {"wall_s", c.wall_seconds},
          {"setup_s", c.setup_seconds},
          {"update_s", c.update_seconds},
          {"ms_per_update", c.updates > 0 ? 1e3 * c.update_seconds / updates : 0.0},
          {"scans_per_s", c.wall_seconds > 0 ? static_cast<double>(c.scans) / c.wall_seconds : 0.0},
          {"reinitializations", c.reinitializations},
          {"view_cells", c.view_cells},
          {"landmark_extractions", c.view_cell_stats.extractions},
          {"landmark_recognitions", c.view_cell_stats.recognitions},
          {"injections", c.view_cell_stats.injections},
          {"map_searches", c.map_searches},
          {"map_search_injections", c.map_search_injections}};
}

}  // namespace bioloc
