#include "bioloc/core/viewcells/view_cell_relocalizer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc {

ViewCellRelocalizer::ViewCellRelocalizer(std::shared_ptr<ViewCells> cells,
                                         std::shared_ptr<const LandmarkExtractor> extractor,
                                         const ViewCellParams& params)
    : cells_(std::move(cells)), extractor_(std::move(extractor)), params_(params) {
  validate(params_);
  if (!cells_ || !extractor_) {
    throw ConfigError("view cells: a store and a landmark extractor are both needed");
  }
  injections_.reserve(params_.max_injections);
}

bool ViewCellRelocalizer::isKnownHypothesis(const Pose2D& pose,
                                            const PoseEstimate& estimate) const {
  if (!(params_.known_hypothesis_distance > 0.0)) return false;
  // Two matches of one scan that land on the same place count once, too.
  const auto near = [&](const Pose2D& other) {
    return samePlace(pose, other, params_.known_hypothesis_distance,
                     params_.known_hypothesis_angle);
  };
  for (const Hypothesis& h : estimate.hypotheses) {
    if (near(h.pose)) return true;
  }
  for (const ViewCellInjection& injection : injections_) {
    if (near(injection.pose)) return true;
  }
  return false;
}

const std::vector<ViewCellInjection>& ViewCellRelocalizer::observe(const LaserScan& scan,
                                                                   const PoseEstimate& estimate,
                                                                   double fit, std::size_t update) {
  injections_.clear();
  if (!params_.enabled) return injections_;
  const bool uncertain =
      estimate.confidence < params_.inject_below_confidence || fit < params_.inject_below_fit;
  const bool may_register = params_.register_during_localization &&
                            estimate.confidence >= params_.register_min_confidence &&
                            fit >= params_.inject_below_fit;
  if (!uncertain && !may_register) return injections_;

  const Landmark landmark = extractor_->extract(scan);
  ++stats_.extractions;
  if (!uncertain) {
    if (cells_->tryRegister(estimate.pose, landmark)) ++stats_.registrations;
    return injections_;
  }
  const std::vector<ViewCellMatch> matches = cells_->match(landmark);
  if (!matches.empty()) ++stats_.recognitions;
  for (const ViewCellMatch& m : matches) {
    if (injections_.size() == params_.max_injections) break;
    if (isKnownHypothesis(m.hypothesis, estimate)) continue;
    injections_.push_back(ViewCellInjection{update, scan.stamp, m.id, m.hypothesis,
                                            params_.injection_energy * m.score, m.score});
  }
  stats_.injections += injections_.size();
  return injections_;
}

}  // namespace bioloc
