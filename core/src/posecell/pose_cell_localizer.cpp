#include "bioloc/core/posecell/pose_cell_localizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/core/posecell/activity_init.hpp"

namespace bioloc {

PoseCellLocalizer::PoseCellLocalizer(SharedLikelihoodGrid observation_grid,
                                     SharedLikelihoodGrid refinement_field,
                                     const Grid2D<std::uint8_t>& free_mask,
                                     const PoseCellParams& params)
    : network_(std::move(observation_grid), params), refiner_(std::move(refinement_field)) {
  free_cells_ = posecell::freeCells(network_.geometry(), free_mask);
  free_count_ = static_cast<std::size_t>(std::count(free_cells_.begin(), free_cells_.end(), 1));
  if (free_count_ == 0) {
    throw ConfigError("pose-cell localizer: the free mask has no free cell inside the map");
  }
}

void PoseCellLocalizer::initializeGlobal() {
  dead_ = false;
  network_.startGlobal(free_cells_);
  initialized_ = true;
  refreshEstimate();
}

void PoseCellLocalizer::initializeGaussian(const Pose2D& mean, double sigma_xy,
                                           double sigma_theta) {
  checkGaussianPrior(mean, sigma_xy, sigma_theta);
  network_.initializeGaussian(mean, sigma_xy, sigma_theta);
  initialized_ = true;
  dead_ = false;
  // A mean off the map leaves nothing to track: fall back to a global start.
  if (network_.empty()) {
    network_.startGlobal(free_cells_);
  }
  refreshEstimate();
}

void PoseCellLocalizer::reinitialize(const char* reason) {
  poor_fit_streak_ = 0;  // the restarted belief is judged on its own scans
  if (!network_.params().reinitialize_when_dead) {
    // Left empty on purpose: count the death once, not every update while it lasts.
    if (!dead_) ++reinitializations_;
    if (!dead_) last_reinitialization_ = ReinitializationEvent{updates_, reason};
    dead_ = true;
    return;
  }
  ++reinitializations_;
  last_reinitialization_ = ReinitializationEvent{updates_, reason};
  network_.startGlobal(free_cells_);
}

void PoseCellLocalizer::refreshEstimate() {
  const posecell::PacketEstimate& packet = network_.estimatePacket();
  if (packet.valid) adoptPacket(packet);  // else keep the last estimate
}

void PoseCellLocalizer::adoptPacket(const posecell::PacketEstimate& packet) {
  raw_.pose = packet.pose;
  raw_.covariance = packet.covariance;
  raw_.confidence = packet.confidence;
  raw_.hypotheses = packet.heaviest;
  output_ = raw_;
  refinement_ = posecell::RefinementResult{};
  refinement_.pose = raw_.pose;
}

PoseEstimate PoseCellLocalizer::update(const Pose2D& motion, const LaserScan& scan) {
  if (!initialized_) initializeGlobal();
  ++updates_;
  const posecell::ObservationOutcome outcome = network_.step(motion, &scan);
  timings_ = network_.timings();
  fit_ = 0.0;
  if (network_.empty()) {
    reinitialize(outcome.activity_died ? "the scan matched nowhere (all activity died)"
                                       : "all activity decayed");
    refreshEstimate();
    consultViewCells(scan);
    return output_;
  }
  adoptPacket(network_.lastPacket());
  const PoseCellParams& p = network_.params();
  if (p.refinement) {
    const auto start = std::chrono::steady_clock::now();
    refinement_ = refiner_.refine(raw_.pose, scan, p.max_beams, p.refinement_iterations,
                                  p.refinement_gate_xy, p.refinement_gate_theta);
    if (refinement_.accepted) {
      output_.pose = refinement_.pose;
      if (!output_.hypotheses.empty()) output_.hypotheses.front().pose = refinement_.pose;
    }
    fit_ = refinement_.accepted ? refinement_.final_score : refinement_.start_score;
    timings_.refinement_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    timings_.total_ms += timings_.refinement_ms;
  }
  consultViewCells(scan);
  relocalizeFromMap(scan);
  return output_;
}

namespace {

// A place within this of a held hypothesis is that hypothesis (the status monitor's
// merge_distance and merge_angle).
constexpr double kHeldPlaceDistance = 0.5;
constexpr double kHeldPlaceAngle = 0.5;

}  // namespace

double PoseCellLocalizer::fitAtOutput(const LaserScan& scan) {
  // Zero iterations: only the fit at the output pose is wanted.
  return refiner_.refine(output_.pose, scan, network_.params().max_beams, 0, 0.0, 0.0).start_score;
}

void PoseCellLocalizer::relocalizeFromMap(const LaserScan& scan) {
  const PoseCellParams& p = network_.params();
  if (p.relocalize_places == 0 || !(p.relocalize_below_fit > 0.0)) return;
  if (!p.refinement && !view_cells_) fit_ = fitAtOutput(scan);
  poor_fit_streak_ = fit_ < p.relocalize_below_fit ? poor_fit_streak_ + 1 : 0;
  if (poor_fit_streak_ < p.relocalize_after) return;
  poor_fit_streak_ = 0;
  ++map_searches_;
  const std::vector<PoseCellNetwork::FittingPlace> places = network_.searchPlaces(
      scan, free_cells_, p.relocalize_places, kHeldPlaceDistance, kHeldPlaceAngle);
  if (places.empty()) return;
  const double best = places.front().score;
  for (const PoseCellNetwork::FittingPlace& place : places) {
    const bool held =
        std::any_of(output_.hypotheses.begin(), output_.hypotheses.end(), [&](const Hypothesis& h) {
          return samePlace(h.pose, place.pose, kHeldPlaceDistance, kHeldPlaceAngle);
        });
    if (held || !(best > 0.0)) continue;
    network_.inject(place.pose,
                    p.relocalize_energy * std::pow(place.score / best, p.observation_gamma));
    ++map_search_injections_;
  }
}

void PoseCellLocalizer::consultViewCells(const LaserScan& scan) {
  if (!view_cells_) return;
  const auto start = std::chrono::steady_clock::now();
  const PoseCellParams& p = network_.params();
  if (!p.refinement) fit_ = fitAtOutput(scan);
  for (const ViewCellInjection& injection : view_cells_->observe(scan, output_, fit_, updates_)) {
    network_.inject(injection.pose, injection.energy);
  }
  dead_ = dead_ && network_.empty();
  timings_.view_cells_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  timings_.total_ms += timings_.view_cells_ms;
}

PoseEstimate PoseCellLocalizer::estimate() const { return output_; }

PoseEstimate PoseCellLocalizer::rawEstimate() const { return raw_; }

void PoseCellLocalizer::attachViewCells(std::unique_ptr<ViewCellRelocalizer> view_cells) {
  view_cells_ = std::move(view_cells);
}

const std::vector<ViewCellInjection>& PoseCellLocalizer::lastInjections() const {
  static const std::vector<ViewCellInjection> kNone;
  return view_cells_ ? view_cells_->lastInjections() : kNone;
}

void PoseCellLocalizer::inject(const Pose2D& pose, double energy) {
  network_.inject(pose, energy);
  initialized_ = true;
  dead_ = network_.empty();
}

}  // namespace bioloc
