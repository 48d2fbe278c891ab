// The only translation unit that includes PCL, for its sample-consensus RANSAC. The
// ground plane is fitted with sample_consensus directly rather than through
// pcl::SACSegmentation, and the voxel grid is bioloc's own: libpcl_segmentation,
// libpcl_features and libpcl_filters (with search, kdtree, octree) carried 200 000 of the
// 230 000 relocations every `bioloc` start paid for.
#include "bioloc/frontend/cloud_filters.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const Cloud3D& cloud) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud) out->emplace_back(p.x(), p.y(), p.z());
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  return out;
}

// RANSAC for the plane nearest perpendicular to +z, then a least-squares refit of its
// inliers and the points within the threshold of the refit plane, as SACSegmentation with
// optimized coefficients does. Fixed seeds: the same cloud gives the same plane.
std::vector<int> groundPlaneInliers(const Cloud3D& low, const GroundRemovalParams& params) {
  using Model = pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>;
  const auto model = std::make_shared<Model>(toPcl(low), /*random=*/false);
  model->setAxis(Eigen::Vector3f::UnitZ());
  model->setEpsAngle(params.max_tilt);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, params.distance_threshold);
  ransac.setMaxIterations(params.max_iterations);
  std::vector<int> inliers;
  if (!ransac.computeModel(0)) return inliers;
  ransac.getInliers(inliers);
  Eigen::VectorXf coefficients;
  ransac.getModelCoefficients(coefficients);
  Eigen::VectorXf refined;
  model->optimizeModelCoefficients(inliers, coefficients, refined);
  model->selectWithinDistance(refined, params.distance_threshold, inliers);
  return inliers;
}

void checkGroundParams(const GroundRemovalParams& p) {
  if (!std::isfinite(p.max_height)) throw ConfigError("ground max_height must be finite");
  if (!(p.distance_threshold > 0.0 && std::isfinite(p.distance_threshold))) {
    throw ConfigError("ground distance_threshold must be a positive number of metres");
  }
  if (!(p.max_tilt >= 0.0 && p.max_tilt < std::acos(0.0))) {
    throw ConfigError("ground max_tilt must lie in [0, pi/2) rad");
  }
  if (p.max_iterations < 1) throw ConfigError("ground max_iterations must be at least 1");
  if (p.min_inliers < 3) throw ConfigError("ground min_inliers must be at least 3");
}

}  // namespace

Cloud3D removeGround(const Cloud3D& cloud, const GroundRemovalParams& params,
                     std::size_t* removed) {
  checkGroundParams(params);
  if (removed != nullptr) *removed = 0;
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud[i].z() < params.max_height) candidates.push_back(i);
  }
  if (candidates.size() < params.min_inliers) return cloud;

  Cloud3D low;
  low.reserve(candidates.size());
  for (const std::size_t i : candidates) low.push_back(cloud[i]);
  const std::vector<int> inliers = groundPlaneInliers(low, params);
  if (inliers.size() < params.min_inliers) return cloud;

  std::vector<bool> ground(cloud.size(), false);
  for (const int i : inliers) ground[candidates[static_cast<std::size_t>(i)]] = true;
  Cloud3D kept;
  kept.reserve(cloud.size() - inliers.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!ground[i]) kept.push_back(cloud[i]);
  }
  if (removed != nullptr) *removed = cloud.size() - kept.size();
  return kept;
}

namespace {

using CubeIndex = Eigen::Matrix<std::int64_t, 3, 1>;

/// The cubes of side 1/inverse that a cloud's finite points fall in: the index range and
/// which points are finite.
struct CubeBounds {
  float inverse = 0.0F;
  CubeIndex low = CubeIndex::Constant(INT64_MAX);
  CubeIndex high = CubeIndex::Constant(INT64_MIN);
  std::vector<std::size_t> finite;

  [[nodiscard]] std::int64_t cellOf(float v) const {
    const float cell = std::floor(v * inverse);
    // A cube index beyond ±2^62 cannot be keyed (and the cast would be undefined).
    if (!(std::abs(cell) < 4.6e18f)) {
      throw ConfigError("the voxel size is too small for the cloud's extent");
    }
    return static_cast<std::int64_t>(cell);
  }
  [[nodiscard]] CubeIndex span() const { return high - low + CubeIndex::Ones(); }
  /// The cube's linear index: x fastest, as PCL's VoxelGrid orders them.
  [[nodiscard]] std::int64_t keyOf(const Eigen::Vector3f& p) const {
    const CubeIndex s = span();
    return (cellOf(p.x()) - low[0]) + (cellOf(p.y()) - low[1]) * s[0] +
           (cellOf(p.z()) - low[2]) * s[0] * s[1];
  }
};

CubeBounds cubeBounds(const Cloud3D& cloud, double leaf_size) {
  CubeBounds b;
  b.inverse = static_cast<float>(1.0 / leaf_size);
  b.finite.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud[i];
    if (!p.allFinite()) continue;
    b.finite.push_back(i);
    for (int a = 0; a < 3; ++a) {
      b.low[a] = std::min(b.low[a], b.cellOf(p[a]));
      b.high[a] = std::max(b.high[a], b.cellOf(p[a]));
    }
  }
  if (b.finite.empty()) return b;
  const CubeIndex span = b.span();
  if (static_cast<double>(span[0]) * static_cast<double>(span[1]) * static_cast<double>(span[2]) >
      9.0e18) {
    throw ConfigError("the voxel size is too small for the cloud's extent");
  }
  return b;
}

/// One centroid per occupied cube, in the cubes' linear order.
Cloud3D cubeCentroids(const Cloud3D& cloud, const CubeBounds& bounds) {
  std::vector<std::pair<std::int64_t, std::size_t>> keyed;  // (cube index, point index)
  keyed.reserve(bounds.finite.size());
  for (const std::size_t i : bounds.finite) keyed.emplace_back(bounds.keyOf(cloud[i]), i);
  std::sort(keyed.begin(), keyed.end());  // ties by point index: deterministic sums
  Cloud3D out;
  for (std::size_t first = 0; first < keyed.size();) {
    std::size_t last = first;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    while (last < keyed.size() && keyed[last].first == keyed[first].first) {
      sum += cloud[keyed[last].second];
      ++last;
    }
    out.push_back(sum / static_cast<float>(last - first));
    first = last;
  }
  return out;
}

}  // namespace

Cloud3D voxelDownsample(const Cloud3D& cloud, double leaf_size) {
  if (!(leaf_size > 0.0 && std::isfinite(leaf_size))) {
    throw ConfigError("the voxel size must be a positive number of metres");
  }
  // PCL's VoxelGrid rule (cubes at multiples of the leaf, one centroid each, in the order
  // of the cubes' linear index), with 64-bit keys so no extent overflows them.
  const CubeBounds bounds = cubeBounds(cloud, leaf_size);
  if (bounds.finite.empty()) return {};
  return cubeCentroids(cloud, bounds);
}

}  // namespace bioloc
