// A 16-beam spinning LiDAR simulated in the Freiburg 079 OctoMap, recorded twice: as a
// PointCloud2 bag (clouds in the sensor frame, odometry on /odom, the mount on /tf_static)
// and as a cloud folder (KITTI .bin + times.txt + TUM odometry, `project-scan` DIR). Both
// must localize alike: the same scans, so the same trajectory up to float rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>

#include "bioloc/core/evaluation.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "bioloc/frontend/cloud_sequence.hpp"
#include "bioloc/frontend/cloud_sequence_log.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/rosbag_localization.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/octomap_lidar_simulator.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "rosbag/bag_writing.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
constexpr double kBandMin = 0.2, kBandMax = 1.8;  // m
constexpr double kSensorHeight = 0.5;             // m above base_link
constexpr double kPeriod = 0.5;                   // s between clouds
constexpr std::size_t kClouds = 30;

// Along building 079's corridor (y = 0) at 0.4 m per cloud; odometry with 3 % and 1 degree
// of noise per step.
void corridor(Trajectory& truth, Trajectory& odometry) {
  std::mt19937 rng(79);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k < kClouds; ++k) {
    const double t = static_cast<double>(k) * kPeriod;
    truth.push_back({t, {0.5 + 0.4 * static_cast<double>(k), 0.0, 0.0}});
    if (k == 0) {
      odometry.push_back(truth.back());
      continue;
    }
    Pose2D step = between(truth[k - 1].pose, truth[k].pose);
    step.x += 0.012 * unit(rng);
    step.theta += (std::numbers::pi / 180) * unit(rng);
    odometry.push_back({t, compose(odometry.back().pose, step)});
  }
}

TEST(RosbagCloud, PointCloud2BagLocalizesLikeTheCloudFolder) {
  test::ScratchDir scratch;
  const fs::path dir = scratch.path();
  const OctomapTree tree = readOctomap(fs::path(BIOLOC_DATA_DIR) / "octomap" / "fr_079.bt");
  const OccupancyGrid map = sliceOctomap(*tree, {kBandMin, kBandMax, 0.0});
  Trajectory truth, odometry;
  corridor(truth, odometry);

  SpinningLidarModel lidar;
  lidar.azimuth_step = std::numbers::pi / 180;
  lidar.range_max = 20.0;
  lidar.range_noise = 0.01;
  fs::create_directory(dir / "velodyne");
  std::string times;
  {
    rosbag::Bag bag((dir / "clouds.bag").string(), rosbag::bagmode::Write);
    ros1::TFMessage mount;
    mount.transforms.push_back(test::transform(0, "base_link", "velodyne", {}, kSensorHeight));
    bag.write("/tf_static", test::recordTime(0), mount);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const Pose2D& p = truth[k].pose;
      const Eigen::Isometry3d sensor = Eigen::Translation3d(p.x, p.y, kSensorHeight) *
                                       Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ());
      const Cloud3D cloud = simulateSpinningLidar(*tree, sensor, lidar, k);
      char name[32];
      std::snprintf(name, sizeof(name), "%06zu.bin", k);
      writeKittiBin(dir / "velodyne" / name, cloud);
      times += std::to_string(truth[k].stamp) + "\n";
      const double t = truth[k].stamp;
      bag.write("/odom", test::recordTime(t), test::odometryMessage(t, odometry[k].pose));
      bag.write("/velodyne_points", test::recordTime(t), test::cloudMessage(t, "velodyne", cloud));
    }
  }
  test::writeBytes(dir / "times.txt", times);
  writeTum(dir / "odometry.tum", odometry);

  CloudProjectionParams projection;
  projection.z_min = kBandMin;
  projection.z_max = kBandMax;
  projection.binning.range_max = lidar.range_max;
  // The cloud folder's path: project-scan DIR --mount 0,0,0.5,0,0,0, then localize --log.
  CloudProjectionParams mounted = projection;
  mounted.mount.z = kSensorHeight;
  writeCloudSequenceLog(listCloudSequence(dir), readOdometry(dir / "odometry.tum"), mounted,
                        dir / "run.log");
  // The bag's: the mount from /tf_static.
  BagSource source;
  source.cloud_topic = "/velodyne_points";
  source.odom_topic = "/odom";
  source.projection = projection;

  for (const LocalizationMethod method : {LocalizationMethod::PoseCell, LocalizationMethod::Mcl}) {
    LocalizationRunOptions options;
    options.method = method;
    options.initial_pose = truth.front().pose;
    options.initial_sigma = {0.2, 0.1};
    const LocalizationRunResult folder = runLocalization(map, dir / "run.log", options);
    const BagLocalizationResult bag = runBagLocalization(map, dir / "clouds.bag", source, options);
    EXPECT_EQ(bag.bag.scans, kClouds);
    EXPECT_NEAR(bag.bag.mount.z, kSensorHeight, 1e-12);
    EXPECT_GT(bag.bag.projection.filled_beams, 300 * kClouds);
    ASSERT_EQ(folder.trajectory.size(), bag.run.trajectory.size());
    double gap = 0.0;
    for (std::size_t i = 0; i < folder.trajectory.size(); ++i) {
      EXPECT_EQ(folder.trajectory[i].stamp, bag.run.trajectory[i].stamp);
      const Pose2D& a = folder.trajectory[i].pose;
      const Pose2D& b = bag.run.trajectory[i].pose;
      gap = std::max(gap, std::hypot(a.x - b.x, a.y - b.y));
    }
    const std::vector<PoseError> errors = associate(bag.run.trajectory, truth, 1e-6);
    const ErrorStatistics e = summarize(errors, 0, errors.size(), 0.2);
    std::printf("%s: PointCloud2 bag vs cloud folder max %.3g m; bag mean error %.3f m\n",
                method == LocalizationMethod::Mcl ? "mcl" : "posecell", gap, e.mean_dist);
    // The same points and mount; the odometry's heading goes through a quaternion in the bag
    // (1e-16 rad), which the filters carry to a micrometre at most.
    EXPECT_LT(gap, 1e-5);
    EXPECT_LT(e.mean_dist, 0.15);
  }
}

}  // namespace
}  // namespace bioloc
