#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/beam_endpoints.hpp"

namespace bioloc {

/// @brief How well a scan fits the map at a pose: the share of its endpoints that lie within
/// inlier_distance of an occupied cell. The same measure for both methods (StatusMonitor).
///
/// Read off a Gaussian likelihood field exp(-d²/2σ²) the method already holds: a cell's
/// value is at least exp(-r²/2σ²) exactly when its distance d is at most r, so no distance
/// grid is built twice. A share, unlike the field's mean value, does not saturate where
/// walls are dense: a wrong pose in a maze still misses most walls by more than r.
class ScanFit {
 public:
  /// @brief A fit on `field` (exp(-d²/2σ²) with σ = field_sigma, clamped at its
  /// max_distance), counting endpoints within `inlier_distance` (m), using up to `beams`
  /// evenly spread valid beams.
  /// @throws ConfigError unless 0 < inlier_distance < max_distance and field_sigma > 0.
  ScanFit(SharedLikelihoodGrid field, double field_sigma, double field_max_distance,
          double inlier_distance, std::size_t beams);

  /// @brief The share, in [0, 1], of the scan's selected endpoints near the map at `pose`;
  /// 0 for a scan without valid beams.
  [[nodiscard]] double operator()(const Pose2D& pose, const LaserScan& scan);

  /// @brief The selected endpoints of the last call's scan, robot frame (m): the same
  /// ones then measure the fit's curvature (fitCurvature).
  [[nodiscard]] std::span<const double> endpointsX() const { return end_x_; }
  /// @brief See endpointsX().
  [[nodiscard]] std::span<const double> endpointsY() const { return end_y_; }

 private:
  SharedLikelihoodGrid field_;
  float threshold_ = 1.0f;
  std::size_t beams_ = 0;
  std::vector<std::size_t> selected_;
  posecell::BeamEndpoints endpoints_;
  std::vector<double> end_x_;  // robot frame, metres
  std::vector<double> end_y_;
};

}  // namespace bioloc
