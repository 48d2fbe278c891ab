#pragma once

#include <cstddef>

#include "bioloc/core/posecell/detail/axis_pass.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief Global inhibition (eq. 7): PC -= min(PC, threshold) in every cell. Bricks left
/// all zero are dropped.
void inhibitGlobally(BrickField& field, float threshold, PassWorkspace& workspace);

/// @brief Global inhibition (eq. 7) relative to the activity nearby: in every brick,
/// PC -= min(PC, fraction * M), M the largest cell of the bricks within `reach` bricks
/// along x, y and theta (theta wraps). Packets farther apart than that do not compete, so
/// a weaker one is trimmed like a stronger one, in proportion to its own peak, instead of
/// being starved by the strongest; where every active brick lies within reach of the
/// maximum this is inhibitGlobally(fraction * max). M is never taken below floor times the
/// whole field's maximum, so packets weaker than that share compete with the strongest as
/// in eq. 7. Bricks left all zero are dropped.
void inhibitRegionally(BrickField& field, float fraction, int reach, float floor,
                       PassWorkspace& workspace);

/// @brief Whether inhibitRegionally() finds each brick's nearby maximum by testing every
/// held brick (true) rather than by looking up the (2 reach + 1)^3 bricks of its region in
/// the brick directory: while the field holds no more bricks than a region has. Both give
/// the same maximum; the choice depends on the work's size only.
[[nodiscard]] bool regionalMaximaByScan(std::size_t bricks, int reach);

/// @brief Scales the activity to sum 1 (sum taken in a fixed order). Returns the sum
/// before scaling; a field summing to 0 (or not finite) is cleared.
double normalizeActivity(BrickField& field);

/// @brief Sets cells below fraction * max to 0 and drops bricks left all zero.
void pruneActivity(BrickField& field, float fraction, PassWorkspace& workspace);

}  // namespace bioloc::posecell
