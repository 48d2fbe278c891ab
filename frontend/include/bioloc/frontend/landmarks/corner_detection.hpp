#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "bioloc/core/viewcells/view_cell_params.hpp"

namespace bioloc {

/// @brief Where a scan breaks into separate surfaces, whether corners are refined between
/// samples, and whether occluding edges count. The CLI takes them from ViewCellParams
/// (cornerOptionsFrom); tests set them directly.
struct CornerExtractorOptions {
  /// @brief Two points consecutive along the scan lie on different surfaces when they are
  /// farther apart than break_distance + break_range_fraction * (the nearer one's range),
  /// metres. Range-relative, because the spacing of beams grows with range.
  double break_distance = 0.3;
  /// @brief See break_distance (dimensionless).
  double break_range_fraction = 0.05;
  /// @brief Move each corner to the intersection of the lines fitted to its two arms (the
  /// neighbours before and after it), which takes it off the voxel and beam lattice and so
  /// makes it repeatable between poses.
  bool refine_at_arm_intersection = true;
  /// @brief ... but only when both arms are straight: the RMS distance of each arm's samples
  /// from its fitted line is at most this, metres. A cluttered arm's line points anywhere.
  double refine_max_arm_residual = 0.02;
  /// @brief Also keep occluding edges: the nearer end point at a range jump, whose surface
  /// runs straight for at least k samples behind it. In a building of thin walls most
  /// corners seen from a corridor are wall ends, which show as such jumps; the nearer side is
  /// the wall's end, fixed in the world (the farther side is a shadow and moves).
  bool occluding_edges = true;
};

/// @brief The extraction options held by a ViewCellParams (its YAML fields of the same names).
[[nodiscard]] CornerExtractorOptions cornerOptionsFrom(const ViewCellParams& params);

/// @brief One detected corner.
struct Corner {
  Eigen::Vector2f position;  ///< metres, in the frame of the input points
  float curvature = 0.0f;    ///< surface variation of its neighbourhood, 0..0.5
  std::size_t index = 0;     ///< its vertex sample, in the input order
};

/// @brief Throws ConfigError naming the first extraction parameter outside its range
/// (voxel_size, curvature_neighbours, corner_curvature_min, corner_suppression_radius,
/// max_corners and every option).
void validateCornerExtraction(const ViewCellParams& params, const CornerExtractorOptions& options);

/// @brief Corners of points that are already ordered along the scan (by bearing around the
/// sensor), the PCL-free heart of CornerExtractor.
///
/// 1. Breaks: the link from point i to point i+1 is cut where the two are farther apart than
///    options.break_distance + options.break_range_fraction * min(range_i, range_i+1), range
///    measured from sensor_origin (an occlusion edge or a gap). When `closed` (a full-circle
///    scan) the last point links to the first, else that link is cut.
/// 2. Curvature: a point whose k = params.curvature_neighbours neighbours on both sides are
///    reachable without crossing a cut gets the surface variation λ_min / (λ_min + λ_max)
///    of the 2×2 covariance of those 2k + 1 points: 0 on a straight wall, 0.2 at a
///    right-angle corner with equal arms, 0.5 at most. Points nearer than k to a cut or to
///    the end of the scan get none: a surface's end is an occlusion edge, which moves with
///    the viewpoint, not a corner.
/// 3. Candidates: curvature >= params.corner_curvature_min and at least that of both adjacent
///    points, which must have a curvature too (a peak cut off by a surface's end is not seen).
/// 4. Vertex: each candidate points at the sample of its window farthest from the chord
///    between the window's ends, the vertex of the two arms even when one arm is sampled
///    much more sparsely (a wall at a grazing angle), which shifts the curvature peak.
/// 5. Non-maximum suppression: a candidate survives only if no stronger candidate's vertex
///    lies within params.corner_suppression_radius of its own (ties: the earlier peak).
///    Occluding edges (options.occluding_edges) join the candidates with the weakest
///    strength, corner_curvature_min, so a true corner nearby wins.
/// 6. The params.max_corners strongest survivors are kept.
/// 7. Refinement (options.refine_at_arm_intersection): each corner moves from its vertex
///    sample to the intersection of the principal lines of up to k samples on either side
///    (not across a cut, at least 2 per side), if both arms are straight (RMS residual at
///    most options.refine_max_arm_residual), not near-parallel, and the
///    intersection lies within the distance to the farther adjacent sample; otherwise it
///    stays at the vertex sample.
///
/// @return the corners in input (scan) order; empty when fewer than 2k + 1 points.
/// Deterministic: the same input gives the same bits. Allocation per call, none per point.
std::vector<Corner> detectCornersAlongScan(const std::vector<Eigen::Vector2f>& ordered_points,
                                           const Eigen::Vector2f& sensor_origin, bool closed,
                                           const ViewCellParams& params,
                                           const CornerExtractorOptions& options = {});

}  // namespace bioloc
