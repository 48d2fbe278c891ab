#include "bioloc/core/odometry_covariance.hpp"

#include <cmath>

namespace bioloc {

Eigen::Matrix3d propagateByOdometry(const Eigen::Matrix3d& covariance, const Pose2D& from,
                                    const Pose2D& motion, const OdometryNoise& noise) {
  const double c = std::cos(from.theta);
  const double s = std::sin(from.theta);
  // d compose(from, motion) / d from: the heading turns the motion's offset.
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Identity();
  jacobian(0, 2) = -s * motion.x - c * motion.y;
  jacobian(1, 2) = c * motion.x - s * motion.y;
  const double travel2 = motion.x * motion.x + motion.y * motion.y + motion.theta * motion.theta;
  Eigen::Matrix3d moved = jacobian * covariance * jacobian.transpose();
  moved(0, 0) += noise.xy * noise.xy * travel2;
  moved(1, 1) += noise.xy * noise.xy * travel2;
  moved(2, 2) += noise.yaw * noise.yaw * travel2;
  return moved;
}

}  // namespace bioloc
