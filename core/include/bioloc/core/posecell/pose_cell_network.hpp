#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/axis_pass.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"
#include "bioloc/core/posecell/detail/gaussian_spread.hpp"
#include "bioloc/core/posecell/detail/global_start_search.hpp"
#include "bioloc/core/posecell/observation_model.hpp"
#include "bioloc/core/posecell/packet_estimator.hpp"
#include "bioloc/core/posecell/path_integrator.hpp"
#include "bioloc/core/posecell/pose_cell_params.hpp"

namespace bioloc {

/// @brief Wall-clock milliseconds of each stage of the last step (std::chrono).
struct PoseCellStageTimings {
  double path_integration_ms = 0.0;
  double observation_ms = 0.0;
  double excitation_ms = 0.0;
  double inhibition_ms = 0.0;
  double global_inhibition_ms = 0.0;
  double normalization_ms = 0.0;
  double pruning_ms = 0.0;
  double estimate_ms = 0.0;
  double refinement_ms = 0.0;  ///< filled by PoseCellLocalizer
  double view_cells_ms = 0.0;  ///< filled by PoseCellLocalizer: landmark extraction, matching
  double total_ms = 0.0;
};

/// @brief The pose-cell network of the paper (eqs. 1-7) as a sparse, parallel engine.
///
/// Activity lives in a posecell::BrickField over cells bounded in x/y by the observation
/// grid's extent and wrapping in theta. Each stage is a public member so it can be run and
/// tested on its own; step() runs them in the paper's order. All stages are deterministic:
/// the same bits for any number of TBB threads.
class PoseCellNetwork {
 public:
  /// @brief A network over `observation_grid`'s extent, reading it in observe() (shared).
  PoseCellNetwork(SharedLikelihoodGrid observation_grid, const PoseCellParams& params);
  /// @brief A network reading a copy of `observation_grid`.
  PoseCellNetwork(const LikelihoodGrid& observation_grid, const PoseCellParams& params)
      : PoseCellNetwork(shareGrid(observation_grid), params) {}

  /// @brief Placement and size of the cells.
  [[nodiscard]] const posecell::PoseCellGeometry& geometry() const { return geometry_; }
  /// @brief The parameters in use.
  [[nodiscard]] const PoseCellParams& params() const { return params_; }

  /// @brief Gaussian initialization with params().init_samples samples and params().seed.
  void initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta);
  /// @brief Uniform over the free cells (see posecell::freeCells()); returns the count.
  std::size_t initializeUniform(const std::vector<std::uint8_t>& free_cells);
  /// @brief A global start: the uniform belief over the free cells, weighed by the next
  /// step's scan. With params().global_start_floor > 0 and more free cells (x, y, theta)
  /// than params().global_start_search_above, the belief stays implicit until then, and
  /// that step seeds only the cells a coarse-to-fine search keeps (posecell::
  /// GlobalStartSearch), with the activity the full belief gives them; steps without a
  /// usable scan leave it pending (motion does not change a uniform belief). Otherwise it
  /// is initializeUniform(). Returns the number of free cells (x, y, theta).
  std::size_t startGlobal(const std::vector<std::uint8_t>& free_cells);
  /// @brief Whether a global start waits for its first scan (see startGlobal()).
  [[nodiscard]] bool globalStartPending() const { return global_pending_; }
  /// @brief Counts of the last coarse-to-fine global start.
  [[nodiscard]] const posecell::GlobalStartStats& globalStartStats() const {
    return global_start_stats_;
  }
  /// @brief Adds energy at a pose, trilinearly over the 2x2x2 surrounding cells (the hook
  /// for local view cells).
  void inject(const Pose2D& pose, double energy);

  /// @brief A place where a scan fits, and its score (the observation model's sum).
  struct FittingPlace {
    Pose2D pose;
    double score = 0.0;
  };
  /// @brief The best places for `scan` over the whole free space (`free_cells`, as for
  /// startGlobal(); the network keeps the first free cells it is given, by this or by
  /// startGlobal(), so every call must pass the same), best first, at most max_places, each farther
  /// than distance (m) or angle (rad) from every better one: the coarse-to-fine search of a global
  /// start over the cells within its ratio of the best (at most kSearchCells of them), leaving the
  /// belief as it is. Empty when the scan has no usable beam. The same on any thread count.
  std::vector<FittingPlace> searchPlaces(const LaserScan& scan,
                                         const std::vector<std::uint8_t>& free_cells,
                                         std::size_t max_places, double distance, double angle);
  /// @brief Cells searchPlaces() ranks at most.
  static constexpr std::size_t kSearchCells = 4096;

  /// @brief Eq. 3: shift by an odometry step given in the robot frame.
  void integratePath(const Pose2D& motion);
  /// @brief Eqs. 4-5 with sharpening: PC *= (p / max p)^gamma (on a pending global start:
  /// its kept cells, see startGlobal()).
  posecell::ObservationOutcome observe(const LaserScan& scan);
  /// @brief Local excitation: PC += s_e (G_e * PC).
  void excite();
  /// @brief Local inhibition: PC = max(0, PC - s_i (G_i * PC)).
  void inhibit();
  /// @brief Eq. 7: PC -= min(PC, s_g), s_g relative to the maximum or absolute.
  void inhibitGlobally();
  /// @brief Scale to sum 1; returns the sum before.
  double normalize();
  /// @brief Drop cells below prune_fraction of the maximum.
  void prune();
  /// @brief The dominant packet (connected components), also kept as lastPacket().
  const posecell::PacketEstimate& estimatePacket();

  /// @brief One iteration: path integration, observation (when scan is not null),
  /// excitation, inhibition, global inhibition, normalization, pruning, estimate. Stops
  /// early when the activity dies; see empty().
  posecell::ObservationOutcome step(const Pose2D& motion, const LaserScan* scan);

  /// @brief The activity.
  [[nodiscard]] const posecell::BrickField& activity() const { return field_; }
  /// @brief Mutable activity (tests and tools set it directly).
  [[nodiscard]] posecell::BrickField& activity() { return field_; }
  /// @brief Whether no cell is active and no global start is pending.
  [[nodiscard]] bool empty() const { return field_.empty() && !global_pending_; }
  /// @brief Number of active (nonzero) cells; while a global start is pending, every free
  /// cell of its implicit belief counts (plus those the field holds, e.g. injections).
  [[nodiscard]] std::size_t activeCellCount() const {
    return field_.activeCellCount() + (global_pending_ ? pending_cells_ : 0);
  }
  /// @brief The packet of the last estimatePacket().
  [[nodiscard]] const posecell::PacketEstimate& lastPacket() const { return packet_; }
  /// @brief Stage timings of the last step().
  [[nodiscard]] const PoseCellStageTimings& timings() const { return timings_; }

 private:
  PoseCellParams params_;
  posecell::PoseCellGeometry geometry_;
  posecell::BrickField field_;
  posecell::BrickField work_a_;
  posecell::BrickField work_b_;
  posecell::PassWorkspace workspace_;
  posecell::PathIntegrator path_integrator_;
  posecell::ObservationModel observation_;
  posecell::GaussianSpread excitation_;
  posecell::GaussianSpread inhibition_;
  posecell::PacketEstimator estimator_;
  posecell::PacketEstimate packet_;
  PoseCellStageTimings timings_;
  // Global start (startGlobal()): the search, its pooled grids built on the first start.
  posecell::GlobalStartSearch global_search_;
  bool global_search_ready_ = false;
  bool global_pending_ = false;
  std::size_t pending_cells_ = 0;  // free cells of the pending belief
  float uniform_value_ = 0.0f;     // each free cell's activity in the uniform belief
  std::vector<posecell::ScoredCell> kept_;
  std::vector<posecell::CellIndex3> seeds_;

  bool search_has_free_cells_ = false;
  // The counts of the last global start's search (searchPlaces() runs the search too).
  posecell::GlobalStartStats global_start_stats_;

  posecell::ObservationOutcome observeGlobalStart(const LaserScan& scan);
  // Builds the search (its pooled grids) on first use and gives it the free cells.
  void prepareSearch(const std::vector<std::uint8_t>& free_cells);
  // The score ratio to the best that the search keeps: the cells whose first-scan activity
  // reaches global_start_floor of the best's.
  [[nodiscard]] double searchRatio() const;
};

}  // namespace bioloc
