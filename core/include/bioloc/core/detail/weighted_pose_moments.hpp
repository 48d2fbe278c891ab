#pragma once

#include <Eigen/Core>

#include <cmath>

#include "bioloc/core/pose2d.hpp"

namespace bioloc::detail {

/// @brief Weighted mean and covariance of a set of poses, with the heading as a circular
/// quantity: the mean heading is the direction of the weighted sum of unit vectors, and
/// heading deviations are wrapped before they enter the covariance.
///
/// Two passes over the same weighted poses: add() every one for the mean, then
/// addDeviation() every one for the covariance about it. The pose-cell packet and the MCL
/// cluster estimates both use it, so the two methods' covariances mean the same thing.
class WeightedPoseMoments {
 public:
  /// @brief First pass: a pose (heading given by its cosine and sine) with weight w.
  void add(double x, double y, double cos_theta, double sin_theta, double w) {
    sw_ += w;
    sx_ += w * x;
    sy_ += w * y;
    sc_ += w * cos_theta;
    ss_ += w * sin_theta;
  }
  /// @brief First pass, from the heading itself.
  void add(const Pose2D& p, double w) { add(p.x, p.y, std::cos(p.theta), std::sin(p.theta), w); }

  /// @brief The weighted mean; fixes it as the centre of the second pass.
  Pose2D mean() {
    mean_ = {sx_ / sw_, sy_ / sw_, std::atan2(ss_, sc_)};
    return mean_;
  }

  /// @brief Second pass: the same pose and weight, after mean().
  void addDeviation(const Pose2D& p, double w) {
    const Eigen::Vector3d d(p.x - mean_.x, p.y - mean_.y, wrapAngle(p.theta - mean_.theta));
    scatter_ += w * d * d.transpose();
  }

  /// @brief The weighted covariance about the mean (m², rad²).
  [[nodiscard]] Eigen::Matrix3d covariance() const { return scatter_ / sw_; }
  /// @brief The sum of the first pass's weights.
  [[nodiscard]] double totalWeight() const { return sw_; }

 private:
  double sw_ = 0.0, sx_ = 0.0, sy_ = 0.0, sc_ = 0.0, ss_ = 0.0;
  Pose2D mean_;
  Eigen::Matrix3d scatter_ = Eigen::Matrix3d::Zero();
};

}  // namespace bioloc::detail
