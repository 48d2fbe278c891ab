#pragma once

#include <cstddef>
#include <string>

#include "bioloc/core/map_limits.hpp"  // kMaxMapCells and the resolution and origin bounds

namespace bioloc {

/// @brief Throws InputError(source, line, ...) naming the size when a width x height cell
/// grid exceeds kMaxMapCells (or either side is not finite); doubles, so sizes computed
/// from world extents are checked before they are converted to int. line 0 means none.
void checkMapSize(double width_cells, double height_cells, const std::string& source,
                  std::size_t line = 0);

}  // namespace bioloc
