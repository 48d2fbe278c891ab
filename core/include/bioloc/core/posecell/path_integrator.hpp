#pragma once

#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/axis_pass.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief Path integration (eq. 3): shifts the activity by one odometry step, unquantized.
///
/// The step (dx, dy, dtheta) is in the robot frame, so each theta layer t moves in its own
/// world direction: dx_w = dx cos(theta_t) - dy sin(theta_t), dy_w = dx sin(theta_t) +
/// dy cos(theta_t). Activity at cell coordinate c goes to c + (dx_w, dy_w) / k_xy and
/// theta + dtheta / k_theta, split over the 2x2x2 neighbours with trilinear weights. That
/// is the sign that moves the packet *with* the robot (the paper's printed indices read
/// the other way). It runs as three separable two-tap passes: x and y per layer (with the
/// source layer's heading), then theta, which is exactly the trilinear split.
class PathIntegrator {
 public:
  /// @brief Moves `field` by `motion`; `scratch` is a work field of the same network.
  void apply(const Pose2D& motion, BrickField& field, BrickField& scratch,
             PassWorkspace& workspace);

  /// @brief Kernel of the x (axis kX) or y (kY) shift for a motion, one per theta layer.
  static void shiftKernelXY(const PoseCellGeometry& g, const Pose2D& motion, Axis axis,
                            AxisKernel& kernel);
  /// @brief The same, with cos/sin of every layer's heading precomputed.
  static void shiftKernelXY(const PoseCellGeometry& g, const std::vector<double>& cosines,
                            const std::vector<double>& sines, const Pose2D& motion, Axis axis,
                            AxisKernel& kernel);
  /// @brief Kernel of the theta shift for a motion.
  static void shiftKernelTheta(const PoseCellGeometry& g, double dtheta, AxisKernel& kernel);

 private:
  std::vector<double> cos_;  // per theta layer, cached for the network in use
  std::vector<double> sin_;
  AxisKernel kernel_x_;
  AxisKernel kernel_y_;
  AxisKernel kernel_theta_;
};

}  // namespace bioloc::posecell
