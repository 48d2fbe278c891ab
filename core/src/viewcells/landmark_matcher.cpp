#include "bioloc/core/viewcells/landmark_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "bioloc/core/mcl/counter_rng.hpp"

namespace bioloc {

namespace {

// Each round re-associates the corners and refits. The RANSAC start is already within
// inlier_distance, so the association settles after one or two rounds.
constexpr int kRefinementRounds = 3;

// s = R(θ) q + t, with (c, s) = (cos θ, sin θ).
template <typename Real>
struct Rigid {
  Real c = 1;
  Real s = 0;
  Real tx = 0;
  Real ty = 0;
  [[nodiscard]] Real applyX(Real x, Real y) const { return c * x - s * y + tx; }
  [[nodiscard]] Real applyY(Real x, Real y) const { return s * x + c * y + ty; }
};

// The transform taking the query segment (qa, qb) onto the stored segment (sa, sb): the
// rotation between their directions, the translation between their midpoints.
Rigid<float> fromSegments(float qax, float qay, float qbx, float qby, float sax, float say,
                          float sbx, float sby) {
  const float qvx = qbx - qax;
  const float qvy = qby - qay;
  const float svx = sbx - sax;
  const float svy = sby - say;
  const float dot = qvx * svx + qvy * svy;
  const float cross = qvx * svy - qvy * svx;
  // Both segments are at least min_pair_distance > 0 long, so the norm is positive.
  const float norm = std::sqrt(dot * dot + cross * cross);
  Rigid<float> t;
  t.c = dot / norm;
  t.s = cross / norm;
  const float qmx = 0.5F * (qax + qbx);
  const float qmy = 0.5F * (qay + qby);
  t.tx = 0.5F * (sax + sbx) - (t.c * qmx - t.s * qmy);
  t.ty = 0.5F * (say + sby) - (t.s * qmx + t.c * qmy);
  return t;
}

// Stored corners within the radius of (px, py). A branch-free count, so the compiler
// vectorizes it; the hot loops only need to know whether there is any.
std::size_t countWithin(float px, float py, const PreparedLandmark& stored, float radius_squared) {
  const float* xs = stored.x().data();
  const float* ys = stored.y().data();
  std::size_t count = 0;
  for (std::size_t k = 0; k < stored.size(); ++k) {
    const float dx = xs[k] - px;
    const float dy = ys[k] - py;
    count += dx * dx + dy * dy <= radius_squared ? 1 : 0;
  }
  return count;
}

// Query corners within the radius of some stored corner under t. Stops early (returning
// fewer than target) once target is out of reach.
std::size_t countInliers(const Rigid<float>& t, const PreparedLandmark& query,
                         const PreparedLandmark& stored, float radius_squared, std::size_t target) {
  const std::size_t n = query.size();
  std::size_t hits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (hits + (n - i) < target) {
      return hits;
    }
    const float qx = query.x()[i];
    const float qy = query.y()[i];
    hits += countWithin(t.applyX(qx, qy), t.applyY(qx, qy), stored, radius_squared) > 0 ? 1 : 0;
  }
  return hits;
}

// One-to-one correspondences under t: each query corner claims its nearest stored corner
// within the radius; a stored corner claimed twice keeps the closer claimant (the lower
// index on a tie). Returns how many stored corners are claimed.
std::size_t associate(const Rigid<double>& t, const PreparedLandmark& query,
                      const PreparedLandmark& stored, double radius_squared,
                      MatcherWorkspace& workspace) {
  workspace.stored_owner.assign(stored.size(), -1);
  workspace.stored_residual.assign(stored.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < query.size(); ++i) {
    const double px = t.applyX(query.x()[i], query.y()[i]);
    const double py = t.applyY(query.x()[i], query.y()[i]);
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_k = 0;
    for (std::size_t k = 0; k < stored.size(); ++k) {
      const double dx = stored.x()[k] - px;
      const double dy = stored.y()[k] - py;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best) {
        best = d2;
        best_k = k;
      }
    }
    if (best <= radius_squared && best < workspace.stored_residual[best_k]) {
      workspace.stored_residual[best_k] = best;
      workspace.stored_owner[best_k] = static_cast<std::int32_t>(i);
    }
  }
  return static_cast<std::size_t>(std::count_if(workspace.stored_owner.begin(),
                                                workspace.stored_owner.end(),
                                                [](std::int32_t owner) { return owner >= 0; }));
}

// Closed-form least squares (2D Procrustes) over the correspondences of the workspace.
Rigid<double> fitCorrespondences(const PreparedLandmark& query, const PreparedLandmark& stored,
                                 const MatcherWorkspace& workspace) {
  double qmx = 0.0;
  double qmy = 0.0;
  double smx = 0.0;
  double smy = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < stored.size(); ++k) {
    const std::int32_t i = workspace.stored_owner[k];
    if (i < 0) {
      continue;
    }
    qmx += query.x()[i];
    qmy += query.y()[i];
    smx += stored.x()[k];
    smy += stored.y()[k];
    ++n;
  }
  const double inv = 1.0 / static_cast<double>(n);
  qmx *= inv;
  qmy *= inv;
  smx *= inv;
  smy *= inv;
  // Maximize Σ s'·R q' = cos θ Σ (s'·q') + sin θ Σ (q' × s').
  double dot = 0.0;
  double cross = 0.0;
  for (std::size_t k = 0; k < stored.size(); ++k) {
    const std::int32_t i = workspace.stored_owner[k];
    if (i < 0) {
      continue;
    }
    const double qx = query.x()[i] - qmx;
    const double qy = query.y()[i] - qmy;
    const double sx = stored.x()[k] - smx;
    const double sy = stored.y()[k] - smy;
    dot += sx * qx + sy * qy;
    cross += qx * sy - qy * sx;
  }
  const double theta = std::atan2(cross, dot);
  Rigid<double> t;
  t.c = std::cos(theta);
  t.s = std::sin(theta);
  t.tx = smx - (t.c * qmx - t.s * qmy);
  t.ty = smy - (t.s * qmx + t.c * qmy);
  return t;
}

// Draws needed to hit, with probability `confidence`, a draw whose two corners and check
// corner are all inliers, when inliers make up `share` of the query corners.
std::size_t drawsNeeded(double share, double confidence, std::size_t cap) {
  const double hit = share * share * share;
  if (hit >= 1.0) {
    return 1;
  }
  if (hit <= 0.0) {
    return cap;
  }
  const double draws = std::ceil(std::log(1.0 - confidence) / std::log1p(-hit));
  return draws >= static_cast<double>(cap)
             ? cap
             : std::max<std::size_t>(1, static_cast<std::size_t>(draws));
}

std::size_t uniformIndex(const mcl::IndexDraws& draws, std::uint64_t draw, std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(draws.uniform(draw) * static_cast<double>(n)));
}

// The weakest acceptable match, in inliers: at least min_inliers and min_inlier_ratio of
// the smaller landmark's corners. The 1e-9 keeps e.g. 0.5 · 30 from rounding up to 16.
std::size_t requiredInliers(const ViewCellParams& p, std::size_t smaller) {
  return std::max(p.min_inliers, static_cast<std::size_t>(std::ceil(
                                     p.min_inlier_ratio * static_cast<double>(smaller) - 1e-9)));
}

struct Hypothesis {
  Rigid<float> transform;
  std::size_t inliers = 0;  // 0: none found
};

// RANSAC over corner pairs of equal length: each draw aligns a query pair with every stored
// pair of that length (both ways), screens it with one check corner, and counts inliers.
// The draw count shrinks as better hypotheses raise the inlier share.
Hypothesis bestHypothesis(const PreparedLandmark& query, const PreparedLandmark& stored,
                          const ViewCellParams& p, std::size_t required, std::uint64_t stream) {
  const std::size_t nq = query.size();
  const auto radius_squared = static_cast<float>(p.inlier_distance * p.inlier_distance);
  const auto tolerance = static_cast<float>(p.pair_distance_tolerance);
  const mcl::IndexDraws draws(mcl::splitMix64(p.seed) ^ mcl::splitMix64(~stream));
  const std::vector<CornerPair>& stored_pairs = stored.pairs();
  const std::vector<CornerPair>& query_pairs = query.pairs();

  std::size_t limit = drawsNeeded(static_cast<double>(required) / static_cast<double>(nq),
                                  p.ransac_confidence, p.ransac_iterations);
  Hypothesis best;
  for (std::size_t draw = 0; draw < limit; ++draw) {
    const CornerPair& qp = query_pairs[uniformIndex(draws, 2 * draw, query_pairs.size())];
    // The check corner: uniform over the query corners other than the pair's two.
    std::size_t check = uniformIndex(draws, 2 * draw + 1, nq - 2);
    check += check >= std::min(qp.first, qp.second) ? 1 : 0;
    check += check >= std::max(qp.first, qp.second) ? 1 : 0;
    const float qax = query.x()[qp.first];
    const float qay = query.y()[qp.first];
    const float qbx = query.x()[qp.second];
    const float qby = query.y()[qp.second];
    const float qcx = query.x()[check];
    const float qcy = query.y()[check];
    auto it = std::lower_bound(
        stored_pairs.begin(), stored_pairs.end(), qp.distance - tolerance,
        [](const CornerPair& pair, float distance) { return pair.distance < distance; });
    for (; it != stored_pairs.end() && it->distance <= qp.distance + tolerance; ++it) {
      for (int orientation = 0; orientation < 2; ++orientation) {
        const std::uint16_t sa = orientation == 0 ? it->first : it->second;
        const std::uint16_t sb = orientation == 0 ? it->second : it->first;
        const Rigid<float> t = fromSegments(qax, qay, qbx, qby, stored.x()[sa], stored.y()[sa],
                                            stored.x()[sb], stored.y()[sb]);
        if (countWithin(t.applyX(qcx, qcy), t.applyY(qcx, qcy), stored, radius_squared) == 0) {
          continue;
        }
        // Ties keep the earlier hypothesis; the refinement settles the fit.
        const std::size_t target = std::max(required, best.inliers + 1);
        const std::size_t hits = countInliers(t, query, stored, radius_squared, target);
        if (hits < target) {
          continue;
        }
        best = {t, hits};
        limit = std::min(limit, drawsNeeded(static_cast<double>(hits) / static_cast<double>(nq),
                                            p.ransac_confidence, p.ransac_iterations));
      }
    }
  }
  return best;
}

// Least-squares refinement of a hypothesis over re-associated corners, then its score:
// the inlier share of the smaller landmark times the fit of their residuals.
std::optional<LandmarkMatch> refineHypothesis(const Rigid<float>& best,
                                              const PreparedLandmark& query,
                                              const PreparedLandmark& stored,
                                              const ViewCellParams& p, std::size_t required,
                                              MatcherWorkspace& workspace) {
  const double radius_squared = p.inlier_distance * p.inlier_distance;
  Rigid<double> refined{best.c, best.s, best.tx, best.ty};
  for (int round = 0; round < kRefinementRounds; ++round) {
    if (associate(refined, query, stored, radius_squared, workspace) < 3) {
      return std::nullopt;
    }
    refined = fitCorrespondences(query, stored, workspace);
  }
  const std::size_t inliers = associate(refined, query, stored, radius_squared, workspace);
  if (inliers < required) {
    return std::nullopt;
  }
  double residual_sum = 0.0;
  for (std::size_t k = 0; k < stored.size(); ++k) {
    if (workspace.stored_owner[k] >= 0) {
      residual_sum += workspace.stored_residual[k];
    }
  }
  const std::size_t smaller = std::min(query.size(), stored.size());
  LandmarkMatch result;
  result.relative = {refined.tx, refined.ty, std::atan2(refined.s, refined.c)};
  result.inliers = inliers;
  result.rms = std::sqrt(residual_sum / static_cast<double>(inliers));
  const double fit = 1.0 - (result.rms * result.rms) / radius_squared;
  result.score =
      std::clamp(static_cast<double>(inliers) / static_cast<double>(smaller) * fit, 0.0, 1.0);
  return result;
}

}  // namespace

PreparedLandmark::PreparedLandmark(const Landmark& landmark, const ViewCellParams& params) {
  assign(landmark, params);
}

void PreparedLandmark::assign(const Landmark& landmark, const ViewCellParams& params) {
  x_.clear();
  y_.clear();
  pairs_.clear();
  for (const Eigen::Vector2f& corner : landmark.corners) {
    if (std::isfinite(corner.x()) && std::isfinite(corner.y())) {
      x_.push_back(corner.x());
      y_.push_back(corner.y());
    }
  }
  if (x_.size() > params.max_corners) {
    throw std::invalid_argument("landmark has " + std::to_string(x_.size()) +
                                " corners, more than max_corners (" +
                                std::to_string(params.max_corners) + ")");
  }
  // A zero-length pair has no direction, whatever min_pair_distance says.
  const double shortest = std::max(params.min_pair_distance, 1e-6);
  for (std::size_t i = 0; i < x_.size(); ++i) {
    for (std::size_t j = i + 1; j < x_.size(); ++j) {
      const double distance =
          std::hypot(static_cast<double>(x_[j]) - x_[i], static_cast<double>(y_[j]) - y_[i]);
      if (distance >= shortest) {
        pairs_.push_back({static_cast<float>(distance), static_cast<std::uint16_t>(i),
                          static_cast<std::uint16_t>(j)});
      }
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const CornerPair& a, const CornerPair& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    if (a.first != b.first) return a.first < b.first;
    return a.second < b.second;
  });
}

LandmarkMatcher::LandmarkMatcher(const ViewCellParams& params) : params_(params) {
  validate(params_);
}

std::optional<LandmarkMatch> LandmarkMatcher::match(const Landmark& query,
                                                    const Landmark& stored) const {
  MatcherWorkspace workspace;
  return match(PreparedLandmark(query, params_), PreparedLandmark(stored, params_), 0, workspace);
}

std::optional<LandmarkMatch> LandmarkMatcher::match(const PreparedLandmark& query,
                                                    const PreparedLandmark& stored,
                                                    std::uint64_t stream,
                                                    MatcherWorkspace& workspace) const {
  const std::size_t smaller = std::min(query.size(), stored.size());
  if (smaller < params_.min_corners || query.pairs().empty() || stored.pairs().empty()) {
    return std::nullopt;
  }
  const std::size_t required = requiredInliers(params_, smaller);
  if (required > smaller) {
    return std::nullopt;
  }
  const Hypothesis best = bestHypothesis(query, stored, params_, required, stream);
  if (best.inliers == 0) {
    return std::nullopt;
  }
  return refineHypothesis(best.transform, query, stored, params_, required, workspace);
}

}  // namespace bioloc
