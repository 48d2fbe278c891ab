#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/viewcells/landmark.hpp"
#include "bioloc/core/viewcells/landmark_matcher.hpp"
#include "bioloc/core/viewcells/landmark_signature.hpp"
#include "bioloc/core/viewcells/view_cell_params.hpp"

namespace bioloc {

/// @brief One local view cell: a landmark and the world pose of the robot that saw it.
///
/// The paper's adjacency matrix A, which links a view cell to pose cells, is this pose: a
/// match injects energy at the pose cells around compose(pose, relative).
struct ViewCell {
  /// @brief Index in the store, 0, 1, 2, ... in order of registration.
  std::size_t id = 0;
  /// @brief World pose of the robot when the landmark was recorded.
  Pose2D pose;
  /// @brief The corners, in that robot's frame (non-finite corners removed).
  Landmark landmark;
  /// @brief The landmark's signature (for ranking candidates).
  LandmarkSignature signature;
};

/// @brief A stored view cell that a landmark matched.
struct ViewCellMatch {
  /// @brief The matched view cell's id.
  std::size_t id = 0;
  /// @brief The current robot pose in the frame of the cell's recorded pose.
  Pose2D relative;
  /// @brief Where the match puts the robot in the world: compose(cell.pose, relative).
  Pose2D hypothesis;
  /// @brief Match quality in [0, 1] (see LandmarkMatch::score).
  double score = 0.0;
  /// @brief Matched corners.
  std::size_t inliers = 0;
};

/// @brief The store of local view cells: registration (with novelty detection for the
/// mapping pass) and matching of a landmark against every stored cell.
///
/// match() ranks all cells by signature distance, verifies the `candidates` closest by
/// RANSAC (LandmarkMatcher, with the cell's id as the random stream) and returns the
/// verified matches. It reuses internal buffers, so one ViewCells must not be matched from
/// two threads at once; results depend only on the stored cells, the landmark and the
/// parameters.
class ViewCells {
 public:
  /// @brief An empty store (the parameters are validated; throws ConfigError).
  explicit ViewCells(const ViewCellParams& params = {});

  /// @brief Stores a view cell unconditionally and returns its id. Throws
  /// std::invalid_argument for a non-finite pose or a landmark with more than max_corners
  /// finite corners. Cells with fewer than min_corners corners are stored but never match.
  std::size_t add(const Pose2D& pose, const Landmark& landmark);

  /// @brief Novelty-based registration for the mapping pass: stores the landmark (and
  /// returns its id) only if it has at least min_corners corners, the robot moved at least
  /// registration_spacing or turned at least registration_turn since the last stored cell,
  /// and no stored cell recognises it at this pose (a match whose hypothesis lies within
  /// registration_spacing and registration_turn of `pose`; matches that put the robot
  /// elsewhere are look-alike places and do not count). Otherwise returns nullopt.
  std::optional<std::size_t> tryRegister(const Pose2D& pose, const Landmark& landmark);

  /// @brief The stored cells that the landmark (in the current robot frame) matches,
  /// by score descending, ties by id. At most `candidates` entries.
  [[nodiscard]] std::vector<ViewCellMatch> match(const Landmark& landmark) const;

  /// @brief As match(landmark), into `matches` (cleared first), reusing its capacity.
  void match(const Landmark& landmark, std::vector<ViewCellMatch>& matches) const;

  /// @brief Number of stored cells.
  [[nodiscard]] std::size_t size() const { return cells_.size(); }
  /// @brief The stored cells; cells()[id].id == id.
  [[nodiscard]] const std::vector<ViewCell>& cells() const { return cells_; }
  /// @brief The parameters in use.
  [[nodiscard]] const ViewCellParams& params() const { return matcher_.params(); }

 private:
  struct Scratch {
    PreparedLandmark query;
    MatcherWorkspace workspace;
    std::vector<std::pair<double, std::size_t>> ranking;  // (signature distance, id)
  };

  LandmarkMatcher matcher_;
  std::vector<ViewCell> cells_;
  std::vector<PreparedLandmark> prepared_;
  mutable Scratch scratch_;
};

}  // namespace bioloc
