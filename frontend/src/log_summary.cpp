#include "bioloc/frontend/log_summary.hpp"

#include <algorithm>
#include <string>
#include <variant>

namespace bioloc {

LogSummary summarizeLog(const std::filesystem::path& log) {
  carmen::LogReader reader(log);
  LogSummary summary;
  bool have_scan = false;
  while (const auto message = reader.next()) {
    const auto* laser = std::get_if<carmen::LaserMessage>(&*message);
    if (laser == nullptr) continue;
    const LaserScan& scan = laser->scan;
    const std::size_t beams = scan.ranges.size();
    if (!have_scan) {
      have_scan = true;
      summary.first_stamp = laser->stamps.ipc;
      summary.beams_min = beams;
      summary.beams_max = beams;
      summary.angle_min = scan.angle_min;
      summary.angle_max = beams > 0 ? scan.angle(beams - 1) : scan.angle_min;
      summary.angle_increment = scan.angle_increment;
      summary.range_max = scan.range_max;
    }
    summary.last_stamp = laser->stamps.ipc;
    summary.beams_min = std::min(summary.beams_min, beams);
    summary.beams_max = std::max(summary.beams_max, beams);
    const std::string type(carmen::laserTypeName(laser->type));
    auto& seen = summary.laser_types_seen;
    if (std::find(seen.begin(), seen.end(), type) == seen.end()) seen.push_back(type);
  }
  summary.stats = reader.stats();
  return summary;
}

}  // namespace bioloc
