#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "bioloc/core/update_gate.hpp"

namespace bioloc {

/// @brief How the per-beam likelihoods of one scan combine into a particle weight.
enum class MclSensorModel {
  /// Product of the beam likelihoods (computed as a sum of logs): the textbook
  /// likelihood-field model of Probabilistic Robotics, Table 6.3.
  Product,
  /// AMCL's ad-hoc weight 1 + sum of pz³ (nav2_amcl likelihood_field), for faithfulness.
  AmclCube,
};

/// @brief Resource bound on MclParams::max_particles: validate() rejects larger values.
inline constexpr std::size_t kMaxParticles = 10'000'000;

/// @brief Parameters of the Monte Carlo Localization baseline.
///
/// Defaults are nav2_amcl's (nav2 parameter names in brackets), except kld_z: see
/// docs/MCL.md for why 2.326 rather than nav2's 0.99 and how to reproduce nav2 exactly.
/// sigma_hit and likelihood_max_dist describe the LikelihoodGrid the caller builds and
/// hands to MclLocalizer; they are kept here so one struct holds the whole configuration.
struct MclParams {
  double alpha1 = 0.2;  ///< [alpha1] rotation variance from rotation, rad²/rad²
  double alpha2 = 0.2;  ///< [alpha2] rotation variance from translation, rad²/m²
  double alpha3 = 0.2;  ///< [alpha3] translation variance from translation, m²/m²
  double alpha4 = 0.2;  ///< [alpha4] translation variance from rotation, m²/rad²

  /// Longest odometry motion sampled as one step of the motion model: a longer one
  /// (sparse scans) is sampled as a chain of equal arcs within both limits, so its noise
  /// is that of the same path driven in short steps. 0 = no limit (nav2). Twice nav2's
  /// update gate, so a gated update of a dense scan stream is one step, as in AMCL.
  double max_motion_step_d = 0.5;  ///< metres of arc length per motion step
  double max_motion_step_a = 0.5;  ///< radians of turn per motion step

  std::size_t min_particles = 500;   ///< [min_particles] lower bound of the KLD set size
  std::size_t max_particles = 2000;  ///< [max_particles] upper bound; also the init size
  double kld_err = 0.05;             ///< [pf_err] KL distance bound ε of Fox's sampling
  /// [pf_z] upper standard normal quantile z_{1-δ}; 2.326 = quantile of 0.99
  /// (kldZFromProbability(0.99)). nav2 passes its 0.99 into the formula unconverted.
  double kld_z = 2.3263478740408408;
  /// Also bound the predicted set, as Fox's KLD-sampling does: after a motion the set
  /// grows (fresh samples from its particles in turn) until it exceeds the bound of the
  /// bins it occupies, so a long motion gets more particles. false (default) = AMCL,
  /// which counts only the bins of the resampled set, before the motion spreads it.
  bool kld_predicted = false;

  double z_hit = 0.5;                ///< [z_hit] weight of the Gaussian hit component
  double z_rand = 0.5;               ///< [z_rand] weight of the uniform 1/range_max component
  double sigma_hit = 0.2;            ///< [sigma_hit] metres, std dev of the hit Gaussian
  double likelihood_max_dist = 2.0;  ///< [laser_likelihood_max_dist] metres, distance cap
  /// Whether the likelihood field measures distances to the obstacles' surface
  /// (LikelihoodFieldParams::from_surfaces) rather than to any occupied cell, as AMCL does.
  /// On a campus of filled buildings AMCL's field is flat inside them (docs/MCL.md).
  bool field_from_surfaces = true;
  std::size_t max_beams = 60;  ///< [max_beams] beams used per scan (evenly spaced)
  MclSensorModel sensor_model = MclSensorModel::Product;  ///< how beam likelihoods combine

  /// Particles of a global start (beyond AMCL, which starts with max_particles): the set
  /// keeps this size, whatever KLD's bound, until the start has settled; then AMCL's KLD
  /// sizing within [min_particles, max_particles] takes over. Enough particles per place
  /// keep every place that fits alive (a symmetric world) and one near the true pose in a
  /// large one. 0 = max_particles, AMCL's global start.
  std::size_t global_particles = 10000;
  /// Tempered weighing after a global start (beyond AMCL): until the belief has settled,
  /// each scan's likelihood enters as p(z|x)^β with the largest β in (0, 1] that keeps the
  /// effective sample size at least this share of the set, so one scan cannot collapse a
  /// spread belief onto its luckiest particle. 0 = off (AMCL: β = 1 always).
  double global_tempering_ess = 0.5;
  /// Consecutive updates on which one cluster must hold global_settle_share of the weight
  /// before a global start counts as settled and weighing returns to β = 1 (AMCL).
  std::size_t global_settle_updates = 5;
  /// Until a global start has settled, the particles that explain each scan best (this
  /// many, by prior weight times likelihood) climb that scan's likelihood (a compass
  /// search, mcl::climbLikelihood) before it is weighed: a particle near the true pose
  /// lands inside the product likelihood's narrow basin, so the scans tell the places
  /// apart within a few updates. 0 = off (AMCL).
  std::size_t global_climb_particles = 1000;

  /// Relocalization when lost (beyond AMCL, whose recovery is off by default and, on, too
  /// slow for the product likelihood): when the mean scan log-likelihood per beam stays
  /// more than this many nats below its running mean for relocalize_after updates, the
  /// filter starts globally again (counted in reinitializations()). Never while a global
  /// start settles; after a start from a prior only with relocalize_from_prior. 0 = off
  /// (AMCL).
  double relocalize_drop = 0.5;
  std::size_t relocalize_after = 1;  ///< updates in a row below the drop
  /// A scan below the drop counts towards relocalize_after only when at least this share
  /// of its beams, cast from the best particle, pass through a wall of the map: a wrong
  /// pose (a kidnap) gives such readings, a covered or occluded sensor (short readings)
  /// does not. Other scans below the drop neither count nor break the run. 0 = every scan
  /// below the drop counts.
  double relocalize_through_share = 0.15;
  /// Before starting over, the filter compares this scan's best fit in a fresh global
  /// search (its global_climb_particles best particles climbed) with the belief's (its best
  /// particles climbed the same way), and starts over only when the search's is better by
  /// more than this many nats per beam: a filter a long stride has thrown off keeps its
  /// belief. Needs global_climb_particles > 0 (0 there: every trigger starts over).
  double relocalize_margin = 0.1;
  /// Also relocalize a run that started from a prior (initializeGaussian). true (default):
  /// the through-wall test keeps a covered sensor from starting the search. false: such a
  /// run is AMCL's filter, which stays lost after a kidnap.
  bool relocalize_from_prior = true;

  std::size_t resample_interval = 1;  ///< [resample_interval] sensor updates per resampling
  double recovery_alpha_slow = 0.0;   ///< [recovery_alpha_slow] 0 = recovery off (nav2)
  double recovery_alpha_fast = 0.0;   ///< [recovery_alpha_fast] 0 = recovery off (nav2)

  /// [update_min_d, update_min_a] motion before an update (the caller's gate)
  UpdateGate gate{0.25, 0.2};

  std::uint64_t seed = 0;  ///< seed of the counter-based random numbers (CLI --seed)
};

/// @brief A named parameter set: "amcl" (the defaults), "augmented" (Augmented MCL
/// recovery on, alpha_slow 0.001 / alpha_fast 0.1) or "amcl_literal" (nav2 reproduced
/// bug for bug: kld_z 0.99, the cube sensor model, long motions sampled in one step, KLD
/// on the resampled set only).
/// @throws ConfigError for an unknown name.
[[nodiscard]] MclParams mclPreset(std::string_view name);

/// @brief The names mclPreset() accepts, for help texts.
[[nodiscard]] std::vector<std::string_view> mclPresetNames();

/// @brief Checks every field's range (docs/PARAMETERS.md, "Valid ranges").
/// @throws ParameterError (a ConfigError) naming the first offending field as `mcl.key`
///         with its range; ConfigError when two fields disagree (max_particles <
///         min_particles, z_hit + z_rand = 0).
void validateMclParams(const MclParams& params);

}  // namespace bioloc
