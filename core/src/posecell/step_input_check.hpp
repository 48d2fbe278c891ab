#pragma once

// Internal to the pose-cell network: the checks PoseCellNetwork::step runs on its input
// before any stage sees it.

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief The motion and scan a step runs on once checked.
struct CheckedStepInput {
  Pose2D motion;                     ///< the odometry step, or zero when it left the network
  const LaserScan* scan = nullptr;   ///< the scan, or a copy with absurd beams shortened
  bool motion_left_network = false;  ///< the step was longer than the network: field cleared
  std::size_t clamped_beams = 0;     ///< beams shortened in the copy
};

/// @brief Checks one step's input against the network that `field` covers.
///
/// - A motion with a non-finite component throws ConfigError (as MclLocalizer does); the
///   network is left untouched.
/// - A scan whose sensor offset or beam angles are not finite, or whose sensor offset lies
///   more than 1 km from the robot, throws InputError naming the scan by its stamp; the
///   network is left untouched.
/// - A translation longer than the network's diagonal (plus two cells) moves every cell off
///   the network, as a jump off the map does: the field is cleared and the motion returned
///   as zero, so path integration never sizes its scratch by an absurd shift.
/// - A valid beam longer than the network's diagonal (plus two cells and the sensor
///   offset) lands off the map from every cell, where the observation scores the outside
///   value. Such beams are shortened to that length in a copy of the scan, which is
///   returned instead: still off the map from every cell, so scored the same, but without
///   an astronomical reach (1e30 m overflowed the observation's int offsets). The copy is a
///   per-thread scratch scan reused from step to step (no allocation once it has grown to
///   the scan's size); the pointer is valid until the next call on the same thread. Scans
///   without such beams are returned as they are, after one pass of comparisons.
CheckedStepInput checkStepInput(const Pose2D& motion, const LaserScan* scan, BrickField& field);

}  // namespace bioloc::posecell
