#pragma once

// Dense, obviously-correct reference implementations of every pose-cell stage, for tests
// only: full 3D double arrays, direct loops, no passes, no bricks.

#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"
#include "bioloc/core/posecell/pose_cell_geometry.hpp"

namespace bioloc::posecell::reference {

/// Every cell of the network, x fastest, then y, then theta.
struct DenseVolume {
  PoseCellGeometry g;
  std::vector<double> v;

  explicit DenseVolume(const PoseCellGeometry& geometry)
      : g(geometry), v(static_cast<std::size_t>(geometry.cellCount()), 0.0) {}
  std::size_t index(int x, int y, int t) const {
    return (static_cast<std::size_t>(t) * g.ny + static_cast<std::size_t>(y)) * g.nx +
           static_cast<std::size_t>(x);
  }
  double& at(int x, int y, int t) { return v[index(x, y, t)]; }
  double at(int x, int y, int t) const { return v[index(x, y, t)]; }
  double sum() const;
  double max() const;
  std::size_t nonzero() const;
};

DenseVolume fromField(const BrickField& field);
/// Writes the volume into an (emptied) field.
void toField(const DenseVolume& volume, BrickField& field);
/// Random activity: sparse random cells plus a few Gaussian blobs (some across the theta
/// wrap and the map edges), values in (0, 1].
DenseVolume randomActivity(const PoseCellGeometry& g, std::mt19937& rng);

/// Path integration as a scatter: each cell's activity goes to its moved continuous
/// position, split trilinearly.
DenseVolume pathIntegrate(const DenseVolume& in, const Pose2D& motion);
/// Observation: per active cell, the mean over beams of grid.atWorld(cell pose + sensor
/// offset + beam endpoint); then multiply by (p / max p)^gamma.
DenseVolume observe(const DenseVolume& in, const LikelihoodGrid& grid, const LaserScan& scan,
                    const std::vector<std::size_t>& beams, double gamma);
/// Normalized 1D Gaussian, offsets -r..r with r = ceil(truncation sigma); {1} for sigma 0.
std::vector<double> gaussian(double sigma_cells, double truncation);
/// Direct 3D convolution with the product of three 1D Gaussians (x/y bounded, theta wraps).
DenseVolume convolve(const DenseVolume& in, double sigma_xy_cells, double sigma_theta_cells,
                     double truncation);
/// in + s (G * in).
DenseVolume excite(const DenseVolume& in, double sigma_xy_cells, double sigma_theta_cells, double s,
                   double truncation);
/// max(0, in - s (G * in)).
DenseVolume inhibit(const DenseVolume& in, double sigma_xy_cells, double sigma_theta_cells,
                    double s, double truncation);
void inhibitGlobally(DenseVolume& v, double threshold);
/// in - min(in, fraction * M), M the largest cell whose 8x8x8 brick lies within `reach`
/// bricks of the cell's along x and y and, circularly, along theta, and at least floor times
/// the largest cell of all.
void inhibitRegionally(DenseVolume& v, double fraction, int reach, double floor);
void normalize(DenseVolume& v);
void prune(DenseVolume& v, double fraction);

struct Packet {
  Pose2D pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double confidence = 0.0;
  std::size_t cells = 0;
  std::size_t packets = 0;
};
/// Flood fill (26-neighbourhood, theta wraps) over cells >= fraction * max.
Packet estimate(const DenseVolume& v, double threshold_fraction);

}  // namespace bioloc::posecell::reference

namespace bioloc::posecell::reference {

/// Asserts (gtest) that every cell of field and volume agree within
/// tolerance * max(volume) + tiny, and that the field has no extra cells.
void expectMatches(const BrickField& field, const DenseVolume& volume, double tolerance);

/// The small test network: 2.15 m x 1.85 m at 0.1 m (22 x 19 cells, partial bricks in x
/// and y) and 20 theta bins (a partial theta brick), origin (-0.3, 0.4).
PoseCellGeometry smallGeometry();
/// A likelihood grid over smallGeometry()'s area with random values at the given
/// resolution (0.05 m: whole ratio; 0.03 m: not), outside value 0.05.
LikelihoodGrid randomLikelihood(double resolution, std::mt19937& rng);

}  // namespace bioloc::posecell::reference
