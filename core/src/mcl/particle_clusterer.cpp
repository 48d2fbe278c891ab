#include "bioloc/core/mcl/particle_clusterer.hpp"

#include <cmath>

#include "angle_wrap.hpp"
#include "bioloc/core/mcl/kld_sampling.hpp"

namespace bioloc::mcl {

ParticleClusterer::ParticleClusterer(std::size_t capacity) {
  bin_index_.reserve(capacity);
  bin_keys_.reserve(capacity);
  parent_.reserve(capacity);
  particle_bin_.reserve(capacity);
  root_weight_.reserve(capacity);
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

  bin_index_.clear();
  bin_keys_.clear();
  parent_.clear();
  particle_bin_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t key = kldBinKey(poses[i]);
    const auto next = static_cast<std::uint32_t>(bin_keys_.size());
    const auto [it, inserted] = bin_index_.try_emplace(key, next);
    if (inserted) {
      bin_keys_.push_back(key);
      parent_.push_back(next);
    }
    particle_bin_[i] = it->second;
  }

  // Connected components over the 26-neighbourhood; the root is always the smaller index,
  // so labels depend only on particle order (deterministic).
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

  // Non-positive total weight cannot rank clusters; fall back to equal weights.
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    total += weights[i];
  }
  const bool uniform = !(total > 0.0);
  const auto weightOf = [&](std::size_t i) { return uniform ? 1.0 : weights[i]; };
  if (uniform) {
    total = static_cast<double>(n);
  }

  root_weight_.assign(bins, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    root_weight_[parent_[particle_bin_[i]]] += weightOf(i);
  }
  std::uint32_t best = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    if (parent_[b] != b) {
      continue;
    }
    ++cluster_count_;
    if (root_weight_[b] > root_weight_[best]) {
      best = static_cast<std::uint32_t>(b);
    }
  }

  const double w_cluster = root_weight_[best];
  double sx = 0.0;
  double sy = 0.0;
  double sc = 0.0;
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (parent_[particle_bin_[i]] != best) {
      continue;
    }
    const double w = weightOf(i);
    sx += w * poses[i].x;
    sy += w * poses[i].y;
    sc += w * std::cos(poses[i].theta);
    ss += w * std::sin(poses[i].theta);
  }
  result.pose = {sx / w_cluster, sy / w_cluster, std::atan2(ss, sc)};

  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (parent_[particle_bin_[i]] != best) {
      continue;
    }
    const Eigen::Vector3d d(poses[i].x - result.pose.x, poses[i].y - result.pose.y,
                            wrapAngle(poses[i].theta - result.pose.theta));
    cov += weightOf(i) * d * d.transpose();
  }
  result.covariance = cov / w_cluster;
  result.confidence = w_cluster / total;
  return result;
}

}  // namespace bioloc::mcl
