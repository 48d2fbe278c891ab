#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/viewcells/landmark.hpp"
#include "bioloc/core/viewcells/view_cell_params.hpp"
#include "bioloc/core/viewcells/view_cells.hpp"

namespace bioloc {

/// @brief One activity injection from a recognised view cell (eq. 8).
struct ViewCellInjection {
  std::size_t update = 0;  ///< 1-based localizer update it followed
  double stamp = 0.0;      ///< the scan's stamp, s
  std::size_t cell_id = 0;
  Pose2D pose;          ///< where the activity went: stored pose ∘ relative transform
  double energy = 0.0;  ///< injected activity (the network's total is 1)
  double score = 0.0;   ///< the match's score, 0..1
};

/// @brief Counters of the view-cell module over a run.
struct ViewCellStats {
  std::size_t extractions = 0;    ///< scans turned into landmarks
  std::size_t recognitions = 0;   ///< scans with at least one verified match
  std::size_t injections = 0;     ///< hypotheses injected
  std::size_t registrations = 0;  ///< view cells added during localization
};

/// @brief Decides per scan whether the local view cells speak, and what they inject.
///
/// The pose-cell localizer calls observe() after each update with its current estimate and
/// the scan's fit at that estimate. While localization is uncertain (low packet share or
/// poor fit) the scan is turned into a landmark and matched against the stored view cells;
/// each verified match is a competing hypothesis at stored pose ∘ relative transform, with
/// energy s_v · score. A match at a place the estimate already lists among its hypotheses
/// (known_hypothesis_distance/angle) injects nothing: injections add hypotheses and leave
/// the weighing of existing ones to the scans. When confident (and enabled) novel view cells are
/// registered at the estimate, as the paper does during localization.
class ViewCellRelocalizer {
 public:
  /// @brief Throws ConfigError for invalid params or a null store/extractor.
  ViewCellRelocalizer(std::shared_ptr<ViewCells> cells,
                      std::shared_ptr<const LandmarkExtractor> extractor,
                      const ViewCellParams& params);

  /// @brief The injections this scan calls for (empty when confident or unrecognised).
  /// `fit` is the mean field value of the scan's endpoints at the estimate, 0..1.
  const std::vector<ViewCellInjection>& observe(const LaserScan& scan, const PoseEstimate& estimate,
                                                double fit, std::size_t update);

  /// @brief What the last observe() returned.
  [[nodiscard]] const std::vector<ViewCellInjection>& lastInjections() const { return injections_; }
  /// @brief Counters so far.
  [[nodiscard]] const ViewCellStats& stats() const { return stats_; }
  /// @brief The store (grows when registering during localization).
  [[nodiscard]] const ViewCells& cells() const { return *cells_; }
  /// @brief The parameters in use.
  [[nodiscard]] const ViewCellParams& params() const { return params_; }

 private:
  // Whether `pose` is within known_hypothesis_distance/angle of one of the estimate's
  // hypotheses or of an injection already chosen for this scan.
  [[nodiscard]] bool isKnownHypothesis(const Pose2D& pose, const PoseEstimate& estimate) const;

  std::shared_ptr<ViewCells> cells_;
  std::shared_ptr<const LandmarkExtractor> extractor_;
  ViewCellParams params_;
  ViewCellStats stats_;
  std::vector<ViewCellInjection> injections_;
};

}  // namespace bioloc
