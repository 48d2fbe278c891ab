#include "bioloc/frontend/radish_converter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/ray_caster.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "formats_test_support.hpp"

namespace bioloc {
namespace {

// A 10 m × 7 m room with 0.1 m walls.
OccupancyGrid room() {
  GridGeometry g;
  g.resolution = 0.05;
  g.width = 200;
  g.height = 140;
  OccupancyGrid map(g, Occupancy::Free);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (ix < 2 || iy < 2 || ix >= g.width - 2 || iy >= g.height - 2) {
        map.set(ix, iy, Occupancy::Occupied);
      }
    }
  }
  return map;
}

// The corrected pose at time t: laps of a 7 m × 4 m rectangle at 0.4 m/s, heading along it.
Pose2D truthAt(double t) {
  const double corners[5][2] = {{1.5, 1.5}, {8.5, 1.5}, {8.5, 5.5}, {1.5, 5.5}, {1.5, 1.5}};
  double s = std::fmod(0.4 * t, 22.0);
  for (int k = 0; k < 4; ++k) {
    const double dx = corners[k + 1][0] - corners[k][0];
    const double dy = corners[k + 1][1] - corners[k][1];
    const double len = std::hypot(dx, dy);
    if (s <= len || k == 3) {
      return {corners[k][0] + dx * s / len, corners[k][1] + dy * s / len, std::atan2(dy, dx)};
    }
    s -= len;
  }
  return {};
}

// The raw odometry's view of a true step: 3 % long and turning 0.01 rad too far.
Pose2D rawIncrement(const Pose2D& a, const Pose2D& b) {
  Pose2D d = between(a, b);
  return {1.03 * d.x, 1.03 * d.y, d.theta + 0.01};
}

struct SyntheticLog {
  std::vector<Pose2D> truth;
  std::vector<Pose2D> increments;  // raw odometry increment from scan k to scan k+1
};

// Writes a log in the corrected-Radish layout: per scan an ODOM at the scan's stamp
// (previous corrected pose ⊕ raw increment), the FLASER with the corrected pose in both
// fields, then a stamp-0 ODOM repeating the corrected pose.
SyntheticLog writeCorrectedLog(const std::filesystem::path& path, int scans, double period) {
  const OccupancyGrid map = room();
  SyntheticLog log;
  std::ofstream out(path);
  out.precision(17);
  out << "# synthetic corrected log\n";
  for (int k = 0; k < scans; ++k) {
    const double t = 100.0 + k * period;
    const Pose2D p = truthAt(k * period);
    if (k > 0) {
      const Pose2D inc = rawIncrement(log.truth.back(), p);
      log.increments.push_back(inc);
      const Pose2D o = compose(log.truth.back(), inc);
      out << "ODOM " << o.x << ' ' << o.y << ' ' << o.theta << " 0 0 0 " << t << " host " << t
          << '\n';
    }
    out << "FLASER 180";
    for (int i = 0; i < 180; ++i) {
      const double a = p.theta - M_PI / 2 + i * M_PI / 180.0;
      out << ' ' << castRay(map, p.x, p.y, a, 50.0);
    }
    out << ' ' << p.x << ' ' << p.y << ' ' << p.theta << ' ' << p.x << ' ' << p.y << ' ' << p.theta
        << ' ' << t << " host " << t << '\n';
    out << "ODOM " << p.x << ' ' << p.y << ' ' << p.theta << " 0 0 0 0 host 0\n";
    log.truth.push_back(p);
  }
  return log;
}

struct CaseContent {
  std::vector<carmen::LaserMessage> scans;
  std::vector<carmen::TruePosMessage> truepos;
  std::vector<carmen::OdomMessage> odometry;
};

CaseContent readCase(const std::filesystem::path& log) {
  CaseContent c;
  double last = -1e300;
  for (auto& m : test::readAll(log)) {
    const double t = carmen::ipcStamp(m);
    EXPECT_GE(t, last) << "the converted log runs backwards";
    last = t;
    if (auto* l = std::get_if<carmen::LaserMessage>(&m)) c.scans.push_back(*l);
    if (auto* p = std::get_if<carmen::TruePosMessage>(&m)) c.truepos.push_back(*p);
    if (auto* o = std::get_if<carmen::OdomMessage>(&m)) c.odometry.push_back(*o);
  }
  return c;
}

TEST(RadishConverter, RebuildsRawOdometryAndKeepsCorrectedPosesAsTruth) {
  test::ScratchDir tmp;
  const SyntheticLog src = writeCorrectedLog(tmp.file("corrected.log"), 120, 0.25);
  RadishConversionParams params;
  params.source_name = "synthetic room";
  const RadishConversionReport r =
      convertRadish(tmp.file("corrected.log"), tmp.file("case"), params);
  EXPECT_EQ(r.source_scans, 120u);
  EXPECT_EQ(r.output_scans, 120u);

  const CaseDirectory dir{tmp.file("case")};
  const CaseContent c = readCase(dir.runLog());
  ASSERT_EQ(c.scans.size(), 120u);
  ASSERT_EQ(c.truepos.size(), 120u);
  for (std::size_t k = 0; k + 1 < c.scans.size(); ++k) {
    const Pose2D step = between(c.scans[k].robot_pose, c.scans[k + 1].robot_pose);
    EXPECT_NEAR(step.x, src.increments[k].x, 1e-9) << k;
    EXPECT_NEAR(step.y, src.increments[k].y, 1e-9) << k;
    EXPECT_NEAR(normalizeAngle(step.theta - src.increments[k].theta), 0.0, 1e-9) << k;
  }
  const Trajectory truth = readTum(dir.groundTruth());
  ASSERT_EQ(truth.size(), 120u);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_NEAR(truth[k].pose.x, src.truth[k].x, 1e-6);
    EXPECT_NEAR(truth[k].pose.y, src.truth[k].y, 1e-6);
    EXPECT_NEAR(truth[k].stamp, c.scans[k].scan.stamp, 1e-6);
    EXPECT_NEAR(c.truepos[k].true_pose.x, src.truth[k].x, 1e-9);
  }
  // The odometry really drifts (3 % and 0.01 rad per step), so the case is not trivial.
  EXPECT_GT(r.odometry_drift_final, 0.5);

  const CaseMeta meta = readCaseMeta(dir.meta());
  EXPECT_EQ(meta.scenario, "tracking");
  ASSERT_TRUE(meta.initial_pose.has_value());
  EXPECT_NEAR(meta.initial_pose->x, src.truth[0].x, 1e-6);
  EXPECT_TRUE(meta.kidnaps.empty());
  EXPECT_EQ(meta.extra.at("source"), "synthetic room");
  EXPECT_NE(meta.extra.at("timestamps").get<std::string>().find("ODOM stamps"), std::string::npos);
}

TEST(RadishConverter, MapShowsTheWallsAndTheTruthLiesInFreeSpace) {
  test::ScratchDir tmp;
  writeCorrectedLog(tmp.file("corrected.log"), 120, 0.25);
  const RadishConversionReport r =
      convertRadish(tmp.file("corrected.log"), tmp.file("case"), RadishConversionParams{});
  EXPECT_GE(r.truth_in_free_fraction, 0.99);
  const OccupancyGrid map = loadRosMap(CaseDirectory{tmp.file("case")}.mapYaml());
  // The inner faces of the walls of the true room, seen from the path.
  EXPECT_EQ(map.atWorld(5.0, 0.07), Occupancy::Occupied);
  EXPECT_EQ(map.atWorld(9.93, 3.5), Occupancy::Occupied);
  EXPECT_EQ(map.atWorld(5.0, 6.93), Occupancy::Occupied);
  EXPECT_EQ(map.atWorld(0.07, 3.5), Occupancy::Occupied);
  EXPECT_EQ(map.atWorld(5.0, 3.5), Occupancy::Free);
  EXPECT_EQ(map.atWorld(3.0, 1.5), Occupancy::Free);
}

TEST(RadishConverter, KidnapsSpliceTheLogWithoutOdometryMotion) {
  test::ScratchDir tmp;
  const double period = 0.25;
  writeCorrectedLog(tmp.file("corrected.log"), 900, period);  // 225 s, about four laps
  RadishConversionParams params;
  params.kidnaps = 2;
  const RadishConversionReport r =
      convertRadish(tmp.file("corrected.log"), tmp.file("case"), params);
  ASSERT_EQ(r.kidnap_stamps.size(), 2u);
  EXPECT_LT(r.output_scans, 900u);

  const CaseDirectory dir{tmp.file("case")};
  const CaseMeta meta = readCaseMeta(dir.meta());
  EXPECT_EQ(meta.scenario, "kidnap");
  ASSERT_EQ(meta.kidnaps.size(), 2u);
  const CaseContent c = readCase(dir.runLog());
  const double t0 = c.scans.front().scan.stamp;
  EXPECT_NEAR(meta.kidnaps[0] - t0, 50.0, 2 * period);
  EXPECT_NEAR(meta.kidnaps[1] - t0, 150.0, 2 * period);

  int jumps = 0;
  for (std::size_t k = 0; k + 1 < c.scans.size(); ++k) {
    const double dt = c.scans[k + 1].scan.stamp - c.scans[k].scan.stamp;
    EXPECT_NEAR(dt, period, 1e-6) << "the clock must run on without a gap";
    const Pose2D a = c.truepos[k].true_pose, b = c.truepos[k + 1].true_pose;
    const double jump = std::hypot(b.x - a.x, b.y - a.y);
    if (jump < 0.5) continue;
    // A splice: the truth jumps, the odometry stands still.
    const Pose2D odo = between(c.scans[k].robot_pose, c.scans[k + 1].robot_pose);
    EXPECT_NEAR(std::hypot(odo.x, odo.y), 0.0, 1e-9);
    EXPECT_NEAR(odo.theta, 0.0, 1e-9);
    EXPECT_GT(meta.kidnaps[jumps], c.scans[k].scan.stamp);
    EXPECT_LT(meta.kidnaps[jumps], c.scans[k + 1].scan.stamp);
    if (jumps == 0) {
      EXPECT_GE(jump, 1.0);
      EXPECT_LE(jump, 3.0);
    } else {
      EXPECT_GT(jump, 5.0);
    }
    ++jumps;
  }
  EXPECT_EQ(jumps, 2);
}

// The robot drives 2 m forward along x, then 1 m backwards; the log's ODOM increments
// drop the sign of the reverse motion, as some corrected Radish logs do.
void writeSignlessReverseLog(const std::filesystem::path& path) {
  std::ofstream out(path);
  out.precision(17);
  Pose2D prev;
  for (int k = 0; k <= 30; ++k) {
    const double x = k <= 20 ? 1.0 + 0.1 * k : 3.0 - 0.1 * (k - 20);
    const Pose2D p{x, 2.0, 0.0};
    const double t = 10.0 + 0.25 * k;
    if (k > 0) {
      const double step = std::abs(p.x - prev.x);  // sign lost
      out << "ODOM " << prev.x + step << " 2 0 0 0 0 " << t << " host " << t << '\n';
    }
    out << "FLASER 4 1 1 1 1 " << p.x << " 2 0 " << p.x << " 2 0 " << t << " host " << t << '\n';
    out << "ODOM " << p.x << " 2 0 0 0 0 0 host 0\n";
    prev = p;
  }
}

TEST(RadishConverter, RestoresTheSignOfReverseMotionUnlessAskedNotTo) {
  test::ScratchDir tmp;
  writeSignlessReverseLog(tmp.file("rev.log"));
  RadishConversionParams params;
  const RadishConversionReport r = convertRadish(tmp.file("rev.log"), tmp.file("a"), params);
  EXPECT_EQ(r.reverse_steps_repaired, 10u);
  const CaseContent a = readCase(CaseDirectory{tmp.file("a")}.runLog());
  ASSERT_EQ(a.scans.size(), 31u);
  EXPECT_NEAR(a.scans[30].robot_pose.x - a.scans[0].robot_pose.x, 1.0, 1e-9);
  EXPECT_NEAR(r.odometry_drift_final, 0.0, 1e-9);

  params.repair_reverse_motion = false;
  const RadishConversionReport k = convertRadish(tmp.file("rev.log"), tmp.file("b"), params);
  EXPECT_EQ(k.reverse_steps_repaired, 0u);
  const CaseContent b = readCase(CaseDirectory{tmp.file("b")}.runLog());
  EXPECT_NEAR(b.scans[30].robot_pose.x - b.scans[0].robot_pose.x, 3.0, 1e-9);
}

bool samePose(const Pose2D& a, const Pose2D& b) {
  return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 &&
         std::abs(normalizeAngle(a.theta - b.theta)) < 1e-9;
}

TEST(RadishConverter, KeepEveryThinsTheScansButKeepsAllOdometry) {
  test::ScratchDir tmp;
  const SyntheticLog src = writeCorrectedLog(tmp.file("corrected.log"), 121, 0.25);
  const RadishConversionReport all =
      convertRadish(tmp.file("corrected.log"), tmp.file("all"), RadishConversionParams{});
  RadishConversionParams params;
  params.keep_every = 5;
  const RadishConversionReport r =
      convertRadish(tmp.file("corrected.log"), tmp.file("thin"), params);
  EXPECT_EQ(r.source_scans, 121u);
  EXPECT_EQ(r.output_scans, 25u);  // scans 0, 5, ..., 120
  EXPECT_EQ(r.dropped_scans, 96u);
  // Every source ODOM line is kept, and each dropped scan adds one with its odometry.
  EXPECT_EQ(r.output_odometry, all.output_odometry + 96u);

  const CaseContent dense = readCase(CaseDirectory{tmp.file("all")}.runLog());
  const CaseContent c = readCase(CaseDirectory{tmp.file("thin")}.runLog());
  ASSERT_EQ(c.scans.size(), 25u);
  ASSERT_EQ(c.truepos.size(), 25u);
  for (std::size_t k = 0; k < c.scans.size(); ++k) {
    const carmen::LaserMessage& d = dense.scans[5 * k];
    EXPECT_DOUBLE_EQ(c.scans[k].scan.stamp, d.scan.stamp) << k;
    EXPECT_TRUE(samePose(c.scans[k].robot_pose, d.robot_pose)) << k;
    EXPECT_NEAR(c.truepos[k].true_pose.x, src.truth[5 * k].x, 1e-9) << k;
  }
  // The odometry of a dropped scan is an ODOM line at its stamp, at its odometry pose.
  bool found = false;
  for (const carmen::OdomMessage& o : c.odometry) {
    if (std::abs(o.stamps.ipc - dense.scans[7].scan.stamp) < 1e-9 &&
        samePose(o.pose, dense.scans[7].robot_pose)) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << "the odometry of dropped scan 7 is missing";
  const Trajectory truth = readTum(CaseDirectory{tmp.file("thin")}.groundTruth());
  ASSERT_EQ(truth.size(), 25u);
  EXPECT_NEAR(truth[3].stamp, dense.scans[15].scan.stamp, 1e-6);
  // The map still comes from every scan: thinning leaves it as it was.
  EXPECT_EQ(r.map_width, all.map_width);
  EXPECT_EQ(r.map_height, all.map_height);
  const CaseMeta meta = readCaseMeta(CaseDirectory{tmp.file("thin")}.meta());
  EXPECT_EQ(meta.extra.at("keep_every"), 5);
  EXPECT_FALSE(readCaseMeta(CaseDirectory{tmp.file("all")}.meta()).extra.contains("keep_every"));

  params.keep_every = 0;
  EXPECT_THROW(convertRadish(tmp.file("corrected.log"), tmp.file("zero"), params), ConfigError);
}

TEST(RadishConverter, AllZeroStampsAreReplacedAndSaidSo) {
  test::ScratchDir tmp;
  std::ofstream out(tmp.file("zero.log"));
  for (int k = 0; k < 5; ++k) {
    out << "FLASER 4 1 1 1 1 " << 0.1 * k << " 0 0 " << 0.1 * k << " 0 0 0 host 0\n";
  }
  out.close();
  RadishConversionParams params;
  params.fallback_scan_period = 0.5;
  const RadishConversionReport r = convertRadish(tmp.file("zero.log"), tmp.file("case"), params);
  EXPECT_NE(r.timestamp_note.find("all zero"), std::string::npos);
  const Trajectory truth = readTum(CaseDirectory{tmp.file("case")}.groundTruth());
  ASSERT_EQ(truth.size(), 5u);
  EXPECT_NEAR(truth[4].stamp - truth[0].stamp, 2.0, 1e-9);
}

TEST(RadishConverter, RejectsLogsWithoutScansAndImpossibleKidnaps) {
  test::ScratchDir tmp;
  std::ofstream(tmp.file("empty.log")) << "ODOM 0 0 0 0 0 0 1 host 1\n";
  EXPECT_THROW(convertRadish(tmp.file("empty.log"), tmp.file("a"), {}), InputError);
  writeCorrectedLog(tmp.file("short.log"), 40, 0.25);  // 10 s: no room for a kidnap at 50 s
  RadishConversionParams params;
  params.kidnaps = 1;
  params.first_kidnap_time = 5.0;
  params.min_skip_time = 30.0;
  EXPECT_THROW(convertRadish(tmp.file("short.log"), tmp.file("b"), params), InputError);
}

}  // namespace
}  // namespace bioloc
