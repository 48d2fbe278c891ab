// `bioloc project-scan`: 3D point clouds to planar scans, one cloud (CSV) or a sequence (log).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "bioloc/frontend/cloud_projection.hpp"
#include "bioloc/frontend/cloud_scan_csv.hpp"
#include "bioloc/frontend/cloud_sequence.hpp"
#include "bioloc/frontend/cloud_sequence_log.hpp"
#include "command_files.hpp"
#include "command_registry.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"

namespace bioloc::cli {
namespace {

namespace fs = std::filesystem;

struct ProjectScanOptions {
  std::string input, output, odometry, points;
  std::vector<double> mount;
  CloudProjectionParams params;
  bool quiet = false;
};

void printStats(const ProjectionStats& s) {
  std::printf("  points      %zu in, %zu binned\n", s.input, s.binned);
  std::printf(
      "  dropped     %zu non-finite, %zu ground, %zu outside the band, %zu outside the field "
      "of view, %zu outside the ranges\n",
      s.non_finite, s.ground, s.outside_band, s.outside_fov, s.outside_range);
  const std::size_t band = s.input - s.non_finite - s.ground - s.outside_band;
  if (band != s.binning_input) {
    std::printf("  voxel grid  %zu band points to %zu\n", band, s.binning_input);
  }
}

int projectOne(const ProjectScanOptions& o) {
  const Cloud3D cloud = readCloud(o.input);
  ProjectionStats stats;
  Cloud3D binned;
  const LaserScan scan = projectCloud(cloud, o.params, &stats, &binned);
  writeScanCsv(o.output, scan);
  if (!o.points.empty()) writeCloudCsv(o.points, binned);
  std::printf("scan %s: %zu of %zu beams with a return\n", o.output.c_str(), stats.filled_beams,
              scan.ranges.size());
  printStats(stats);
  return 0;
}

int projectSequence(const ProjectScanOptions& o) {
  if (o.odometry.empty()) {
    throw ConfigError("a folder of clouds needs --odometry (TUM file or CARMEN log)");
  }
  if (!o.points.empty()) throw ConfigError("--points applies to a single cloud only");
  const std::vector<CloudFrame> frames = listCloudSequence(o.input);
  const Trajectory odometry = readOdometry(o.odometry);
  std::function<void(std::size_t, std::size_t)> progress;
  if (!o.quiet) {
    auto line = std::make_shared<ProgressLine>();
    progress = [line](std::size_t done, std::size_t total) {
      line->show("  %zu / %zu clouds", done, total);
    };
  }
  const CloudLogReport r = writeCloudSequenceLog(frames, odometry, o.params, o.output, progress);
  progress = nullptr;  // ends the progress line
  std::printf("log %s: %zu of %zu clouds projected", o.output.c_str(), r.written, r.clouds);
  if (r.without_odometry > 0) {
    std::printf(" (%zu outside the odometry's time span skipped)", r.without_odometry);
  }
  std::printf("\n");
  printStats(r.totals);
  return 0;
}

}  // namespace

void registerProjectScan(CLI::App& app, CommandRegistry& registry) {
  auto o = std::make_shared<ProjectScanOptions>();
  CLI::App* sub = app.add_subcommand(
      "project-scan", "Project 3D point clouds to planar scans (one cloud, or a sequence)");
  sub->footer(
      "Moves the cloud into the robot frame (--mount, the sensor's pose there), keeps the\n"
      "height band [--z-min, --z-max] of the robot frame, optionally removes the ground\n"
      "(RANSAC plane) and downsamples (--voxel), then bins the points by bearing into --beams\n"
      "beams over [--angle-min, --angle-max], keeping the nearest return per beam (NaN when\n"
      "a beam has none), as pointcloud_to_laserscan does; each beam's bearing is its bin's\n"
      "centre.\n"
      "--z-reference ground: --z-min/--z-max are heights above the ground under each point,\n"
      "estimated from the cloud itself (the lowest point per --ground-cell cell, tops of\n"
      "objects dropped, holes filled, smoothed), so the band follows hills, ramps and steps;\n"
      "points where no ground is estimated are dropped. absolute (default): z of the robot\n"
      "frame. For localizing, use the same reference for the map (`map --z-reference`).\n"
      "INPUT is one cloud (.pcd, KITTI .bin, or an OctoMap scan log .dat/.txt[.gz]): writes\n"
      "OUTPUT as CSV (beam,angle,range,x,y). Or a folder of clouds (DIR/*.pcd, DIR/*.bin or\n"
      "DIR/velodyne/*.bin, stamped by DIR/times.txt or by their file names) with --odometry:\n"
      "writes OUTPUT as a CARMEN log (ODOM + ROBOTLASER1) that `bioloc localize --log` reads.\n"
      "Examples:\n"
      "  bioloc project-scan data/octomap/scan.dat.gz --z-min 0.2 --z-max 1.5 --output scan.csv\n"
      "  bioloc project-scan kitti/00 --odometry odom.tum --z-min 0.3 --z-max 2.0 \\\n"
      "                      --mount 0,0,1.73,0,0,0 --voxel 0.1 --output run.log\n"
      "  bioloc project-scan cloud.pcd --z-reference ground --z-min 0.3 --z-max 1.5 \\\n"
      "                      --mount 0,0,1.0,0,0,0 --output scan.csv");
  sub->add_option("input", o->input, "A cloud file, or a folder of clouds")
      ->required()
      ->check(CLI::ExistingPath);
  sub->add_option("--output", o->output, "Scan CSV (one cloud) or CARMEN log (a folder)")
      ->required();
  sub->add_option("--z-min", o->params.z_min, "Lowest point kept, m (robot frame)")
      ->required()
      ->check(finiteNumber());
  sub->add_option("--z-max", o->params.z_max, "Highest point kept, m (robot frame)")
      ->required()
      ->check(finiteNumber());
  sub->add_option("--beams", o->params.binning.beams, "Beams of the planar scan")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--angle-min", o->params.binning.angle_min,
                  "Lower edge of the first beam's bin, rad (>= -pi)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--angle-max", o->params.binning.angle_max,
                  "Upper edge of the last beam's bin, rad (<= pi)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--range-min", o->params.binning.range_min, "Nearer points are dropped, m")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--range-max", o->params.binning.range_max,
                  "Points this far or farther are dropped, m")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--mount", o->mount,
                  "Sensor pose in the robot frame X,Y,Z,ROLL,PITCH,YAW (m, rad)")
      ->check(finiteNumber())
      ->delimiter(',')
      ->expected(6);
  sub->add_option("--voxel", o->params.voxel_size, "VoxelGrid leaf size, m (0: off)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_flag("--ground", o->params.ground.enabled,
                "Remove the ground plane (RANSAC) before the height band");
  sub->add_option_function<std::string>(
         "--z-reference", [o](const std::string& v) { o->params.z_reference = parseZReference(v); },
         "Band heights: absolute (robot frame z) or ground (above the local ground)")
      ->check(CLI::IsMember({"absolute", "ground"}))
      ->default_str("absolute");
  auto* slope = sub->add_option("--max-slope", o->params.local_ground.surface.max_slope_deg,
                                "With --z-reference ground: a point standing higher above its "
                                "neighbours than this slope allows is no ground, degrees")
                    ->capture_default_str()
                    ->check(finiteIn(0.0, 89.999, true, "a number of degrees in (0, 90)"));
  auto* cell = sub->add_option("--ground-cell", o->params.local_ground.cell_size,
                               "With --z-reference ground: cell of the lowest-point grid, m")
                   ->capture_default_str()
                   ->check(positiveNumber());
  sub->add_option("--odometry", o->odometry, "Odometry of a folder of clouds (TUM or CARMEN)")
      ->check(CLI::ExistingFile);
  sub->add_option("--points", o->points,
                  "Also write the points that were binned (robot frame) as CSV x,y,z");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  registry.add(sub, [o, slope, cell] {
    if ((slope->count() > 0 || cell->count() > 0) && o->params.z_reference != ZReference::Ground) {
      throw ConfigError("--max-slope and --ground-cell apply with --z-reference ground only");
    }
    if (!o->mount.empty()) {
      o->params.mount = {o->mount[0], o->mount[1], o->mount[2],
                         o->mount[3], o->mount[4], o->mount[5]};
    }
    CommandFiles files;
    if (fs::is_directory(o->input)) {
      files.inputDirectory(o->input);
      files.inputDirectory(fs::path(o->input) / "velodyne");
    } else {
      files.input(o->input);
    }
    files.input(o->odometry);
    files.output(o->output);
    files.output(o->points);
    return fs::is_directory(o->input) ? projectSequence(*o) : projectOne(*o);
  });
}

}  // namespace bioloc::cli
