#include "bioloc/core/posecell/scan_refiner.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "bioloc/core/posecell/observation_model.hpp"

namespace bioloc::posecell {

float ScanRefiner::cellValue(int ix, int iy) const {
  const GridGeometry& g = field_->geometry();
  const CellIndex c{ix, iy};
  return g.contains(c) ? field_->values.cells[g.offset(c)] : field_->outside_value;
}

double ScanRefiner::sample(double x, double y, double& gx, double& gy) const {
  const GridGeometry& g = field_->geometry();
  // Values sit at cell centres: continuous index u has centres at integers.
  const double u = (x - g.origin_x) / g.resolution - 0.5;
  const double v = (y - g.origin_y) / g.resolution - 0.5;
  if (!(std::abs(u) < 1e9 && std::abs(v) < 1e9)) {
    // Far off the map (an absurd range): outside, flat; also keeps the int casts defined.
    gx = 0.0;
    gy = 0.0;
    return field_->outside_value;
  }
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int i = static_cast<int>(fu);
  const int j = static_cast<int>(fv);
  const double a = u - fu;
  const double b = v - fv;
  double v00, v10, v01, v11;
  if (i >= 0 && j >= 0 && i + 1 < g.width && j + 1 < g.height) {
    // All four inside (nearly every endpoint): two rows, no per-read bounds checks.
    const float* row = field_->values.cells.data() + static_cast<std::ptrdiff_t>(j) * g.width + i;
    v00 = row[0];
    v10 = row[1];
    v01 = row[g.width];
    v11 = row[g.width + 1];
  } else {
    v00 = cellValue(i, j);
    v10 = cellValue(i + 1, j);
    v01 = cellValue(i, j + 1);
    v11 = cellValue(i + 1, j + 1);
  }
  gx = ((1.0 - b) * (v10 - v00) + b * (v11 - v01)) / g.resolution;
  gy = ((1.0 - a) * (v01 - v00) + a * (v11 - v10)) / g.resolution;
  return (1.0 - b) * ((1.0 - a) * v00 + a * v10) + b * ((1.0 - a) * v01 + a * v11);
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
