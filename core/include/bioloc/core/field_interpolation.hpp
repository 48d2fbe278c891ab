#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc {

/// @brief The gradient with respect to the pose (x, y, yaw) of a field read at robot-frame
/// endpoint (ex, ey): (fx, fy) the field's gradient at its world point, (c, s) the cosine
/// and sine of the pose's heading. The yaw term is the endpoint's lever arm turned by 90
/// degrees. The scan refiner and the fit's curvature share it.
[[nodiscard]] inline Eigen::Vector3d poseGradient(double fx, double fy, double ex, double ey,
                                                  double c, double s) {
  return {fx, fy, fx * (-s * ex - c * ey) + fy * (c * ex - s * ey)};
}

/// @brief Bilinear value of `field` at world point (x, y), its values sitting at cell
/// centres, and the value's gradient (per metre) into gx, gy. Cells off the grid read as
/// the field's outside value; a point absurdly far off (|index| ≥ 1e9) is outside and flat.
///
/// Inline: the scan refiner and the fit's curvature call it once per endpoint.
[[nodiscard]] inline double interpolateField(const LikelihoodGrid& field, double x, double y,
                                             double& gx, double& gy) {
  const GridGeometry& g = field.geometry();
  // Values sit at cell centres: continuous index u has centres at integers.
  const double u = (x - g.origin_x) / g.resolution - 0.5;
  const double v = (y - g.origin_y) / g.resolution - 0.5;
  if (!(std::abs(u) < 1e9 && std::abs(v) < 1e9)) {
    // Far off the map (an absurd range): outside, flat; also keeps the int casts defined.
    gx = 0.0;
    gy = 0.0;
    return field.outside_value;
  }
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int i = static_cast<int>(fu);
  const int j = static_cast<int>(fv);
  const double a = u - fu;
  const double b = v - fv;
  double v00, v10, v01, v11;
  if (i >= 0 && j >= 0 && i + 1 < g.width && j + 1 < g.height) {
    // All four inside (nearly every endpoint): two rows, no per-read bounds checks.
    const float* row = field.values.cells.data() + static_cast<std::ptrdiff_t>(j) * g.width + i;
    v00 = row[0];
    v10 = row[1];
    v01 = row[g.width];
    v11 = row[g.width + 1];
  } else {
    const auto cell = [&](int ix, int iy) -> double {
      const CellIndex c{ix, iy};
      return g.contains(c) ? field.values.cells[g.offset(c)] : field.outside_value;
    };
    v00 = cell(i, j);
    v10 = cell(i + 1, j);
    v01 = cell(i, j + 1);
    v11 = cell(i + 1, j + 1);
  }
  gx = ((1.0 - b) * (v10 - v00) + b * (v11 - v01)) / g.resolution;
  gy = ((1.0 - a) * (v01 - v00) + a * (v11 - v10)) / g.resolution;
  return (1.0 - b) * ((1.0 - a) * v00 + a * v10) + b * ((1.0 - a) * v01 + a * v11);
}

/// @brief interpolateField() at every endpoint of a scan seen from one pose, in stages over
/// all endpoints (world points, grid coordinates, reads, blends) that the compiler
/// vectorizes, where a loop calling interpolateField() waits on each point's divisions.
///
/// Endpoint k, (end_x[k], end_y[k]) in the robot frame (m), lands at world point
/// (pose.x + c end_x[k] - s end_y[k], pose.y + s end_x[k] + c end_y[k]), c and s the cosine
/// and sine of pose.theta; value(k), gradX(k) and gradY(k) are then the same bits as
/// interpolateField() there. The buffers are reused: no allocation once they have grown.
class FieldSampler {
 public:
  /// @brief Samples `field` at the endpoints seen from `pose` (end_x and end_y of one
  /// length).
  void sample(const LikelihoodGrid& field, const Pose2D& pose, std::span<const double> end_x,
              std::span<const double> end_y);
  /// @brief F at endpoint k of the last sample().
  [[nodiscard]] double value(std::size_t k) const { return value_[k]; }
  /// @brief dF/dx at endpoint k (per metre).
  [[nodiscard]] double gradX(std::size_t k) const { return grad_x_[k]; }
  /// @brief dF/dy at endpoint k (per metre).
  [[nodiscard]] double gradY(std::size_t k) const { return grad_y_[k]; }

 private:
  std::vector<double> u_, v_;                  // grid coordinates (cell centres on integers)
  std::vector<double> a_, b_;                  // fractional parts (0 off the grid's reach)
  std::vector<double> c00_, c10_, c01_, c11_;  // the four cells read
  std::vector<std::uint8_t> far_;              // absurdly far off the map: outside, flat
  std::vector<double> value_, grad_x_, grad_y_;
};

}  // namespace bioloc
