#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "bioloc/core/viewcells/view_cell_params.hpp"

namespace bioloc {

/// @brief One detected corner.
struct Corner {
  Eigen::Vector2f position;  ///< metres, in the frame of the input points
  float curvature = 0.0f;    ///< surface variation of its neighbourhood, 0..0.5
  std::size_t index = 0;     ///< its vertex sample, in the input order
};

/// @brief Throws ConfigError naming the first extraction parameter outside its range
/// (voxel_size, curvature_neighbours, corner_curvature_min, corner_suppression_radius,
/// max_corners, break_distance, break_range_fraction, refine_max_arm_residual).
void validateCornerExtraction(const ViewCellParams& params);

/// @brief Corners of points that are already ordered along the scan (by bearing around the
/// sensor), the PCL-free heart of CornerExtractor.
///
/// 1. Breaks: the link from point i to point i+1 is cut where the two are farther apart than
///    params.break_distance + params.break_range_fraction * min(range_i, range_i+1), range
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
///    Occluding edges (params.occluding_edges) join the candidates with the weakest
///    strength, corner_curvature_min, so a true corner nearby wins.
/// 6. The params.max_corners strongest survivors are kept.
/// 7. Refinement (params.refine_at_arm_intersection): each corner moves from its vertex
///    sample to the intersection of the principal lines of up to k samples on either side
///    (not across a cut, at least 2 per side), if both arms are straight (RMS residual at
///    most params.refine_max_arm_residual), not near-parallel, and the
///    intersection lies within the distance to the farther adjacent sample; otherwise it
///    stays at the vertex sample.
///
/// @return the corners in input (scan) order; empty when fewer than 2k + 1 points.
/// Deterministic: the same input gives the same bits. Allocation per call, none per point.
std::vector<Corner> detectCornersAlongScan(const std::vector<Eigen::Vector2f>& ordered_points,
                                           const Eigen::Vector2f& sensor_origin, bool closed,
                                           const ViewCellParams& params);

}  // namespace bioloc
