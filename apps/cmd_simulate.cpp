// `bioloc simulate`: a simulated case with exact ground truth (see docs/SIMULATOR.md).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/sim/case_simulator.hpp"
#include "bioloc/frontend/sim/world_builders.hpp"
#include "command_files.hpp"
#include "command_registry.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"

namespace bioloc::cli {
namespace {

struct SimulateOptions {
  std::string world = "maze";
  std::string scenario = "tracking";
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> run_seed;
  std::optional<double> free_area;
  std::string output;
  double duration = 200.0;
  double map_resolution = 0.05;
  bool gzip_log = false;
  std::vector<double> cruise_speed = {0.2, 0.6};
  int beams = 360;
  double fov_deg = 360.0;
  double rate = 10.0;
  double range_max = 12.0;
  double range_noise = 0.01;
  double dropout = 0.01;
  double odom_rate = 20.0;
  std::vector<double> odom_alpha = {0.05, 0.01, 0.05, 0.01};
  std::vector<double> sensor_offset = {0.0, 0.0, 0.0};
  bool force = false;
  bool quiet = false;
};

sim::SimConfig toConfig(const SimulateOptions& o) {
  sim::SimConfig c;
  c.world = o.world;
  c.scenario = sim::parseScenario(o.scenario);
  c.seed = o.seed;
  c.run_seed = o.run_seed;
  c.free_area = o.free_area;
  c.duration = o.duration;
  c.map_resolution = o.map_resolution;
  c.gzip_log = o.gzip_log;
  c.motion.min_cruise_speed = o.cruise_speed[0];
  c.motion.max_cruise_speed = o.cruise_speed[1];
  c.lidar.beams = o.beams;
  c.lidar.fov = o.fov_deg * std::numbers::pi / 180.0;
  c.lidar.rate = o.rate;
  c.lidar.range_max = o.range_max;
  c.lidar.range_noise = o.range_noise;
  c.lidar.dropout = o.dropout;
  c.lidar.sensor_offset = {o.sensor_offset[0], o.sensor_offset[1],
                           o.sensor_offset[2] * std::numbers::pi / 180.0};
  c.odom_rate = o.odom_rate;
  c.odom_noise = {o.odom_alpha[0], o.odom_alpha[1], o.odom_alpha[2], o.odom_alpha[3]};
  return c;
}

void printSummary(const SimulateOptions& o, const sim::SimConfig& c, const sim::SimSummary& s) {
  std::printf("wrote case %s (world %s, scenario %s, seed %llu)\n", o.output.c_str(),
              c.world.c_str(), o.scenario.c_str(), static_cast<unsigned long long>(c.seed));
  std::printf("  duration    %.1f s\n", s.duration);
  std::printf("  scans       %zu (%d beams over %.0f deg, %.4g Hz)\n", s.scans, c.lidar.beams,
              o.fov_deg, c.lidar.rate);
  std::printf("  odometry    %zu samples (%.4g Hz)\n", s.odometry, c.odom_rate);
  std::printf("  travelled   %.1f m, %zu stops, %zu goals\n", s.distance, s.trajectory.pauses,
              s.trajectory.goals);
  for (const sim::Teleport& t : s.teleports) {
    std::printf("  kidnap      at %.2f s: (%.2f, %.2f) -> (%.2f, %.2f), %.2f m\n", t.stamp,
                t.from.x, t.from.y, t.to.x, t.to.y,
                std::hypot(t.to.x - t.from.x, t.to.y - t.from.y));
  }
}

}  // namespace

void registerSimulate(CLI::App& app, CommandRegistry& registry) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate",
      "Simulate a robot with a 2D LiDAR and wheel odometry in a built-in world and write a\n"
      "case directory with exact ground truth: map.yaml + map.pgm (the world at 0.05 m, or\n"
      "--map-resolution), run.log (CARMEN: ODOM, ROBOTLASER1, TRUEPOS; run.log.gz with\n"
      "--gzip-log), groundtruth.tum and meta.json.\n"
      "Scenarios:\n"
      "  tracking  meta.json gives the true initial pose (sigma 0.3 m, 0.2 rad)\n"
      "  global    no initial pose: the localizer must find the robot anywhere\n"
      "  kidnap    as tracking, but the robot is carried away twice while odometry sees\n"
      "            nothing: 1-3 m at duration/4 and more than 5.5 m at 3*duration/4\n"
      "            (50 s and 150 s for the default 200 s); meta.json lists the times\n"
      "Worlds: maze (15 x 12 m, corridors, pillars, a diagonal wall, two identical rooms),\n"
      "office (20 x 10 m, rooms off a corridor), hall (14 x 14 m with 4-fold rotational\n"
      "symmetry: four identical corner rooms, broken only by a 0.4 m cue box in one room;\n"
      "meta.json lists the cue's sightings under cue_visible), campus (outdoors: buildings,\n"
      "courtyards, open squares, long walls and poles inside a fence, and an open field;\n"
      "its free area is --free-area, 100 to 100000 m2, default 10000).\n"
      "The same arguments give byte-identical files.\n"
      "Example:\n"
      "  bioloc simulate --world maze --scenario kidnap --seed 1 --beams 180 --output case");
  sub->add_option("--world", o->world, "Built-in world")
      ->check(CLI::IsMember(sim::worldNames()))
      ->capture_default_str();
  sub->add_option("--scenario", o->scenario, "tracking | global | kidnap")
      ->check(CLI::IsMember({"tracking", "global", "kidnap"}))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Varies the world's layout and the whole run")
      ->check(seedNumber())
      ->capture_default_str();
  sub->add_option("--run-seed", o->run_seed,
                  "Varies the route and noise but keeps the world of --seed (a second run "
                  "through the same building, e.g. to map view cells)")
      ->check(seedNumber());
  sub->add_option("--free-area", o->free_area,
                  "Campus only: free area of the world, m2, 100 to 100000 (default 10000)")
      ->check(numberIn(sim::kMinCampusArea, sim::kMaxCampusArea));
  sub->add_option("--output,-o", o->output, "Case directory to write (created if missing)")
      ->required();
  sub->add_option("--duration", o->duration, "Seconds to simulate, up to 3600")
      ->check(numberIn(1e-3, 3600.0))
      ->capture_default_str();
  sub->add_option("--map-resolution", o->map_resolution,
                  "Metres per cell of map.pgm (0.1 keeps a large campus's map small)")
      ->check(numberIn(0.01, 1.0))
      ->capture_default_str();
  sub->add_flag("--gzip-log", o->gzip_log, "Write run.log.gz (gzip) instead of run.log");
  sub->add_option("--cruise-speed", o->cruise_speed,
                  "Range min,max of each route's cruise speed, m/s")
      ->delimiter(',')
      ->expected(2)
      ->check(numberIn(0.0, 5.0))
      ->capture_default_str();
  sub->add_option("--beams", o->beams, "LiDAR beams per scan")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--fov", o->fov_deg, "LiDAR field of view, degrees, centred ahead")
      ->check(numberIn(1e-3, 360.0))
      ->capture_default_str();
  sub->add_option("--rate", o->rate, "LiDAR scans per second")
      ->check(numberIn(1e-3, 1000.0))
      ->capture_default_str();
  sub->add_option("--range-max", o->range_max, "LiDAR maximum range, m")
      ->check(numberIn(0.1, 1000.0))
      ->capture_default_str();
  sub->add_option("--range-noise", o->range_noise, "Std. dev. of the Gaussian range noise, m")
      ->check(numberIn(0.0, 10.0))
      ->capture_default_str();
  sub->add_option("--dropout", o->dropout, "Probability that a beam returns nothing")
      ->check(numberIn(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--odom-rate", o->odom_rate, "Odometry samples per second")
      ->check(numberIn(1e-3, 1000.0))
      ->capture_default_str();
  sub->add_option("--odom-alpha", o->odom_alpha,
                  "Odometry motion-model noise a1,a2,a3,a4 (variance factors, as ROS AMCL)")
      ->delimiter(',')
      ->expected(4)
      ->check(numberIn(0.0, 100.0))
      ->capture_default_str();
  sub->add_option("--sensor-offset", o->sensor_offset,
                  "LiDAR pose on the robot: x,y in m and yaw in degrees")
      ->check(finiteNumber())
      ->delimiter(',')
      ->expected(3)
      ->capture_default_str();
  sub->add_flag("--force", o->force, "Write into a non-empty directory, replacing the case files");
  sub->add_flag("--quiet,-q", o->quiet, "No progress line on stderr");

  registry.add(sub, [o] {
    CommandFiles files;
    files.outputDirectory(o->output);
    const sim::SimConfig config = toConfig(*o);
    sim::SimOutputOptions output;
    output.force = o->force;
    if (!o->quiet) {
      auto line = std::make_shared<ProgressLine>();
      output.progress = [line](double done, double total) {
        line->show("simulating %.0f / %.0f s", done, total);
      };
    }
    const sim::SimSummary summary = sim::simulateCase(config, o->output, output);
    output.progress = nullptr;  // ends the progress line
    printSummary(*o, config, summary);
    return 0;
  });
}

}  // namespace bioloc::cli
