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
  /// @brief Adds energy at a pose, trilinearly over the 2x2x2 surrounding cells (the hook
  /// for local view cells).
  void inject(const Pose2D& pose, double energy);

  /// @brief Eq. 3: shift by an odometry step given in the robot frame.
  void integratePath(const Pose2D& motion);
  /// @brief Eqs. 4-5 with sharpening: PC *= (p / max p)^gamma.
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
  /// @brief Whether no cell is active.
  [[nodiscard]] bool empty() const { return field_.empty(); }
  /// @brief Number of active (nonzero) cells.
  [[nodiscard]] std::size_t activeCellCount() const { return field_.activeCellCount(); }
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
};

}  // namespace bioloc
