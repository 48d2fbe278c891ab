#pragma once

// Shared by the fault-injection tests: the scratch directory and file helpers
// (support/scratch_files.hpp), a small asymmetric room, scans ray-cast in it, both
// localizers built on it, synthetic CARMEN logs, and checks on what a localizer outputs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/localizer.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/core/trajectory.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/maps/ray_caster.hpp"
#include "support/scratch_files.hpp"

namespace bioloc::robustness {

inline constexpr double kPi = std::numbers::pi;

using test::readBytes;
using test::ScratchDir;
using test::writeBytes;

/// @brief An axis-aligned block of wall, world metres.
struct Box {
  double x0, y0, x1, y1;
};

/// @brief A width x height room at the origin with a one-cell wall all round and blocks.
inline OccupancyGrid makeRoom(double width, double height, double resolution,
                              const std::vector<Box>& boxes) {
  GridGeometry g;
  g.resolution = resolution;
  g.width = static_cast<int>(std::lround(width / resolution));
  g.height = static_cast<int>(std::lround(height / resolution));
  OccupancyGrid map(g, Occupancy::Free);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.cellCenterX(ix);
      const double y = g.cellCenterY(iy);
      bool wall = ix == 0 || iy == 0 || ix == g.width - 1 || iy == g.height - 1;
      for (const Box& b : boxes) wall = wall || (x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1);
      if (wall) map.set(ix, iy, Occupancy::Occupied);
    }
  }
  return map;
}

/// @brief The map, likelihood field and free mask both localizers run on.
struct World {
  OccupancyGrid map;
  LikelihoodGrid field;
  Grid2D<std::uint8_t> free_mask;
};

/// @brief An 8 m x 6 m room at 0.05 m with three blocks that break its symmetry.
inline const World& asymmetricRoom() {
  static const World world = [] {
    World w;
    w.map = makeRoom(8.0, 6.0, 0.05,
                     {{1.5, 1.0, 2.5, 1.8}, {5.0, 3.5, 5.6, 6.0}, {6.4, 0.0, 8.0, 1.4}});
    w.field = buildLikelihoodField(w.map, {0.1, 1.0});
    w.free_mask = w.map.freeMask();
    return w;
  }();
  return world;
}

/// @brief The beam layout of the simulated LiDAR: 180 beams over 360 degrees, 10 m range.
struct LidarLayout {
  std::size_t beams = 180;
  double angle_min = -kPi;
  double angle_increment = 2.0 * kPi / 180.0;
  double range_max = 10.0;
};

/// @brief A noise-free scan ray-cast in the map from a robot pose (sensor at the robot).
inline LaserScan castScan(const OccupancyGrid& map, const Pose2D& pose, double stamp,
                          const LidarLayout& layout = {}) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = layout.angle_min;
  scan.angle_increment = layout.angle_increment;
  scan.range_min = 0.0;
  scan.range_max = layout.range_max;
  scan.ranges.resize(layout.beams);
  for (std::size_t i = 0; i < layout.beams; ++i) {
    const double r = castRay(map, pose.x, pose.y, pose.theta + scan.angle(i), layout.range_max);
    scan.ranges[i] = static_cast<float>(r);
  }
  return scan;
}

/// @brief The true poses of a drive through the room: 0.1 m steps east, then north.
inline std::vector<Pose2D> truePath(std::size_t steps) {
  std::vector<Pose2D> path;
  Pose2D p{1.0, 3.0, 0.0};
  for (std::size_t k = 0; k < steps; ++k) {
    path.push_back(p);
    if (p.x < 4.0) {
      p.x += 0.1;
    } else {
      p.theta = kPi / 2.0;
      p.y = std::min(p.y + 0.1, 5.0);
    }
  }
  return path;
}

/// @brief Which localizer a test runs.
enum class Method { PoseCell, Mcl };

inline std::string methodName(const testing::TestParamInfo<Method>& info) {
  return info.param == Method::PoseCell ? "PoseCell" : "Mcl";
}

/// @brief Pose-cell parameters for the small room: the defaults, with fewer samples.
inline PoseCellParams testPoseCellParams() {
  PoseCellParams p;
  p.init_samples = 500;
  return p;
}

/// @brief MCL parameters for the small room: AMCL's defaults with fewer particles.
inline MclParams testMclParams() {
  MclParams p;
  p.min_particles = 200;
  p.max_particles = 1000;
  return p;
}

/// @brief A localizer of the given method on the room (the room outlives it).
inline std::unique_ptr<Localizer> makeLocalizer(Method method,
                                                const World& world = asymmetricRoom()) {
  if (method == Method::PoseCell) {
    return std::make_unique<PoseCellLocalizer>(world.field, world.field, world.free_mask,
                                               testPoseCellParams());
  }
  return std::make_unique<MclLocalizer>(world.field, world.free_mask, testMclParams());
}

/// @brief Whether every component of a pose is finite.
inline bool isFinite(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

/// @brief Whether an estimate is usable: finite pose, confidence in [0, 1], finite covariance.
inline ::testing::AssertionResult isUsable(const PoseEstimate& e) {
  if (!isFinite(e.pose)) {
    return ::testing::AssertionFailure()
           << "pose (" << e.pose.x << ", " << e.pose.y << ", " << e.pose.theta << ")";
  }
  if (!(e.confidence >= 0.0 && e.confidence <= 1.0)) {
    return ::testing::AssertionFailure() << "confidence " << e.confidence;
  }
  if (!e.covariance.allFinite()) return ::testing::AssertionFailure() << "covariance not finite";
  return ::testing::AssertionSuccess();
}

/// @brief Planar distance between two poses.
inline double distance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/// @brief One scan of a synthetic CARMEN log: the odometry pose and the scan.
struct LogScan {
  Pose2D odom;
  LaserScan scan;
};

/// @brief Writes scans as ROBOTLASER1 lines (robot pose = laser pose = odom), each after
/// `odom_per_scan` ODOM lines at the same pose.
inline void writeLog(const std::filesystem::path& path, const std::vector<LogScan>& scans,
                     std::size_t odom_per_scan = 1) {
  carmen::LogWriter writer(path);
  for (const LogScan& s : scans) {
    for (std::size_t k = 0; k < odom_per_scan; ++k) {
      carmen::OdomMessage odom;
      odom.pose = s.odom;
      odom.stamps.ipc = odom.stamps.logger = s.scan.stamp;
      writer.write(odom);
    }
    carmen::LaserMessage laser;
    laser.type = carmen::LaserType::RobotLaser1;
    laser.scan = s.scan;
    laser.scan.sensor_offset = Pose2D{};
    laser.laser_pose = s.odom;
    laser.robot_pose = s.odom;
    laser.stamps.ipc = laser.stamps.logger = s.scan.stamp;
    writer.write(laser);
  }
  writer.close();
}

/// @brief A ROBOTLASER1 line with robot pose = laser pose = `pose`, written by hand so that
/// it can hold what LogWriter refuses to write (poses whose difference overflows).
inline std::string robotLaser1Line(const Pose2D& pose, const LaserScan& scan) {
  std::ostringstream line;
  line.precision(17);
  line << "ROBOTLASER1 0 " << scan.angle_min << ' '
       << scan.angle_increment * static_cast<double>(scan.ranges.size() - 1) << ' '
       << scan.angle_increment << ' ' << scan.range_max << " 0 0 " << scan.ranges.size();
  for (const float r : scan.ranges) line << ' ' << (std::isfinite(r) ? r : scan.range_max);
  line << " 0";
  for (int k = 0; k < 2; ++k) line << ' ' << pose.x << ' ' << pose.y << ' ' << pose.theta;
  line << " 0 0 0 0 0 " << scan.stamp << " host " << scan.stamp << '\n';
  return line.str();
}

/// @brief A drive along truePath(steps): perfect odometry, noise-free scans 0.1 s apart.
inline std::vector<LogScan> driveScans(std::size_t steps, const World& world = asymmetricRoom()) {
  std::vector<LogScan> scans;
  const std::vector<Pose2D> path = truePath(steps);
  for (std::size_t k = 0; k < path.size(); ++k) {
    scans.push_back({path[k], castScan(world.map, path[k], 0.1 * static_cast<double>(k))});
  }
  return scans;
}

/// @brief Run options for the room: the test parameters, tracking from the true start.
inline LocalizationRunOptions runOptions(Method method, bool tracking = true) {
  LocalizationRunOptions o;
  o.method = method == Method::PoseCell ? LocalizationMethod::PoseCell : LocalizationMethod::Mcl;
  o.config.posecell.network = testPoseCellParams();
  o.config.posecell.field = {0.1, 1.0};
  o.config.mcl = testMclParams();
  o.config.mcl.gate.min_distance = 0.0;
  o.config.mcl.gate.min_angle = 0.0;
  if (tracking) o.initial_pose = truePath(1).front();
  o.initial_sigma = {0.2, 0.1};
  return o;
}

/// @brief One pose per scan, at the scan's stamp, every one finite.
inline void expectOnePosePerScan(const LocalizationRunResult& r,
                                 const std::vector<LogScan>& scans) {
  ASSERT_EQ(r.trajectory.size(), scans.size());
  EXPECT_EQ(r.scans, scans.size());
  for (std::size_t k = 0; k < scans.size(); ++k) {
    EXPECT_EQ(r.trajectory[k].stamp, scans[k].scan.stamp) << "scan " << k;
    EXPECT_TRUE(isFinite(r.trajectory[k].pose)) << "scan " << k;
  }
}

}  // namespace bioloc::robustness
