#include "bioloc/maps/map_size_limit.hpp"

#include <cmath>
#include <cstdio>

#include "bioloc/core/error.hpp"

namespace bioloc {

void checkMapSize(double width_cells, double height_cells, const std::string& source,
                  std::size_t line) {
  const double cells = width_cells * height_cells;
  if (std::isfinite(cells) && cells <= kMaxMapCells) return;
  char what[200];
  std::snprintf(what, sizeof what,
                "a map of %.0f x %.0f cells (%.3g cells) exceeds the limit of %.0f cells "
                "(about 27 bytes per cell to localize on); use a coarser resolution",
                width_cells, height_cells, cells, kMaxMapCells);
  throw InputError(source, line, what);
}

}  // namespace bioloc
