#pragma once

#include <cstddef>

namespace bioloc {

/// @brief The rules that turn a belief into a status (docs/CONFIDENCE.md); the same for
/// both methods. The `status:` section of a parameter file.
struct StatusParams {
  /// @brief A hypothesis holds a real share of the belief at this weight or more.
  double min_share = 0.1;
  /// @brief Packets or clusters closer than this (m) and merge_angle are one pose.
  double merge_distance = 0.5;
  /// @brief See merge_distance (rad).
  double merge_angle = 0.5;
  /// @brief How many distinct poses an estimate lists (its `hypotheses`).
  std::size_t top_k = 4;
  /// @brief The scan fits poorly when its fit falls below this share of the fit seen
  /// while tracking (the baseline), or below min_fit.
  double fit_drop_ratio = 0.85;
  /// @brief A fit below this is poor on any map (a share of the endpoints, 0..1).
  double min_fit = 0.15;
  /// @brief Consecutive poorly fitting scans that make a tracked pose lost.
  std::size_t lost_after = 2;
  /// @brief Consecutive well fitting scans on one hypothesis, without a jump, before a
  /// new or regained pose is reported as tracking.
  std::size_t confirm_after = 3;
  /// @brief The estimate jumped (the belief changed its mind) when it lands farther than
  /// this (m) or jump_angle from where the odometry moved the previous one.
  double jump_distance = 0.5;
  /// @brief See jump_distance (rad).
  double jump_angle = 0.5;
  /// @brief Weight of a new tracking scan in the fit baseline's running mean.
  double baseline_rate = 0.05;
  /// @brief Beams (evenly spread) whose endpoints measure the fit.
  std::size_t fit_beams = 90;
  /// @brief The fit is the share of those endpoints within this distance (m) of the map's
  /// obstacles; below the likelihood field's max distance.
  double inlier_distance = 0.1;
  /// @brief The covariance's scale, the same for both methods: the reported covariance
  /// is this times the scan fit's mean squared residual times its inverse curvature, plus
  /// the hypotheses' spread (poseCovariance, docs/CONFIDENCE.md). Fitted on
  /// sim-maze-tracking and fr079-tracking.
  double covariance_temperature = 0.1;
  /// @brief How fast the covariance of a pose moved by odometry alone (a scan the update
  /// gate skips) grows: the standard deviation (m) added to each position axis per metre
  /// of motion (a radian turned counts as a metre). Fitted with covariance_temperature.
  double odometry_xy_noise = 0.05;
  /// @brief The same for the heading (rad per metre of motion).
  double odometry_yaw_noise = 0.2;
  /// @brief A pose whose covariance leaves its position this uncertain (m, standard
  /// deviation along the least certain direction) is not tracked but `ambiguous`: the scan
  /// fixes it across a long wall, not along it, so a line of poses fits it as well. On the
  /// bundled campus the estimate drifts 0.5 m along a 30 m wall, with a standard deviation
  /// of tens of metres along it; no pose of the indoor cases exceeds 0.3 m
  /// (docs/CONFIDENCE.md).
  double max_tracking_sigma = 0.5;
};

/// @brief Checks every status parameter against its range (docs/PARAMETERS.md).
/// @throws ParameterError naming the key as `status.key`.
void validate(const StatusParams& params);

}  // namespace bioloc
