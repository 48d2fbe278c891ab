#include "bioloc/frontend/radish_converter.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/io/input_registry.hpp"
#include "bioloc/maps/ros_map_io.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

struct SourceScan {
  carmen::LaserMessage message;
  Pose2D corrected;
  Pose2D raw_odometry;  // rebuilt, in an odometry frame that starts at the first corrected pose
};

struct SourceOdom {
  double stamp;
  Pose2D raw_odometry;  // rebuilt
};

struct SourceLog {
  std::vector<SourceScan> scans;
  std::vector<SourceOdom> odometry;
  std::vector<std::size_t> odometry_after_scan;  // index of the scan each ODOM follows
};

// Some corrected logs store the odometry increments without the sign of reverse motion:
// their odometry never moves backwards while the corrected path does. When the corrected
// step clearly goes backwards and the odometry increment forwards, the increment's
// translation is mirrored (its size stays the raw odometry's).
constexpr double kReverseStep = 0.02;  // m of backward corrected motion that counts as reversing

Pose2D repairedIncrement(Pose2D increment, bool reversing) {
  if (reversing && increment.x > 0.0) {
    increment.x = -increment.x;
    increment.y = -increment.y;
  }
  return increment;
}

SourceLog readSource(const fs::path& path, bool repair_reverse, std::size_t& repaired) {
  carmen::LogReader reader(path);
  SourceLog log;
  std::vector<std::pair<Pose2D, double>> pending;  // ODOMs since the last scan: (pose, stamp)
  // Turns the pending ODOMs into raw odometry once the next corrected pose is known.
  const auto flush = [&](const std::optional<Pose2D>& next_corrected) {
    if (log.scans.empty()) return false;
    const SourceScan& prev = log.scans.back();
    const bool reversing = repair_reverse && next_corrected &&
                           between(prev.corrected, *next_corrected).x < -kReverseStep &&
                           !pending.empty() &&
                           between(prev.corrected, pending.back().first).x > 0.0;
    for (const auto& [pose, stamp] : pending) {
      const Pose2D inc = repairedIncrement(between(prev.corrected, pose), reversing);
      log.odometry.push_back({stamp, compose(prev.raw_odometry, inc)});
      log.odometry_after_scan.push_back(log.scans.size() - 1);
    }
    pending.clear();
    return reversing;
  };
  while (auto message = reader.next()) {
    if (auto* laser = std::get_if<carmen::LaserMessage>(&*message)) {
      if (laser->type != carmen::LaserType::FLaser) continue;  // only the front laser is mapped
      SourceScan scan{*laser, laser->laser_pose, {}};
      if (log.scans.empty()) {
        scan.raw_odometry = scan.corrected;
        pending.clear();
      } else {
        const std::size_t before = log.odometry.size();
        const bool reversed = flush(scan.corrected);
        repaired += reversed ? 1 : 0;
        scan.raw_odometry = log.odometry.size() == before ? log.scans.back().raw_odometry
                                                          : log.odometry.back().raw_odometry;
      }
      log.scans.push_back(std::move(scan));
    } else if (auto* odom = std::get_if<carmen::OdomMessage>(&*message)) {
      if (log.scans.empty()) continue;  // no corrected pose yet to hang it on
      pending.emplace_back(odom->pose, odom->stamps.ipc);
    }
  }
  flush(std::nullopt);
  if (log.scans.size() < 2) {
    throw InputError(path.string(), "needs at least two FLASER scans to make a case");
  }
  return log;
}

// ODOM stamps must fall between the scan they follow and the next one, or the output
// log would run backwards; Radish logs write stamp 0 on the ODOM line right after each
// scan (it repeats the corrected pose: zero increment), so it takes that scan's stamp.
std::string clampOdometryStamps(SourceLog& log, std::string note) {
  std::size_t clamped = 0;
  for (std::size_t j = 0; j < log.odometry.size(); ++j) {
    const std::size_t k = log.odometry_after_scan[j];
    const double lo = log.scans[k].message.scan.stamp;
    const double hi = k + 1 < log.scans.size() ? log.scans[k + 1].message.scan.stamp : lo + 1e9;
    if (log.odometry[j].stamp < lo || log.odometry[j].stamp > hi) {
      log.odometry[j].stamp = lo;
      ++clamped;
    }
  }
  if (clamped > 0) {
    note += "; " + std::to_string(clamped) +
            " ODOM stamps outside their scan interval (e.g. zero) set to the preceding scan's";
  }
  return note;
}

// Makes the stamps usable: some Radish logs have all-zero or coarse (repeated) stamps.
std::string repairStamps(SourceLog& log, double fallback_period) {
  const std::size_t n = log.scans.size();
  std::size_t non_increasing = 0;
  bool all_zero = true;
  for (std::size_t k = 0; k < n; ++k) {
    all_zero = all_zero && log.scans[k].message.scan.stamp == 0.0;
    if (k > 0 && log.scans[k].message.scan.stamp <= log.scans[k - 1].message.scan.stamp) {
      ++non_increasing;
    }
  }
  if (!all_zero && non_increasing == 0)
    return clampOdometryStamps(log, "source scan stamps used as they are");

  std::string note;
  double first = 0.0, period = fallback_period;
  if (all_zero) {
    note = "source timestamps are all zero: scans re-stamped every " +
           std::to_string(fallback_period) + " s";
  } else {
    first = log.scans.front().message.scan.stamp;
    const double span = log.scans.back().message.scan.stamp - first;
    period = span > 0.0 ? span / static_cast<double>(n - 1) : fallback_period;
    note = "source timestamps are coarse (" + std::to_string(non_increasing) +
           " scans not later than the previous): scans re-stamped evenly over the log's span";
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double s = first + period * static_cast<double>(k);
    log.scans[k].message.scan.stamp = s;
    log.scans[k].message.stamps.ipc = s;
    log.scans[k].message.stamps.logger = s;
  }
  // ODOM lines are spread evenly between the scan they follow and the next one.
  for (std::size_t j = 0; j < log.odometry.size();) {
    const std::size_t k = log.odometry_after_scan[j];
    std::size_t end = j;
    while (end < log.odometry.size() && log.odometry_after_scan[end] == k) ++end;
    const double t0 = log.scans[k].message.scan.stamp;
    for (std::size_t m = j; m < end; ++m) {
      log.odometry[m].stamp =
          t0 + period * static_cast<double>(m - j + 1) / static_cast<double>(end - j + 1);
    }
    j = end;
  }
  return clampOdometryStamps(log, note);
}

// A stretch of source scans [first, last] copied to the output with a time offset and an
// odometry transform (so odometry reports no motion across the splice before it).
struct Segment {
  std::size_t first = 0, last = 0;
  double time_offset = 0.0;
  Pose2D odometry_transform;  // output odometry = transform ⊕ raw odometry
};

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::vector<Segment> planSegments(const SourceLog& log, const RadishConversionParams& p,
                                  RadishConversionReport& report) {
  const auto& scans = log.scans;
  const std::size_t n = scans.size();
  std::vector<Segment> segments;
  Segment current;
  current.first = 0;
  const double t_start = scans.front().message.scan.stamp;
  for (int m = 0; m < p.kidnaps; ++m) {
    const double target = p.first_kidnap_time + p.kidnap_spacing * m;  // output clock
    std::size_t i = current.first;
    while (i + 1 < n && scans[i].message.scan.stamp + current.time_offset - t_start < target) ++i;
    if (i + 1 >= n) break;
    const bool is_short = m % 2 == 0;
    std::optional<std::size_t> jump;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (scans[j].message.scan.stamp - scans[i].message.scan.stamp < p.min_skip_time) continue;
      const double d = distance(scans[i].corrected, scans[j].corrected);
      if (is_short ? (d >= p.short_kidnap_min && d <= p.short_kidnap_max) : d > p.long_kidnap_min) {
        jump = j;
        break;
      }
    }
    if (!jump) {
      throw InputError("kidnap", "the log has no place " +
                                     std::string(is_short ? "1-3 m" : "over 5 m") +
                                     " away to splice to after " + std::to_string(target) + " s");
    }
    current.last = i;
    segments.push_back(current);
    const double period = scans[i].message.scan.stamp - scans[i - 1].message.scan.stamp;
    Segment next;
    next.first = *jump;
    next.time_offset = scans[i].message.scan.stamp + current.time_offset + period -
                       scans[*jump].message.scan.stamp;
    const Pose2D out_odom_i = compose(current.odometry_transform, scans[i].raw_odometry);
    next.odometry_transform = compose(out_odom_i, inverse(scans[*jump].raw_odometry));
    report.kidnap_stamps.push_back(scans[*jump].message.scan.stamp + next.time_offset -
                                   0.5 * period);
    report.kidnap_distances.push_back(distance(scans[i].corrected, scans[*jump].corrected));
    current = next;
  }
  current.last = n - 1;
  segments.push_back(current);
  return segments;
}

carmen::MessageStamps stampsAt(double t, const std::string& host) {
  carmen::MessageStamps s;
  s.ipc = t;
  s.host = host;
  s.logger = t;
  return s;
}

// One scan of the run: the ROBOTLASER1 line at the odometry pose and its TRUEPOS line.
void writeScan(carmen::LogWriter& writer, const SourceScan& s, double t, const Pose2D& odom,
               const std::string& host) {
  carmen::LaserMessage out;
  out.type = carmen::LaserType::RobotLaser1;
  out.scan = s.message.scan;
  out.scan.stamp = t;
  out.scan.sensor_offset = {};
  out.robot_pose = odom;
  out.laser_pose = odom;
  out.stamps = stampsAt(t, host);
  writer.write(out);
  writer.write(carmen::TruePosMessage{s.corrected, odom, stampsAt(t, host)});
}

}  // namespace

RadishConversionReport convertRadish(const fs::path& corrected_log, const fs::path& output_dir,
                                     const RadishConversionParams& params) {
  if (params.kidnaps < 0) throw ConfigError("the number of kidnaps cannot be negative");
  if (params.keep_every < 1)
    throw ConfigError("keep_every must be at least 1 (1 keeps every scan)");
  io::noteInput(corrected_log);  // the source may sit in the output directory as run.log
  io::OutputDirectory staging(output_dir, caseDirectoryLayout());
  std::size_t repaired = 0;
  SourceLog log = readSource(corrected_log, params.repair_reverse_motion, repaired);
  RadishConversionReport report;
  report.source_scans = log.scans.size();
  report.reverse_steps_repaired = repaired;
  report.timestamp_note = repairStamps(log, params.fallback_scan_period);
  const std::vector<Segment> segments = planSegments(log, params, report);

  // The map comes from every scan of the source at its corrected pose.
  std::vector<PosedScan> posed;
  posed.reserve(log.scans.size());
  for (const SourceScan& s : log.scans) posed.push_back({s.corrected, s.message.scan});
  const OccupancyGrid map = buildOccupancyMap(posed, params.mapping);
  posed.clear();
  posed.shrink_to_fit();

  const CaseDirectory dir{staging.staging()};
  saveRosMap(map, dir.mapYaml());
  report.map_width = map.geometry().width;
  report.map_height = map.geometry().height;

  const fs::path log_path = dir.root / (params.compress_log ? "run.log.gz" : "run.log");
  carmen::LogWriter writer(log_path);
  writer.writeComment("bioloc case converted from " + (params.source_name.empty()
                                                           ? corrected_log.filename().string()
                                                           : params.source_name));
  writer.writeComment(
      "ODOM and ROBOTLASER1 robot poses: raw odometry rebuilt from the log's "
      "increments; TRUEPOS: the SLAM-corrected pose");
  Trajectory truth;
  std::size_t in_free = 0;
  std::size_t odom_index = 0;
  const std::string host = "bioloc";
  std::size_t run_scan = 0;  // position in the output run, before thinning
  for (const Segment& seg : segments) {
    for (std::size_t k = seg.first; k <= seg.last; ++k, ++run_scan) {
      const SourceScan& s = log.scans[k];
      const double t = s.message.scan.stamp + seg.time_offset;
      const Pose2D odom = compose(seg.odometry_transform, s.raw_odometry);
      if (run_scan % params.keep_every == 0) {
        writeScan(writer, s, t, odom, host);
        truth.push_back({t, s.corrected});
        in_free += map.atWorld(s.corrected.x, s.corrected.y) == Occupancy::Free ? 1 : 0;
      } else {
        // A dropped scan's odometry reading stays in the log.
        carmen::OdomMessage om;
        om.pose = odom;
        om.stamps = stampsAt(t, host);
        writer.write(om);
        ++report.output_odometry;
        ++report.dropped_scans;
      }
      if (k > seg.first) report.path_length += distance(log.scans[k - 1].corrected, s.corrected);
      if (params.kidnaps == 0) {
        const double drift = distance(odom, s.corrected);
        report.odometry_drift_max = std::max(report.odometry_drift_max, drift);
        report.odometry_drift_final = drift;
      }
      // The ODOM lines that follow this scan in the source, unless the splice skips them.
      while (odom_index < log.odometry.size() && log.odometry_after_scan[odom_index] < k) {
        ++odom_index;
      }
      if (k == seg.last) continue;
      for (; odom_index < log.odometry.size() && log.odometry_after_scan[odom_index] == k;
           ++odom_index) {
        const SourceOdom& o = log.odometry[odom_index];
        carmen::OdomMessage om;
        om.pose = compose(seg.odometry_transform, o.raw_odometry);
        om.stamps = stampsAt(o.stamp + seg.time_offset, host);
        writer.write(om);
        ++report.output_odometry;
      }
    }
  }
  writer.close();
  writeTum(dir.groundTruth(), truth);
  report.output_scans = truth.size();
  report.duration = truth.back().stamp - truth.front().stamp;
  report.truth_in_free_fraction = static_cast<double>(in_free) / static_cast<double>(truth.size());

  CaseMeta meta;
  meta.scenario = params.kidnaps > 0 ? "kidnap" : "tracking";
  meta.initial_pose = truth.front().pose;
  meta.initial_sigma = std::array<double, 2>{params.initial_sigma_xy, params.initial_sigma_yaw};
  meta.kidnaps = report.kidnap_stamps;
  meta.extra["generator"] = "bioloc convert radish";
  if (!params.source_name.empty()) meta.extra["source"] = params.source_name;
  meta.extra["timestamps"] = report.timestamp_note;
  meta.extra["map_resolution"] = params.mapping.resolution;
  meta.extra["kidnap_distances_m"] = report.kidnap_distances;
  if (params.kidnaps == 0) {
    meta.extra["odometry_drift_final_m"] = report.odometry_drift_final;
    meta.extra["odometry_drift_max_m"] = report.odometry_drift_max;
  }
  meta.extra["truth_in_free_fraction"] = report.truth_in_free_fraction;
  meta.extra["odometry_reverse_steps_repaired"] = report.reverse_steps_repaired;
  if (params.keep_every > 1) meta.extra["keep_every"] = params.keep_every;
  writeCaseMeta(dir.meta(), meta);
  staging.commit();
  return report;
}

}  // namespace bioloc
