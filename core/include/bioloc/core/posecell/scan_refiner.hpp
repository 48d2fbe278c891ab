#pragma once

#include <cstddef>
#include <vector>

#include "bioloc/core/field_interpolation.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/beam_endpoints.hpp"

namespace bioloc::posecell {

/// @brief Outcome of one refinement.
struct RefinementResult {
  Pose2D pose;               ///< refined pose when accepted, else the start pose
  double start_score = 0.0;  ///< mean interpolated field value of the endpoints at the start
  double final_score = 0.0;  ///< the same at the best pose found
  int iterations = 0;        ///< Gauss-Newton steps taken
  bool accepted = false;     ///< improved the score and stayed within the gate
};

/// @brief Sub-cell refinement (beyond the paper): Gauss-Newton of the scan endpoints on a
/// smooth field F (e.g. exp(-d^2 / 2 sigma^2)), continuous pose, bilinear F with its
/// analytic gradient.
///
/// Minimizes sum_b (1 - F(T(pose) e_b))^2 over the beams (as Hector SLAM does). The best
/// pose is accepted only if it raises the mean interpolated score above the start's and
/// lies within the gate; otherwise the start pose is kept.
class ScanRefiner {
 public:
  ScanRefiner() = default;
  /// @brief A refiner on `field` (shared). F is sampled at cell centres.
  explicit ScanRefiner(SharedLikelihoodGrid field) : field_(std::move(field)) {}
  /// @brief A refiner on a copy of `field`.
  explicit ScanRefiner(const LikelihoodGrid& field) : ScanRefiner(shareGrid(field)) {}

  /// @brief Bilinear value of F at a world point; its gradient (per metre) into gx, gy
  /// (interpolateField).
  double sample(double x, double y, double& gx, double& gy) const;

  /// @brief Refines `start` against the scan's beams (the same subsampling as the
  /// observation update).
  RefinementResult refine(const Pose2D& start, const LaserScan& scan, std::size_t max_beams,
                          int iterations, double gate_xy, double gate_theta);

  /// @brief Mean bilinear F over the endpoints prepared by the last refine().
  [[nodiscard]] double score(const Pose2D& pose) const;

 private:
  SharedLikelihoodGrid field_ = shareGrid({});
  std::vector<std::size_t> beams_;
  BeamEndpoints endpoints_;
  std::vector<double> end_x_;  // robot frame, metres
  std::vector<double> end_y_;
  mutable FieldSampler sampler_;  // scratch of score() and refine()
};

}  // namespace bioloc::posecell
