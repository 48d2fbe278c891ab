#include "bioloc/core/posecell/scan_refiner.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "bioloc/core/field_interpolation.hpp"
#include "bioloc/core/posecell/observation_model.hpp"

namespace bioloc::posecell {

namespace {

// Mean F over the endpoints at `pose` (the score), summed in endpoint order.
double meanField(const LikelihoodGrid& field, FieldSampler& sampler,
                 const std::vector<double>& end_x, const std::vector<double>& end_y,
                 const Pose2D& pose) {
  sampler.sample(field, pose, end_x, end_y);
  double total = 0.0;
  for (std::size_t k = 0; k < end_x.size(); ++k) total += sampler.value(k);
  return total / static_cast<double>(end_x.size());
}

// The Gauss-Newton system of sum_b (1 - F)^2 at `pose` into h and g, and the mean F over
// the endpoints: the same reads and sums as meanField(), so the same bits. One pass gives
// both the step from a pose and that pose's score.
double linearize(const LikelihoodGrid& field, FieldSampler& sampler,
                 const std::vector<double>& end_x, const std::vector<double>& end_y,
                 const Pose2D& pose, Eigen::Matrix3d& h, Eigen::Vector3d& g) {
  sampler.sample(field, pose, end_x, end_y);
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  h.setZero();
  g.setZero();
  double total = 0.0;
  for (std::size_t k = 0; k < end_x.size(); ++k) {
    const double ex = end_x[k];
    const double ey = end_y[k];
    const double f = sampler.value(k);
    const double fx = sampler.gradX(k);
    const double fy = sampler.gradY(k);
    total += f;
    // Residual 1 - F; its Jacobian is -dF/dpose.
    const Eigen::Vector3d j = -poseGradient(fx, fy, ex, ey, c, s);
    h += j * j.transpose();
    g += j * (1.0 - f);
  }
  return total / static_cast<double>(end_x.size());
}

}  // namespace

double ScanRefiner::sample(double x, double y, double& gx, double& gy) const {
  return interpolateField(*field_, x, y, gx, gy);
}

double ScanRefiner::score(const Pose2D& pose) const {
  if (end_x_.empty()) return 0.0;
  return meanField(*field_, sampler_, end_x_, end_y_, pose);
}

RefinementResult ScanRefiner::refine(const Pose2D& start, const LaserScan& scan,
                                     std::size_t max_beams, int iterations, double gate_xy,
                                     double gate_theta) {
  selectBeams(scan, max_beams, beams_);
  endpoints_.compute(scan, beams_, end_x_, end_y_);
  RefinementResult result;
  result.pose = start;
  if (beams_.size() < 3 || iterations <= 0) {
    result.start_score = score(start);
    result.final_score = result.start_score;
    return result;
  }

  Eigen::Matrix3d h;
  Eigen::Vector3d g;
  result.start_score = linearize(*field_, sampler_, end_x_, end_y_, start, h, g);
  result.final_score = result.start_score;
  Pose2D pose = start;
  Pose2D best = start;
  double best_score = result.start_score;
  for (int it = 0; it < iterations; ++it) {
    // A little Levenberg damping keeps a flat direction (a corridor) from blowing up.
    h.diagonal() += 1e-6 * (h.diagonal().array() + 1e-9).matrix();
    const Eigen::Vector3d delta = -h.ldlt().solve(g);
    if (!delta.allFinite()) break;
    pose = {pose.x + delta.x(), pose.y + delta.y(), normalizeAngle(pose.theta + delta.z())};
    ++result.iterations;
    const bool converged = delta.head<2>().norm() < 1e-5 && std::abs(delta.z()) < 1e-5;
    // The score of the new pose comes with its linearization, unless no step follows.
    const bool last = converged || it + 1 == iterations;
    const double sc = last ? score(pose) : linearize(*field_, sampler_, end_x_, end_y_, pose, h, g);
    if (sc > best_score) {
      best_score = sc;
      best = pose;
    }
    if (converged) break;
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
