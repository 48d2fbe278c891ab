// ROS bags in the CLI: the source options, `localize --bag` and `info FILE.bag`.
#include "bag_commands.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/rosbag_localization.hpp"
#include "bioloc/maps/z_reference.hpp"
#include "command_files.hpp"
#include "option_checks.hpp"

namespace bioloc::cli {

BagSource BagOptions::checkedSource() const {
  BagSource s = source;
  if (!sensor_pose.empty()) {
    s.sensor_pose = PoseRPY{sensor_pose[0], sensor_pose[1], sensor_pose[2],
                            sensor_pose[3], sensor_pose[4], sensor_pose[5]};
  }
  validateBagSource(s);
  return s;
}

void addBagSourceOptions(CLI::App* sub, BagOptions& o) {
  BagSource& s = o.source;
  sub->add_option("--scan-topic", s.scan_topic, "Topic of the scans (sensor_msgs/LaserScan)");
  sub->add_option("--cloud-topic", s.cloud_topic,
                  "Topic of 3D clouds (sensor_msgs/PointCloud2), projected to planar scans");
  sub->add_option("--odom-topic", s.odom_topic,
                  "Odometry topic (nav_msgs/Odometry); default: --odom-frame -> --base-frame "
                  "on /tf");
  sub->add_option("--odom-frame", s.odom_frame, "Odometry frame on /tf")->capture_default_str();
  sub->add_option("--base-frame", s.base_frame, "Robot frame (odometry child, sensor parent)")
      ->capture_default_str();
  sub->add_option("--tf-topic", s.tf_topic, "Transform topic for --odom-frame")
      ->capture_default_str();
  sub->add_option("--tf-static-topic", s.tf_static_topic,
                  "Static transforms: the sensor's mount in --base-frame")
      ->capture_default_str();
  sub->add_option("--sensor-pose", o.sensor_pose,
                  "Sensor pose in the robot frame X,Y,Z,ROLL,PITCH,YAW (m, rad); overrides "
                  "/tf_static")
      ->check(finiteNumber())
      ->delimiter(',')
      ->expected(6);
  CloudProjectionParams& p = s.projection;
  sub->add_option("--cloud-z-min", p.z_min, "--cloud-topic: lowest point kept, m (robot frame)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--cloud-z-max", p.z_max, "--cloud-topic: highest point kept, m (robot frame)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--cloud-beams", p.binning.beams, "--cloud-topic: beams of the planar scan")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--cloud-angle-min", p.binning.angle_min,
                  "--cloud-topic: lower edge of the first beam's bin, rad (>= -pi)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--cloud-angle-max", p.binning.angle_max,
                  "--cloud-topic: upper edge of the last beam's bin, rad (<= pi)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--cloud-range-min", p.binning.range_min,
                  "--cloud-topic: nearer points are dropped, m")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--cloud-range-max", p.binning.range_max,
                  "--cloud-topic: points this far or farther are dropped, m")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_option("--cloud-voxel", p.voxel_size, "--cloud-topic: VoxelGrid leaf size, m (0: off)")
      ->capture_default_str()
      ->check(finiteNumber());
  sub->add_flag("--cloud-ground", p.ground.enabled,
                "--cloud-topic: remove the ground plane (RANSAC) before the height band");
  sub->add_option_function<std::string>(
         "--cloud-z-reference", [&p](const std::string& v) { p.z_reference = parseZReference(v); },
         "--cloud-topic: band heights absolute (robot frame z) or ground (above the local "
         "ground, as project-scan --z-reference)")
      ->check(CLI::IsMember({"absolute", "ground"}))
      ->default_str("absolute");
  sub->add_option("--cloud-max-slope", p.local_ground.surface.max_slope_deg,
                  "--cloud-topic, --cloud-z-reference ground: steeper is no ground, degrees")
      ->capture_default_str()
      ->check(finiteIn(0.0, 89.999, true, "a number of degrees in (0, 90)"));
  sub->add_option("--cloud-ground-cell", p.local_ground.cell_size,
                  "--cloud-topic, --cloud-z-reference ground: cell of the lowest-point grid, m")
      ->capture_default_str()
      ->check(positiveNumber());
}

std::string bagSourceHelp() {
  return "ROS 1 bags (docs/ROSBAG.md; `bioloc info FILE.bag` lists the topics):\n"
         "  scans     --scan-topic T (sensor_msgs/LaserScan), or --cloud-topic T\n"
         "            (sensor_msgs/PointCloud2) projected as `project-scan` does, with its\n"
         "            options spelled --cloud-z-min, --cloud-z-max, --cloud-beams, ...,\n"
         "            --cloud-z-reference ground for a band above the local ground\n"
         "  odometry  --odom-topic T (nav_msgs/Odometry), or the --odom-frame -> --base-frame\n"
         "            transform on /tf; interpolated at each scan's header stamp. Scans\n"
         "            outside the odometry's time span are skipped and counted.\n"
         "  mount     the sensor frame's pose in --base-frame, chained through /tf_static,\n"
         "            or --sensor-pose X,Y,Z,ROLL,PITCH,YAW.\n";
}

void addLocalizeBagOptions(CLI::App* localize, BagOptions& o) {
  localize->add_option("--bag", o.bag, "ROS 1 bag instead of --log (see --scan-topic)")
      ->check(CLI::ExistingFile);
  addBagSourceOptions(localize, o);
}

void checkLocalizeBag(const BagOptions& o, CommandFiles& files) {
  files.input(o.bag);
  (void)o.checkedSource();
}

LocalizationRunResult runLocalizeBag(const OccupancyGrid& map, const BagOptions& o,
                                     const LocalizationRunOptions& run) {
  const BagLocalizationResult r = runBagLocalization(map, o.bag, o.checkedSource(), run);
  const BagReadStats& b = r.bag;
  std::printf(
      "bag: %zu of %zu scans paired with odometry (%zu samples); sensor frame %s, mount "
      "from %s\n",
      b.scans, b.scan_messages, b.odometry_samples,
      b.sensor_frame.empty() ? "(none)" : b.sensor_frame.c_str(), b.mount_source.c_str());
  if (b.without_odometry > 0) {
    std::fprintf(stderr,
                 "bioloc: warning: %zu scans of %s skipped: outside the odometry's time span\n",
                 b.without_odometry, o.bag.c_str());
  }
  return r.run;
}

bool isBagPath(const std::filesystem::path& path) { return path.extension() == ".bag"; }

void printBagInfo(const std::filesystem::path& bag) {
  const BagSummary s = summarizeBag(bag);
  std::printf("bag %s\n", bag.string().c_str());
  std::printf("  messages    %zu over %.3f s (%.6f .. %.6f, record time)\n", s.messages,
              s.end - s.start, s.start, s.end);
  for (const BagTopic& t : s.topics) {
    std::printf("  topic       %-24s %-26s %8zu msgs %9.2f Hz\n", t.name.c_str(), t.type.c_str(),
                t.messages, t.rate());
  }
}

}  // namespace bioloc::cli
