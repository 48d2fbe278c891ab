#include "bioloc/frontend/carmen_reader.hpp"

#include <cmath>
#include <string_view>
#include <vector>

#include "bioloc/core/error.hpp"
#include "carmen_fields.hpp"
#include "carmen_line_parser.hpp"
#include "line_source.hpp"
#include "text_fields.hpp"

namespace bioloc::carmen {

namespace {

// A message type is an identifier; anything else means the file is not a CARMEN log
// (binary data, a different format), which must not be skipped silently.
bool isMessageType(std::string_view token) {
  for (const char c : token) {
    const bool ok =
        (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return !token.empty();
}

}  // namespace

struct LogReader::Impl {
  explicit Impl(const std::filesystem::path& p) : path(p), source(p) {}

  std::filesystem::path path;
  bioloc::detail::LineSource source;
  ReaderStats stats;
  std::string line;
  std::vector<std::string_view> fields;
  double front_range_max = detail::kDefaultFlaserRangeMax;
  double rear_range_max = detail::kDefaultFlaserRangeMax;
  bool have_stamp = false;
  double last_stamp = 0.0;

  std::optional<Message> parse(detail::FieldCursor& cursor);
  void applyParam(const ParamMessage& param, const detail::FieldCursor& cursor);
};

void LogReader::Impl::applyParam(const ParamMessage& param, const detail::FieldCursor& cursor) {
  double* target = nullptr;
  if (param.name == "robot_front_laser_max") target = &front_range_max;
  if (param.name == "robot_rear_laser_max") target = &rear_range_max;
  if (target == nullptr) return;
  const auto value = bioloc::detail::parseDouble(param.value);
  if (!value || !std::isfinite(*value) || *value <= 0.0) {
    cursor.fail(param.name + " must be a positive number of metres, not " +
                bioloc::detail::quoteField(param.value));
  }
  *target = *value;
}

std::optional<Message> LogReader::Impl::parse(detail::FieldCursor& cursor) {
  const std::string_view type = cursor.at(0);
  if (type == "ODOM") {
    auto m = detail::parseOdom(cursor);
    ++stats.odom;
    return m;
  }
  if (type == "FLASER" || type == "RLASER") {
    const bool front = type == "FLASER";
    std::size_t invalid = 0;  // counted only once the whole line has parsed
    auto m = detail::parseFlaser(cursor, front ? LaserType::FLaser : LaserType::RLaser,
                                 front ? front_range_max : rear_range_max, invalid);
    stats.invalid_ranges += invalid;
    ++stats.laser;
    return m;
  }
  if (type == "ROBOTLASER1") {
    std::size_t invalid = 0;
    auto m = detail::parseRobotLaser1(cursor, invalid);
    stats.invalid_ranges += invalid;
    ++stats.laser;
    return m;
  }
  if (type == "TRUEPOS") {
    auto m = detail::parseTruePos(cursor);
    ++stats.truepos;
    return m;
  }
  if (type == "PARAM") {
    auto m = detail::parseParam(cursor);
    applyParam(m, cursor);
    ++stats.param;
    return m;
  }
  if (!isMessageType(type)) {
    throw InputError(source.name(), source.lineNumber(),
                     "not a CARMEN message line: starts with " + bioloc::detail::quoteField(type));
  }
  ++stats.skipped[std::string(type)];
  return std::nullopt;
}

LogReader::LogReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>(path)) {}
LogReader::~LogReader() = default;
LogReader::LogReader(LogReader&&) noexcept = default;
LogReader& LogReader::operator=(LogReader&&) noexcept = default;

std::optional<Message> LogReader::next() {
  Impl& s = *impl_;
  while (s.source.next(s.line)) {
    ++s.stats.lines;
    const std::string_view text = bioloc::detail::trimFields(s.line);
    if (text.empty()) continue;
    if (text.front() == '#') {
      ++s.stats.comments;
      continue;
    }
    bioloc::detail::splitFields(text, s.fields);
    detail::FieldCursor cursor(s.fields, s.source.name(), s.source.lineNumber());
    std::optional<Message> message = s.parse(cursor);
    if (!message) continue;
    const double stamp = ipcStamp(*message);
    if (s.have_stamp && stamp < s.last_stamp) ++s.stats.backwards_stamps;
    s.have_stamp = true;
    s.last_stamp = stamp;
    return message;
  }
  return std::nullopt;
}

const ReaderStats& LogReader::stats() const { return impl_->stats; }
std::size_t LogReader::lineNumber() const { return impl_->source.lineNumber(); }
const std::filesystem::path& LogReader::path() const { return impl_->path; }

}  // namespace bioloc::carmen
