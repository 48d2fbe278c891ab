#include "bioloc/core/posecell/scan_refiner.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "bioloc/core/field_interpolation.hpp"
#include "bioloc/core/posecell/observation_model.hpp"

namespace bioloc::posecell {

double ScanRefiner::sample(double x, double y, double& gx, double& gy) const {
  return interpolateField(*field_, x, y, gx, gy);
}

double ScanRefiner::score(const Pose2D& pose) const {
  if (end_x_.empty()) return 0.0;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  double total = 0.0;
  double gx = 0.0;
  double gy = 0.0;
  for (std::size_t k = 0; k < end_x_.size(); ++k) {
    total += sample(pose.x + c * end_x_[k] - s * end_y_[k], pose.y + s * end_x_[k] + c * end_y_[k],
                    gx, gy);
  }
  return total / static_cast<double>(end_x_.size());
}

RefinementResult ScanRefiner::refine(const Pose2D& start, const LaserScan& scan,
                                     std::size_t max_beams, int iterations, double gate_xy,
                                     double gate_theta) {
  selectBeams(scan, max_beams, beams_);
  endpoints_.compute(scan, beams_, end_x_, end_y_);
  RefinementResult result;
  result.pose = start;
  result.start_score = score(start);
  result.final_score = result.start_score;
  if (beams_.size() < 3) return result;

  Pose2D pose = start;
  Pose2D best = start;
  double best_score = result.start_score;
  for (int it = 0; it < iterations; ++it) {
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < end_x_.size(); ++k) {
      const double ex = end_x_[k];
      const double ey = end_y_[k];
      double fx = 0.0;
      double fy = 0.0;
      const double f = sample(pose.x + c * ex - s * ey, pose.y + s * ex + c * ey, fx, fy);
      // Residual 1 - F; its Jacobian is -dF/dpose.
      const Eigen::Vector3d j(-fx, -fy, -(fx * (-s * ex - c * ey) + fy * (c * ex - s * ey)));
      h += j * j.transpose();
      g += j * (1.0 - f);
    }
    // A little Levenberg damping keeps a flat direction (a corridor) from blowing up.
    h.diagonal() += 1e-6 * (h.diagonal().array() + 1e-9).matrix();
    const Eigen::Vector3d delta = -h.ldlt().solve(g);
    if (!delta.allFinite()) break;
    pose = {pose.x + delta.x(), pose.y + delta.y(), normalizeAngle(pose.theta + delta.z())};
    ++result.iterations;
    const double sc = score(pose);
    if (sc > best_score) {
      best_score = sc;
      best = pose;
    }
    if (delta.head<2>().norm() < 1e-5 && std::abs(delta.z()) < 1e-5) break;
  }
  const bool within = std::hypot(best.x - start.x, best.y - start.y) <= gate_xy &&
                      std::abs(normalizeAngle(best.theta - start.theta)) <= gate_theta;
  result.accepted = within && best_score > result.start_score;
  if (result.accepted) {
    result.pose = best;
    result.final_score = best_score;
  }
  return result;
}

}  // namespace bioloc::posecell
