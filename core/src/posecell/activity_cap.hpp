#pragma once

// Internal to the pose-cell network: the resource bound on active cells.

#include <cstddef>

#include "bioloc/core/posecell/detail/axis_pass.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief Keeps at most `max_cells` active cells, the strongest: raises the prune threshold
/// to the smallest activity t with at most max_cells cells >= t and drops every cell below
/// it (cells tied at the boundary value are all dropped, so fewer may remain). 0 means no
/// cap. The threshold is found by bisection over the bits of the float activities, each
/// probe one counting pass, so the result depends on the values alone (the same for any
/// thread count) and nothing is allocated. Returns the number of cells dropped.
std::size_t capActiveCells(BrickField& field, std::size_t max_cells, PassWorkspace& workspace);

}  // namespace bioloc::posecell
