#pragma once

#include <string>

#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/mcl/mcl_params.hpp"
#include "bioloc/core/posecell/pose_cell_params.hpp"
#include "bioloc/core/status_params.hpp"
#include "bioloc/core/update_gate.hpp"
#include "bioloc/core/viewcells/view_cell_params.hpp"

namespace bioloc {

/// @brief What eqs. 4–5 read for the pose-cell observation update.
enum class PoseCellObservation {
  LikelihoodField,  ///< exp(-d²/2σ²) from the exact distance transform (default)
  OccupancyMax,     ///< the paper's occupancy grid with the 2×2 max (faithful)
};

/// @brief Everything the pose-cell localizer needs besides the map and the scans.
struct PoseCellSetup {
  PoseCellParams network;
  /// The likelihood field used by the observation update (when LikelihoodField) and by the
  /// sub-cell refinement.
  LikelihoodFieldParams field{0.1, 1.0, true};
  /// m: with a likelihood-field observation, the σ of a field of its own for the
  /// observation update (field.max_distance as its reach), while the refinement keeps
  /// `field`; 0 (default) reads `field` for both. A field as narrow as a cell can make
  /// the network drop a true pose that lies between cell centres where a scan reaches far
  /// (an outdoor campus); a wider one for the observation alone keeps the refinement's
  /// accuracy (docs/POSECELL.md).
  double observation_field_sigma = 0.0;
  /// Without observation_field_sigma: the observation's field is at least this many map
  /// resolutions wide (σ = max(field.sigma, this × resolution); 0: no minimum). A wall lies
  /// anywhere in its map cell and an endpoint is read at its map cell, so a perfect beam is
  /// off by up to about one resolution: a field as narrow as that (0.1 m on a 0.1 m map)
  /// gives the true pose 0.80 of a perfect fit on the bundled campus's first scans, where
  /// wrong places 38-76 m away score 0.84-0.85, and the global start never converges. Two
  /// resolutions give the true pose 0.94 (docs/POSECELL.md). On the 0.05 m maps the default
  /// field (0.1 m) is already two resolutions wide: nothing changes there.
  double observation_field_min_resolutions = 2.0;
  PoseCellObservation observation = PoseCellObservation::LikelihoodField;
  /// Update gating; zero means every scan updates the network.
  UpdateGate gate{0.0, 0.0};
  /// The local view cells (used when a run has landmarks).
  ViewCellParams viewcells;
};

/// @brief The σ of the likelihood field the pose-cell observation update reads on a map of
/// `map_resolution` (m): observation_field_sigma when set, else field.sigma widened to
/// observation_field_min_resolutions × map_resolution. Equal to field.sigma: the observation
/// shares the refinement's field.
[[nodiscard]] double observationFieldSigma(const PoseCellSetup& setup, double map_resolution);

/// @brief Parameters of both localizers; one YAML file holds any subset of them
/// (bioloc/frontend/localization_config.hpp reads and writes it).
struct LocalizationConfig {
  PoseCellSetup posecell;
  MclParams mcl;
  /// How estimates get their status (both methods).
  StatusParams status;
};

/// @brief Named presets: "default"; "paper" (pose-cell network as printed, no refinement,
/// occupancy-max observation); "amcl", "augmented", "amcl_literal" (MCL presets).
/// @throws ConfigError for an unknown name.
LocalizationConfig localizationPreset(const std::string& name);

/// @brief Checks every parameter of a pose-cell setup against its range (docs/PARAMETERS.md,
/// "Valid ranges"): the network, the likelihood field, the gate and the view cells.
/// @throws ParameterError naming the key as `posecell.key` or `viewcells.key`.
void validate(const PoseCellSetup& setup);

/// @brief Checks both localizers' parameters and the status rules; see
/// validate(PoseCellSetup), validateMclParams and validate(StatusParams).
void validate(const LocalizationConfig& config);

}  // namespace bioloc
