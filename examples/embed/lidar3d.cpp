// A robot with a 3D LiDAR, localizing on the 2D slice of an OctoMap: each cloud goes
// through the online projector to a planar scan, and the scan into the localizer.
//
// The clouds come from bioloc's ray-cast LiDAR model (a 16-beam spinning sensor) on the
// same OctoMap, standing in for a driver; a robot's own loop would take them from its
// sensor instead. Usage: bioloc_embed_3d OCTOMAP.bt [STEPS]
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <numbers>

#include "bioloc/bioloc.hpp"
#include "bioloc/frontend/cloud_scan_projector.hpp"
#include "bioloc/maps/octomap_lidar_simulator.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "bioloc/maps/octomap_slicer.hpp"

namespace {

constexpr double kSensorHeight = 0.5;  // m above the floor
constexpr double kBandMin = 0.2;       // m: the slice and the scan keep the same band
constexpr double kBandMax = 1.8;
constexpr double kStep = 0.4;  // m driven between clouds

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bioloc_embed_3d OCTOMAP.bt [STEPS]\n");
    return 2;
  }
  const int steps = argc > 2 ? std::atoi(argv[2]) : 40;
  const bioloc::OctomapTree tree = bioloc::readOctomap(argv[1]);
  const bioloc::OccupancyGrid map = bioloc::sliceOctomap(*tree, {kBandMin, kBandMax, 0.0});

  // Set up once: the localizer on the slice, the projector with project-scan's options.
  const std::unique_ptr<bioloc::MapLocalizer> localizer = bioloc::makeLocalizer(
      bioloc::LocalizationMethod::PoseCell, bioloc::localizationPreset("default"), map);
  bioloc::CloudProjectionParams projection;
  projection.mount.z = kSensorHeight;  // sensor frame -> robot frame
  projection.z_min = kBandMin;
  projection.z_max = kBandMax;
  projection.binning.beams = 360;
  projection.binning.range_max = 20.0;
  bioloc::CloudScanProjector projector(projection);
  bioloc::SpinningLidarModel lidar;
  lidar.azimuth_step = std::numbers::pi / 180;
  lidar.range_max = 20.0;
  lidar.range_noise = 0.01;

  // Down the corridor of the map's building (along +x from the origin).
  bioloc::Pose2D truth{0.5, 0.0, 0.0};
  localizer->initializeGaussian(truth, 0.3, 0.2);
  const bioloc::Pose2D motion{kStep, 0.0, 0.0};  // odometry since the previous cloud
  double error_sum = 0.0;
  bioloc::PoseEstimate e;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Isometry3d sensor = Eigen::Translation3d(truth.x, truth.y, kSensorHeight) *
                                     Eigen::AngleAxisd(truth.theta, Eigen::Vector3d::UnitZ());
    const bioloc::Cloud3D cloud = bioloc::simulateSpinningLidar(*tree, sensor, lidar, k);

    const bioloc::LaserScan scan = projector.project(cloud, 0.5 * k);
    e = localizer->update(k == 0 ? bioloc::Pose2D{} : motion, scan);

    error_sum += std::hypot(e.pose.x - truth.x, e.pose.y - truth.y);
    truth = bioloc::compose(truth, motion);
  }
  std::printf("%d clouds, %zu points in the last; last pose %.3f %.3f %.3f, confidence %.2f\n",
              steps, projector.lastStats().input, e.pose.x, e.pose.y, e.pose.theta, e.confidence);
  std::printf("mean error %.4f m over %d clouds\n", error_sum / steps, steps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bioloc_embed_3d: %s\n", e.what());
    return 1;
  }
}
