#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <tsl/robin_map.h>

#include "bioloc/core/detail/heaviest_components.hpp"
#include "bioloc/core/detail/weighted_pose_moments.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/mcl/kld_sampling.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl {

/// @brief AMCL's estimate: particles grouped into clusters of connected KLD bins
/// (26-neighbourhood, heading wrapping around), and the heaviest cluster summarised.
///
/// Buffers are reserved for a particle capacity, so clustering up to that many particles
/// does not allocate.
class ParticleClusterer {
 public:
  /// @brief A clusterer for up to `capacity` particles without reallocation.
  explicit ParticleClusterer(std::size_t capacity);

  /// @brief The heaviest cluster: weighted mean (circular mean for θ), weighted
  /// covariance of (x, y, θ) with θ deviations wrapped about that mean, and the cluster's
  /// share of the total weight as confidence. Weights need not be normalised; they must be
  /// non-negative with a positive sum. Ties go to the cluster met first in particle order.
  /// The estimate's `hypotheses` hold the HypothesisList::kCapacity heaviest clusters,
  /// summarised the same way, heaviest first.
  [[nodiscard]] PoseEstimate heaviestCluster(std::span<const Pose2D> poses,
                                             std::span<const double> weights);

  /// @brief Number of clusters found by the last heaviestCluster().
  [[nodiscard]] std::size_t clusterCount() const { return cluster_count_; }

 private:
  // The steps of heaviestCluster(), in order.
  void binParticles(std::span<const Pose2D> poses);
  void joinNeighbouringBins();
  void weighRoots(std::span<const double> weights, bool uniform);  // counts clusters
  std::uint32_t findRoot(std::uint32_t bin);

  tsl::robin_map<std::uint64_t, std::uint32_t, KldBinHash> bin_index_;  // packed bin -> dense index
  std::vector<std::uint64_t> bin_keys_;                                 // dense index -> packed bin
  std::vector<std::uint32_t> parent_;                                   // union-find over bins
  std::vector<std::uint32_t> particle_bin_;  // particle -> dense bin index
  std::vector<double> root_weight_;
  detail::ComponentRanking ranking_;                  // the heaviest clusters
  std::vector<detail::WeightedPoseMoments> moments_;  // per kept cluster
  std::size_t cluster_count_ = 0;
};

}  // namespace bioloc::mcl
