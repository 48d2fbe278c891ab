#pragma once

#include <filesystem>
#include <vector>

#include "bioloc/core/viewcells/view_cell_relocalizer.hpp"

namespace bioloc {

/// @brief Writes the view-cell injections of a run as CSV, one row per injection:
/// `stamp,update,cell,x,y,theta,energy,score` (s, -, -, m, m, rad, activity, 0..1).
/// Plots mark these as the moments landmarks spoke (the paper's Fig. 5). Atomic.
void writeInjectionsCsv(const std::filesystem::path& path,
                        const std::vector<ViewCellInjection>& injections);

}  // namespace bioloc
