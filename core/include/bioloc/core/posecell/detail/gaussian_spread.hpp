#pragma once

#include <vector>

#include "bioloc/core/posecell/detail/axis_pass.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief Whether a spread adds (local excitation) or subtracts (local inhibition).
enum class SpreadSign { kExcite, kInhibit };

/// @brief Local excitation or inhibition (eq. 6): a separable 3D Gaussian G, as three 1D
/// passes. Excitation: PC += s (G * PC). Inhibition: PC = max(0, PC - s (G * PC)).
///
/// Sigmas are given in metres and radians (per step: excitation is the motion-noise
/// model) and converted to cells here. Each 1D kernel samples exp(-m^2 / 2 sigma^2) at
/// integer offsets |m| <= ceil(truncation * sigma) and is normalized to sum 1, so G
/// keeps the activity's mass away from the map edge. sigma 0 is the identity. x and y
/// are bounded (mass spread off the map is lost), theta wraps.
class GaussianSpread {
 public:
  GaussianSpread() = default;
  /// @brief A spread for a network; sigma_xy metres, sigma_theta radians, coefficient s.
  GaussianSpread(const PoseCellGeometry& geometry, double sigma_xy, double sigma_theta,
                 double coefficient, double truncation_sigmas, SpreadSign sign);

  /// @brief Applies the spread to `field` (in place); t1, t2 are work fields.
  void apply(BrickField& field, BrickField& t1, BrickField& t2, PassWorkspace& workspace) const;

  /// @brief Normalized 1D Gaussian taps for offsets -r..r, r = ceil(truncation * sigma).
  [[nodiscard]] static std::vector<float> taps(double sigma_cells, double truncation_sigmas);

  /// @brief The x and y kernel (cells).
  [[nodiscard]] const AxisKernel& kernelXY() const { return kernel_xy_; }
  /// @brief The theta kernel (cells).
  [[nodiscard]] const AxisKernel& kernelTheta() const { return kernel_theta_; }

 private:
  AxisKernel kernel_xy_;
  AxisKernel kernel_theta_;
  float coefficient_ = 0.0f;
  SpreadSign sign_ = SpreadSign::kExcite;
};

}  // namespace bioloc::posecell
