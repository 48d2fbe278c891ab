#include "bioloc/core/posecell/pose_cell_network.hpp"

#include <chrono>
#include <utility>

#include "bioloc/core/posecell/activity_init.hpp"
#include "bioloc/core/posecell/detail/activity_ops.hpp"

#include "activity_cap.hpp"
#include "step_input_check.hpp"

namespace bioloc {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point& start) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - start).count();
  start = now;
  return ms;
}

}  // namespace

PoseCellNetwork::PoseCellNetwork(SharedLikelihoodGrid observation_grid,
                                 const PoseCellParams& params)
    : params_(params) {
  validate(params_);
  geometry_ = posecell::PoseCellGeometry::covering(observation_grid->geometry(),
                                                   params_.cell_size_xy, params_.cell_size_theta);
  field_.reset(geometry_);
  work_a_.reset(geometry_);
  work_b_.reset(geometry_);
  observation_ = posecell::ObservationModel(std::move(observation_grid), geometry_);
  excitation_ =
      posecell::GaussianSpread(geometry_, params_.excitation_sigma_xy,
                               params_.excitation_sigma_theta, params_.excitation_coefficient,
                               params_.kernel_truncation_sigmas, posecell::SpreadSign::kExcite);
  inhibition_ =
      posecell::GaussianSpread(geometry_, params_.inhibition_sigma_xy,
                               params_.inhibition_sigma_theta, params_.inhibition_coefficient,
                               params_.kernel_truncation_sigmas, posecell::SpreadSign::kInhibit);
}

void PoseCellNetwork::initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) {
  posecell::initializeGaussianActivity(field_, mean, sigma_xy, sigma_theta, params_.init_samples,
                                       params_.seed);
}

std::size_t PoseCellNetwork::initializeUniform(const std::vector<std::uint8_t>& free_cells) {
  return posecell::initializeUniformActivity(field_, free_cells);
}

void PoseCellNetwork::inject(const Pose2D& pose, double energy) {
  posecell::injectActivity(field_, pose, energy);
}

void PoseCellNetwork::integratePath(const Pose2D& motion) {
  path_integrator_.apply(motion, field_, work_a_, workspace_);
}

posecell::ObservationOutcome PoseCellNetwork::observe(const LaserScan& scan) {
  return observation_.apply(scan, params_.observation_gamma, params_.max_beams, field_);
}

void PoseCellNetwork::excite() { excitation_.apply(field_, work_a_, work_b_, workspace_); }

void PoseCellNetwork::inhibit() { inhibition_.apply(field_, work_a_, work_b_, workspace_); }

void PoseCellNetwork::inhibitGlobally() {
  const auto s = static_cast<float>(params_.global_inhibition);
  const float threshold = params_.global_inhibition_relative ? s * field_.maxValue() : s;
  posecell::inhibitGlobally(field_, threshold, workspace_);
}

double PoseCellNetwork::normalize() { return posecell::normalizeActivity(field_); }

void PoseCellNetwork::prune() {
  posecell::pruneActivity(field_, static_cast<float>(params_.prune_fraction), workspace_);
  posecell::capActiveCells(field_, params_.max_active_cells, workspace_);
}

const posecell::PacketEstimate& PoseCellNetwork::estimatePacket() {
  packet_ = estimator_.estimate(field_, static_cast<float>(params_.packet_threshold_fraction));
  return packet_;
}

posecell::ObservationOutcome PoseCellNetwork::step(const Pose2D& motion, const LaserScan* scan) {
  const posecell::CheckedStepInput input = posecell::checkStepInput(motion, scan, field_);
  timings_ = PoseCellStageTimings{};
  const Clock::time_point begin = Clock::now();
  Clock::time_point t = begin;
  posecell::ObservationOutcome outcome;
  integratePath(input.motion);
  timings_.path_integration_ms = millisecondsSince(t);
  if (input.scan != nullptr) outcome = observe(*input.scan);
  timings_.observation_ms = millisecondsSince(t);
  if (!empty()) {
    excite();
    timings_.excitation_ms = millisecondsSince(t);
    inhibit();
    timings_.inhibition_ms = millisecondsSince(t);
    inhibitGlobally();
    timings_.global_inhibition_ms = millisecondsSince(t);
    normalize();
    timings_.normalization_ms = millisecondsSince(t);
    prune();
    timings_.pruning_ms = millisecondsSince(t);
  }
  estimatePacket();
  timings_.estimate_ms = millisecondsSince(t);
  timings_.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
  return outcome;
}

}  // namespace bioloc
