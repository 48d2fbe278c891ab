#include "bioloc/frontend/cloud_sequence_log.hpp"

#include <string>

#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/cloud_io.hpp"

namespace bioloc {
namespace {

void addStats(ProjectionStats& total, const ProjectionStats& s) {
  total.input += s.input;
  total.non_finite += s.non_finite;
  total.ground += s.ground;
  total.outside_band += s.outside_band;
  total.binning_input += s.binning_input;
  total.outside_fov += s.outside_fov;
  total.outside_range += s.outside_range;
  total.binned += s.binned;
  total.filled_beams += s.filled_beams;
}

}  // namespace

CloudLogReport writeCloudSequenceLog(
    const std::vector<CloudFrame>& frames, const Trajectory& odometry,
    const CloudProjectionParams& projection, const std::filesystem::path& log,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  CloudLogReport report;
  report.clouds = frames.size();
  carmen::LogWriter writer(log);
  writer.writeComment(
      "bioloc: 3D clouds projected to planar scans (ROBOTLASER1, robot frame), with the\n"
      "odometry pose at each cloud's stamp (ODOM).");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const CloudFrame& frame = frames[i];
    const std::optional<Pose2D> pose = odometryAt(odometry, frame.stamp);
    if (!pose) {
      ++report.without_odometry;
    } else {
      ProjectionStats stats;
      carmen::LaserMessage laser;
      laser.type = carmen::LaserType::RobotLaser1;
      laser.scan = projectCloud(readCloud(frame.file), projection, &stats);
      laser.scan.stamp = frame.stamp;
      laser.robot_pose = *pose;
      laser.laser_pose = *pose;
      laser.stamps = {frame.stamp, "bioloc", frame.stamp};
      carmen::OdomMessage odom;
      odom.pose = *pose;
      odom.stamps = laser.stamps;
      writer.write(odom);
      writer.write(laser);
      addStats(report.totals, stats);
      ++report.written;
    }
    if (progress) progress(i + 1, frames.size());
  }
  writer.close();
  return report;
}

}  // namespace bioloc
