#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

#include "bioloc/core/viewcells/view_cell_params.hpp"
#include "bioloc/core/viewcells/view_cells.hpp"
#include "bioloc/frontend/landmarks/landmarks_file.hpp"
#include "bioloc/maps/log_odds_mapper.hpp"

namespace bioloc {

/// @brief What a view-cell mapping pass did.
struct LandmarkMappingReport {
  std::size_t scans = 0;            ///< scans with a known pose
  std::size_t without_corners = 0;  ///< of which gave fewer than min_corners corners
  std::size_t registered = 0;       ///< view cells registered (novel places)
  double corners_per_scan = 0.0;    ///< mean over the scans
};

/// @brief The mapping pass of the local view cells: every scan with a known pose becomes a
/// landmark, registered as a new view cell only when no stored one matches it (novelty) and
/// the robot moved on from the last one (ViewCellParams::registration_spacing / _turn).
std::vector<StoredViewCell> viewCellsFromScans(const std::vector<PosedScan>& scans,
                                               const ViewCellParams& params,
                                               LandmarkMappingReport* report = nullptr);

/// @brief A view-cell store holding `cells` (e.g. read from a landmarks file).
std::shared_ptr<ViewCells> makeViewCellStore(const std::vector<StoredViewCell>& cells,
                                             const ViewCellParams& params);

}  // namespace bioloc
