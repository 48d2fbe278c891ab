#include "bioloc/frontend/tum_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/io/output_file.hpp"
#include "line_source.hpp"
#include "text_fields.hpp"

namespace bioloc {

namespace {

constexpr std::size_t kTumFields = 8;
constexpr double kUnitNormTolerance = 1e-3;
constexpr double kMaxTiltRadians = std::numbers::pi / 180.0;  // 1 degree

constexpr std::array<const char*, kTumFields> kFieldNames = {"stamp", "x",  "y",  "z",
                                                             "qx",    "qy", "qz", "qw"};

StampedPose parseTumLine(const std::vector<std::string_view>& fields,
                         const detail::LineSource& source) {
  const auto fail = [&](const std::string& what) {
    throw InputError(source.name(), source.lineNumber(), what);
  };
  if (fields.size() != kTumFields) {
    fail("has " + std::to_string(fields.size()) + " fields, expected 8 (stamp x y z qx qy qz qw)");
  }
  std::array<double, kTumFields> v{};
  for (std::size_t i = 0; i < kTumFields; ++i) {
    const auto value = detail::parseDouble(fields[i]);
    if (!value) {
      fail(std::string(kFieldNames[i]) + " is not a number: " + detail::quoteField(fields[i]));
    }
    if (!std::isfinite(*value)) {
      fail(std::string(kFieldNames[i]) + " is not finite: " + detail::quoteField(fields[i]));
    }
    v[i] = *value;
  }
  const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
  if (std::abs(norm - 1.0) > kUnitNormTolerance) {
    fail("quaternion is not a unit quaternion (norm " + std::to_string(norm) + ")");
  }
  const double qx = v[4] / norm;
  const double qy = v[5] / norm;
  const double qz = v[6] / norm;
  const double qw = v[7] / norm;
  // The body z axis in the world frame has z component 1 - 2(qx² + qy²) = cos(tilt).
  const double cos_tilt = 1.0 - 2.0 * (qx * qx + qy * qy);
  if (cos_tilt < std::cos(kMaxTiltRadians)) {
    fail("pose is not planar: tilted " +
         std::to_string(std::acos(std::max(-1.0, cos_tilt)) * 180.0 / std::numbers::pi) +
         " degrees from the vertical (limit 1)");
  }
  StampedPose pose;
  pose.stamp = v[0];
  pose.pose.x = v[1];
  pose.pose.y = v[2];
  pose.pose.theta =
      normalizeAngle(std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)));
  return pose;
}

}  // namespace

Trajectory readTum(const std::filesystem::path& path) {
  detail::LineSource source(path);
  Trajectory trajectory;
  std::string line;
  std::vector<std::string_view> fields;
  while (source.next(line)) {
    const std::string_view text = detail::trimFields(line);
    if (text.empty() || text.front() == '#') continue;
    detail::splitFields(text, fields);
    StampedPose pose = parseTumLine(fields, source);
    if (!trajectory.empty() && pose.stamp < trajectory.back().stamp) {
      throw InputError(
          source.name(), source.lineNumber(),
          "stamp " + detail::quoteField(fields[0]) + " is lower than the previous line's");
    }
    trajectory.push_back(pose);
  }
  return trajectory;
}

std::size_t sortByStamp(Trajectory& trajectory) {
  std::size_t out_of_order = 0;
  double latest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const double stamp = trajectory[i].stamp;
    // A NaN would break the sort's ordering; writeTum reports it.
    if (!std::isfinite(stamp)) {
      throw std::invalid_argument("sortByStamp: stamp of pose " + std::to_string(i) +
                                  " is not finite");
    }
    // Counted against the latest stamp so far: after a clock that jumps back, every pose
    // until it passes the jump again is out of order.
    if (stamp < latest) ++out_of_order;
    latest = std::max(latest, stamp);
  }
  if (out_of_order > 0) {
    std::stable_sort(trajectory.begin(), trajectory.end(),
                     [](const StampedPose& a, const StampedPose& b) { return a.stamp < b.stamp; });
  }
  return out_of_order;
}

std::size_t sortByStampWarning(Trajectory& trajectory, std::string_view run) {
  const std::size_t moved = sortByStamp(trajectory);
  if (moved > 0) {
    const std::string prefix = run.empty() ? std::string() : std::string(run) + ": ";
    std::fprintf(stderr,
                 "bioloc: warning: %sthe log's clock goes backwards; %zu poses written in stamp "
                 "order instead of log order\n",
                 prefix.c_str(), moved);
  }
  return moved;
}

void writeTum(const std::filesystem::path& path, const Trajectory& trajectory) {
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const StampedPose& p = trajectory[i];
    if (!std::isfinite(p.stamp) || !std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) ||
        !std::isfinite(p.pose.theta)) {
      throw std::invalid_argument("writeTum: pose " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && p.stamp < trajectory[i - 1].stamp) {
      throw std::invalid_argument("writeTum: stamp of pose " + std::to_string(i) +
                                  " is lower than the previous one");
    }
  }
  io::OutputFile file(path);
  file.write("# timestamp x y z qx qy qz qw\n");
  std::string line;
  for (const StampedPose& p : trajectory) {
    line.clear();
    detail::appendFixed(line, p.stamp, 6);
    line += ' ';
    detail::appendFixed(line, p.pose.x, 6);
    line += ' ';
    detail::appendFixed(line, p.pose.y, 6);
    line += " 0 0 0 ";
    detail::appendFixed(line, std::sin(p.pose.theta / 2.0), 9);
    line += ' ';
    detail::appendFixed(line, std::cos(p.pose.theta / 2.0), 9);
    line += '\n';
    file.write(line);
  }
  file.commit();
}

}  // namespace bioloc
