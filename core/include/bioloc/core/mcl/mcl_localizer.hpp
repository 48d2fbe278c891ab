#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <tsl/robin_set.h>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/mcl/counter_rng.hpp"
#include "bioloc/core/mcl/free_space_sampler.hpp"
#include "bioloc/core/mcl/kld_sampling.hpp"
#include "bioloc/core/mcl/likelihood_field_model.hpp"
#include "bioloc/core/mcl/mcl_params.hpp"
#include "bioloc/core/mcl/odometry_motion_model.hpp"
#include "bioloc/core/mcl/particle_clusterer.hpp"
#include "bioloc/core/mcl/systematic_resampler.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief Monte Carlo Localization as ROS AMCL does it: odometry motion model,
/// likelihood-field sensor model, KLD-adaptive low-variance resampling, optional
/// Augmented-MCL recovery, estimate from the heaviest particle cluster.
///
/// Random numbers are counter-based (see mcl::CounterRng), so for one seed the particles
/// and estimates are bit-identical for any TBB thread count. Buffers are sized for
/// max_particles at construction: update() does not allocate once it has seen a scan of
/// the largest size. Not thread-safe: one thread drives one localizer.
class MclLocalizer : public Localizer {
 public:
  /// @brief A filter on a likelihood field (exp(-d²/2σ_hit²), see
  /// mcl::LikelihoodFieldModel) and a mask of free cells (non-zero = free) for
  /// global initialisation and recovery. `field` is shared; the mask is copied. The
  /// filter starts empty: an update() before any initialize call starts globally.
  /// @throws ConfigError for invalid params, an empty field, a field value outside [0, 1],
  ///         a field outside checkMapGeometry's bounds (ResourceLimitError beyond
  ///         kMaxMapCells) or a mask without free cells.
  MclLocalizer(SharedLikelihoodGrid field, const Grid2D<std::uint8_t>& free_mask,
               const MclParams& params);
  /// @brief The same on a copy of `field`.
  MclLocalizer(const LikelihoodGrid& field, const Grid2D<std::uint8_t>& free_mask,
               const MclParams& params)
      : MclLocalizer(shareGrid(field), free_mask, params) {}

  /// @brief MclParams::global_particles poses (max_particles when 0) uniform over the free
  /// cells, uniform heading. The start then settles (settling()): the set keeps its size
  /// and each scan is weighed tempered until one cluster holds the belief (docs/MCL.md,
  /// "Global start").
  void initializeGlobal() override;
  /// @brief max_particles poses from N(mean, diag(σ_xy², σ_xy², σ_θ²)), as AMCL's pf_init.
  /// When no particle lands on the map, a global start instead (as the pose cells do; not
  /// counted as a re-initialization).
  /// @throws ConfigError (checkGaussianPrior) if a sigma is negative or anything is not
  ///         finite; the filter is left as it was.
  void initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) override;
  /// @brief predict(motion), weigh(scan) and, every resample_interval weighings, resample().
  /// When the motion has carried every particle off the map (an odometry jump), the filter
  /// re-initializes globally before weighing, and counts it (reinitializations()), as the
  /// pose cells do when their activity leaves the map; and when the scans have stopped
  /// fitting the belief (MclParams::relocalize_drop, with beams through walls,
  /// relocalize_through_share) and a fresh global search, climbed, explains this scan
  /// clearly better than the belief (relocalize_margin), it re-initializes globally and
  /// weighs this scan again. The update gate (update_min_d /
  /// update_min_a) is the caller's job (UpdateGate). Before any initialization it starts
  /// globally, as the pose cells do.
  /// @throws ConfigError for a non-finite motion; InputError for a scan with usable beams
  ///         but no finite range_max.
  PoseEstimate update(const Pose2D& motion, const LaserScan& scan) override;
  /// @brief The heaviest cluster's weighted mean and covariance; confidence is its weight
  /// share. Before initialisation: the zero pose with confidence 0.
  [[nodiscard]] PoseEstimate estimate() const override;

  /// @brief Motion step alone: every particle moves by its own sample of the odometry
  /// motion model (a long motion as a chain of arcs, MclParams::max_motion_step_d). With
  /// kld_predicted and uniform weights the set then grows to the KLD bound of the bins it
  /// occupies. Part of update(), public for benchmarks and custom drivers.
  void predict(const Pose2D& motion);
  /// @brief Sensor step alone: weights multiplied by the scan likelihood and normalised;
  /// updates the recovery averages. Returns false (and changes nothing) when the scan has
  /// no usable beam.
  bool weigh(const LaserScan& scan);
  /// @brief Resampling step alone: KLD-sized, low-variance, with recovery particles.
  void resample();

  /// @brief The particle poses.
  [[nodiscard]] std::span<const Pose2D> particles() const { return poses_; }
  /// @brief The particle weights, normalised to sum 1.
  [[nodiscard]] std::span<const double> weights() const { return weights_; }
  /// @brief The current number of particles.
  [[nodiscard]] std::size_t particleCount() const { return poses_.size(); }
  /// @brief Number of clusters behind the last estimate().
  [[nodiscard]] std::size_t clusterCount() const;
  /// @brief Probability that a resampled particle is replaced by a random one:
  /// max(0, 1 - w_fast / w_slow); 0 while recovery is off.
  [[nodiscard]] double recoveryProbability() const;
  /// @brief The recovery probability the last resample() used (recoveryProbability() is
  /// reset to 0 once random particles have been injected, as AMCL does).
  [[nodiscard]] double lastRecoveryProbability() const { return last_recovery_probability_; }
  /// @brief Global searches run because the scans stopped fitting (relocalize_drop),
  /// whether or not they replaced the belief. After one the belief wins, the next waits
  /// 5 weighed updates.
  [[nodiscard]] std::size_t relocalizationSearches() const { return relocalization_searches_; }
  /// @brief Global re-initializations in update() because every particle had left the map.
  [[nodiscard]] std::size_t reinitializations() const override { return reinitializations_; }
  /// @brief The most recent re-initialization, if any.
  [[nodiscard]] const std::optional<ReinitializationEvent>& lastReinitialization() const {
    return last_reinitialization_;
  }
  /// @brief Whether a global start is still settling (its weighing tempered).
  [[nodiscard]] bool settling() const { return settling_; }
  /// @brief The likelihood exponent β the last weighing used (1 = AMCL's weighing).
  [[nodiscard]] double lastTempering() const { return last_tempering_; }
  /// @brief Whether the filter holds particles.
  [[nodiscard]] bool initialized() const { return !poses_.empty(); }
  /// @brief The parameters in use.
  [[nodiscard]] const MclParams& params() const { return params_; }

 private:
  void resetToUniformWeights();
  void resetRecoveryAverages();
  // A fresh particle set: uniform weights, recovery averages and resampling clock reset.
  void startNewBelief();
  void updateRecoveryAverages(double log_mean_likelihood);
  [[nodiscard]] std::size_t kldResampleSize(double recovery_probability, std::uint64_t epoch);
  // kld_predicted: grows the just-predicted set to Fox's bound; sample(parent, index)
  // draws one motion sample.
  template <typename Sample>
  void growToPredictedBound(const Sample& sample);
  void computeEstimate() const;
  // The exponent β of this scan's likelihood (1 unless settling).
  [[nodiscard]] double temperingExponent() const;
  // log Σ wᵢ p(z|xᵢ) of this scan, before the weights take it in.
  [[nodiscard]] double logMeanLikelihood() const;
  void trackSettling();
  // MclParams::global_climb_particles: the best-explaining particles climb this scan's
  // likelihood (poses and scan_log_likelihood_ updated in place).
  void climbBestParticles();
  // The m particles of the highest log_prior + log_likelihood climb this scan's likelihood
  // (in place); returns the highest log-likelihood of the set afterwards.
  double climbBest(std::span<Pose2D> poses, std::span<const double> log_prior,
                   std::span<double> log_likelihood, std::size_t m);
  // Whether a fresh global search, its best particles climbed, explains this scan better
  // than the belief's best particles climbed, by MclParams::relocalize_margin per beam.
  [[nodiscard]] bool searchFitsClearlyBetter();
  // The poses of a global start, drawn with the given epoch.
  void drawGlobalStart(std::uint64_t epoch, std::vector<Pose2D>& out) const;
  // Feeds the last weighing to the lost test; true when the belief should start over.
  [[nodiscard]] bool scansStoppedFitting();
  // Whether this scan, cast from the best particle, passes through walls in at least
  // MclParams::relocalize_through_share of its beams.
  [[nodiscard]] bool contradictsTheMap() const;
  // Particles of a global start (MclParams::global_particles, or max_particles).
  [[nodiscard]] std::size_t globalStartSize() const;
  [[nodiscard]] bool onTheMap(const Pose2D& pose) const;
  [[nodiscard]] bool anyParticleOnTheMap() const;

  MclParams params_;
  mcl::OdometryNoise noise_;
  mcl::MotionStepLimit step_limit_;
  mcl::CounterRng rng_;
  mcl::LikelihoodFieldModel sensor_;
  mcl::FreeSpaceSampler free_space_;
  GridGeometry map_geometry_;  // the field's extent: a particle outside it is off the map
  std::uint64_t epoch_ = 0;    // one per randomised stage call: keys the random numbers
  std::size_t weighings_since_resample_ = 0;
  std::size_t updates_ = 0;
  std::size_t reinitializations_ = 0;
  std::optional<ReinitializationEvent> last_reinitialization_;

  std::vector<Pose2D> poses_;
  std::vector<Pose2D> next_poses_;
  std::vector<double> log_weights_;          // log of the normalised weights
  std::vector<double> scan_log_likelihood_;  // this scan's log p(z|x) per particle
  // Scratch of searchFitsClearlyBetter: the search's likelihoods, and the prior that ranks
  // the particles to climb (the belief's weights before the scan; uniform for the search).
  std::vector<double> search_log_likelihood_;
  std::vector<double> ranking_log_prior_;
  // A global start not yet settled: weighing is tempered (MclParams::global_tempering_ess).
  bool settling_ = false;
  bool started_globally_ = false;  // the belief comes from a global start, not a prior
  std::size_t settled_updates_ = 0;
  double last_tempering_ = 1.0;
  // The lost test (MclParams::relocalize_drop): this scan's log mean likelihood and the
  // running per-beam baseline it is compared with.
  double last_log_mean_likelihood_ = 0.0;
  bool have_fit_baseline_ = false;
  double fit_baseline_ = 0.0;
  std::size_t poor_fit_streak_ = 0;
  // Weighed updates before a search may run again after one that the belief won.
  static constexpr std::size_t kRejectedSearchCooldownUpdates = 5;
  std::size_t search_cooldown_ = 0;
  std::size_t relocalization_searches_ = 0;
  std::vector<double> weights_;
  std::vector<double> cumulative_;
  mcl::GuideTable guide_;
  std::vector<std::size_t> indices_;
  std::vector<Pose2D> recovery_poses_;
  tsl::robin_set<std::uint64_t, mcl::KldBinHash> kld_bins_;

  // Running averages of the mean scan likelihood (Probabilistic Robotics p. 258), kept as
  // logarithms because product-form likelihoods underflow a double.
  bool have_averages_ = false;
  double last_recovery_probability_ = 0.0;
  double log_w_slow_ = 0.0;
  double log_w_fast_ = 0.0;

  // estimate() is const but computed lazily: clustering costs a hash pass over all
  // particles, which callers that never look at the estimate should not pay.
  mutable bool estimate_stale_ = true;
  mutable PoseEstimate estimate_;
  mutable mcl::ParticleClusterer clusterer_;
};

}  // namespace bioloc
