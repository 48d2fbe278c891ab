#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "bioloc/core/localization_status.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief What a localizer said about one pose of its estimate: one row of the status file
/// (`localize --status`, docs/EVALUATION.md), at the same stamp as the pose.
struct StatusRecord {
  double stamp = 0.0;  ///< s, the stamp of the pose in the estimate
  LocalizationStatus status = LocalizationStatus::Initializing;
  double confidence = 0.0;  ///< in [0, 1]
  /// Covariance of (x, y, yaw) in m², m·m, rad²; only xx, xy, yy and yawyaw are kept in the
  /// file: the evaluator treats position and heading as uncorrelated.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  std::size_t hypotheses = 0;  ///< distinct poses holding a real share of the belief
};

/// @brief One of the top hypotheses at a pose: one row of the hypotheses file
/// (`localize --hypotheses`).
struct HypothesisRecord {
  double stamp = 0.0;  ///< s, the stamp of the pose in the estimate
  int rank = 1;        ///< 1 for the most weighted hypothesis at this stamp, then 2, 3, ...
  Pose2D pose;
  double weight = 0.0;  ///< its share of the belief, in [0, 1]
};

}  // namespace bioloc
