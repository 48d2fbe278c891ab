#include "bioloc/frontend/sim/case_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <variant>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/ray_caster.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "sim/sim_test_support.hpp"

namespace bioloc::sim {
namespace {

namespace fs = std::filesystem;

struct ReadBack {
  std::vector<carmen::OdomMessage> odom;
  std::vector<carmen::LaserMessage> laser;
  std::vector<carmen::TruePosMessage> truepos;
  std::vector<carmen::Message> all;
  carmen::ReaderStats stats;
};

ReadBack readLog(const fs::path& log) {
  ReadBack r;
  carmen::LogReader reader(log);
  while (auto m = reader.next()) {
    r.all.push_back(*m);
    if (auto* o = std::get_if<carmen::OdomMessage>(&*m)) r.odom.push_back(*o);
    if (auto* l = std::get_if<carmen::LaserMessage>(&*m)) r.laser.push_back(*l);
    if (auto* t = std::get_if<carmen::TruePosMessage>(&*m)) r.truepos.push_back(*t);
  }
  r.stats = reader.stats();
  return r;
}

SimConfig shortConfig(Scenario scenario, double duration) {
  SimConfig c;
  c.scenario = scenario;
  c.duration = duration;
  c.lidar.beams = 120;
  return c;
}

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(CaseSimulator, WritesACaseTheReadersReadBack) {
  test::TempDir dir;
  const SimConfig c = shortConfig(Scenario::Kidnap, 40.0);
  const SimSummary summary = simulateCase(c, dir.path());
  const CaseDirectory out{dir.path()};
  for (const fs::path& p : {out.mapYaml(), out.runLog(), out.groundTruth(), out.meta()}) {
    EXPECT_TRUE(fs::exists(p)) << p;
  }
  EXPECT_TRUE(fs::exists(dir.path() / "map.pgm"));

  const ReadBack log = readLog(out.runLog());
  EXPECT_EQ(log.odom.size(), 40u * 20u + 1u);
  EXPECT_EQ(log.laser.size(), 40u * 10u + 1u);
  EXPECT_EQ(log.truepos.size(), log.laser.size());
  EXPECT_EQ(summary.scans, log.laser.size());
  EXPECT_EQ(summary.odometry, log.odom.size());
  EXPECT_TRUE(log.stats.skipped.empty());
  EXPECT_EQ(log.stats.backwards_stamps, 0u);
  EXPECT_EQ(log.stats.invalid_ranges, 0u);

  // Message order: ODOM first on ties; every ROBOTLASER1 followed by its TRUEPOS, whose odom
  // pose and the laser's robot pose are the latest ODOM.
  const carmen::OdomMessage* last_odom = nullptr;
  for (std::size_t i = 0; i < log.all.size(); ++i) {
    if (const auto* o = std::get_if<carmen::OdomMessage>(&log.all[i])) last_odom = o;
    const auto* l = std::get_if<carmen::LaserMessage>(&log.all[i]);
    if (l == nullptr) continue;
    ASSERT_NE(last_odom, nullptr);
    ASSERT_LT(i + 1, log.all.size());
    const auto* t = std::get_if<carmen::TruePosMessage>(&log.all[i + 1]);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->stamps.ipc, l->stamps.ipc);
    EXPECT_LE(last_odom->stamps.ipc, l->stamps.ipc);
    EXPECT_EQ(l->robot_pose.x, last_odom->pose.x);
    EXPECT_EQ(t->odom_pose.y, last_odom->pose.y);
    EXPECT_EQ(l->type, carmen::LaserType::RobotLaser1);
    EXPECT_EQ(l->scan.ranges.size(), 120u);
    EXPECT_NEAR(l->scan.angle_min, -std::numbers::pi, 1e-12);
    EXPECT_NEAR(l->scan.angle_increment, 2.0 * std::numbers::pi / 120.0, 1e-12);
    EXPECT_DOUBLE_EQ(l->scan.range_max, c.lidar.range_max);
  }
  EXPECT_DOUBLE_EQ(log.laser.front().stamps.ipc, 0.0);
  EXPECT_DOUBLE_EQ(log.laser.back().stamps.ipc, 40.0);

  // The ground truth is the TRUEPOS pose at every scan.
  const Trajectory truth = readTum(out.groundTruth());
  ASSERT_EQ(truth.size(), log.truepos.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_DOUBLE_EQ(truth[i].stamp, log.laser[i].stamps.ipc);
    EXPECT_NEAR(truth[i].pose.x, log.truepos[i].true_pose.x, 1e-6);
    EXPECT_NEAR(truth[i].pose.y, log.truepos[i].true_pose.y, 1e-6);
    EXPECT_NEAR(normalizeAngle(truth[i].pose.theta - log.truepos[i].true_pose.theta), 0.0, 1e-6);
  }

  const CaseMeta meta = readCaseMeta(out.meta());
  EXPECT_EQ(meta.scenario, "kidnap");
  ASSERT_TRUE(meta.initial_pose.has_value());
  EXPECT_NEAR(meta.initial_pose->x, truth.front().pose.x, 1e-6);
  EXPECT_NEAR(meta.initial_pose->y, truth.front().pose.y, 1e-6);
  ASSERT_TRUE(meta.initial_sigma.has_value());
  EXPECT_DOUBLE_EQ((*meta.initial_sigma)[0], 0.3);
  EXPECT_DOUBLE_EQ((*meta.initial_sigma)[1], 0.2);
  EXPECT_EQ(meta.extra.at("generator"), "bioloc simulate");
  EXPECT_EQ(meta.extra.at("world"), "maze");
  EXPECT_EQ(meta.extra.at("seed"), 1);
  EXPECT_EQ(meta.extra.at("lidar").at("beams"), 120);

  const OccupancyGrid map = loadRosMap(out.mapYaml());
  EXPECT_DOUBLE_EQ(map.geometry().resolution, c.map_resolution);
  EXPECT_GT(map.count(Occupancy::Free), 10000u);
}

// Kidnaps at duration/4 (1–3 m) and 3·duration/4 (> 5 m): the truth jumps there and only
// there, while odometry reports no more than one sample's motion across the jump.
TEST(CaseSimulator, KidnapsAreWhereTheMetaSaysAndOdometryDoesNotSeeThem) {
  test::TempDir dir;
  SimConfig c = shortConfig(Scenario::Kidnap, 80.0);
  c.odom_noise = {0, 0, 0, 0};
  simulateCase(c, dir.path());
  const CaseDirectory out{dir.path()};
  const CaseMeta meta = readCaseMeta(out.meta());
  ASSERT_EQ(meta.kidnaps.size(), 2u);
  EXPECT_DOUBLE_EQ(meta.kidnaps[0], 20.0);
  EXPECT_DOUBLE_EQ(meta.kidnaps[1], 60.0);

  const ReadBack log = readLog(out.runLog());
  const double max_step = c.motion.max_cruise_speed / c.lidar.rate + 1e-6;
  std::vector<double> jumps_at;
  for (std::size_t i = 1; i < log.truepos.size(); ++i) {
    const double moved = distance(log.truepos[i].true_pose, log.truepos[i - 1].true_pose);
    const double odom = distance(log.truepos[i].odom_pose, log.truepos[i - 1].odom_pose);
    EXPECT_LE(odom, max_step) << "odometry must never jump";
    if (moved <= max_step) continue;
    jumps_at.push_back(log.truepos[i].stamps.ipc);
    const double jump = moved;  // up to one step of driving on either side
    if (jumps_at.size() == 1) {
      EXPECT_GE(jump, 1.0 - max_step);
      EXPECT_LE(jump, 3.0 + max_step);
    } else {
      EXPECT_GT(jump, 5.0 - max_step);
    }
  }
  ASSERT_EQ(jumps_at.size(), 2u);
  EXPECT_DOUBLE_EQ(jumps_at[0], meta.kidnaps[0]);
  EXPECT_DOUBLE_EQ(jumps_at[1], meta.kidnaps[1]);
}

// Every noise-free simulated range against an independent ray cast on the map the case
// wrote (map.yaml read back): equal within a cell diagonal, except grazing rays, which pass
// within a cell diagonal of a wall where the map's cells stop them early.
TEST(CaseSimulator, RangesMatchRayCastsOnTheWrittenMap) {
  test::TempDir dir;
  SimConfig c = shortConfig(Scenario::Tracking, 20.0);
  c.lidar.beams = 360;
  c.lidar.range_noise = 0.0;
  c.lidar.dropout = 0.0;
  simulateCase(c, dir.path());
  const CaseDirectory out{dir.path()};
  const OccupancyGrid map = loadRosMap(out.mapYaml());
  const World world = makeWorld(c.world, c.seed);
  const ReadBack log = readLog(out.runLog());
  const double tolerance = map.geometry().resolution * std::sqrt(2.0) + c.lidar.quantum;
  std::size_t beams = 0;
  std::size_t grazing = 0;
  for (std::size_t s = 0; s < log.laser.size(); ++s) {
    const LaserScan& scan = log.laser[s].scan;
    const Pose2D sensor = compose(log.truepos[s].true_pose, scan.sensor_offset);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i, ++beams) {
      const double angle = sensor.theta + scan.angle(i);
      const double grid = castRay(map, sensor.x, sensor.y, angle, scan.range_max);
      const double sim = scan.ranges[i];
      ASSERT_LE(grid, sim + c.lidar.quantum + 1e-5) << "scan " << s << " beam " << i;
      if (std::abs(grid - sim) <= tolerance) continue;
      const double hx = sensor.x + grid * std::cos(angle);
      const double hy = sensor.y + grid * std::sin(angle);
      ASSERT_LE(world.clearance(hx, hy), tolerance) << "scan " << s << " beam " << i;
      ++grazing;
    }
  }
  EXPECT_EQ(beams, 201u * 360u);
  EXPECT_LT(static_cast<double>(grazing), 0.03 * static_cast<double>(beams));
}

// With alphas = 0 the odometry increments are the true motion: chained from the true start
// they give the true pose of every scan.
TEST(CaseSimulator, NoiseFreeOdometryReproducesTheTruth) {
  test::TempDir dir;
  SimConfig c = shortConfig(Scenario::Tracking, 60.0);
  c.odom_noise = {0, 0, 0, 0};
  simulateCase(c, dir.path());
  const ReadBack log = readLog(CaseDirectory{dir.path()}.runLog());
  const Pose2D start = log.truepos.front().true_pose;
  const Pose2D odom0 = log.truepos.front().odom_pose;
  EXPECT_DOUBLE_EQ(odom0.x, 0.0);  // the odometry frame starts at the origin
  double travelled = 0.0;
  for (std::size_t i = 0; i < log.truepos.size(); ++i) {
    const Pose2D predicted = compose(start, between(odom0, log.truepos[i].odom_pose));
    const Pose2D& truth = log.truepos[i].true_pose;
    ASSERT_NEAR(predicted.x, truth.x, 1e-5) << "scan " << i;
    ASSERT_NEAR(predicted.y, truth.y, 1e-5) << "scan " << i;
    ASSERT_NEAR(normalizeAngle(predicted.theta - truth.theta), 0.0, 1e-5) << "scan " << i;
    if (i > 0) travelled += distance(truth, log.truepos[i - 1].true_pose);
  }
  EXPECT_GT(travelled, 5.0);
}

TEST(CaseSimulator, DefaultOdometryNoiseMakesItDrift) {
  test::TempDir dir;
  simulateCase(shortConfig(Scenario::Tracking, 60.0), dir.path());
  const ReadBack log = readLog(CaseDirectory{dir.path()}.runLog());
  const Pose2D start = log.truepos.front().true_pose;
  const Pose2D& last = log.truepos.back().odom_pose;
  const Pose2D predicted = compose(start, between(log.truepos.front().odom_pose, last));
  EXPECT_GT(distance(predicted, log.truepos.back().true_pose), 0.01);
}

TEST(CaseSimulator, SameSeedGivesByteIdenticalFiles) {
  test::TempDir a("_a");
  test::TempDir b("_b");
  test::TempDir other("_other");
  const SimConfig c = shortConfig(Scenario::Kidnap, 30.0);
  simulateCase(c, a.path());
  simulateCase(c, b.path());
  SimConfig c2 = c;
  c2.seed = 2;
  simulateCase(c2, other.path());
  for (const char* name : {"map.yaml", "map.pgm", "run.log", "groundtruth.tum", "meta.json"}) {
    const std::string bytes = test::readBytes(a.path() / name);
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(bytes, test::readBytes(b.path() / name)) << name;
  }
  EXPECT_NE(test::readBytes(a.path() / "run.log"), test::readBytes(other.path() / "run.log"));
  EXPECT_NE(test::readBytes(a.path() / "map.pgm"), test::readBytes(other.path() / "map.pgm"));
}

TEST(CaseSimulator, RunSeedKeepsTheWorldButChangesTheRoute) {
  test::TempDir a("_run_a");
  test::TempDir b("_run_b");
  const SimConfig c = shortConfig(Scenario::Tracking, 20.0);
  SimConfig second = c;
  second.run_seed = 7;
  simulateCase(c, a.path());
  simulateCase(second, b.path());
  // The same building...
  EXPECT_EQ(test::readBytes(a.path() / "map.pgm"), test::readBytes(b.path() / "map.pgm"));
  // ...walked on another route, with other noise.
  const Trajectory ta = readTum(a.path() / "groundtruth.tum");
  const Trajectory tb = readTum(b.path() / "groundtruth.tum");
  ASSERT_FALSE(ta.empty());
  ASSERT_FALSE(tb.empty());
  EXPECT_GT(distance(ta.back().pose, tb.back().pose), 0.5);
  EXPECT_EQ(readCaseMeta(b.path() / "meta.json").extra.at("run_seed"), 7);
  EXPECT_FALSE(readCaseMeta(a.path() / "meta.json").extra.contains("run_seed"));
}

TEST(CaseSimulator, GlobalScenarioHasNoInitialPoseOrKidnaps) {
  test::TempDir dir;
  simulateCase(shortConfig(Scenario::Global, 5.0), dir.path());
  const CaseMeta meta = readCaseMeta(CaseDirectory{dir.path()}.meta());
  EXPECT_EQ(meta.scenario, "global");
  EXPECT_FALSE(meta.initial_pose.has_value());
  EXPECT_TRUE(meta.kidnaps.empty());
}

TEST(CaseSimulator, RefusesANonEmptyDirectoryUnlessForced) {
  test::TempDir dir;
  std::ofstream(dir.path() / "notes.txt") << "keep me\n";
  const SimConfig c = shortConfig(Scenario::Tracking, 5.0);
  EXPECT_THROW(simulateCase(c, dir.path()), OutputPathError);
  EXPECT_FALSE(fs::exists(dir.path() / "run.log"));
  SimOutputOptions force;
  force.force = true;
  EXPECT_NO_THROW(simulateCase(c, dir.path(), force));
  EXPECT_TRUE(fs::exists(dir.path() / "run.log"));
  EXPECT_TRUE(fs::exists(dir.path() / "notes.txt"));
  EXPECT_THROW(simulateCase(c, dir.path() / "notes.txt", force), OutputPathError);
}

TEST(CaseSimulator, ABadConfigWritesNothing) {
  test::TempDir dir;
  const fs::path target = dir.path() / "case";
  SimConfig c = shortConfig(Scenario::Tracking, 5.0);
  c.world = "castle";
  EXPECT_THROW(simulateCase(c, target), ConfigError);
  c = shortConfig(Scenario::Tracking, 0.0);
  EXPECT_THROW(simulateCase(c, target), ConfigError);
  c = shortConfig(Scenario::Tracking, 5.0);
  c.odom_rate = -1.0;
  EXPECT_THROW(simulateCase(c, target), ConfigError);
  c = shortConfig(Scenario::Tracking, 5.0);
  c.lidar.beams = 0;
  EXPECT_THROW(simulateCase(c, target), ConfigError);
  EXPECT_FALSE(fs::exists(target));
}

TEST(CaseSimulator, ProgressIsReportedForLongRuns) {
  test::TempDir dir;
  std::vector<double> reported;
  SimOutputOptions options;
  options.progress = [&reported](double done, double total) {
    EXPECT_DOUBLE_EQ(total, 30.0);
    reported.push_back(done);
  };
  simulateCase(shortConfig(Scenario::Tracking, 30.0), dir.path(), options);
  EXPECT_EQ(reported, (std::vector<double>{10.0, 20.0, 30.0}));
}

}  // namespace
}  // namespace bioloc::sim
