#include "bioloc/core/viewcells/view_cell_params.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/parameter_range.hpp"

namespace bioloc {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The documented ranges (docs/PARAMETERS.md, "Valid ranges"; a test compares the two).
// The pair table indexes corners with 16 bits and grows with the square of the corner
// count; a thousand corners is far beyond any LiDAR landmark. Two corners fit any rigid
// transform exactly, so a third is the first real evidence.
constexpr ParameterRange kCorners{3.0, 1000.0};
constexpr ParameterRange kVoxelSize{0.0, 1.0, true};
constexpr ParameterRange kCurvatureNeighbours{1.0, 100.0};
constexpr ParameterRange kCurvature{0.0, 0.5};  // surface variation of 2D points
constexpr ParameterRange kDistanceUpTo10{0.0, 10.0};
constexpr ParameterRange kArmResidual{0.0, 1.0};
constexpr ParameterRange kCandidates{1.0, 1000.0};
constexpr ParameterRange kPositiveUpTo2{0.0, 2.0, true};
constexpr ParameterRange kRatio{0.0, 1.0, true};
constexpr ParameterRange kRansacIterations{1.0, 1e6};
constexpr ParameterRange kConfidence{0.0, 1.0, true, true};
constexpr ParameterRange kMinPairDistance{0.0, 100.0};
constexpr ParameterRange kSignatureMaxDistance{0.0, 1000.0, true};
constexpr ParameterRange kSignatureCountWeight{0.0, 100.0};
constexpr ParameterRange kRegistrationSpacing{0.0, 1000.0};
constexpr ParameterRange kTurn{0.0, kTwoPi};
constexpr ParameterRange kUnitInterval{0.0, 1.0};
constexpr ParameterRange kMaxInjections{1.0, 100.0};

constexpr ParameterSection check{"viewcells"};

double count(std::size_t n) { return static_cast<double>(n); }

}  // namespace

void validate(const ViewCellParams& p) {
  check("voxel_size", p.voxel_size, kVoxelSize, "m");
  check("curvature_neighbours", count(p.curvature_neighbours), kCurvatureNeighbours);
  check("corner_curvature_min", p.corner_curvature_min, kCurvature);
  check("corner_suppression_radius", p.corner_suppression_radius, kDistanceUpTo10, "m");
  check("break_distance", p.break_distance, kDistanceUpTo10, "m");
  check("break_range_fraction", p.break_range_fraction, kUnitInterval);
  check("refine_max_arm_residual", p.refine_max_arm_residual, kArmResidual, "m");
  check("min_corners", count(p.min_corners), kCorners);
  check("max_corners", count(p.max_corners), kCorners);
  if (p.max_corners < p.min_corners) {
    throw ConfigError("viewcells.max_corners = " + std::to_string(p.max_corners) +
                      " must be >= viewcells.min_corners = " + std::to_string(p.min_corners));
  }
  check("candidates", count(p.candidates), kCandidates);
  check("inlier_distance", p.inlier_distance, kPositiveUpTo2, "m");
  check("min_inliers", count(p.min_inliers), kCorners);
  check("min_inlier_ratio", p.min_inlier_ratio, kRatio);
  check("ransac_iterations", count(p.ransac_iterations), kRansacIterations);
  check("ransac_confidence", p.ransac_confidence, kConfidence);
  check("pair_distance_tolerance", p.pair_distance_tolerance, kPositiveUpTo2, "m");
  check("min_pair_distance", p.min_pair_distance, kMinPairDistance, "m");
  check("signature_max_distance", p.signature_max_distance, kSignatureMaxDistance, "m");
  check("signature_count_weight", p.signature_count_weight, kSignatureCountWeight);
  check("registration_spacing", p.registration_spacing, kRegistrationSpacing, "m");
  check("registration_turn", p.registration_turn, kTurn, "rad");
  check("register_min_confidence", p.register_min_confidence, kUnitInterval);
  check("injection_energy", p.injection_energy, kUnitInterval);
  check("inject_below_confidence", p.inject_below_confidence, kUnitInterval);
  check("inject_below_fit", p.inject_below_fit, kUnitInterval);
  check("max_injections", count(p.max_injections), kMaxInjections);
  check("known_hypothesis_distance", p.known_hypothesis_distance, kDistanceUpTo10, "m");
  check("known_hypothesis_angle", p.known_hypothesis_angle, kTurn, "rad");
}

}  // namespace bioloc
