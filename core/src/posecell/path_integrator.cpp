#include "bioloc/core/posecell/path_integrator.hpp"

#include <cmath>
#include <utility>

namespace bioloc::posecell {
namespace {

// Activity at i moves to i + shift: out[i] = (1 - f) in[i - n] + f in[i - n - 1] with
// n = floor(shift), f = shift - n. Written as taps at offsets -n-1 and -n.
void twoTapShift(double shift, int& first, float* weights) {
  const double n = std::floor(shift);
  const double f = shift - n;
  first = -static_cast<int>(n) - 1;
  weights[0] = static_cast<float>(f);
  weights[1] = static_cast<float>(1.0 - f);
}

void layerTrig(const PoseCellGeometry& g, std::vector<double>& cosines,
               std::vector<double>& sines) {
  cosines.resize(static_cast<std::size_t>(g.ntheta));
  sines.resize(static_cast<std::size_t>(g.ntheta));
  for (int t = 0; t < g.ntheta; ++t) {
    cosines[static_cast<std::size_t>(t)] = std::cos(t * g.cell_size_theta);
    sines[static_cast<std::size_t>(t)] = std::sin(t * g.cell_size_theta);
  }
}

}  // namespace

void PathIntegrator::shiftKernelXY(const PoseCellGeometry& g, const Pose2D& motion, Axis axis,
                                   AxisKernel& kernel) {
  std::vector<double> cosines;
  std::vector<double> sines;
  layerTrig(g, cosines, sines);
  shiftKernelXY(g, cosines, sines, motion, axis, kernel);
}

void PathIntegrator::shiftKernelXY(const PoseCellGeometry& g, const std::vector<double>& cosines,
                                   const std::vector<double>& sines, const Pose2D& motion,
                                   Axis axis, AxisKernel& kernel) {
  kernel.taps = 2;
  kernel.first.resize(static_cast<std::size_t>(g.ntheta));
  kernel.weights.resize(static_cast<std::size_t>(g.ntheta) * 2);
  for (int t = 0; t < g.ntheta; ++t) {
    const double c = cosines[static_cast<std::size_t>(t)];
    const double s = sines[static_cast<std::size_t>(t)];
    const double world =
        axis == Axis::kX ? motion.x * c - motion.y * s : motion.x * s + motion.y * c;
    twoTapShift(world / g.cell_size_xy, kernel.first[static_cast<std::size_t>(t)],
                kernel.weights.data() + static_cast<std::size_t>(t) * 2);
  }
}

void PathIntegrator::shiftKernelTheta(const PoseCellGeometry& g, double dtheta,
                                      AxisKernel& kernel) {
  kernel.taps = 2;
  kernel.first.resize(1);
  kernel.weights.resize(2);
  twoTapShift(dtheta / g.cell_size_theta, kernel.first[0], kernel.weights.data());
}

void PathIntegrator::apply(const Pose2D& motion, BrickField& field, BrickField& scratch,
                           PassWorkspace& workspace) {
  const PoseCellGeometry& g = field.geometry();
  if (cos_.size() != static_cast<std::size_t>(g.ntheta)) layerTrig(g, cos_, sin_);
  shiftKernelXY(g, cos_, sin_, motion, Axis::kX, kernel_x_);
  shiftKernelXY(g, cos_, sin_, motion, Axis::kY, kernel_y_);
  shiftKernelTheta(g, normalizeAngle(motion.theta), kernel_theta_);
  // x and y first, while every layer still holds the heading it moved with.
  for (const auto& [axis, kernel] : {std::pair<Axis, const AxisKernel*>{Axis::kX, &kernel_x_},
                                     {Axis::kY, &kernel_y_},
                                     {Axis::kTheta, &kernel_theta_}}) {
    if (kernel->isIdentity()) continue;
    applyAxisPass(field, scratch, axis, *kernel, workspace);
    std::swap(field, scratch);
  }
}

}  // namespace bioloc::posecell
