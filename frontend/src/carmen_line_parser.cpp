#include "carmen_line_parser.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace bioloc::carmen::detail {

namespace {

constexpr std::size_t kStampFields = 3;

// Ranges are floats: a range logged as exactly the maximum (e.g. "80.99") may round to a
// float just below the double maximum and would pass as a reading. Rounding the maximum
// down to a float keeps "at the maximum" meaning "no return".
double floatSafeRangeMax(double range_max) {
  return std::min(range_max, static_cast<double>(static_cast<float>(range_max)));
}

}  // namespace

OdomMessage parseOdom(FieldCursor& fields) {
  fields.expectFieldCount(10, "(x y theta tv rv accel ipc_timestamp host logger_timestamp)");
  OdomMessage m;
  m.pose = fields.pose("");
  m.tv = fields.finite("tv");
  m.rv = fields.finite("rv");
  m.accel = fields.finite("accel");
  m.stamps = fields.stamps();
  return m;
}

double flaserAngleIncrement(std::size_t num_readings) {
  // gmapping's convention: an odd count includes both ends of the half circle.
  if (num_readings <= 1) return 0.0;
  const std::size_t gaps = num_readings % 2 == 0 ? num_readings : num_readings - 1;
  return std::numbers::pi / static_cast<double>(gaps);
}

LaserMessage parseFlaser(FieldCursor& fields, LaserType type, double range_max,
                         std::size_t& invalid_ranges) {
  fields.expectAtLeast(2, "(num_readings)");
  LaserMessage m;
  m.type = type;
  const std::size_t n = fields.count("num_readings");
  fields.expectFieldCount(n + 11, "for " + std::to_string(n) + " readings");
  m.scan.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    bool invalid = false;
    m.scan.ranges[i] = fields.range(invalid);
    invalid_ranges += invalid ? 1 : 0;
  }
  m.laser_pose = fields.pose("laser");
  m.robot_pose = fields.pose("odom");
  m.stamps = fields.stamps();
  m.scan.stamp = m.stamps.ipc;
  m.scan.angle_min = -std::numbers::pi / 2.0;
  m.scan.angle_increment = flaserAngleIncrement(n);
  m.scan.range_min = 0.0;
  m.scan.range_max = floatSafeRangeMax(range_max);
  // Both pose fields hold the robot pose in the logs that exist (the CARMEN logger and
  // the SLAM-corrected Radish logs write the same pose twice), so their difference is not
  // the laser's mounting offset.
  m.scan.sensor_offset = Pose2D{};
  return m;
}

LaserMessage parseRobotLaser1(FieldCursor& fields, std::size_t& invalid_ranges) {
  constexpr std::size_t kHeadFields = 9;   // type .. num_readings
  constexpr std::size_t kTailFields = 11;  // two poses and five robot values
  fields.expectAtLeast(kHeadFields, "(laser_type .. num_readings)");
  LaserMessage m;
  m.type = LaserType::RobotLaser1;
  m.laser_kind = fields.integer("laser_type");
  const double start_angle = fields.finite("start_angle");
  fields.finite("field_of_view");  // implied by the resolution and count; checked, not kept
  const double resolution = fields.finite("angular_resolution");
  if (std::abs(resolution) > 2.0 * std::numbers::pi) fields.fail("angular_resolution over 2 pi");
  const double maximum_range = fields.finite("maximum_range");
  m.accuracy = fields.finite("accuracy");
  m.remission_mode = fields.integer("remission_mode");
  const std::size_t n = fields.count("num_readings");
  if (floatSafeRangeMax(maximum_range) <= 0.0) fields.fail("maximum_range must be positive");
  fields.expectAtLeast(kHeadFields + n + 1,
                       "for " + std::to_string(n) + " readings and num_remissions");
  m.scan.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    bool invalid = false;
    m.scan.ranges[i] = fields.range(invalid);
    invalid_ranges += invalid ? 1 : 0;
  }
  const std::size_t r = fields.count("num_remissions");
  fields.expectFieldCount(
      kHeadFields + n + 1 + r + kTailFields + kStampFields,
      "for " + std::to_string(n) + " readings and " + std::to_string(r) + " remissions");
  m.remissions.resize(r);
  for (std::size_t i = 0; i < r; ++i) m.remissions[i] = fields.finiteFloat("remission");
  m.laser_pose = fields.pose("laser_pose");
  m.robot_pose = fields.pose("robot_pose");
  m.tv = fields.finite("laser_tv");
  m.rv = fields.finite("laser_rv");
  m.forward_safety_dist = fields.finite("forward_safety_dist");
  m.side_safety_dist = fields.finite("side_safety_dist");
  m.turn_axis = fields.finite("turn_axis");
  m.stamps = fields.stamps();
  m.scan.stamp = m.stamps.ipc;
  m.scan.angle_min = start_angle;
  m.scan.angle_increment = resolution;
  m.scan.range_min = 0.0;
  m.scan.range_max = floatSafeRangeMax(maximum_range);
  m.scan.sensor_offset = between(m.robot_pose, m.laser_pose);
  return m;
}

TruePosMessage parseTruePos(FieldCursor& fields) {
  fields.expectFieldCount(10,
                          "(true_x true_y true_theta odom_x odom_y odom_theta ipc_timestamp host "
                          "logger_timestamp)");
  TruePosMessage m;
  m.true_pose = fields.pose("true");
  m.odom_pose = fields.pose("odom");
  m.stamps = fields.stamps();
  return m;
}

ParamMessage parseParam(FieldCursor& fields) {
  constexpr std::size_t kLegacyFields = 5;  // PARAM name value host timestamp
  fields.expectAtLeast(kLegacyFields,
                       "(param_name param_value ipc_timestamp host "
                       "logger_timestamp)");
  ParamMessage m;
  m.name = std::string(fields.word());
  if (fields.size() == kLegacyFields) {
    m.value = std::string(fields.word());
    m.stamps.host = std::string(fields.word());
    m.stamps.ipc = fields.finite("timestamp");
    m.stamps.logger = m.stamps.ipc;
    return m;
  }
  // Everything between the name and the three stamps is the value.
  const std::size_t value_end = fields.size() - kStampFields;
  while (fields.position() < value_end) {
    if (!m.value.empty()) m.value += ' ';
    m.value += fields.word();
  }
  m.stamps = fields.stamps();
  return m;
}

}  // namespace bioloc::carmen::detail
