#pragma once

#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc {

/// @brief The map with the inside of every solid obstacle taken out: each Occupied cell
/// whose eight neighbours are all Occupied becomes Unknown. What stays Occupied is the
/// obstacles' surface, the cells a beam can end on (cells on the map's edge always stay).
///
/// A likelihood field from the whole obstacle is flat at its maximum inside a filled
/// building, so a scan of its face fits as well a cell or two inside it as on it; from the
/// surface it peaks on the face. Rows in parallel; the result does not depend on the
/// thread count.
[[nodiscard]] OccupancyGrid obstacleSurface(const OccupancyGrid& map);

}  // namespace bioloc
