#pragma once

// One way to build a localizer from a map and a configuration, for every caller: the CLI's
// runs, compare, the examples and the Python module.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/localization_driver.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/frontend/localization_config.hpp"
#include "bioloc/maps/occupancy_grid.hpp"

namespace bioloc {

/// @brief Which localizer a run uses.
enum class LocalizationMethod { PoseCell, Mcl };

/// @brief Parses "posecell" or "mcl"; throws ConfigError otherwise.
LocalizationMethod parseLocalizationMethod(const std::string& name);

/// @brief A localizer with the grids it reads. The localizer may keep references into
/// them, so they live and die together: hold the whole object (it does not move).
struct OwnedLocalizer {
  LikelihoodGrid field;        ///< the likelihood field (MCL's model; pose cells' refinement)
  LikelihoodGrid observation;  ///< pose cells in the paper preset: the occupancy 2x2-max grid
  Grid2D<std::uint8_t> free_mask;
  std::unique_ptr<Localizer> localizer;
  PoseCellLocalizer* posecell = nullptr;  ///< the same localizer when it is the pose cells
  UpdateGate gate;                        ///< when a scan is worth an update, per the method
};

/// @brief Builds the method's localizer on `map` with `config` (not initialized: call
/// initializeGlobal or initializeGaussian). Pose cells with `landmarks` get the local view
/// cells of that file (when config.posecell.viewcells.enabled).
/// @throws ConfigError for parameters outside their ranges; InputError for a bad
///         landmarks file.
std::unique_ptr<OwnedLocalizer> makeLocalizer(
    const OccupancyGrid& map, LocalizationMethod method, const LocalizationConfig& config,
    const std::optional<std::filesystem::path>& landmarks = std::nullopt);

}  // namespace bioloc
