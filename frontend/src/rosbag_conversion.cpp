// `bioloc convert bag`: a bag's scans and odometry as a CARMEN log or a case directory.
#include "bioloc/frontend/rosbag_conversion.hpp"

#include <cmath>
#include <optional>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/io/input_registry.hpp"
#include "bioloc/io/output_directory.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

carmen::MessageStamps stampsAt(double t) { return {t, "bioloc", t}; }

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Writes the log; returns the report (without case_directory).
BagConversionReport writeLog(const fs::path& bag, const BagSource& source, const fs::path& log) {
  BagScanReader reader(bag, source);  // a bad bag fails before any output exists
  BagConversionReport report;
  carmen::LogWriter writer(log);
  writer.writeComment(
      "bioloc: converted from the ROS bag " + bag.filename().string() + ", topic " +
      (source.scan_topic.empty() ? source.cloud_topic + " (projected)" : source.scan_topic) +
      ", odometry from " +
      (source.odom_topic.empty()
           ? source.tf_topic + " " + source.odom_frame + " -> " + source.base_frame
           : source.odom_topic));
  writer.writeComment("ROBOTLASER1 robot pose: the odometry interpolated at the scan's stamp");
  const Trajectory& odometry = reader.odometry();
  std::size_t next_odom = 0;
  auto writeOdometryUpTo = [&](double t) {
    for (; next_odom < odometry.size() && odometry[next_odom].stamp <= t; ++next_odom) {
      carmen::OdomMessage m;
      m.pose = odometry[next_odom].pose;
      m.stamps = stampsAt(odometry[next_odom].stamp);
      writer.write(m);
      ++report.odometry_lines;
    }
  };
  std::optional<double> first, last;
  while (auto s = reader.next()) {
    const double t = s->scan.stamp;
    writeOdometryUpTo(t);
    carmen::LaserMessage m;
    m.type = carmen::LaserType::RobotLaser1;
    m.scan = s->scan;
    m.robot_pose = s->odometry;
    m.laser_pose = compose(s->odometry, s->scan.sensor_offset);
    m.stamps = stampsAt(t);
    writer.write(m);
    if (!first) first = t;
    last = t;
  }
  writeOdometryUpTo(HUGE_VAL);
  report.bag = reader.stats();
  if (!first) {
    throw InputError(bag.string(),
                     "no scan to convert: " + std::to_string(report.bag.scan_messages) +
                         " messages on the scan topic, " +
                         std::to_string(report.bag.without_odometry) +
                         " of them outside the odometry's time span");
  }
  report.duration = *last - *first;
  writer.close();
  return report;
}

}  // namespace

bool isCarmenLogPath(const fs::path& output) {
  const std::string s = output.string();
  for (const char* ext : {".log", ".clf", ".log.gz", ".clf.gz"}) {
    if (endsWith(s, ext)) return true;
  }
  return false;
}

BagConversionReport convertBag(const fs::path& bag, const BagSource& source,
                               const fs::path& output) {
  validateBagSource(source);
  io::noteInput(bag);
  if (isCarmenLogPath(output)) return writeLog(bag, source, output);
  io::OutputDirectory staging(output, caseDirectoryLayout());
  const CaseDirectory dir{staging.staging()};
  BagConversionReport report = writeLog(bag, source, dir.root / "run.log");
  report.case_directory = true;
  CaseMeta meta;
  meta.scenario = "global";
  meta.extra["generator"] = "bioloc convert bag";
  meta.extra["source"] = bag.filename().string();
  meta.extra["scan_topic"] = source.scan_topic.empty() ? source.cloud_topic : source.scan_topic;
  meta.extra["odometry"] = source.odom_topic.empty() ? source.tf_topic + " " + source.odom_frame +
                                                           " -> " + source.base_frame
                                                     : source.odom_topic;
  meta.extra["sensor_mount"] = report.bag.mount_source;
  meta.extra["scans_without_odometry"] = report.bag.without_odometry;
  writeCaseMeta(dir.meta(), meta);
  staging.commit();
  return report;
}

}  // namespace bioloc
