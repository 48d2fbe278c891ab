#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "bioloc/core/detail/heaviest_components.hpp"
#include "bioloc/core/detail/weighted_pose_moments.hpp"
#include "bioloc/core/hypothesis.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief The dominant activity packet, summarised.
struct PacketEstimate {
  Pose2D pose;  ///< weighted centroid (circular mean in theta)
  /// Covariance of (x, y, theta) over the packet, m^2 and rad^2, plus the variance of one
  /// cell (k^2 / 12) so that a single-cell packet is not certain.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double confidence = 0.0;       ///< packet activity / total activity
  std::size_t packet_cells = 0;  ///< cells in the packet
  std::size_t packets = 0;       ///< connected components found
  bool valid = false;            ///< false when the field is empty
  /// The heaviest packets, heaviest first (the first is the one above), each with its
  /// share of the total activity: the competing hypotheses.
  HypothesisList heaviest;
};

/// @brief Finds packets as connected components and summarises the heaviest one.
///
/// Packets are formed by the cells whose activity is at least threshold_fraction of the
/// maximum, connected through their 26 neighbours (theta wraps, x/y do not). The packet
/// with the most activity wins (ties: the one containing the lowest cell); the next
/// heaviest are summarised the same way as competing hypotheses. Union-find,
/// serial and in brick order, so the result is the same for any thread count.
class PacketEstimator {
 public:
  /// @brief Summarises the dominant packet of `field`.
  [[nodiscard]] PacketEstimate estimate(const BrickField& field, float threshold_fraction);

 private:
  // The steps of estimate(), in order.
  void markMembers(const BrickField& field, float threshold);
  void joinNeighbours(const BrickField& field);
  void labelComponents(const BrickField& field);
  void cacheHeadings(const PoseCellGeometry& g);
  void summarize(const BrickField& field, PacketEstimate& out);
  std::int32_t find(std::int32_t i);

  std::vector<std::int32_t> parent_;                  // per brick cell; -1: not in any packet
  std::vector<std::int32_t> component_;               // at a root: its component number
  std::vector<std::int32_t> members_;                 // cells in packets, ascending
  std::vector<double> mass_;                          // per component
  detail::ComponentRanking ranking_;                  // the heaviest components
  std::vector<detail::WeightedPoseMoments> moments_;  // per kept component
  std::vector<double> heading_;  // per theta layer: centre heading, its cos and sin
  std::vector<double> cos_;
  std::vector<double> sin_;
};

}  // namespace bioloc::posecell
