#include "bioloc/core/viewcells/view_cells.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bioloc {

ViewCells::ViewCells(const ViewCellParams& params) : matcher_(params) {}

std::size_t ViewCells::add(const Pose2D& pose, const Landmark& landmark) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    throw std::invalid_argument("view cell pose is not finite");
  }
  PreparedLandmark prepared(landmark, params());
  ViewCell cell;
  cell.id = cells_.size();
  cell.pose = {pose.x, pose.y, normalizeAngle(pose.theta)};
  cell.landmark.corners.reserve(prepared.size());
  for (std::size_t i = 0; i < prepared.size(); ++i) {
    cell.landmark.corners.emplace_back(prepared.x()[i], prepared.y()[i]);
  }
  cell.signature = computeSignature(cell.landmark, params().signature_max_distance);
  cells_.push_back(std::move(cell));
  prepared_.push_back(std::move(prepared));
  return cells_.back().id;
}

std::optional<std::size_t> ViewCells::tryRegister(const Pose2D& pose, const Landmark& landmark) {
  const ViewCellParams& p = params();
  const auto finite_corners = static_cast<std::size_t>(
      std::count_if(landmark.corners.begin(), landmark.corners.end(),
                    [](const Eigen::Vector2f& c) { return c.allFinite(); }));
  if (finite_corners < p.min_corners) {
    return std::nullopt;
  }
  if (!cells_.empty()) {
    const Pose2D& last = cells_.back().pose;
    const double moved = std::hypot(pose.x - last.x, pose.y - last.y);
    const double turned = std::abs(normalizeAngle(pose.theta - last.theta));
    if (moved < p.registration_spacing && turned < p.registration_turn) {
      return std::nullopt;
    }
    // Familiar means recognised *here*: in a building of repeated corridors a landmark also
    // matches look-alike places elsewhere, and counting those would leave most of the
    // building without a view cell of its own.
    for (const ViewCellMatch& m : match(landmark)) {
      const double off = std::hypot(m.hypothesis.x - pose.x, m.hypothesis.y - pose.y);
      const double turn = std::abs(normalizeAngle(m.hypothesis.theta - pose.theta));
      if (off < p.registration_spacing && turn < p.registration_turn) return std::nullopt;
    }
  }
  return add(pose, landmark);
}

std::vector<ViewCellMatch> ViewCells::match(const Landmark& landmark) const {
  std::vector<ViewCellMatch> matches;
  match(landmark, matches);
  return matches;
}

void ViewCells::match(const Landmark& landmark, std::vector<ViewCellMatch>& matches) const {
  matches.clear();
  const ViewCellParams& p = params();
  scratch_.query.assign(landmark, p);
  if (cells_.empty() || scratch_.query.size() < p.min_corners) {
    return;
  }
  const LandmarkSignature signature = computeSignature(landmark, p.signature_max_distance);
  std::vector<std::pair<double, std::size_t>>& ranking = scratch_.ranking;
  ranking.clear();
  for (std::size_t id = 0; id < cells_.size(); ++id) {
    if (prepared_[id].size() >= p.min_corners) {
      ranking.emplace_back(
          signatureDistance(signature, cells_[id].signature, p.signature_count_weight), id);
    }
  }
  // Pairs compare by (distance, id): a total order, so the short list is deterministic.
  const std::size_t verified = std::min(p.candidates, ranking.size());
  std::partial_sort(ranking.begin(), ranking.begin() + static_cast<std::ptrdiff_t>(verified),
                    ranking.end());
  for (std::size_t r = 0; r < verified; ++r) {
    const std::size_t id = ranking[r].second;
    const std::optional<LandmarkMatch> found =
        matcher_.match(scratch_.query, prepared_[id], id, scratch_.workspace);
    if (found) {
      matches.push_back({id, found->relative, compose(cells_[id].pose, found->relative),
                         found->score, found->inliers});
    }
  }
  std::sort(matches.begin(), matches.end(), [](const ViewCellMatch& a, const ViewCellMatch& b) {
    return a.score != b.score ? a.score > b.score : a.id < b.id;
  });
}

}  // namespace bioloc
