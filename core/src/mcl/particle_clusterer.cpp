#include "bioloc/core/mcl/particle_clusterer.hpp"

#include <cmath>

#include "bioloc/core/mcl/kld_sampling.hpp"

namespace bioloc::mcl {
namespace {

double sumOf(std::span<const double> weights) {
  double total = 0.0;  // serial, in index order: deterministic
  for (const double w : weights) total += w;
  return total;
}

}  // namespace

ParticleClusterer::ParticleClusterer(std::size_t capacity) {
  bin_index_.reserve(capacity);
  bin_keys_.reserve(capacity);
  parent_.reserve(capacity);
  particle_bin_.reserve(capacity);
  root_weight_.reserve(capacity);
  ranking_.reserve(capacity);
  moments_.reserve(HypothesisList::kCapacity);
}

std::uint32_t ParticleClusterer::findRoot(std::uint32_t bin) {
  std::uint32_t root = bin;
  while (parent_[root] != root) {
    root = parent_[root];
  }
  while (parent_[bin] != root) {  // path compression
    const std::uint32_t next = parent_[bin];
    parent_[bin] = root;
    bin = next;
  }
  return root;
}

PoseEstimate ParticleClusterer::heaviestCluster(std::span<const Pose2D> poses,
                                                std::span<const double> weights) {
  PoseEstimate result;
  cluster_count_ = 0;
  const std::size_t n = poses.size();
  if (n == 0) {
    return result;
  }
  binParticles(poses);
  joinNeighbouringBins();
  // Non-positive total weight cannot rank clusters; fall back to equal weights.
  double total = sumOf(weights);
  const bool uniform = !(total > 0.0);
  if (uniform) total = static_cast<double>(n);
  weighRoots(weights, uniform);
  ranking_.rank(root_weight_, HypothesisList::kCapacity,
                [&](std::size_t b) { return parent_[b] == b; });
  const std::span<const std::uint32_t> kept = ranking_.kept();
  const auto weightOf = [&](std::size_t i) { return uniform ? 1.0 : weights[i]; };
  moments_.assign(kept.size(), detail::WeightedPoseMoments{});
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t r = ranking_.rankOf(parent_[particle_bin_[i]]);
    if (r >= 0) moments_[static_cast<std::size_t>(r)].add(poses[i], weightOf(i));
  }
  for (detail::WeightedPoseMoments& cluster : moments_) (void)cluster.mean();
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t r = ranking_.rankOf(parent_[particle_bin_[i]]);
    if (r >= 0) moments_[static_cast<std::size_t>(r)].addDeviation(poses[i], weightOf(i));
  }
  for (std::size_t r = 0; r < kept.size(); ++r) {
    result.hypotheses.push_back(
        {moments_[r].mean(), moments_[r].covariance(), root_weight_[kept[r]] / total});
  }
  result.pose = result.hypotheses.front().pose;
  result.covariance = result.hypotheses.front().covariance;
  result.confidence = result.hypotheses.front().weight;
  return result;
}

void ParticleClusterer::binParticles(std::span<const Pose2D> poses) {
  bin_index_.clear();
  bin_keys_.clear();
  parent_.clear();
  particle_bin_.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::uint64_t key = kldBinKey(poses[i]);
    const auto next = static_cast<std::uint32_t>(bin_keys_.size());
    const auto [it, inserted] = bin_index_.try_emplace(key, next);
    if (inserted) {
      bin_keys_.push_back(key);
      parent_.push_back(next);
    }
    particle_bin_[i] = it->second;
  }
}

// Connected components over the 26-neighbourhood; the root is always the smaller index,
// so labels depend only on particle order (deterministic).
void ParticleClusterer::joinNeighbouringBins() {
  const std::size_t bins = bin_keys_.size();
  for (std::size_t b = 0; b < bins; ++b) {
    const KldBin bin = unpackKldBin(bin_keys_[b]);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dt = -1; dt <= 1; ++dt) {
          if (dx == 0 && dy == 0 && dt == 0) {
            continue;
          }
          const KldBin nb{bin.ix + dx, bin.iy + dy,
                          (bin.itheta + dt + kKldThetaBins) % kKldThetaBins};
          const auto it = bin_index_.find(packKldBin(nb));
          if (it == bin_index_.end()) {
            continue;
          }
          const std::uint32_t ra = findRoot(static_cast<std::uint32_t>(b));
          const std::uint32_t rb = findRoot(it->second);
          if (ra < rb) {
            parent_[rb] = ra;
          }
          if (rb < ra) {
            parent_[ra] = rb;
          }
        }
      }
    }
  }
  for (std::size_t b = 0; b < bins; ++b) {
    parent_[b] = findRoot(static_cast<std::uint32_t>(b));
  }
}

// Each cluster's weight (each particle counting 1 when `uniform`), at its root.
void ParticleClusterer::weighRoots(std::span<const double> weights, bool uniform) {
  const std::size_t n = particle_bin_.size();
  root_weight_.assign(bin_keys_.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    root_weight_[parent_[particle_bin_[i]]] += uniform ? 1.0 : weights[i];
  }
  for (std::size_t b = 0; b < bin_keys_.size(); ++b) {
    if (parent_[b] == b) ++cluster_count_;
  }
}

}  // namespace bioloc::mcl
