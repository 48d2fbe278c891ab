#include "bioloc/core/mcl/mcl_localizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "bioloc/core/detail/parallel_loops.hpp"
#include "bioloc/core/error.hpp"
#include "bioloc/core/map_limits.hpp"
#include "bioloc/core/mcl/kld_sampling.hpp"
#include "bioloc/core/mcl/likelihood_climb.hpp"
#include "bioloc/core/mcl/systematic_resampler.hpp"

namespace bioloc {

namespace {

using mcl::RngStream;

// Particles per TBB task: a particle costs one motion sample or max_beams grid reads, so
// a few hundred amortise the scheduling.
constexpr std::size_t kGrain = 256;

// The fractional part of the golden ratio: the additive recurrence u₀ + j·g (mod 1) keeps
// every prefix of the KLD size pass spread evenly over the cumulative weights.
constexpr double kGoldenFraction = 0.6180339887498949;

// Bisection steps for the tempering exponent: 2^-30 of the unit interval.
constexpr int kTemperingBisections = 30;

// A global start has settled once one cluster holds this share of the weight.
constexpr double kSettledShare = 0.95;

// Rate of the running mean of the per-beam log-likelihood that relocalize_drop is
// measured from: about the last 20 updates (the status monitor's baseline_rate).
constexpr double kFitBaselineRate = 0.05;

// A beam counts as passing through a wall when it crosses an occupied cell more than this
// before its endpoint: beyond the range noise, the endpoint's own wall and a tracking error
// of a few centimetres and hundredths of a radian at 10 m.
constexpr double kThroughWallMargin = 0.5;

template <typename Body>
void forEachParticle(std::size_t n, const Body& body) {
  parallelFor(n, kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) body(i);
  });
}

// log((1 - a)·e^x + a·e^y) without leaving the log domain.
double logMix(double x, double y, double a) {
  if (a <= 0.0) {
    return x;
  }
  if (a >= 1.0) {
    return y;
  }
  const double lx = std::log1p(-a) + x;
  const double ly = std::log(a) + y;
  const double m = std::max(lx, ly);
  return m + std::log(std::exp(lx - m) + std::exp(ly - m));
}

bool finitePose(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// The most particles the filter ever holds: a global start may hold more than KLD's bound.
std::size_t particleCapacity(const MclParams& params) {
  return std::max(params.max_particles, params.global_particles);
}

const MclParams& validated(const MclParams& params) {
  validateMclParams(params);
  return params;
}

const SharedLikelihoodGrid& checkedField(const SharedLikelihoodGrid& shared) {
  if (!shared) throw ConfigError("MCL needs a likelihood field (got none)");
  const LikelihoodGrid& field = *shared;
  const GridGeometry& g = field.geometry();
  checkMapGeometry(g, "MCL");
  if (g.width <= 0 || g.height <= 0 || !(g.resolution > 0.0) ||
      field.values.cells.size() != g.size()) {
    throw ConfigError("MCL likelihood field is empty or its cells do not match its geometry");
  }
  // A NaN or negative score would poison every weight without any error downstream.
  const auto in_unit_interval = [](float v) { return v >= 0.0f && v <= 1.0f; };
  if (!std::all_of(field.values.cells.begin(), field.values.cells.end(), in_unit_interval) ||
      !in_unit_interval(field.outside_value)) {
    throw ConfigError("MCL likelihood field holds a value outside [0, 1]");
  }
  return shared;
}

}  // namespace

MclLocalizer::MclLocalizer(SharedLikelihoodGrid field, const Grid2D<std::uint8_t>& free_mask,
                           const MclParams& params)
    : params_(validated(params)),
      noise_{params.alpha1, params.alpha2, params.alpha3, params.alpha4},
      step_limit_{params.max_motion_step_d, params.max_motion_step_a},
      rng_(params.seed),
      sensor_(checkedField(field),
              {params.z_hit, params.z_rand, params.max_beams, params.sensor_model}),
      free_space_(free_mask),
      map_geometry_(field->geometry()),
      clusterer_(particleCapacity(params)) {
  const std::size_t n = particleCapacity(params_);
  poses_.reserve(n);
  next_poses_.reserve(n);
  log_weights_.reserve(n);
  scan_log_likelihood_.reserve(n);
  search_log_likelihood_.reserve(n);
  ranking_log_prior_.reserve(n);
  weights_.reserve(n);
  cumulative_.reserve(n);
  guide_.reserve(n);
  indices_.reserve(n);
  recovery_poses_.reserve(n);
  kld_bins_.reserve(n);
}

void MclLocalizer::drawGlobalStart(std::uint64_t epoch, std::vector<Pose2D>& out) const {
  const mcl::StreamDraws draws = rng_.stream(epoch, RngStream::InitPose);
  out.resize(globalStartSize());
  forEachParticle(out.size(), [&](std::size_t i) {
    const mcl::IndexDraws d = draws.at(i);
    out[i] = free_space_.sample(d.uniform(0), d.uniform(1), d.uniform(2), d.uniform(3));
  });
}

void MclLocalizer::initializeGlobal() {
  drawGlobalStart(epoch_++, poses_);
  startNewBelief();
  settling_ = true;
  started_globally_ = true;
}

std::size_t MclLocalizer::globalStartSize() const {
  return params_.global_particles > 0 ? params_.global_particles : params_.max_particles;
}

void MclLocalizer::initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) {
  checkGaussianPrior(mean, sigma_xy, sigma_theta);
  const mcl::StreamDraws draws = rng_.stream(epoch_++, RngStream::InitPose);
  poses_.resize(params_.max_particles);
  forEachParticle(poses_.size(), [&](std::size_t i) {
    const mcl::IndexDraws d = draws.at(i);
    const auto [nx, ny] = d.normalPair(0);
    poses_[i] = {mean.x + sigma_xy * nx, mean.y + sigma_xy * ny,
                 normalizeAngle(mean.theta + sigma_theta * d.normal(1))};
  });
  startNewBelief();
  settling_ = false;
  started_globally_ = false;
  // Nothing to track when the whole Gaussian lies off the map: start globally instead.
  if (!anyParticleOnTheMap()) initializeGlobal();
}

bool MclLocalizer::onTheMap(const Pose2D& pose) const {
  const GridGeometry& g = map_geometry_;
  const double u = (pose.x - g.origin_x) / g.resolution;
  const double v = (pose.y - g.origin_y) / g.resolution;
  return u >= 0.0 && v >= 0.0 && u < g.width && v < g.height;  // false for NaN too
}

bool MclLocalizer::anyParticleOnTheMap() const {
  return std::any_of(poses_.begin(), poses_.end(), [&](const Pose2D& p) { return onTheMap(p); });
}

void MclLocalizer::startNewBelief() {
  resetToUniformWeights();
  resetRecoveryAverages();
  last_recovery_probability_ = 0.0;
  weighings_since_resample_ = 0;
  settled_updates_ = 0;
  last_tempering_ = 1.0;
  have_fit_baseline_ = false;
  poor_fit_streak_ = 0;
  search_cooldown_ = 0;
  estimate_stale_ = true;
}

PoseEstimate MclLocalizer::update(const Pose2D& motion, const LaserScan& scan) {
  // The same rule as the pose cells: no prior means a global start, not an error.
  if (!initialized()) initializeGlobal();
  predict(motion);
  ++updates_;
  // Off the map every particle scores the same outside value: the weights carry no
  // information and the filter would drift there for ever, so start over globally.
  if (!anyParticleOnTheMap()) {
    initializeGlobal();
    ++reinitializations_;
    last_reinitialization_ = ReinitializationEvent{updates_, "every particle left the map"};
  }
  if (weigh(scan)) {
    if (search_cooldown_ > 0) --search_cooldown_;
    if (scansStoppedFitting() && search_cooldown_ == 0) {
      if (searchFitsClearlyBetter()) {
        // The belief no longer explains the scans (a kidnap): search the whole map again,
        // with this scan, as a global start does.
        initializeGlobal();
        ++reinitializations_;
        last_reinitialization_ = ReinitializationEvent{updates_, "the scans stopped fitting"};
        (void)weigh(scan);
      } else {
        // The belief still explains the scan best (a changed map, a long stride): the
        // search costs a global start's scoring, so it waits before trying again.
        search_cooldown_ = kRejectedSearchCooldownUpdates;
      }
    }
    if (++weighings_since_resample_ >= params_.resample_interval) resample();
  }
  if (settling_) trackSettling();
  return estimate();
}

void MclLocalizer::predict(const Pose2D& motion) {
  if (!initialized()) {
    throw std::logic_error("MclLocalizer::predict before initialisation");
  }
  if (!finitePose(motion)) {
    throw ConfigError("MCL odometry motion must be finite");
  }
  const mcl::StreamDraws draws = rng_.stream(epoch_++, RngStream::Motion);
  // A long motion (sparse scans) is sampled as a chain of shorter arcs; see
  // MclParams::max_motion_step_d. One step (k = 1) is AMCL's model exactly.
  const std::size_t steps = mcl::motionSubsteps(motion, step_limit_);
  const mcl::OdometryIncrement inc = mcl::decomposeOdometry(mcl::motionFraction(motion, steps));
  const mcl::OdometryNoiseStd sd = mcl::odometryNoiseStd(inc, noise_);
  const auto sample = [&](const Pose2D& from, std::size_t i) {
    const mcl::IndexDraws d = draws.at(i);
    Pose2D pose = from;
    for (std::size_t k = 0; k < steps; ++k) {
      const auto [n_rot1, n_trans] = d.normalPair(2 * k);
      const double n_rot2 = d.normal(2 * k + 1);
      pose = mcl::applyOdometrySample(pose, inc, sd, n_rot1, n_trans, n_rot2);
    }
    return pose;
  };
  // Growing needs uniform weights (every particle an equal parent): right after a
  // resampling or an initialisation.
  const bool grow = params_.kld_predicted && weighings_since_resample_ == 0 && !settling_;
  if (grow) next_poses_.assign(poses_.begin(), poses_.end());
  forEachParticle(poses_.size(), [&](std::size_t i) { poses_[i] = sample(poses_[i], i); });
  if (grow) growToPredictedBound(sample);
  estimate_stale_ = true;
}

template <typename Sample>
void MclLocalizer::growToPredictedBound(const Sample& sample) {
  // Fox's KLD-sampling bounds the predicted set: a long motion spreads it over more bins,
  // and the set grows (never shrinks here) until it exceeds their bound, each new
  // particle a fresh sample from a parent (next_poses_, the set before the motion) taken
  // in turn. AMCL only counts the bins of the resampled set, before the motion spreads it.
  const std::size_t n = poses_.size();
  kld_bins_.clear();
  for (const Pose2D& p : poses_) kld_bins_.insert(mcl::kldBinKey(p));
  std::size_t bins_at_bound = 0;
  std::size_t bound = 0;
  while (poses_.size() < params_.max_particles) {
    if (kld_bins_.size() != bins_at_bound) {
      bins_at_bound = kld_bins_.size();
      bound = mcl::kldSampleBound(bins_at_bound, params_.kld_err, params_.kld_z,
                                  params_.min_particles, params_.max_particles);
    }
    if (poses_.size() > bound) break;
    const std::size_t j = poses_.size();
    poses_.push_back(sample(next_poses_[j % n], j));
    kld_bins_.insert(mcl::kldBinKey(poses_.back()));
  }
  if (poses_.size() != n) resetToUniformWeights();
}

bool MclLocalizer::weigh(const LaserScan& scan) {
  if (!initialized()) {
    throw std::logic_error("MclLocalizer::weigh before initialisation");
  }
  if (sensor_.setScan(scan) == 0) {
    return false;
  }
  const std::size_t n = poses_.size();
  scan_log_likelihood_.resize(n);
  forEachParticle(
      n, [&](std::size_t i) { scan_log_likelihood_[i] = sensor_.logLikelihood(poses_[i]); });
  if (settling_) climbBestParticles();
  last_tempering_ = temperingExponent();
  const double beta = last_tempering_;
  // Before the weights change: the prior-weighted mean of the untempered likelihood, the
  // quantity Augmented MCL averages (a tempered one would change scale with β).
  const double log_mean_likelihood = beta == 1.0 ? 0.0 : logMeanLikelihood();
  for (std::size_t i = 0; i < n; ++i) log_weights_[i] += beta * scan_log_likelihood_[i];
  estimate_stale_ = true;

  const double max_log = *std::max_element(log_weights_.begin(), log_weights_.end());
  if (!std::isfinite(max_log)) {
    // Every particle explains the scan with probability zero: no information, as AMCL's
    // zero-total branch.
    resetToUniformWeights();
    return true;
  }
  double sum = 0.0;  // serial, in index order: deterministic
  for (std::size_t i = 0; i < n; ++i) {
    sum += std::exp(log_weights_[i] - max_log);
  }
  const double log_total = max_log + std::log(sum);
  for (std::size_t i = 0; i < n; ++i) {
    log_weights_[i] -= log_total;
    weights_[i] = std::exp(log_weights_[i]);
  }
  // The prior weights summed to one, so the total is the prior-weighted mean likelihood.
  last_log_mean_likelihood_ = beta == 1.0 ? log_total : log_mean_likelihood;
  updateRecoveryAverages(last_log_mean_likelihood_);
  return true;
}

bool MclLocalizer::scansStoppedFitting() {
  const bool watched = started_globally_ || params_.relocalize_from_prior;
  if (settling_ || !watched || params_.relocalize_drop == 0.0) {
    poor_fit_streak_ = 0;
    have_fit_baseline_ = false;
    return false;
  }
  const double per_beam = last_log_mean_likelihood_ / static_cast<double>(sensor_.beamCount());
  if (!have_fit_baseline_) {
    fit_baseline_ = per_beam;
    have_fit_baseline_ = true;
    return false;
  }
  if (per_beam < fit_baseline_ - params_.relocalize_drop) {
    // Poorly fitting scans do not move the baseline; they count only when the map rules
    // the belief out (readings through walls), not when the sensor is covered.
    if (contradictsTheMap()) ++poor_fit_streak_;
  } else {
    poor_fit_streak_ = 0;
    fit_baseline_ = (1.0 - kFitBaselineRate) * fit_baseline_ + kFitBaselineRate * per_beam;
  }
  return poor_fit_streak_ >= params_.relocalize_after;
}

void MclLocalizer::climbBestParticles() {
  (void)climbBest(poses_, log_weights_, scan_log_likelihood_,
                  std::min(params_.global_climb_particles, poses_.size()));
}

double MclLocalizer::climbBest(std::span<Pose2D> poses, std::span<const double> log_prior,
                               std::span<double> log_likelihood, std::size_t m) {
  const std::size_t n = poses.size();
  double best = -std::numeric_limits<double>::infinity();
  if (m == 0) {
    for (const double ll : log_likelihood) best = std::max(best, ll);
    return best;
  }
  // The m particles of the highest posterior (prior weight times likelihood), ties to
  // the lower index: a strict order, so the same set for any thread count.
  indices_.resize(n);
  std::iota(indices_.begin(), indices_.end(), std::size_t{0});
  const auto better = [&](std::size_t a, std::size_t b) {
    const double pa = log_prior[a] + log_likelihood[a];
    const double pb = log_prior[b] + log_likelihood[b];
    return pa > pb || (pa == pb && a < b);
  };
  std::nth_element(indices_.begin(), indices_.begin() + static_cast<std::ptrdiff_t>(m - 1),
                   indices_.end(), better);
  forEachParticle(m, [&](std::size_t k) {
    const std::size_t i = indices_[k];
    const mcl::ClimbedPose climbed = mcl::climbLikelihood(sensor_, poses[i], log_likelihood[i]);
    poses[i] = climbed.pose;
    log_likelihood[i] = climbed.log_likelihood;
  });
  for (const double ll : log_likelihood) best = std::max(best, ll);
  return best;
}

bool MclLocalizer::searchFitsClearlyBetter() {
  ++relocalization_searches_;
  if (params_.global_climb_particles == 0) return true;  // nothing to compare: start over
  const std::size_t beams = sensor_.beamCount();
  const std::size_t m = params_.global_climb_particles;
  // The belief's best explanation of this scan, climbed: a filter that a long stride has
  // only thrown off (not a kidnap) finds its fit again here.
  next_poses_.assign(poses_.begin(), poses_.end());
  search_log_likelihood_.assign(scan_log_likelihood_.begin(), scan_log_likelihood_.end());
  // log_weights_ already hold this scan (the posterior): the weights before it, up to a
  // constant, are the posterior less the scan's likelihood, so that the ranking is by
  // posterior (prior + likelihood), with the likelihood counted once.
  ranking_log_prior_.resize(poses_.size());
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    ranking_log_prior_[i] = log_weights_[i] - scan_log_likelihood_[i];
  }
  const double belief = climbBest(next_poses_, ranking_log_prior_, search_log_likelihood_,
                                  std::min(m, poses_.size()));
  // The search a global start would begin with (the same draws as the next
  // initializeGlobal), its best particles climbed the same way.
  drawGlobalStart(epoch_, next_poses_);
  const std::size_t n = next_poses_.size();
  search_log_likelihood_.resize(n);
  forEachParticle(
      n, [&](std::size_t i) { search_log_likelihood_[i] = sensor_.logLikelihood(next_poses_[i]); });
  ranking_log_prior_.assign(n, 0.0);
  const double search =
      climbBest(next_poses_, ranking_log_prior_, search_log_likelihood_, std::min(m, n));
  return search > belief + params_.relocalize_margin * static_cast<double>(beams);
}

bool MclLocalizer::contradictsTheMap() const {
  if (params_.relocalize_through_share == 0.0) return true;
  // The posterior's mode: the belief's best explanation of this scan (first on ties).
  const auto best = std::max_element(log_weights_.begin(), log_weights_.end());
  const Pose2D& pose = poses_[static_cast<std::size_t>(best - log_weights_.begin())];
  const double through = static_cast<double>(sensor_.beamsThroughWalls(pose, kThroughWallMargin));
  return through >= params_.relocalize_through_share * static_cast<double>(sensor_.beamCount());
}

void MclLocalizer::resample() {
  if (!initialized()) {
    throw std::logic_error("MclLocalizer::resample before initialisation");
  }
  const std::uint64_t e = epoch_++;
  cumulative_.resize(weights_.size());
  std::partial_sum(weights_.begin(), weights_.end(), cumulative_.begin());
  guide_.build(cumulative_);

  const double w_diff = recoveryProbability();
  last_recovery_probability_ = w_diff;
  const std::size_t n_new = kldResampleSize(w_diff, e);
  const std::size_t n_random = recovery_poses_.size();
  const std::size_t n_drawn = n_new - n_random;

  indices_.resize(n_drawn);
  mcl::systematicResample(cumulative_, n_drawn,
                          rng_.stream(e, RngStream::ResampleDraw).at(0).uniform(0), indices_);
  next_poses_.resize(n_new);
  for (std::size_t j = 0; j < n_drawn; ++j) {
    next_poses_[j] = poses_[indices_[j]];
  }
  std::copy(recovery_poses_.begin(), recovery_poses_.end(),
            next_poses_.begin() + static_cast<std::ptrdiff_t>(n_drawn));
  std::swap(poses_, next_poses_);

  resetToUniformWeights();
  // AMCL resets the averages after injecting, "to avoid spiraling off into complete
  // randomness".
  if (w_diff > 0.0) {
    resetRecoveryAverages();
  }
  weighings_since_resample_ = 0;
  estimate_stale_ = true;
}

std::size_t MclLocalizer::kldResampleSize(double recovery_probability, std::uint64_t e) {
  // AMCL's loop: draw particles one by one and stop once the count exceeds the KLD bound
  // of the bins the new set occupies. Only the count is kept; the set itself is then drawn
  // by systematic resampling, which cannot stop early without bias.
  kld_bins_.clear();
  recovery_poses_.clear();
  const mcl::StreamDraws coins = rng_.stream(e, RngStream::RecoveryCoin);
  const mcl::StreamDraws random_poses = rng_.stream(e, RngStream::RecoveryPose);
  const double u0 = rng_.stream(e, RngStream::ResampleSize).at(0).uniform(0);
  // A settling global start keeps its size; KLD sizes the set once it has settled.
  const bool keep_size = settling_ && params_.global_particles > 0;
  const std::size_t min_size = keep_size ? params_.global_particles : params_.min_particles;
  const std::size_t max_size = keep_size ? params_.global_particles : params_.max_particles;
  std::size_t bins_at_bound = 0;  // the bound only changes when the bin count does
  std::size_t bound = max_size;
  std::size_t n = 0;
  while (n < max_size) {
    const std::size_t j = n;
    Pose2D pose;
    if (recovery_probability > 0.0 && coins.at(j).uniform(0) < recovery_probability) {
      const mcl::IndexDraws d = random_poses.at(j);
      pose = free_space_.sample(d.uniform(0), d.uniform(1), d.uniform(2), d.uniform(3));
      recovery_poses_.push_back(pose);
    } else {
      double u = u0 + static_cast<double>(j) * kGoldenFraction;
      u -= std::floor(u);
      pose = poses_[guide_.draw(u)];
    }
    kld_bins_.insert(mcl::kldBinKey(pose));
    ++n;
    if (kld_bins_.size() != bins_at_bound) {
      bins_at_bound = kld_bins_.size();
      bound =
          mcl::kldSampleBound(bins_at_bound, params_.kld_err, params_.kld_z, min_size, max_size);
    }
    if (n > bound) {
      break;
    }
  }
  return n;
}

namespace {

// log Σ exp(a_i + β b_i), serial in index order (deterministic); -inf when every term is.
double logSumExp(std::span<const double> a, std::span<const double> b, double beta) {
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, a[i] + beta * b[i]);
  if (!std::isfinite(m)) return m;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::exp(a[i] + beta * b[i] - m);
  return m + std::log(sum);
}

// Effective sample share of the weights exp(lw_i + β ℓ_i), 1/n·(Σv)²/Σv², in logs.
double effectiveShare(std::span<const double> log_prior, std::span<const double> log_lik,
                      double beta) {
  const std::size_t n = log_prior.size();
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) m = std::max(m, log_prior[i] + beta * log_lik[i]);
  if (!std::isfinite(m)) return 0.0;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::exp(log_prior[i] + beta * log_lik[i] - m);
    sum += v;
    sum_sq += v * v;
  }
  return sum * sum / sum_sq / static_cast<double>(n);
}

}  // namespace

double MclLocalizer::logMeanLikelihood() const {
  return logSumExp(log_weights_, scan_log_likelihood_, 1.0);
}

double MclLocalizer::temperingExponent() const {
  if (!settling_ || params_.global_tempering_ess == 0.0) return 1.0;
  const std::span<const double> prior = log_weights_;
  const std::span<const double> lik = scan_log_likelihood_;
  const double target = params_.global_tempering_ess * effectiveShare(prior, lik, 0.0);
  if (effectiveShare(prior, lik, 1.0) >= target) return 1.0;
  double lo = 0.0;  // effectiveShare(lo) >= target
  double hi = 1.0;  // effectiveShare(hi) < target
  for (int k = 0; k < kTemperingBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (effectiveShare(prior, lik, mid) >= target ? lo : hi) = mid;
  }
  return lo;
}

void MclLocalizer::trackSettling() {
  const bool one_place = estimate().confidence >= kSettledShare;
  settled_updates_ = one_place ? settled_updates_ + 1 : 0;
  if (settled_updates_ >= params_.global_settle_updates) settling_ = false;
}

void MclLocalizer::resetToUniformWeights() {
  const std::size_t n = poses_.size();
  log_weights_.assign(n, -std::log(static_cast<double>(n)));
  weights_.assign(n, 1.0 / static_cast<double>(n));
}

void MclLocalizer::resetRecoveryAverages() {
  have_averages_ = false;
  log_w_slow_ = 0.0;
  log_w_fast_ = 0.0;
}

void MclLocalizer::updateRecoveryAverages(double log_mean_likelihood) {
  const double alpha_slow = params_.recovery_alpha_slow;
  const double alpha_fast = params_.recovery_alpha_fast;
  if (alpha_slow == 0.0 && alpha_fast == 0.0) {
    return;
  }
  if (!have_averages_) {
    // AMCL seeds both averages with the first mean it sees.
    log_w_slow_ = log_w_fast_ = log_mean_likelihood;
    have_averages_ = true;
    return;
  }
  log_w_slow_ = logMix(log_w_slow_, log_mean_likelihood, alpha_slow);
  log_w_fast_ = logMix(log_w_fast_, log_mean_likelihood, alpha_fast);
}

double MclLocalizer::recoveryProbability() const {
  if (!have_averages_) {
    return 0.0;
  }
  return std::max(0.0, 1.0 - std::exp(log_w_fast_ - log_w_slow_));
}

void MclLocalizer::computeEstimate() const {
  estimate_ = clusterer_.heaviestCluster(poses_, weights_);
  estimate_stale_ = false;
}

PoseEstimate MclLocalizer::estimate() const {
  if (!initialized()) {
    return PoseEstimate{};
  }
  if (estimate_stale_) {
    computeEstimate();
  }
  return estimate_;
}

std::size_t MclLocalizer::clusterCount() const {
  if (!initialized()) {
    return 0;
  }
  if (estimate_stale_) {
    computeEstimate();
  }
  return clusterer_.clusterCount();
}

}  // namespace bioloc
