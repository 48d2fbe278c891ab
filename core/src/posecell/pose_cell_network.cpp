#include "bioloc/core/posecell/pose_cell_network.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>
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
  global_pending_ = false;
  posecell::initializeGaussianActivity(field_, mean, sigma_xy, sigma_theta, params_.init_samples,
                                       params_.seed);
}

std::size_t PoseCellNetwork::initializeUniform(const std::vector<std::uint8_t>& free_cells) {
  global_pending_ = false;
  return posecell::initializeUniformActivity(field_, free_cells);
}

std::size_t PoseCellNetwork::startGlobal(const std::vector<std::uint8_t>& free_cells) {
  const auto free_xy =
      static_cast<std::size_t>(std::count(free_cells.begin(), free_cells.end(), std::uint8_t{1}));
  if (params_.global_start_floor == 0.0 ||
      free_xy * static_cast<std::size_t>(geometry_.ntheta) <= params_.global_start_search_above) {
    return initializeUniform(free_cells);
  }
  prepareSearch(free_cells);
  field_.clear();
  const std::size_t count =
      global_search_.freeCellsXY() * static_cast<std::size_t>(geometry_.ntheta);
  global_pending_ = count != 0;
  pending_cells_ = count;
  // The value initializeUniformActivity() gives every free cell.
  uniform_value_ = count == 0 ? 0.0f : static_cast<float>(1.0 / static_cast<double>(count));
  return count;
}

double PoseCellNetwork::searchRatio() const {
  // (p / max p)^gamma >= floor  <=>  p >= floor^(1/gamma) max p.
  return std::pow(params_.global_start_floor, 1.0 / params_.observation_gamma);
}

void PoseCellNetwork::prepareSearch(const std::vector<std::uint8_t>& free_cells) {
  if (!global_search_ready_) {
    global_search_ = posecell::GlobalStartSearch(observation_.grid(), observation_, geometry_);
    global_search_ready_ = true;
  }
  global_search_.setFreeCells(free_cells);
  search_has_free_cells_ = true;
}

std::vector<PoseCellNetwork::FittingPlace> PoseCellNetwork::searchPlaces(
    const LaserScan& scan, const std::vector<std::uint8_t>& free_cells, std::size_t max_places,
    double distance, double angle) {
  // The localizer's free cells never change, so they are set once.
  if (!search_has_free_cells_) prepareSearch(free_cells);
  std::vector<FittingPlace> places;
  std::vector<posecell::ScoredCell> ranked;
  const double ratio = searchRatio();
  if (max_places == 0 ||
      !global_search_.run(observation_, scan, params_.max_beams, ratio, kSearchCells, ranked)) {
    return places;
  }
  // Best first; ties in (theta, y, x) order, a total order, so the list is deterministic.
  std::sort(ranked.begin(), ranked.end(),
            [](const posecell::ScoredCell& a, const posecell::ScoredCell& b) {
              return std::tie(b.score, a.itheta, a.iy, a.ix) <
                     std::tie(a.score, b.itheta, b.iy, b.ix);
            });
  for (const posecell::ScoredCell& c : ranked) {
    const Pose2D pose = geometry_.centerPose(c.ix, c.iy, c.itheta);
    const bool known = std::any_of(places.begin(), places.end(), [&](const FittingPlace& p) {
      return samePlace(p.pose, pose, distance, angle);
    });
    if (known) continue;
    places.push_back({pose, static_cast<double>(c.score)});
    if (places.size() == max_places) break;
  }
  return places;
}

posecell::ObservationOutcome PoseCellNetwork::observeGlobalStart(const LaserScan& scan) {
  const double ratio = searchRatio();
  if (!global_search_.run(observation_, scan, params_.max_beams, ratio, params_.max_active_cells,
                          kept_)) {
    // No usable beam: the belief stays pending, the field unchanged.
    return observation_.apply(scan, params_.observation_gamma, params_.max_beams, field_);
  }
  global_start_stats_ = global_search_.stats();
  global_pending_ = false;
  seeds_.clear();
  for (const posecell::ScoredCell& c : kept_) seeds_.push_back({c.ix, c.iy, c.itheta});
  posecell::seedActivity(field_, seeds_, uniform_value_);
  // The ordinary update on the kept cells: the values a full global start gives them.
  posecell::ObservationOutcome outcome =
      observation_.apply(scan, params_.observation_gamma, params_.max_beams, field_);
  if (kept_.empty() && field_.empty()) outcome.activity_died = true;
  return outcome;
}

void PoseCellNetwork::inject(const Pose2D& pose, double energy) {
  posecell::injectActivity(field_, pose, energy);
}

void PoseCellNetwork::integratePath(const Pose2D& motion) {
  path_integrator_.apply(motion, field_, work_a_, workspace_);
}

posecell::ObservationOutcome PoseCellNetwork::observe(const LaserScan& scan) {
  if (global_pending_) return observeGlobalStart(scan);
  return observation_.apply(scan, params_.observation_gamma, params_.max_beams, field_);
}

void PoseCellNetwork::excite() { excitation_.apply(field_, work_a_, work_b_, workspace_); }

void PoseCellNetwork::inhibit() { inhibition_.apply(field_, work_a_, work_b_, workspace_); }

void PoseCellNetwork::inhibitGlobally() {
  const auto s = static_cast<float>(params_.global_inhibition);
  if (params_.global_inhibition_relative && params_.global_inhibition_reach > 0) {
    posecell::inhibitRegionally(field_, s, params_.global_inhibition_reach,
                                static_cast<float>(params_.global_inhibition_floor), workspace_);
    return;
  }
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
  if (input.scan != nullptr) {
    outcome = observe(*input.scan);
  }
  timings_.observation_ms = millisecondsSince(t);
  if (!field_.empty()) {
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
