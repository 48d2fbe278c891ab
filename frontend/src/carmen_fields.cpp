#include "carmen_fields.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "bioloc/core/error.hpp"
#include "text_fields.hpp"

namespace bioloc::carmen::detail {

using bioloc::detail::parseDouble;
using bioloc::detail::parseFloat;
using bioloc::detail::parseInteger;
using bioloc::detail::quoteField;

FieldCursor::FieldCursor(std::span<const std::string_view> fields, const std::string& source,
                         std::size_t line)
    : fields_(fields), source_(source), line_(line) {}

void FieldCursor::fail(const std::string& what) const {
  throw InputError(source_, line_, std::string(fields_[0]) + ": " + what);
}

void FieldCursor::expectFieldCount(std::size_t expected, const std::string& why) const {
  if (fields_.size() != expected) {
    fail("has " + std::to_string(fields_.size()) + " fields, expected " + std::to_string(expected) +
         " " + why + (fields_.size() < expected ? " (truncated line?)" : ""));
  }
}

void FieldCursor::expectAtLeast(std::size_t needed, const std::string& why) const {
  if (fields_.size() < needed) {
    fail("has " + std::to_string(fields_.size()) + " fields, expected at least " +
         std::to_string(needed) + " " + why + " (truncated line?)");
  }
}

std::string_view FieldCursor::take(const char* name) {
  if (next_ >= fields_.size()) {
    fail(std::string("line ends before field ") + std::to_string(next_ + 1) + " (" + name +
         ") (truncated line?)");
  }
  return fields_[next_++];
}

double FieldCursor::finite(const char* name) {
  const std::string_view text = take(name);
  const auto value = parseDouble(text);
  if (!value) {
    fail("field " + std::to_string(next_) + " (" + name + ") is not a number: " + quoteField(text));
  }
  if (!std::isfinite(*value)) {
    fail("field " + std::to_string(next_) + " (" + name + ") is not finite: " + quoteField(text));
  }
  return *value;
}

float FieldCursor::range(bool& invalid) {
  const std::string_view text = take("range");
  // Parsed as a float directly so that a written float reads back bit-exact.
  if (const auto value = parseFloat(text)) {
    invalid = !std::isfinite(*value) || *value < 0.0f;
    return invalid ? std::numeric_limits<float>::quiet_NaN() : *value;
  }
  const auto wide = parseDouble(text);
  if (!wide) {
    fail("field " + std::to_string(next_) + " (range) is not a number: " + quoteField(text));
  }
  // Beyond float's reach: huge ranges are as much "no reading" as inf; tiny ones are 0.
  invalid = std::abs(*wide) >= 1.0 || *wide < 0.0;
  return invalid ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
}

float FieldCursor::finiteFloat(const char* name) {
  const std::string_view text = take(name);
  const auto value = parseFloat(text);
  if (!value || !std::isfinite(*value)) {
    fail("field " + std::to_string(next_) + " (" + name +
         ") is not a finite float: " + quoteField(text));
  }
  return *value;
}

int FieldCursor::integer(const char* name) {
  const std::string_view text = take(name);
  const auto value = parseInteger(text);
  if (!value || *value < std::numeric_limits<int>::min() ||
      *value > std::numeric_limits<int>::max()) {
    fail("field " + std::to_string(next_) + " (" + name +
         ") is not an integer: " + quoteField(text));
  }
  return static_cast<int>(*value);
}

std::size_t FieldCursor::count(const char* name) {
  const std::string_view text = take(name);
  const auto value = parseInteger(text);
  if (!value) {
    fail("field " + std::to_string(next_) + " (" + name +
         ") is not an integer: " + quoteField(text));
  }
  if (*value < 0) fail(std::string("negative ") + name + " " + std::to_string(*value));
  if (*value > kMaxReadings) {
    fail(std::string(name) + " " + std::to_string(*value) + " is absurd (limit " +
         std::to_string(kMaxReadings) + ")");
  }
  return static_cast<std::size_t>(*value);
}

std::string_view FieldCursor::word() { return take("word"); }

double FieldCursor::coordinate(const char* name) {
  const double value = finite(name);
  if (std::abs(value) > kMaxPoseCoordinate) {
    fail("field " + std::to_string(next_) + " (" + name +
         ") is absurd: " + quoteField(fields_[next_ - 1]) + " m (limit 1e9 m)");
  }
  return value;
}

Pose2D FieldCursor::pose(const char* name) {
  const std::string prefix = *name == '\0' ? std::string() : std::string(name) + "_";
  Pose2D p;
  p.x = coordinate((prefix + "x").c_str());
  p.y = coordinate((prefix + "y").c_str());
  p.theta = finite((prefix + "theta").c_str());
  return p;
}

MessageStamps FieldCursor::stamps() {
  MessageStamps s;
  s.ipc = finite("ipc_timestamp");
  s.host = std::string(take("ipc_hostname"));
  s.logger = finite("logger_timestamp");
  return s;
}

}  // namespace bioloc::carmen::detail
