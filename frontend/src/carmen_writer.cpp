#include "bioloc/frontend/carmen_writer.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "bioloc/io/output_file.hpp"
#include "carmen_fields.hpp"
#include "carmen_line_parser.hpp"
#include "text_fields.hpp"

namespace bioloc::carmen {

namespace {

using bioloc::detail::formatShortest;

// Tolerances for "this scan has the FLASER beam layout": far below any real difference.
constexpr double kLayoutAngleTolerance = 1e-6;      // radians
constexpr double kLayoutIncrementTolerance = 1e-9;  // radians
constexpr double kSensorOffsetTolerance = 1e-6;     // metres and radians

[[noreturn]] void reject(std::string_view type, const std::string& what) {
  throw std::invalid_argument(std::string(type) + ": " + what);
}

bool isToken(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (bioloc::detail::isFieldSeparator(c) || c == '\n') return false;
  }
  return true;
}

// A value survives the reader when it is tokens joined by single spaces.
bool isSpacedValue(std::string_view text) {
  std::vector<std::string_view> fields;
  bioloc::detail::splitFields(text, fields);
  std::string joined;
  for (const auto& f : fields) {
    if (!joined.empty()) joined += ' ';
    joined += f;
  }
  return !fields.empty() && joined == text && text.find('\n') == std::string_view::npos;
}

// The smallest float at or above limit: written as a range, it reads back as "no return"
// against a range_max of limit.
float noReturnValue(double limit) {
  auto value = static_cast<float>(limit);
  if (static_cast<double>(value) < limit) {
    value = std::nextafter(value, std::numeric_limits<float>::infinity());
  }
  return value;
}

class LineBuilder {
 public:
  explicit LineBuilder(std::string_view type) : type_(type) { text_ = type; }

  void number(double value, const char* name) {
    if (!std::isfinite(value)) reject(type_, std::string(name) + " is not finite");
    text_ += ' ';
    text_ += formatShortest(value);
  }
  void floatNumber(float value) {
    text_ += ' ';
    text_ += formatShortest(value);
  }
  void integer(long long value) {
    text_ += ' ';
    text_ += std::to_string(value);
  }
  void word(std::string_view value) {
    text_ += ' ';
    text_ += value;
  }
  void pose(const Pose2D& p, const char* name) {
    // What LogReader would refuse as absurd is refused here, so every log written reads.
    if (std::abs(p.x) > detail::kMaxPoseCoordinate || std::abs(p.y) > detail::kMaxPoseCoordinate) {
      reject(type_, std::string(name) + " lies beyond 1e9 m");
    }
    number(p.x, name);
    number(p.y, name);
    number(p.theta, name);
  }
  void stamps(const MessageStamps& s) {
    number(s.ipc, "ipc timestamp");
    if (!isToken(s.host)) reject(type_, "host must be one non-empty token");
    word(s.host);
    number(s.logger, "logger timestamp");
  }
  void ranges(const LaserScan& scan, double no_return_limit) {
    const float no_return = noReturnValue(no_return_limit);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      floatNumber(scan.isValid(i) ? scan.ranges[i] : no_return);
    }
  }
  std::string finish() {
    text_ += '\n';
    return std::move(text_);
  }

 private:
  std::string_view type_;
  std::string text_;
};

}  // namespace

struct LogWriter::Impl {
  explicit Impl(const std::filesystem::path& path) : file(path) {}

  bioloc::io::OutputFile file;
  // What a reader will take as range_max for the FLASER/RLASER lines written next.
  double front_range_max = detail::kDefaultFlaserRangeMax;
  double rear_range_max = detail::kDefaultFlaserRangeMax;

  [[nodiscard]] std::string format(const OdomMessage& m) const;
  [[nodiscard]] std::string format(const LaserMessage& m) const;
  [[nodiscard]] std::string format(const TruePosMessage& m) const;
  std::string format(const ParamMessage& m);
};

std::string LogWriter::Impl::format(const OdomMessage& m) const {
  LineBuilder line("ODOM");
  line.pose(m.pose, "pose");
  line.number(m.tv, "tv");
  line.number(m.rv, "rv");
  line.number(m.accel, "accel");
  line.stamps(m.stamps);
  return line.finish();
}

std::string LogWriter::Impl::format(const LaserMessage& m) const {
  const std::string_view type = laserTypeName(m.type);
  const LaserScan& scan = m.scan;
  const std::size_t n = scan.ranges.size();
  if (static_cast<long long>(n) > detail::kMaxReadings) reject(type, "too many beams");
  LineBuilder line(type);
  if (m.type != LaserType::RobotLaser1) {
    if (std::abs(scan.angle_min + std::numbers::pi / 2.0) > kLayoutAngleTolerance ||
        (n > 1 && std::abs(scan.angle_increment - detail::flaserAngleIncrement(n)) >
                      kLayoutIncrementTolerance)) {
      reject(type,
             "the scan does not have the FLASER beam layout (180 degrees from -90); "
             "write it as ROBOTLASER1");
    }
    const Pose2D& o = scan.sensor_offset;
    if (std::abs(o.x) > kSensorOffsetTolerance || std::abs(o.y) > kSensorOffsetTolerance ||
        std::abs(o.theta) > kSensorOffsetTolerance) {
      reject(type, "cannot carry a sensor offset; write it as ROBOTLASER1");
    }
    const double assumed = m.type == LaserType::FLaser ? front_range_max : rear_range_max;
    line.integer(static_cast<long long>(n));
    line.ranges(scan, std::max(scan.range_max, assumed));
    line.pose(m.laser_pose, "laser pose");
    line.pose(m.robot_pose, "odom pose");
    line.stamps(m.stamps);
    return line.finish();
  }
  if (!std::isfinite(scan.range_max) || scan.range_max <= 0.0) {
    reject(type, "range_max must be positive and finite");
  }
  if (static_cast<long long>(m.remissions.size()) > detail::kMaxReadings) {
    reject(type, "too many remissions");
  }
  const Pose2D derived = between(m.robot_pose, m.laser_pose);
  const Pose2D& o = scan.sensor_offset;
  if (std::abs(derived.x - o.x) > kSensorOffsetTolerance ||
      std::abs(derived.y - o.y) > kSensorOffsetTolerance ||
      std::abs(normalizeAngle(derived.theta - o.theta)) > kSensorOffsetTolerance) {
    reject(type, "scan.sensor_offset disagrees with between(robot_pose, laser_pose)");
  }
  line.integer(m.laser_kind);
  line.number(scan.angle_min, "start_angle");
  line.number(n > 1 ? scan.angle_increment * static_cast<double>(n - 1) : 0.0, "field_of_view");
  line.number(scan.angle_increment, "angular_resolution");
  line.number(scan.range_max, "maximum_range");
  line.number(m.accuracy, "accuracy");
  line.integer(m.remission_mode);
  line.integer(static_cast<long long>(n));
  line.ranges(scan, scan.range_max);
  line.integer(static_cast<long long>(m.remissions.size()));
  for (const float r : m.remissions) {
    if (!std::isfinite(r)) reject(type, "remission values must be finite");
    line.floatNumber(r);
  }
  line.pose(m.laser_pose, "laser pose");
  line.pose(m.robot_pose, "robot pose");
  line.number(m.tv, "laser_tv");
  line.number(m.rv, "laser_rv");
  line.number(m.forward_safety_dist, "forward_safety_dist");
  line.number(m.side_safety_dist, "side_safety_dist");
  line.number(m.turn_axis, "turn_axis");
  line.stamps(m.stamps);
  return line.finish();
}

std::string LogWriter::Impl::format(const TruePosMessage& m) const {
  LineBuilder line("TRUEPOS");
  line.pose(m.true_pose, "true pose");
  line.pose(m.odom_pose, "odom pose");
  line.stamps(m.stamps);
  return line.finish();
}

std::string LogWriter::Impl::format(const ParamMessage& m) {
  if (!isToken(m.name)) reject("PARAM", "name must be one non-empty token");
  if (!isSpacedValue(m.value)) {
    reject("PARAM", "value of " + m.name + " must be tokens separated by single spaces");
  }
  LineBuilder line("PARAM");
  line.word(m.name);
  line.word(m.value);
  line.stamps(m.stamps);
  double* limit = nullptr;
  if (m.name == "robot_front_laser_max") limit = &front_range_max;
  if (m.name == "robot_rear_laser_max") limit = &rear_range_max;
  if (limit != nullptr) {
    const auto value = bioloc::detail::parseDouble(m.value);
    if (!value || !std::isfinite(*value) || *value <= 0.0) {
      reject("PARAM", m.name + " must be a positive number of metres");
    }
    *limit = *value;
  }
  return line.finish();
}

LogWriter::LogWriter(const std::filesystem::path& path) : impl_(std::make_unique<Impl>(path)) {}
LogWriter::~LogWriter() = default;
LogWriter::LogWriter(LogWriter&&) noexcept = default;
LogWriter& LogWriter::operator=(LogWriter&&) noexcept = default;

void LogWriter::writeComment(const std::string& text) {
  std::string lines;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = text.find('\n', begin);
    std::string_view part = std::string_view(text).substr(begin, end - begin);
    if (!part.empty() && part.back() == '\r') part.remove_suffix(1);
    lines += part.empty() ? "#\n" : "# " + std::string(part) + "\n";
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  impl_->file.write(lines);
}

void LogWriter::write(const Message& message) {
  // Format first so that a rejected message leaves the file unchanged.
  const std::string line = std::visit([this](const auto& m) { return impl_->format(m); }, message);
  impl_->file.write(line);
}

void LogWriter::close() { impl_->file.commit(); }

}  // namespace bioloc::carmen
