#include "bioloc/frontend/sim/case_simulator.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/sim/cue_visibility.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"
#include "bioloc/frontend/sim/world_raster.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/ros_map_io.hpp"

namespace bioloc::sim {
namespace {

namespace fs = std::filesystem;

// Independent random streams, so that e.g. more beams do not change the trajectory.
constexpr std::uint64_t kTrajectoryStream = 10;
constexpr std::uint64_t kLidarStream = 11;
constexpr std::uint64_t kOdometryStream = 12;
constexpr double kMaxDuration = 3600.0;  // s; the true path is kept in memory at 100 Hz
constexpr double kProgressEvery = 10.0;  // simulated seconds between progress reports

// Logged poses and velocities are rounded to a micrometre / microradian: far below any
// sensor's noise, and it keeps the log small (a double's shortest round-trip form takes up to
// 17 digits).
double logged(double value) { return std::round(value * 1e6) / 1e6; }
Pose2D logged(const Pose2D& p) { return {logged(p.x), logged(p.y), logged(p.theta)}; }

std::size_t sampleCount(double duration, double rate) {
  return static_cast<std::size_t>(std::floor(duration * rate + 1e-9)) + 1;
}

nlohmann::json poseJson(const Pose2D& p) { return nlohmann::json::array({p.x, p.y, p.theta}); }

std::string describe(const SimConfig& c) {
  std::ostringstream s;
  // No scenario here: it lives in meta.json, so that a tracking and a global case of one seed
  // share a byte-identical log.
  s << "bioloc simulate: world " << c.world << ", seed " << c.seed;
  if (c.free_area) s << ", free area " << *c.free_area << " m2";
  if (c.run_seed) s << ", run seed " << *c.run_seed;
  s << ", duration " << c.duration << " s\n"
    << "LiDAR " << c.lidar.beams << " beams over " << c.lidar.fov * 180.0 / std::numbers::pi
    << " deg at " << c.lidar.rate << " Hz, range_max " << c.lidar.range_max << " m, noise "
    << c.lidar.range_noise << " m, dropout " << c.lidar.dropout << "\n"
    << "ODOM at " << c.odom_rate << " Hz, alphas " << c.odom_noise.alpha1 << " "
    << c.odom_noise.alpha2 << " " << c.odom_noise.alpha3 << " " << c.odom_noise.alpha4 << "\n"
    << "per scan: ROBOTLASER1 (robot_pose = latest ODOM) then TRUEPOS (true pose, that ODOM)";
  return s.str();
}

// `cue_sightings` is null for a world without a cue, so that its meta.json has no such key.
CaseMeta makeMeta(const SimConfig& c, const TruePath& path, const StampIntervals* cue_sightings) {
  CaseMeta meta;
  meta.scenario = std::string(scenarioName(c.scenario));
  if (c.scenario != Scenario::Global) {
    meta.initial_pose = path.poseAt(0.0);
    meta.initial_sigma = c.initial_sigma;
  }
  nlohmann::json kidnap_poses = nlohmann::json::array();
  for (const Teleport& t : path.teleports()) {
    meta.kidnaps.push_back(t.stamp);
    kidnap_poses.push_back({{"time", t.stamp}, {"from", poseJson(t.from)}, {"to", poseJson(t.to)}});
  }
  meta.extra = {
      {"generator", "bioloc simulate"},
      {"world", c.world},
      {"seed", c.seed},
      {"duration", c.duration},
      {"map_resolution", c.map_resolution},
      {"robot_radius", c.motion.robot_radius},
      {"lidar",
       {{"beams", c.lidar.beams},
        {"fov_deg", c.lidar.fov * 180.0 / std::numbers::pi},
        {"rate", c.lidar.rate},
        {"range_min", c.lidar.range_min},
        {"range_max", c.lidar.range_max},
        {"range_noise", c.lidar.range_noise},
        {"dropout", c.lidar.dropout},
        {"quantum", c.lidar.quantum},
        {"sensor_offset", poseJson(c.lidar.sensor_offset)}}},
      {"odometry",
       {{"rate", c.odom_rate},
        {"model", "sample_motion_model_odometry, alphas as variance factors (ROS AMCL)"},
        {"alphas",
         {c.odom_noise.alpha1, c.odom_noise.alpha2, c.odom_noise.alpha3, c.odom_noise.alpha4}}}},
  };
  if (c.run_seed) meta.extra["run_seed"] = *c.run_seed;
  if (c.free_area) meta.extra["free_area"] = *c.free_area;
  if (!path.teleports().empty()) meta.extra["kidnap_poses"] = kidnap_poses;
  if (cue_sightings) meta.extra["cue_visible"] = cue_sightings->intervals();
  return meta;
}

// A fine resolution on a large campus would write gigabytes; say so before rasterising.
void refuseHugeMap(const World& world, double resolution) {
  const Box2 b = world.bounds();
  const double cells = (b.x1 - b.x0) * (b.y1 - b.y0) / (resolution * resolution);
  if (cells > kMaxMapCells) {
    std::ostringstream s;
    s << "a map of world '" << world.name() << "' at " << resolution << " m would have "
      << std::llround(cells) << " cells (at most " << kMaxMapCells
      << "); choose a coarser map resolution";
    throw ConfigError(s.str());
  }
}

}  // namespace

void validateSimConfig(const SimConfig& c) {
  (void)makeWorld(c.world, 0, c.free_area);  // throws for an unknown name or a bad area
  if (!(c.duration > 0.0) || c.duration > kMaxDuration) {
    throw ConfigError("duration must be in (0, 3600] s");
  }
  if (!(c.map_resolution > 0.0) || c.map_resolution > 1.0) {
    throw ConfigError("map resolution must be in (0, 1] m");
  }
  validateLidarParams(c.lidar);
  if (!(c.odom_rate > 0.0) || !std::isfinite(c.odom_rate)) {
    throw ConfigError("odometry rate must be > 0 Hz");
  }
  validateOdometryNoise(c.odom_noise);
  if (!(c.motion.min_cruise_speed >= 0.0) ||
      !(c.motion.min_cruise_speed <= c.motion.max_cruise_speed) ||
      !(c.motion.max_cruise_speed > 0.0)) {
    throw ConfigError("cruise speeds need 0 <= min <= max and max > 0 m/s");
  }
  if (!(c.initial_sigma[0] >= 0.0) || !(c.initial_sigma[1] >= 0.0)) {
    throw ConfigError("initial sigma must be >= 0");
  }
  if (!(c.short_kidnap[0] >= 0.0) || !(c.short_kidnap[0] <= c.short_kidnap[1]) ||
      !(c.long_kidnap_min >= 0.0)) {
    throw ConfigError("kidnap distances need 0 <= min <= max");
  }
}

std::vector<KidnapSpec> kidnapSchedule(const SimConfig& c) {
  if (c.scenario != Scenario::Kidnap) return {};
  return {{0.25 * c.duration, c.short_kidnap[0], c.short_kidnap[1]},
          {0.75 * c.duration, c.long_kidnap_min, std::numeric_limits<double>::infinity()}};
}

SimSummary simulateCase(const SimConfig& c, const fs::path& directory,
                        const SimOutputOptions& options) {
  validateSimConfig(c);
  const World world = makeWorld(c.world, c.seed, c.free_area);
  refuseHugeMap(world, c.map_resolution);
  io::refuseNonEmptyDirectory(directory, options.force, "--force");
  io::OutputDirectory staging(directory, caseDirectoryLayout());

  const OccupancyGrid map = rasterizeWorld(world, {c.map_resolution});
  const std::uint64_t run_seed = c.run_seed.value_or(c.seed);
  SimRandom trajectory_rng = SimRandom::forStream(run_seed, kTrajectoryStream);
  SimRandom lidar_rng = SimRandom::forStream(run_seed, kLidarStream);
  SimRandom odometry_rng = SimRandom::forStream(run_seed, kOdometryStream);

  SimSummary summary;
  const TrajectoryParams trajectory{c.duration, c.motion, c.planner, kidnapSchedule(c)};
  const TruePath path = generateTrajectory(world, trajectory, trajectory_rng, &summary.trajectory);

  const CaseDirectory out{staging.staging()};
  saveRosMap(map, out.mapYaml());

  carmen::LogWriter log(c.gzip_log ? out.root / "run.log.gz" : out.root / "run.log");
  log.writeComment(describe(c));
  OdometrySimulator odometry(c.odom_noise);
  Pose2D last_wheel = path.wheelPoseAt(0.0);
  Pose2D odom_pose;  // the latest ODOM, as logged
  Trajectory truth;
  StampIntervals cue_sightings;
  const std::size_t scans = sampleCount(c.duration, c.lidar.rate);
  const std::size_t odoms = sampleCount(c.duration, c.odom_rate);
  double next_progress = kProgressEvery;
  for (std::size_t i = 0, j = 0; i < scans || j < odoms;) {
    const double t_scan = static_cast<double>(i) / c.lidar.rate;
    const double t_odom = static_cast<double>(j) / c.odom_rate;
    if (j < odoms && (i >= scans || t_odom <= t_scan)) {
      const Pose2D wheel = path.wheelPoseAt(t_odom);
      if (j > 0) odometry.step(between(last_wheel, wheel), odometry_rng);
      last_wheel = wheel;
      odom_pose = logged(odometry.pose());
      const PathSample& s = path.sampleAt(t_odom);
      log.write(carmen::OdomMessage{
          odom_pose, logged(s.v), logged(s.w), 0.0, {t_odom, "bioloc", t_odom}});
      ++j;
      continue;
    }
    const Pose2D true_pose = path.poseAt(t_scan);
    const PathSample& s = path.sampleAt(t_scan);
    carmen::LaserMessage laser;
    laser.type = carmen::LaserType::RobotLaser1;
    laser.scan = simulateScan(world, c.lidar, true_pose, t_scan, lidar_rng);
    if (world.hasCue()) cue_sightings.add(t_scan, cueBeams(world, laser.scan, true_pose) > 0);
    laser.robot_pose = odom_pose;
    laser.laser_pose = logged(compose(odom_pose, c.lidar.sensor_offset));
    laser.accuracy = c.lidar.range_noise;
    laser.tv = logged(s.v);
    laser.rv = logged(s.w);
    laser.stamps = {t_scan, "bioloc", t_scan};
    log.write(laser);
    log.write(carmen::TruePosMessage{logged(true_pose), odom_pose, {t_scan, "bioloc", t_scan}});
    truth.push_back({t_scan, logged(true_pose)});
    ++i;
    if (options.progress && t_scan >= next_progress) {
      options.progress(t_scan, c.duration);
      next_progress += kProgressEvery;
    }
  }
  log.close();
  writeTum(out.groundTruth(), truth);
  writeCaseMeta(out.meta(), makeMeta(c, path, world.hasCue() ? &cue_sightings : nullptr));
  staging.commit();

  summary.duration = c.duration;
  summary.scans = scans;
  summary.odometry = odoms;
  summary.distance = path.distanceTravelled();
  summary.teleports = path.teleports();
  return summary;
}

}  // namespace bioloc::sim
