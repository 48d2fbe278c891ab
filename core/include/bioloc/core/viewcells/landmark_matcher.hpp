#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/viewcells/landmark.hpp"
#include "bioloc/core/viewcells/view_cell_params.hpp"

namespace bioloc {

/// @brief Two corners of a landmark and their distance, metres.
struct CornerPair {
  float distance = 0.0F;
  std::uint16_t first = 0;
  std::uint16_t second = 0;
};

/// @brief A landmark laid out for matching: finite corners as contiguous x and y arrays and
/// every corner pair at least min_pair_distance long, sorted by length (then by corners).
///
/// Built once per stored view cell and once per query, so RANSAC finds the stored pairs of a
/// given length by binary search instead of recomputing distances per hypothesis.
class PreparedLandmark {
 public:
  PreparedLandmark() = default;
  /// @brief See assign().
  PreparedLandmark(const Landmark& landmark, const ViewCellParams& params);

  /// @brief Lays out a landmark, reusing this object's buffers. Non-finite corners are
  /// dropped. Throws std::invalid_argument when more than params.max_corners remain (the
  /// pair table grows with the square of the corner count).
  void assign(const Landmark& landmark, const ViewCellParams& params);

  /// @brief Number of (finite) corners.
  [[nodiscard]] std::size_t size() const { return x_.size(); }
  /// @brief Corner x coordinates, metres.
  [[nodiscard]] const std::vector<float>& x() const { return x_; }
  /// @brief Corner y coordinates, metres.
  [[nodiscard]] const std::vector<float>& y() const { return y_; }
  /// @brief Corner pairs no shorter than min_pair_distance, sorted by distance.
  [[nodiscard]] const std::vector<CornerPair>& pairs() const { return pairs_; }

 private:
  std::vector<float> x_;
  std::vector<float> y_;
  std::vector<CornerPair> pairs_;
};

/// @brief A verified match between a query landmark and a stored one.
struct LandmarkMatch {
  /// @brief T with T ⊕ q ≈ s for the matched query corners q and stored corners s: the
  /// current robot pose in the frame of the robot pose at which the stored landmark was
  /// recorded. If that view cell was recorded at world pose P, the robot is now at
  /// compose(P, relative).
  Pose2D relative;
  /// @brief In [0, 1]: the inlier share of the smaller landmark times the fit quality
  /// 1 − (rms / inlier_distance)².
  double score = 0.0;
  /// @brief Query corners within inlier_distance of a distinct stored corner under relative.
  std::size_t inliers = 0;
  /// @brief Root mean square inlier residual, metres.
  double rms = 0.0;
};

/// @brief Reusable buffers of LandmarkMatcher, so repeated matching does not allocate.
/// One per thread.
struct MatcherWorkspace {
  /// @brief Per stored corner: the query corner matched to it, or -1.
  std::vector<std::int32_t> stored_owner;
  /// @brief Per stored corner: the squared residual of that correspondence, m².
  std::vector<double> stored_residual;
};

/// @brief Geometric verification of a landmark against a stored one by RANSAC on corner
/// pairs, then least squares on the inliers.
///
/// Each RANSAC draw takes a query corner pair and, for every stored pair of the same length
/// (within pair_distance_tolerance) in both orientations, the rigid transform that maps one
/// onto the other. A third, randomly drawn query corner must land within inlier_distance of
/// a stored corner before the hypothesis is scored by its inlier count (nearest stored
/// corner by brute force: landmarks hold at most max_corners corners). The number of draws
/// adapts to the best inlier share found (ransac_confidence), capped by ransac_iterations.
/// The best hypothesis is refined by closed-form 2D Procrustes on one-to-one
/// correspondences. Matches with fewer than min_inliers inliers, or less than
/// min_inlier_ratio of the smaller landmark, are rejected.
///
/// Deterministic: the draws are a counter-based hash of (seed, stream, draw).
class LandmarkMatcher {
 public:
  /// @brief A matcher with the given parameters (validated; throws ConfigError).
  explicit LandmarkMatcher(const ViewCellParams& params);

  /// @brief Matches two landmarks (convenience: prepares both and allocates).
  [[nodiscard]] std::optional<LandmarkMatch> match(const Landmark& query,
                                                   const Landmark& stored) const;

  /// @brief Matches two prepared landmarks.
  /// @param stream selects an independent sequence of random draws (e.g. the stored view
  /// cell's id), so a stored landmark is verified the same way whatever else is verified.
  /// @param workspace buffers reused between calls; not shared between threads.
  [[nodiscard]] std::optional<LandmarkMatch> match(const PreparedLandmark& query,
                                                   const PreparedLandmark& stored,
                                                   std::uint64_t stream,
                                                   MatcherWorkspace& workspace) const;

  /// @brief The parameters in use.
  [[nodiscard]] const ViewCellParams& params() const { return params_; }

 private:
  ViewCellParams params_;
};

}  // namespace bioloc
