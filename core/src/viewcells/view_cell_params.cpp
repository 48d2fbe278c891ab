#include "bioloc/core/viewcells/view_cell_params.hpp"

#include <cmath>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc {

namespace {

// The pair table indexes corners with 16 bits and grows with the square of the corner
// count; a thousand corners is far beyond any LiDAR landmark.
constexpr std::size_t kMaxCornersLimit = 1000;

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw ConfigError("view cell parameter " + what);
  }
}

bool finite(double v) { return std::isfinite(v); }

bool unitInterval(double v) { return finite(v) && v >= 0.0 && v <= 1.0; }

}  // namespace

void validate(const ViewCellParams& p) {
  require(finite(p.voxel_size) && p.voxel_size > 0.0, "voxel_size must be finite and > 0");
  require(p.curvature_neighbours >= 1, "curvature_neighbours must be >= 1");
  require(finite(p.corner_curvature_min) && p.corner_curvature_min >= 0.0 &&
              p.corner_curvature_min <= 0.5,
          "corner_curvature_min must lie in [0, 0.5]");
  require(finite(p.corner_suppression_radius) && p.corner_suppression_radius >= 0.0,
          "corner_suppression_radius must be finite and >= 0");
  require(finite(p.break_distance) && p.break_distance >= 0.0,
          "break_distance must be finite and >= 0");
  require(finite(p.break_range_fraction) && p.break_range_fraction >= 0.0,
          "break_range_fraction must be finite and >= 0");
  require(finite(p.refine_max_arm_residual) && p.refine_max_arm_residual >= 0.0,
          "refine_max_arm_residual must be finite and >= 0");
  // Two corners fit any rigid transform exactly; a third is the first real evidence.
  require(p.min_corners >= 3, "min_corners must be >= 3");
  require(p.max_corners >= p.min_corners, "max_corners must be >= min_corners");
  require(p.max_corners <= kMaxCornersLimit,
          "max_corners must be <= " + std::to_string(kMaxCornersLimit));
  require(p.candidates >= 1, "candidates must be >= 1");
  require(finite(p.inlier_distance) && p.inlier_distance > 0.0,
          "inlier_distance must be finite and > 0");
  require(p.min_inliers >= 3, "min_inliers must be >= 3");
  require(finite(p.min_inlier_ratio) && p.min_inlier_ratio > 0.0 && p.min_inlier_ratio <= 1.0,
          "min_inlier_ratio must lie in (0, 1]");
  require(p.ransac_iterations >= 1, "ransac_iterations must be >= 1");
  require(finite(p.ransac_confidence) && p.ransac_confidence > 0.0 && p.ransac_confidence < 1.0,
          "ransac_confidence must lie in (0, 1)");
  require(finite(p.pair_distance_tolerance) && p.pair_distance_tolerance > 0.0,
          "pair_distance_tolerance must be finite and > 0");
  require(finite(p.min_pair_distance) && p.min_pair_distance >= 0.0,
          "min_pair_distance must be finite and >= 0");
  require(finite(p.signature_max_distance) && p.signature_max_distance > 0.0,
          "signature_max_distance must be finite and > 0");
  require(finite(p.signature_count_weight) && p.signature_count_weight >= 0.0,
          "signature_count_weight must be finite and >= 0");
  require(finite(p.registration_spacing) && p.registration_spacing >= 0.0,
          "registration_spacing must be finite and >= 0");
  require(finite(p.registration_turn) && p.registration_turn >= 0.0,
          "registration_turn must be finite and >= 0");
  require(unitInterval(p.register_min_confidence), "register_min_confidence must lie in [0, 1]");
  require(unitInterval(p.injection_energy), "injection_energy must lie in [0, 1]");
  require(unitInterval(p.inject_below_confidence), "inject_below_confidence must lie in [0, 1]");
  require(unitInterval(p.inject_below_fit), "inject_below_fit must lie in [0, 1]");
  require(p.max_injections >= 1, "max_injections must be >= 1");
}

}  // namespace bioloc
