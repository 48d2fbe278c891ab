#pragma once

#include <cstddef>
#include <string>

namespace bioloc {

/// @brief Largest map bioloc builds or loads, in cells: 2^27 (134 M cells, e.g. 1.1 km x
/// 1.1 km at 0.1 m or 230 m x 230 m at 0.02 m). Loading takes about 13 bytes per cell and
/// localizing with both localizers about 27 (docs/ROBUSTNESS.md, "Memory and time
/// budget"), so the limit stands for 1.7-3.6 GB: a larger map is refused before anything
/// is allocated rather than failing later with std::bad_alloc.
inline constexpr double kMaxMapCells = 134217728.0;

/// @brief Throws InputError(source, line, ...) naming the size when a width x height cell
/// grid exceeds kMaxMapCells (or either side is not finite); doubles, so sizes computed
/// from world extents are checked before they are converted to int. line 0 means none.
void checkMapSize(double width_cells, double height_cells, const std::string& source,
                  std::size_t line = 0);

}  // namespace bioloc
