#pragma once

// Internal: turning the fields of one CARMEN message line into a message.

#include <cstddef>

#include "bioloc/frontend/carmen_messages.hpp"
#include "carmen_fields.hpp"

namespace bioloc::carmen::detail {

/// @brief range_max a FLASER/RLASER line gets when no PARAM sets it: a SICK LMS reports
/// "no return" as 81.9 m or more.
inline constexpr double kDefaultFlaserRangeMax = 81.9;

/// @brief `ODOM x y theta tv rv accel ipc host logger`.
OdomMessage parseOdom(FieldCursor& fields);

/// @brief `FLASER|RLASER n r1..rn x y theta odom_x odom_y odom_theta ipc host logger`;
/// adds the beams that are not readings to invalid_ranges.
LaserMessage parseFlaser(FieldCursor& fields, LaserType type, double range_max,
                         std::size_t& invalid_ranges);

/// @brief `ROBOTLASER1 ...` (see the CARMEN log format); adds the beams that are not
/// readings to invalid_ranges.
LaserMessage parseRobotLaser1(FieldCursor& fields, std::size_t& invalid_ranges);

/// @brief `TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ipc host logger`.
TruePosMessage parseTruePos(FieldCursor& fields);

/// @brief `PARAM name value ipc host logger` (value may span several fields), or the older
/// `PARAM name value host timestamp`.
ParamMessage parseParam(FieldCursor& fields);

/// @brief The angular spacing of an n-beam FLASER/RLASER scan over 180°.
double flaserAngleIncrement(std::size_t num_readings);

}  // namespace bioloc::carmen::detail
