// End to end on real data: a 16-beam spinning LiDAR simulated by ray casting in 3D against
// the Freiburg 079 OctoMap, each cloud projected to a planar scan, localized (tracking) on
// the 2D slice of the same OctoMap with both methods, and the mean error reported.
//
// A longer run (docs/OCTOMAP.md): set BIOLOC_OCTOMAP_E2E_POSES=300 and
// BIOLOC_OCTOMAP_E2E_AZIMUTH_DEG=0.2, run test_frontend --gtest_filter='CloudLocalization.*'.
// BIOLOC_OCTOMAP_E2E_OUTPUT=DIR keeps the clouds, odometry, log, truth and estimates in DIR.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bioloc/core/evaluation.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "bioloc/frontend/cloud_sequence.hpp"
#include "bioloc/frontend/cloud_sequence_log.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/octomap_lidar_simulator.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "frontend/formats_test_support.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
constexpr double kBandMin = 0.2, kBandMax = 1.8;  // m, map frame (and robot frame: z = 0 alike)
constexpr double kSensorHeight = 0.5;             // m above the robot frame's z = 0
constexpr double kStep = 0.4;                     // m between clouds
constexpr double kPeriod = 0.5;                   // s between clouds

double envOr(const char* name, double fallback) {
  const char* text = std::getenv(name);
  return text != nullptr ? std::atof(text) : fallback;
}

// Along the corridor of building 079 (y = 0, x from -5 to 27) and back, turning on the spot
// at most 30 degrees per step at each end.
Trajectory corridorRun(std::size_t poses) {
  const std::vector<Pose2D> ends = {{-4.0, 0.1, 0.0}, {26.0, -0.1, 0.0}};
  Trajectory out;
  Pose2D pose = {0.5, 0.0, 0.0};
  std::size_t target = 1;
  while (out.size() < poses) {
    out.push_back({static_cast<double>(out.size()) * kPeriod, pose});
    const Pose2D& goal = ends[target];
    const double dx = goal.x - pose.x, dy = goal.y - pose.y;
    const double heading = std::atan2(dy, dx);
    const double turn = normalizeAngle(heading - pose.theta);
    if (std::abs(turn) > 1e-9) {
      pose.theta = normalizeAngle(pose.theta + std::clamp(turn, -kPi / 6, kPi / 6));
    } else if (std::hypot(dx, dy) > kStep) {
      pose.x += kStep * std::cos(heading);
      pose.y += kStep * std::sin(heading);
    } else {
      pose.x = goal.x;
      pose.y = goal.y;
      target = 1 - target;
    }
  }
  return out;
}

// Wheel odometry: the true steps with 3% translation and 1 degree rotation noise per step.
Trajectory noisyOdometry(const Trajectory& truth) {
  std::mt19937 rng(79);
  std::normal_distribution<double> unit(0.0, 1.0);
  Trajectory odometry = {truth.front()};
  for (std::size_t k = 1; k < truth.size(); ++k) {
    Pose2D step = between(truth[k - 1].pose, truth[k].pose);
    const double length = std::hypot(step.x, step.y);
    step.x += 0.03 * length * unit(rng);
    step.y += 0.03 * length * unit(rng);
    step.theta += (kPi / 180) * unit(rng);
    odometry.push_back({truth[k].stamp, compose(odometry.back().pose, step)});
  }
  return odometry;
}

struct Scenario {
  OccupancyGrid map;
  Trajectory truth;
  fs::path log;
  CloudLogReport report;
};

class CloudLocalization : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new test::ScratchDir();
    const char* keep = std::getenv("BIOLOC_OCTOMAP_E2E_OUTPUT");
    output_ = keep != nullptr ? fs::path(keep) : scratch_->path();
    fs::create_directories(output_);
    scenario_ = new Scenario(build(output_));
  }
  static void TearDownTestSuite() {
    delete scenario_;
    delete scratch_;
  }

  static Scenario build(const fs::path& dir) {
    Scenario s;
    const OctomapTree tree = readOctomap(fs::path(BIOLOC_DATA_DIR) / "octomap" / "fr_079.bt");
    s.map = sliceOctomap(*tree, {kBandMin, kBandMax, 0.0});
    s.truth = corridorRun(static_cast<std::size_t>(envOr("BIOLOC_OCTOMAP_E2E_POSES", 60)));

    SpinningLidarModel lidar;  // 16 rings over +-15 degrees
    lidar.azimuth_step = envOr("BIOLOC_OCTOMAP_E2E_AZIMUTH_DEG", 1.0) * kPi / 180;
    lidar.range_max = 20.0;
    lidar.range_noise = 0.01;
    fs::create_directory(dir / "velodyne");
    std::string times;
    for (std::size_t k = 0; k < s.truth.size(); ++k) {
      const Pose2D& p = s.truth[k].pose;
      const Eigen::Isometry3d sensor = Eigen::Translation3d(p.x, p.y, kSensorHeight) *
                                       Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ());
      char name[32];
      std::snprintf(name, sizeof(name), "%06zu.bin", k);
      writeKittiBin(dir / "velodyne" / name, simulateSpinningLidar(*tree, sensor, lidar, k));
      times += std::to_string(s.truth[k].stamp) + "\n";
    }
    test::writeBytes(dir / "times.txt", times);
    writeTum(dir / "truth.tum", s.truth);
    writeTum(dir / "odometry.tum", noisyOdometry(s.truth));

    CloudProjectionParams projection;
    projection.mount.z = kSensorHeight;
    projection.z_min = kBandMin;
    projection.z_max = kBandMax;
    projection.binning.beams = 360;
    projection.binning.range_max = lidar.range_max;
    s.log = dir / "run.log";
    s.report = writeCloudSequenceLog(listCloudSequence(dir), readOdometry(dir / "odometry.tum"),
                                     projection, s.log);
    return s;
  }

  static ErrorStatistics localize(LocalizationMethod method, const char* name) {
    LocalizationRunOptions options;
    options.method = method;
    options.initial_pose = scenario_->truth.front().pose;
    options.initial_sigma = {0.2, 0.1};
    const LocalizationRunResult run = runLocalization(scenario_->map, scenario_->log, options);
    EXPECT_EQ(run.scans, scenario_->truth.size());
    writeTum(output_ / ("estimate-" + std::string(name) + ".tum"), run.trajectory);
    const std::vector<PoseError> errors = associate(run.trajectory, scenario_->truth, 1e-6);
    EXPECT_EQ(errors.size(), scenario_->truth.size());
    return summarize(errors, 0, errors.size(), 0.2);
  }

  static test::ScratchDir* scratch_;
  static fs::path output_;
  static Scenario* scenario_;
};

test::ScratchDir* CloudLocalization::scratch_ = nullptr;
fs::path CloudLocalization::output_;
Scenario* CloudLocalization::scenario_ = nullptr;

TEST_F(CloudLocalization, TheRunStaysInTheCorridorsFreeSpace) {
  const Scenario& s = *scenario_;
  for (const StampedPose& p : s.truth) {
    EXPECT_EQ(s.map.atWorld(p.pose.x, p.pose.y), Occupancy::Free) << p.pose.x << "," << p.pose.y;
  }
  EXPECT_EQ(s.report.written, s.truth.size());
  // Every cloud projects to a scan with returns all around (walls within 20 m).
  EXPECT_GT(s.report.totals.filled_beams, 300 * s.truth.size());
}

TEST_F(CloudLocalization, PoseCellsTrackOnTheSlice) {
  const ErrorStatistics e = localize(LocalizationMethod::PoseCell, "posecell");
  std::printf(
      "posecell on the fr_079 slice: mean error %.3f m, max %.3f m, mean |dyaw| %.4f rad "
      "over %zu scans\n",
      e.mean_dist, e.max_dist, e.mean_abs_dyaw, e.n);
  RecordProperty("posecell_mean_error_m", std::to_string(e.mean_dist));
  EXPECT_LT(e.mean_dist, 0.15);
  EXPECT_LT(e.max_dist, 0.5);
}

TEST_F(CloudLocalization, MclTracksOnTheSlice) {
  const ErrorStatistics e = localize(LocalizationMethod::Mcl, "mcl");
  std::printf(
      "mcl on the fr_079 slice: mean error %.3f m, max %.3f m, mean |dyaw| %.4f rad "
      "over %zu scans\n",
      e.mean_dist, e.max_dist, e.mean_abs_dyaw, e.n);
  RecordProperty("mcl_mean_error_m", std::to_string(e.mean_dist));
  EXPECT_LT(e.mean_dist, 0.15);
  EXPECT_LT(e.max_dist, 0.5);
}

}  // namespace
}  // namespace bioloc
