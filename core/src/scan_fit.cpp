#include "bioloc/core/scan_fit.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/core/posecell/observation_model.hpp"

namespace bioloc {

namespace {

// Endpoints at `pose` on field cells of at least `threshold`. Cloned for AVX2 where the CPU
// has it (std::floor in one instruction); the same cells either way.
__attribute__((target_clones("avx2", "default"))) std::size_t countInliers(
    const LikelihoodGrid& field, float threshold, const Pose2D& pose,
    const std::vector<double>& end_x, const std::vector<double>& end_y) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  std::size_t inliers = 0;
  for (std::size_t k = 0; k < end_x.size(); ++k) {
    const double x = pose.x + c * end_x[k] - s * end_y[k];
    const double y = pose.y + s * end_x[k] + c * end_y[k];
    // An absurd range lands far off any map (and would overflow the cell index).
    const bool near_map = std::abs(x) < 1e9 && std::abs(y) < 1e9;
    inliers += near_map && field.atWorld(x, y) >= threshold ? 1 : 0;
  }
  return inliers;
}

}  // namespace

ScanFit::ScanFit(SharedLikelihoodGrid field, double field_sigma, double field_max_distance,
                 double inlier_distance, std::size_t beams)
    : field_(std::move(field)), beams_(beams) {
  if (!(field_sigma > 0.0) || !(inlier_distance > 0.0) || !(inlier_distance < field_max_distance)) {
    throw ConfigError("status.inlier_distance = " + std::to_string(inlier_distance) +
                      " must lie in (0, " + std::to_string(field_max_distance) +
                      "), the likelihood field's max distance");
  }
  // The float value of a cell exactly inlier_distance away, less a rounding step, so that
  // cells at the boundary count.
  const double at_boundary =
      std::exp(-inlier_distance * inlier_distance / (2.0 * field_sigma * field_sigma));
  threshold_ = std::nextafter(static_cast<float>(at_boundary), 0.0f);
}

double ScanFit::operator()(const Pose2D& pose, const LaserScan& scan) {
  posecell::selectBeams(scan, beams_, selected_);
  if (selected_.empty()) {
    end_x_.clear();  // no endpoints of this scan, none of the last
    end_y_.clear();
    return 0.0;
  }
  endpoints_.compute(scan, selected_, end_x_, end_y_);
  const std::size_t inliers = countInliers(*field_, threshold_, pose, end_x_, end_y_);
  return static_cast<double>(inliers) / static_cast<double>(end_x_.size());
}

}  // namespace bioloc
