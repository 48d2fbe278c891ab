#pragma once

// Local view cells from a landmarks file, attached to a localizer built by
// bioloc::makeLocalizer (bioloc/core/map_localizer.hpp).

#include <filesystem>

#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/viewcells/view_cell_params.hpp"

namespace bioloc {

/// @brief Gives the pose-cell localizer the view cells stored in `landmarks` (written by
/// `bioloc map`), with corner extraction and matching per `params`. Does nothing for MCL
/// or when params.enabled is false: MCL has no view cells, and a disabled configuration
/// must behave as if the file were not given.
/// @throws InputError for a bad landmarks file, or one whose cells this configuration
///         cannot hold (more corners per cell than params.max_corners).
void attachViewCells(MapLocalizer& localizer, const std::filesystem::path& landmarks,
                     const ViewCellParams& params);

}  // namespace bioloc
