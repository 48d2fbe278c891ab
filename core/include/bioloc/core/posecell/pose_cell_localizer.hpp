#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/posecell/pose_cell_network.hpp"
#include "bioloc/core/posecell/pose_cell_params.hpp"
#include "bioloc/core/posecell/scan_refiner.hpp"
#include "bioloc/core/viewcells/view_cell_relocalizer.hpp"

namespace bioloc {

/// @brief Localizer on the pose-cell network (the paper's method), with optional sub-cell
/// refinement of the output.
///
/// update() runs path integration, observation, excitation, inhibition, global
/// inhibition, normalization, pruning and the packet estimate, then (when enabled) refines
/// the packet centroid by Gauss-Newton on the refinement field. The refined pose is output
/// only; the cells never see it. If all activity dies the network re-initializes over the
/// free space and the event is counted (the CLI reports it). An update() before any
/// initialization starts globally.
class PoseCellLocalizer final : public Localizer {
 public:
  /// @brief observation_grid: what eqs. 4-5 read (the likelihood field by default, the
  /// occupancy 2x2-max grid in the paper preset); refinement_field: the smooth field the
  /// refinement reads (both shared, and may be the same grid); free_mask: nonzero = free
  /// (for global starts; copied).
  /// Throws ConfigError for bad parameters or a mask without free space in the network.
  PoseCellLocalizer(SharedLikelihoodGrid observation_grid, SharedLikelihoodGrid refinement_field,
                    const Grid2D<std::uint8_t>& free_mask, const PoseCellParams& params);
  /// @brief The same on copies of the two grids.
  PoseCellLocalizer(const LikelihoodGrid& observation_grid, const LikelihoodGrid& refinement_field,
                    const Grid2D<std::uint8_t>& free_mask, const PoseCellParams& params)
      : PoseCellLocalizer(shareGrid(observation_grid), shareGrid(refinement_field), free_mask,
                          params) {}

  void initializeGlobal() override;
  /// @brief Activity around `mean`; a mean whose Gaussian lands nowhere on the map falls
  /// back to a global start (not counted as a re-initialization).
  /// @throws ConfigError (checkGaussianPrior) for a non-finite mean or a negative or
  ///         non-finite sigma; the network is left as it was.
  void initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) override;
  PoseEstimate update(const Pose2D& motion, const LaserScan& scan) override;
  /// @brief The output pose: refined when refinement is on and was accepted, else the
  /// packet centroid.
  [[nodiscard]] PoseEstimate estimate() const override;

  /// @brief The packet centroid, never refined.
  [[nodiscard]] PoseEstimate rawEstimate() const;
  /// @brief Whether the last update's refinement was accepted.
  [[nodiscard]] bool refinementAccepted() const { return refinement_.accepted; }
  /// @brief Details of the last refinement.
  [[nodiscard]] const posecell::RefinementResult& lastRefinement() const { return refinement_; }

  /// @brief Adds energy at a pose, split over the 2x2x2 surrounding cells (for the local
  /// view cells). Takes effect from the next update().
  void inject(const Pose2D& pose, double energy);

  /// @brief Attaches the local view cells: after each update they may inject competing
  /// hypotheses (eq. 8), which take effect from the next update.
  void attachViewCells(std::unique_ptr<ViewCellRelocalizer> view_cells);
  /// @brief The attached view cells, or null.
  [[nodiscard]] const ViewCellRelocalizer* viewCells() const { return view_cells_.get(); }
  /// @brief What the view cells injected after the last update.
  [[nodiscard]] const std::vector<ViewCellInjection>& lastInjections() const;
  /// @brief Mean likelihood-field value of the last scan's endpoints at the output pose
  /// (0..1); computed when refinement or view cells are on, else 0.
  [[nodiscard]] double lastFit() const { return fit_; }

  /// @brief How many times the activity died (and, with reinitialize_when_dead, was spread
  /// over the free space again).
  [[nodiscard]] std::size_t reinitializations() const override { return reinitializations_; }
  /// @brief The most recent re-initialization, if any.
  [[nodiscard]] const std::optional<ReinitializationEvent>& lastReinitialization() const {
    return last_reinitialization_;
  }
  /// @brief Searches of the map for the scan (relocalize_below_fit) so far.
  [[nodiscard]] std::size_t mapSearches() const { return map_searches_; }
  /// @brief Places those searches injected, in all.
  [[nodiscard]] std::size_t mapSearchInjections() const { return map_search_injections_; }
  /// @brief update() calls so far.
  [[nodiscard]] std::size_t updateCount() const { return updates_; }
  /// @brief Stage timings of the last update (refinement included).
  [[nodiscard]] const PoseCellStageTimings& lastTimings() const { return timings_; }
  /// @brief Active cells after the last update.
  [[nodiscard]] std::size_t activeCellCount() const { return network_.activeCellCount(); }
  /// @brief Free cells of the network at one heading (what a global start fills per layer).
  [[nodiscard]] std::size_t freeCellCount() const { return free_count_; }
  /// @brief The network itself.
  [[nodiscard]] const PoseCellNetwork& network() const { return network_; }

 private:
  void reinitialize(const char* reason);
  void refreshEstimate();
  // The packet as the new raw and output estimate, before any refinement.
  void adoptPacket(const posecell::PacketEstimate& packet);
  void consultViewCells(const LaserScan& scan);
  // relocalize_below_fit: counts poorly fitting updates, and after relocalize_after of
  // them injects the places a search of the whole map finds for the scan.
  void relocalizeFromMap(const LaserScan& scan);
  // The refinement field's fit of `scan` at the output pose (when no refinement gave it).
  double fitAtOutput(const LaserScan& scan);

  PoseCellNetwork network_;
  posecell::ScanRefiner refiner_;
  std::vector<std::uint8_t> free_cells_;
  std::size_t free_count_ = 0;
  bool initialized_ = false;
  bool dead_ = false;  // empty and left so (reinitialize_when_dead off)
  std::size_t updates_ = 0;
  std::size_t reinitializations_ = 0;
  std::optional<ReinitializationEvent> last_reinitialization_;
  PoseEstimate raw_;
  PoseEstimate output_;
  posecell::RefinementResult refinement_;
  PoseCellStageTimings timings_;
  double fit_ = 0.0;
  std::size_t poor_fit_streak_ = 0;
  std::size_t map_searches_ = 0;
  std::size_t map_search_injections_ = 0;
  std::unique_ptr<ViewCellRelocalizer> view_cells_;
};

}  // namespace bioloc
