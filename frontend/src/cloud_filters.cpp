// The only translation unit that includes PCL's filter and sample-consensus headers.
// The ground plane is fitted with sample_consensus directly rather than through
// pcl::SACSegmentation: the same RANSAC, but libpcl_segmentation (and libpcl_features
// behind it) carried 160 000 of the 230 000 relocations every `bioloc` start paid for.
#include "bioloc/frontend/cloud_filters.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

#include <cmath>
#include <memory>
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

Cloud3D voxelDownsample(const Cloud3D& cloud, double leaf_size) {
  if (!(leaf_size > 0.0 && std::isfinite(leaf_size))) {
    throw ConfigError("the voxel size must be a positive number of metres");
  }
  if (cloud.empty()) return {};
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  const auto leaf = static_cast<float>(leaf_size);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(toPcl(cloud));
  pcl::PointCloud<pcl::PointXYZ> filtered;
  grid.filter(filtered);
  Cloud3D out;
  out.reserve(filtered.size());
  for (const pcl::PointXYZ& p : filtered) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace bioloc
