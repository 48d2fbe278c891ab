#include "bioloc/core/posecell/detail/gaussian_spread.hpp"

#include <cmath>
#include <utility>

namespace bioloc::posecell {

std::vector<float> GaussianSpread::taps(double sigma_cells, double truncation_sigmas) {
  if (!(sigma_cells > 0.0)) return {1.0f};
  const int r = static_cast<int>(std::ceil(truncation_sigmas * sigma_cells));
  std::vector<double> w(static_cast<std::size_t>(2 * r + 1));
  double total = 0.0;
  for (int m = -r; m <= r; ++m) {
    w[static_cast<std::size_t>(m + r)] = std::exp(-0.5 * m * m / (sigma_cells * sigma_cells));
    total += w[static_cast<std::size_t>(m + r)];
  }
  std::vector<float> out(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) out[i] = static_cast<float>(w[i] / total);
  return out;
}

GaussianSpread::GaussianSpread(const PoseCellGeometry& geometry, double sigma_xy,
                               double sigma_theta, double coefficient, double truncation_sigmas,
                               SpreadSign sign)
    : coefficient_(static_cast<float>(coefficient)), sign_(sign) {
  const std::vector<float> wxy = taps(sigma_xy / geometry.cell_size_xy, truncation_sigmas);
  const std::vector<float> wt = taps(sigma_theta / geometry.cell_size_theta, truncation_sigmas);
  kernel_xy_.setUniform(-static_cast<int>(wxy.size() / 2), wxy);
  kernel_theta_.setUniform(-static_cast<int>(wt.size() / 2), wt);
}

void GaussianSpread::apply(BrickField& field, BrickField& t1, BrickField& t2,
                           PassWorkspace& workspace) const {
  if (coefficient_ == 0.0f || field.empty()) return;
  // Blur into the work fields, ping-ponging; `blurred` ends as G * field.
  const BrickField* blurred = &field;
  BrickField* targets[2] = {&t1, &t2};
  int next = 0;
  for (const auto& [axis, kernel] : {std::pair<Axis, const AxisKernel*>{Axis::kX, &kernel_xy_},
                                     {Axis::kY, &kernel_xy_},
                                     {Axis::kTheta, &kernel_theta_}}) {
    if (kernel->isIdentity()) continue;
    applyAxisPass(*blurred, *targets[next], axis, *kernel, workspace);
    blurred = targets[next];
    next ^= 1;
  }
  const float s = sign_ == SpreadSign::kExcite ? coefficient_ : -coefficient_;
  BrickField& result = *targets[next];
  // Inhibition: where PC is 0, max(0, 0 - s (G * PC)) is 0, so only PC's bricks matter.
  const bool inhibit = sign_ == SpreadSign::kInhibit;
  combineFields(field, 1.0f, *blurred, s, inhibit, result, workspace, inhibit);
  std::swap(field, result);
}

}  // namespace bioloc::posecell
