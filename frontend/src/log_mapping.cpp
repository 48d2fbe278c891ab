#include "bioloc/frontend/log_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/tum_io.hpp"

namespace bioloc {
namespace {

// The pose of `trajectory` nearest in time to `stamp`, if within tolerance.
std::optional<Pose2D> nearestPose(const Trajectory& trajectory, double stamp, double tolerance) {
  const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), stamp,
                                   [](const StampedPose& p, double s) { return p.stamp < s; });
  std::optional<Pose2D> best;
  double best_gap = tolerance;
  for (auto c = it == trajectory.begin() ? it : it - 1; c != trajectory.end() && c <= it; ++c) {
    const double gap = std::abs(c->stamp - stamp);
    if (gap <= best_gap) {
      best_gap = gap;
      best = c->pose;
    }
  }
  return best;
}

}  // namespace

MappingPoseSource parseMappingPoseSource(const std::string& text) {
  MappingPoseSource s;
  if (text == "truepos") {
    s.kind = MappingPoseSource::Kind::TruePos;
  } else if (text == "laser") {
    s.kind = MappingPoseSource::Kind::LaserPose;
  } else {
    s.kind = MappingPoseSource::Kind::TumFile;
    s.trajectory = text;
    if (!std::filesystem::exists(s.trajectory)) {
      throw ConfigError("--poses must be truepos, laser or an existing TUM file, not '" + text +
                        "'");
    }
  }
  return s;
}

std::vector<PosedScan> posedScansFromLog(const std::filesystem::path& log,
                                         const MappingPoseSource& poses, LogMappingReport* report) {
  Trajectory reference;
  if (poses.kind == MappingPoseSource::Kind::TumFile) reference = readTum(poses.trajectory);

  carmen::LogReader reader(log);
  std::vector<PosedScan> scans;
  // A TRUEPOS may come just before or just after its scan.
  std::vector<carmen::LaserMessage> waiting;  // scans whose TRUEPOS has not come yet
  std::optional<carmen::TruePosMessage> last_truth;
  LogMappingReport r;
  const auto add = [&](const Pose2D& robot, const LaserScan& scan) {
    scans.push_back({robot, scan});
    ++r.scans_used;
  };
  while (auto message = reader.next()) {
    if (auto* laser = std::get_if<carmen::LaserMessage>(&*message)) {
      switch (poses.kind) {
        case MappingPoseSource::Kind::LaserPose:
          add(compose(laser->laser_pose, inverse(laser->scan.sensor_offset)), laser->scan);
          break;
        case MappingPoseSource::Kind::TumFile:
          if (auto p = nearestPose(reference, laser->scan.stamp, poses.tolerance)) {
            add(*p, laser->scan);
          } else {
            ++r.scans_skipped;
          }
          break;
        case MappingPoseSource::Kind::TruePos:
          if (last_truth &&
              std::abs(last_truth->stamps.ipc - laser->scan.stamp) <= poses.tolerance) {
            add(last_truth->true_pose, laser->scan);
          } else {
            waiting.push_back(*laser);
          }
          break;
      }
    } else if (auto* truth = std::get_if<carmen::TruePosMessage>(&*message)) {
      // A TRUEPOS belongs to the waiting scans stamped within the tolerance of it.
      for (const carmen::LaserMessage& w : waiting) {
        if (std::abs(w.scan.stamp - truth->stamps.ipc) <= poses.tolerance) {
          add(truth->true_pose, w.scan);
        } else {
          ++r.scans_skipped;
        }
      }
      waiting.clear();
      last_truth = *truth;
    }
  }
  r.scans_skipped += waiting.size();
  if (scans.empty()) {
    throw InputError(log.string(), "no scan with a known pose to map from (--poses)");
  }
  if (report != nullptr) *report = r;
  return scans;
}

OccupancyGrid mapFromLog(const std::filesystem::path& log, const MappingPoseSource& poses,
                         const LogOddsMapperParams& params, LogMappingReport* report) {
  return buildOccupancyMap(posedScansFromLog(log, poses, report), params);
}

}  // namespace bioloc
