#pragma once

#include <cstddef>
#include <cstdint>

namespace bioloc {

/// @brief Every constant of the local view cells (extraction, matching, registration,
/// injection), with units.
struct ViewCellParams {
  // --- Extraction (frontend: PCL VoxelGrid + curvature corners) ---
  /// @brief VoxelGrid leaf size applied to the scan's points, metres.
  double voxel_size = 0.05;
  /// @brief Neighbours on each side of a point used for its curvature.
  std::size_t curvature_neighbours = 5;
  /// @brief A point is a corner when its curvature (surface variation, 0..0.5) is at least
  /// this.
  double corner_curvature_min = 0.08;
  /// @brief Non-maximum suppression radius between corners, metres.
  double corner_suppression_radius = 0.3;
  /// @brief At most this many corners per landmark (the strongest are kept).
  std::size_t max_corners = 40;
  /// @brief Consecutive scan points farther apart than break_distance +
  /// break_range_fraction * (the nearer one's range) lie on different surfaces, metres.
  /// Range-relative, because the spacing of beams grows with range.
  double break_distance = 0.3;
  /// @brief See break_distance (dimensionless).
  double break_range_fraction = 0.05;
  /// @brief Move each corner to the intersection of the lines fitted to its two arms (the
  /// neighbours before and after it), which takes it off the voxel and beam lattice and so
  /// makes it repeatable between poses.
  bool refine_at_arm_intersection = true;
  /// @brief ... but only when both arms are this straight (RMS distance of each arm's
  /// samples from its fitted line), metres: a cluttered arm's line points anywhere. Also how
  /// straight the surface behind an occluding edge must be.
  double refine_max_arm_residual = 0.02;
  /// @brief Keep occluding edges (the nearer end point at a range jump, whose surface runs
  /// straight for curvature_neighbours samples behind it) as landmark points too. In a
  /// building of thin walls most corners seen from a corridor are wall ends, which show as
  /// such jumps; the nearer side is the wall's end, fixed in the world (the farther side is a
  /// shadow and moves).
  bool occluding_edges = true;

  // --- Matching (core: signature short list, then RANSAC on corner pairs) ---
  /// @brief Landmarks with fewer corners are neither registered nor matched.
  std::size_t min_corners = 4;
  /// @brief How many stored view cells, ranked by signature distance, get verified.
  std::size_t candidates = 16;
  /// @brief A transformed corner within this distance of a stored one is an inlier, metres.
  double inlier_distance = 0.1;
  /// @brief A match needs at least this many inlier corners.
  std::size_t min_inliers = 4;
  /// @brief ... and at least this share of the smaller landmark's corners as inliers.
  double min_inlier_ratio = 0.5;
  /// @brief RANSAC draws per candidate, at most: each draw is one query corner pair, tried
  /// against every stored pair of the same length (see pair_distance_tolerance).
  std::size_t ransac_iterations = 200;
  /// @brief RANSAC stops early once it would have found a match this probable to be there
  /// (the adaptive bound from the best inlier share so far; the weakest acceptable match
  /// bounds the draws when nothing matches).
  double ransac_confidence = 0.999;
  /// @brief A query and a stored corner pair form a hypothesis only when their lengths agree
  /// within this, metres.
  double pair_distance_tolerance = 0.1;
  /// @brief Corner pairs shorter than this form no hypothesis (their direction, and so the
  /// rotation they give, is too noisy), metres.
  double min_pair_distance = 0.3;
  /// @brief The signature histograms pair distances over [0, this); longer pairs fall into
  /// the last bin, metres.
  double signature_max_distance = 16.0;
  /// @brief Weight of the relative corner-count difference in the signature distance (the
  /// histogram part lies in [0, 1]). The count separates layouts well, but a revisit seen
  /// from elsewhere may show a different number of corners, hence a weight below 1.
  double signature_count_weight = 0.5;
  /// @brief Seed of the RANSAC sampler (deterministic runs).
  std::uint64_t seed = 1;

  // --- Registration ---
  /// @brief During the mapping pass a new view cell is registered only if no stored one
  /// matches and the robot moved at least this far from the last registered one, metres.
  double registration_spacing = 0.5;
  /// @brief ... or turned at least this much, radians.
  double registration_turn = 0.5;
  /// @brief Register novel view cells during localization too (when confident).
  bool register_during_localization = false;
  /// @brief ... only when the localizer's confidence is at least this.
  double register_min_confidence = 0.9;

  // --- Injection (eq. 8) ---
  /// @brief Master switch of the view cells in the localizer.
  bool enabled = true;
  /// @brief s_v: energy injected per match, as a share of the network's total activity
  /// (which normalization keeps at 1), scaled by the match score in [0, 1].
  double injection_energy = 0.2;
  /// @brief Inject while the packet's share of the activity is below this (1 = always)...
  double inject_below_confidence = 0.6;
  /// @brief ... or while the scan fits the map poorly at the estimate: mean likelihood-field
  /// value of the beam endpoints (0..1) below this. A kidnapped robot's packet keeps its
  /// share of the activity, but its scan stops fitting. Measured: tracking fits 0.94-0.95 on
  /// the simulated maze and at least 0.77 for 95 % of the Freiburg 079 scans; a kidnapped
  /// packet's fit is 0.2-0.7.
  double inject_below_fit = 0.75;
  /// @brief At most this many competing hypotheses injected per scan.
  std::size_t max_injections = 3;
  /// @brief A match that lies within this distance (metres) and known_hypothesis_angle of
  /// a hypothesis the localizer already holds injects nothing: an injection adds a
  /// hypothesis, it never reinforces one, so the scans alone weigh the places they all
  /// fit (a symmetric world). 0: every match injects (reinforcing what is there).
  double known_hypothesis_distance = 0.5;
  /// @brief ... and within this heading difference, radians.
  double known_hypothesis_angle = 0.5;
};

/// @brief Throws ParameterError (a ConfigError) naming the first parameter outside its
/// valid range as `viewcells.key`, with the range (docs/PARAMETERS.md, "Valid ranges");
/// ConfigError when max_corners < min_corners.
void validate(const ViewCellParams& params);

}  // namespace bioloc
