// A bundled CARMEN case (sim-maze-tracking) written as a bag with the rosbag API, then
// localized from the bag: the trajectory must be the CARMEN run's up to the float rounding
// a LaserScan's float32 geometry brings. BIOLOC_ROSBAG_OUTPUT=DIR keeps the bags there
// (docs/ROSBAG.md measures with them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "bioloc/core/evaluation.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/rosbag_conversion.hpp"
#include "bioloc/frontend/rosbag_localization.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "rosbag/bag_writing.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

class RosbagCase : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new test::ScratchDir();
    const char* keep = std::getenv("BIOLOC_ROSBAG_OUTPUT");
    dir_ = new fs::path(keep != nullptr ? fs::path(keep) : scratch_->path());
    fs::create_directories(*dir_);
    test::writeBagFromLog(kCase.runLog(), *dir_ / "sim-maze-tracking.bag");
    test::CaseBagLayout tf;
    tf.odom_topic = false;
    tf.tf_odometry = true;
    test::writeBagFromLog(kCase.runLog(), *dir_ / "sim-maze-tracking-tf.bag", tf);
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete scratch_;
  }

  static LocalizationRunOptions runOptions(LocalizationMethod method) {
    const CaseMeta meta = readCaseMeta(kCase.meta());
    LocalizationRunOptions o;
    o.method = method;
    o.initial_pose = meta.initial_pose;
    o.initial_sigma = *meta.initial_sigma;
    return o;
  }

  static BagSource odomTopicSource() {
    BagSource s;
    s.scan_topic = "/scan";
    s.odom_topic = "/odom";
    return s;
  }

  static inline const CaseDirectory kCase{fs::path(BIOLOC_DATA_DIR) / "sim-maze-tracking"};
  static inline test::ScratchDir* scratch_ = nullptr;
  static inline fs::path* dir_ = nullptr;
};

// Largest position and heading differences between two trajectories of the same stamps.
struct Difference {
  double position = 0.0, heading = 0.0;
};

Difference compare(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.size(), b.size());
  Difference d;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(a[i].stamp, b[i].stamp) << "pose " << i;
    d.position =
        std::max(d.position, std::hypot(a[i].pose.x - b[i].pose.x, a[i].pose.y - b[i].pose.y));
    d.heading = std::max(d.heading, std::abs(normalizeAngle(a[i].pose.theta - b[i].pose.theta)));
  }
  return d;
}

// The CARMEN log with each scan's geometry rounded to float32, as a LaserScan carries it:
// the one difference a bag of the case has from the case.
// Not inlined on purpose: GCC 12 at -O2 vectorizes the two adjacent double -> float ->
// double conversions below into code that drops the rounding (seen on Debian 12's g++).
[[gnu::noinline]] double roundToFloat(double v) { return static_cast<float>(v); }

void writeFloatGeometryLog(const fs::path& log, const fs::path& out) {
  carmen::LogReader reader(log);
  carmen::LogWriter writer(out);
  while (auto m = reader.next()) {
    if (auto* l = std::get_if<carmen::LaserMessage>(&*m)) {
      l->scan.angle_min = roundToFloat(l->scan.angle_min);
      l->scan.angle_increment = roundToFloat(l->scan.angle_increment);
    }
    writer.write(*m);
  }
  writer.close();
}

double meanError(const Trajectory& estimate, const Trajectory& truth) {
  const std::vector<PoseError> errors = associate(estimate, truth, 0.02);
  return summarize(errors, 0, errors.size(), 0.2).mean_dist;
}

// Same run as the CARMEN case up to float rounding: the run of the case with its scan
// geometry in float32 (to 1e-9), and as accurate as the case itself. (The filters amplify the
// 1e-7 rad of rounding: MCL resamples differently, the pose cells drop other cells under the
// threshold, so the trajectories themselves part by centimetres.)
TEST_F(RosbagCase, BagGivesTheCarmenTrajectory) {
  const OccupancyGrid map = loadRosMap(kCase.mapYaml());
  const Trajectory truth = readTum(kCase.groundTruth());
  const fs::path rounded = scratch_->path() / "float-geometry.log";
  writeFloatGeometryLog(kCase.runLog(), rounded);
  for (const LocalizationMethod method : {LocalizationMethod::PoseCell, LocalizationMethod::Mcl}) {
    const char* name = method == LocalizationMethod::Mcl ? "mcl" : "posecell";
    const LocalizationRunResult carmen = runLocalization(map, kCase.runLog(), runOptions(method));
    const LocalizationRunResult carmen_float = runLocalization(map, rounded, runOptions(method));
    const BagLocalizationResult bag = runBagLocalization(map, *dir_ / "sim-maze-tracking.bag",
                                                         odomTopicSource(), runOptions(method));
    EXPECT_EQ(bag.bag.scans, 2001U);
    EXPECT_EQ(bag.bag.without_odometry, 0U);
    EXPECT_EQ(bag.bag.odometry_samples, 4001U);
    // Up to the log's ROBOTLASER1 sensor offset, between(robot pose, laser pose): zero to
    // 1e-16 where the bag's is exactly zero.
    const Difference same = compare(carmen_float.trajectory, bag.run.trajectory);
    EXPECT_LT(same.position, 1e-9) << name;
    EXPECT_LT(same.heading, 1e-9) << name;
    const Difference d = compare(carmen.trajectory, bag.run.trajectory);
    const double e_carmen = meanError(carmen.trajectory, truth);
    const double e_bag = meanError(bag.run.trajectory, truth);
    std::printf(
        "%s: bag vs CARMEN max %.4f m, %.4f rad; mean error %.4f m (bag) vs %.4f m (CARMEN)\n",
        name, d.position, d.heading, e_bag, e_carmen);
    EXPECT_LT(std::abs(e_bag - e_carmen), 0.01) << name;
    EXPECT_LT(d.position, 0.1) << name;
  }
}

TEST_F(RosbagCase, TfOdometryMatchesTheOdometryTopic) {
  BagReadStats from_topic, from_tf;
  Trajectory a, b;
  {
    BagScanReader r(*dir_ / "sim-maze-tracking.bag", odomTopicSource());
    while (auto s = r.next()) a.push_back({s->scan.stamp, s->odometry});
    from_topic = r.stats();
  }
  {
    BagSource s;
    s.scan_topic = "/scan";  // odometry: odom -> base_link on /tf, the defaults
    BagScanReader r(*dir_ / "sim-maze-tracking-tf.bag", s);
    while (auto m = r.next()) b.push_back({m->scan.stamp, m->odometry});
    from_tf = r.stats();
  }
  ASSERT_EQ(a.size(), 2001U);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].stamp, b[i].stamp);
    ASSERT_EQ(a[i].pose.x, b[i].pose.x);
    ASSERT_EQ(a[i].pose.y, b[i].pose.y);
    ASSERT_EQ(a[i].pose.theta, b[i].pose.theta);
  }
  EXPECT_EQ(from_tf.odometry_samples, from_topic.odometry_samples);
  EXPECT_EQ(from_tf.mount_source, "same frame as base_link");
}

// convert bag writes a log whose run is the bag's run, exactly.
TEST_F(RosbagCase, ConvertedLogGivesTheBagTrajectory) {
  const OccupancyGrid map = loadRosMap(kCase.mapYaml());
  const fs::path bag = *dir_ / "sim-maze-tracking.bag";
  const fs::path out = scratch_->path() / "converted";
  const BagConversionReport report = convertBag(bag, odomTopicSource(), out);
  EXPECT_TRUE(report.case_directory);
  EXPECT_EQ(report.bag.scans, 2001U);
  EXPECT_EQ(report.odometry_lines, 4001U);
  const CaseMeta meta = readCaseMeta(out / "meta.json");
  EXPECT_EQ(meta.scenario, "global");
  EXPECT_FALSE(fs::exists(out / "map.yaml"));

  const LocalizationRunOptions o = runOptions(LocalizationMethod::PoseCell);
  const LocalizationRunResult from_log = runLocalization(map, out / "run.log", o);
  const BagLocalizationResult from_bag = runBagLocalization(map, bag, odomTopicSource(), o);
  const Difference d = compare(from_log.trajectory, from_bag.run.trajectory);
  // The log's ROBOTLASER1 sensor offset is between(robot pose, laser pose): zero up to
  // 1e-16 where the bag's is exactly zero.
  EXPECT_LT(d.position, 1e-9);
  EXPECT_LT(d.heading, 1e-9);
}

}  // namespace
}  // namespace bioloc
