#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>

#include "bioloc/core/hypothesis.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/localization_status.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief A localizer's belief summarised as one pose.
struct PoseEstimate {
  Pose2D pose;
  /// Covariance of (x, y, theta), m² and rad². From an engine: its packet's or cluster's
  /// spread; from MapLocalizer: the scan fit's at `pose` plus the hypotheses' spread, the
  /// same rule for both methods (poseCovariance, docs/CONFIDENCE.md).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  /// Share of the belief (activity or particle weight) that supports this pose, in [0, 1].
  double confidence = 0.0;
  /// What the localizer says about this pose (docs/CONFIDENCE.md). An engine on its own
  /// leaves it Initializing; MapLocalizer sets it, by the same rules for both methods.
  LocalizationStatus status = LocalizationStatus::Initializing;
  /// The places the belief holds, heaviest first. From an engine: its packets or
  /// clusters; from MapLocalizer: merged into distinct poses, at most StatusParams::top_k.
  HypothesisList hypotheses;
  /// How many distinct poses hold a real share (StatusParams::min_share) of the belief
  /// (set by MapLocalizer).
  std::size_t hypothesis_count = 0;
  /// How well the scan fits the map at `pose`: the mean likelihood-field value of its
  /// endpoints, in [0, 1] (set by MapLocalizer).
  double fit = 0.0;
};

/// @brief A global re-initialization: the belief died or left the map and was spread over
/// the free space again.
struct ReinitializationEvent {
  std::size_t update = 0;  ///< 1-based update() call it happened in
  std::string reason;      ///< e.g. "the scan matched nowhere"
};

/// @brief Throws ConfigError naming the offending value unless every component of `mean`
/// is finite and both sigmas are finite and >= 0. Both localizers check a Gaussian start
/// with it, so a bad prior is an error for either method, never a silent global start.
void checkGaussianPrior(const Pose2D& mean, double sigma_xy, double sigma_theta);

/// @brief The interface the localization driver uses for both methods (pose cells, MCL).
///
/// Called once per accepted scan, never per beam, so a virtual call costs nothing here.
class Localizer {
 public:
  virtual ~Localizer() = default;

  /// @brief Belief spread over all free space: no idea where the robot is.
  virtual void initializeGlobal() = 0;
  /// @brief Belief around a known pose with standard deviations sigma_xy (m), sigma_theta (rad).
  virtual void initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) = 0;
  /// @brief One filter step: move by the odometry motion (robot frame of the previous
  /// update) and weigh against the scan. Before any initialization it starts globally
  /// (both methods: no prior means "anywhere on the map").
  /// @return the estimate after this step, the same as estimate() then returns.
  virtual PoseEstimate update(const Pose2D& motion, const LaserScan& scan) = 0;
  /// @brief The current best pose.
  [[nodiscard]] virtual PoseEstimate estimate() const = 0;
  /// @brief How many times the belief was re-initialized over the free space during
  /// update() (it died, or left the map); 0 for a localizer that never does.
  [[nodiscard]] virtual std::size_t reinitializations() const { return 0; }
};

}  // namespace bioloc
