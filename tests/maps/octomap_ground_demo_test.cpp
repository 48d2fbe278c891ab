// The outdoor OctoMap of docs/OCTOMAP.md ("Ground-relative slices"): a simulated robot with a
// 32-beam LiDAR drives over hilly ground with buildings, trees, a wall and a footbridge, and
// its scans are inserted into an OcTree as octomap_server would. Skipped unless
// BIOLOC_GROUND_DEMO_OUTPUT names the .bt file to write (a minute or two).
// BIOLOC_GROUND_DEMO_CLOUDS=DIR also writes the drive as a cloud sequence for `project-scan`:
// DIR/velodyne/*.bin (KITTI, sensor frame), DIR/times.txt, DIR/truth.tum and
// DIR/odometry.tum (3 % and 1 degree of noise per step).
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bioloc/maps/octomap_lidar_simulator.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "maps/octomap_terrain.hpp"

namespace bioloc {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Rolling hills rising to the east, and a 0.6 m terrace along the north edge.
double hills(double x, double y) {
  const double rolling = 1.2 * std::sin(x / 6.0) * std::cos(y / 7.0) + 0.06 * x;
  return rolling + (y > 26.0 ? 0.6 : 0.0);
}

test::Terrain campus() {
  test::Terrain t;
  t.size_x = 40.0;
  t.size_y = 30.0;
  t.free_above = 0.0;  // the world holds occupied voxels only; the scans carve the free space
  t.ground = hills;
  t.slope_deg = [](double x, double y) {
    const double e = 1e-3;
    const double gx = (hills(x + e, y) - hills(x - e, y)) / (2 * e);
    const double gy = (hills(x, y + e) - hills(x, y - e)) / (2 * e);
    return std::atan(std::hypot(gx, gy)) * kDeg;
  };
  t.boxes.push_back({6.0, 12.0, 18.0, 23.0, 0.0, 4.0});   // a building
  t.boxes.push_back({26.0, 33.0, 4.0, 9.0, 0.0, 5.0});    // another
  t.boxes.push_back({15.0, 25.0, 12.0, 12.3, 0.0, 1.2});  // a garden wall
  for (int i = 0; i < 8; ++i) {                           // a row of trees
    const double x = 4.0 + 4.0 * i;
    t.boxes.push_back({x, x + 0.3, 3.0, 3.3, 0.0, 3.0});
  }
  t.boxes.push_back({18.0, 21.0, 20.0, 26.0, 3.0, 3.3});  // a footbridge deck, 3 m up
  return t;
}

// Poses along the loop the robot drives, 1 m apart (x, y, heading).
std::vector<Eigen::Vector3d> loop() {
  std::vector<Eigen::Vector3d> poses;
  const std::vector<Eigen::Vector2d> corners{{2, 1.5}, {37, 1.5}, {37, 15}, {22, 16}, {15, 16},
                                             {15, 25}, {3, 25},   {2, 10},  {2, 1.5}};
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const Eigen::Vector2d a = corners[k], b = corners[k + 1];
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int steps = static_cast<int>((b - a).norm());
    for (int s = 0; s < steps; ++s) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(s) / steps);
      poses.emplace_back(p.x(), p.y(), heading);
    }
  }
  return poses;
}

// The drive as KITTI clouds with stamps, ground truth and noisy odometry (TUM, 2D poses).
class CloudWriter {
 public:
  explicit CloudWriter(const char* dir) : dir_(dir != nullptr ? dir : "") {
    if (dir_.empty()) return;
    std::filesystem::create_directories(dir_ / "velodyne");
    times_.open(dir_ / "times.txt");
    truth_.open(dir_ / "truth.tum");
    odometry_.open(dir_ / "odometry.tum");
  }
  void add(const Eigen::Vector3d& pose, const std::vector<Eigen::Vector3f>& cloud) {
    if (dir_.empty()) return;
    char name[32];
    std::snprintf(name, sizeof(name), "%06zu.bin", count_);
    std::ofstream bin(dir_ / "velodyne" / name, std::ios::binary);
    for (const Eigen::Vector3f& p : cloud) {
      const float v[4] = {p.x(), p.y(), p.z(), 0.0f};
      bin.write(reinterpret_cast<const char*>(v), sizeof(v));
    }
    const double stamp = static_cast<double>(count_);
    times_ << stamp << "\n";
    tum(truth_, stamp, pose);
    if (count_ == 0) {
      odom_ = pose;
    } else {  // the true step in the robot frame, with noise, composed onto the odometry
      const double c = std::cos(last_.z()), s = std::sin(last_.z());
      const double dx = pose.x() - last_.x(), dy = pose.y() - last_.y();
      double fx = c * dx + s * dy, fy = -s * dx + c * dy, dt = pose.z() - last_.z();
      const double length = std::hypot(fx, fy);
      fx += 0.03 * length * unit_(rng_);
      fy += 0.03 * length * unit_(rng_);
      dt += unit_(rng_) / kDeg;
      odom_ = {odom_.x() + std::cos(odom_.z()) * fx - std::sin(odom_.z()) * fy,
               odom_.y() + std::sin(odom_.z()) * fx + std::cos(odom_.z()) * fy, odom_.z() + dt};
    }
    tum(odometry_, stamp, odom_);
    last_ = pose;
    ++count_;
  }

 private:
  static void tum(std::ofstream& out, double stamp, const Eigen::Vector3d& p) {
    char line[160];
    std::snprintf(line, sizeof(line), "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", stamp, p.x(), p.y(),
                  std::sin(p.z() / 2), std::cos(p.z() / 2));
    out << line;
  }
  std::filesystem::path dir_;
  std::ofstream times_, truth_, odometry_;
  std::size_t count_ = 0;
  Eigen::Vector3d last_{0, 0, 0}, odom_{0, 0, 0};
  std::mt19937 rng_{19};
  std::normal_distribution<double> unit_{0.0, 1.0};
};

TEST(OctomapGroundDemo, WritesTheOutdoorDemoMap) {
  const char* output = std::getenv("BIOLOC_GROUND_DEMO_OUTPUT");
  if (output == nullptr) GTEST_SKIP() << "set BIOLOC_GROUND_DEMO_OUTPUT=FILE.bt to write it";
  const test::Terrain t = campus();
  const octomap::OcTree world = test::terrainTree(t);
  SpinningLidarModel lidar;
  lidar.rings = 32;
  lidar.elevation_min = -30.0 / kDeg;
  lidar.elevation_max = 10.0 / kDeg;
  lidar.azimuth_step = 0.5 / kDeg;
  lidar.range_max = 25.0;
  lidar.range_noise = 0.01;
  octomap::OcTree map(t.resolution);
  std::uint64_t seed = 1;
  CloudWriter clouds(std::getenv("BIOLOC_GROUND_DEMO_CLOUDS"));
  for (const Eigen::Vector3d& pose : loop()) {
    const double z = hills(pose.x(), pose.y()) + 1.0;  // the sensor 1 m above the ground
    const Eigen::Isometry3d sensor = Eigen::Translation3d(pose.x(), pose.y(), z) *
                                     Eigen::AngleAxisd(pose.z(), Eigen::Vector3d::UnitZ());
    octomap::Pointcloud cloud;
    const std::vector<Eigen::Vector3f> hits = simulateSpinningLidar(world, sensor, lidar, seed++);
    clouds.add(pose, hits);
    for (const Eigen::Vector3f& p : hits) {
      const Eigen::Vector3d w = sensor * p.cast<double>();
      cloud.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()),
                      static_cast<float>(w.z()));
    }
    map.insertPointCloud(cloud,
                         octomap::point3d(static_cast<float>(pose.x()),
                                          static_cast<float>(pose.y()), static_cast<float>(z)),
                         lidar.range_max);
  }
  map.updateInnerOccupancy();
  map.prune();
  ASSERT_TRUE(map.writeBinary(output)) << output;
  // How well the ground slice matches the known obstacles, over the cells the map knows.
  const OccupancyGrid known = test::terrainObstacles(t, 0.3, 1.5, 30.0);
  OctomapSliceParams ground{0.3, 1.5, 0.0};
  ground.z_reference = ZReference::Ground;
  const OccupancyGrid sliced = sliceOctomap(map, ground);
  const OccupancyGrid fixed = sliceOctomap(map, {0.3, 1.5, 0.0});
  for (const auto& [name, grid] : {std::pair{"ground", &sliced}, std::pair{"absolute", &fixed}}) {
    std::size_t seen = 0, same = 0;
    const GridGeometry& g = known.geometry();
    for (int iy = 0; iy < g.height; ++iy) {
      for (int ix = 0; ix < g.width; ++ix) {
        const Occupancy s = grid->atWorld(g.cellCenterX(ix), g.cellCenterY(iy));
        if (s == Occupancy::Unknown) continue;
        ++seen;
        same += s == known.at(ix, iy) ? 1 : 0;
      }
    }
    std::printf(
        "[ demo     ] %s slice: %zu known cells, %.2f %% match the true obstacles, %zu "
        "occupied\n",
        name, seen, 100.0 * static_cast<double>(same) / static_cast<double>(seen),
        grid->count(Occupancy::Occupied));
  }
}

}  // namespace
}  // namespace bioloc
