// libFuzzer target: carmen::LogReader (frontend/carmen_reader.hpp) on arbitrary bytes,
// plain or gzip (zlib detects the magic), through a scratch file because the reader takes
// a path.
//
// Reading must end (every malformed line is one InputError and the reader moves on), every
// message returned must be well formed, and the messages must survive LogWriter and a
// second read unchanged: the writer accepts whatever the reader returns.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "fuzz_support.hpp"

namespace {

using bioloc::carmen::LaserMessage;
using bioloc::carmen::Message;

bool finitePose(const bioloc::Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

bool samePose(const bioloc::Pose2D& a, const bioloc::Pose2D& b) {
  return a.x == b.x && a.y == b.y && a.theta == b.theta;
}

bool sameStamps(const bioloc::carmen::MessageStamps& a, const bioloc::carmen::MessageStamps& b) {
  return a.ipc == b.ipc && a.host == b.host && a.logger == b.logger;
}

void checkLaser(const LaserMessage& m) {
  const bioloc::LaserScan& s = m.scan;
  BIOLOC_FUZZ_CHECK(s.stamp == m.stamps.ipc);
  BIOLOC_FUZZ_CHECK(std::isfinite(s.angle_min) && std::isfinite(s.angle_increment));
  BIOLOC_FUZZ_CHECK(s.range_min == 0.0 && s.range_max >= 0.0);
  BIOLOC_FUZZ_CHECK(finitePose(m.laser_pose) && finitePose(m.robot_pose));
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    // A beam is a finite non-negative range or NaN (not a reading); never inf or negative.
    BIOLOC_FUZZ_CHECK(std::isnan(s.ranges[i]) || (std::isfinite(s.ranges[i]) && s.ranges[i] >= 0));
  }
}

void checkMessage(const Message& message) {
  BIOLOC_FUZZ_CHECK(std::isfinite(bioloc::carmen::ipcStamp(message)));
  if (const auto* laser = std::get_if<LaserMessage>(&message)) checkLaser(*laser);
}

// Invalid beams are written as "no return" and so come back as some invalid value; valid
// beams come back bit-exact.
bool sameLaser(const LaserMessage& a, const LaserMessage& b) {
  const bioloc::LaserScan& s = a.scan;
  const bioloc::LaserScan& t = b.scan;
  if (a.type != b.type || s.stamp != t.stamp || s.angle_min != t.angle_min ||
      s.angle_increment != t.angle_increment || s.range_min != t.range_min ||
      s.range_max != t.range_max || s.ranges.size() != t.ranges.size()) {
    return false;
  }
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    if (s.isValid(i) != t.isValid(i)) return false;
    if (s.isValid(i) && s.ranges[i] != t.ranges[i]) return false;
  }
  return samePose(a.laser_pose, b.laser_pose) && samePose(a.robot_pose, b.robot_pose) &&
         a.laser_kind == b.laser_kind && a.accuracy == b.accuracy &&
         a.remission_mode == b.remission_mode && a.remissions == b.remissions && a.tv == b.tv &&
         a.rv == b.rv && a.forward_safety_dist == b.forward_safety_dist &&
         a.side_safety_dist == b.side_safety_dist && a.turn_axis == b.turn_axis &&
         sameStamps(a.stamps, b.stamps);
}

bool sameMessage(const Message& a, const Message& b) {
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<bioloc::carmen::OdomMessage>(&a)) {
    const auto& y = std::get<bioloc::carmen::OdomMessage>(b);
    return samePose(x->pose, y.pose) && x->tv == y.tv && x->rv == y.rv && x->accel == y.accel &&
           sameStamps(x->stamps, y.stamps);
  }
  if (const auto* l = std::get_if<LaserMessage>(&a)) {
    return sameLaser(*l, std::get<LaserMessage>(b));
  }
  if (const auto* t = std::get_if<bioloc::carmen::TruePosMessage>(&a)) {
    const auto& u = std::get<bioloc::carmen::TruePosMessage>(b);
    return samePose(t->true_pose, u.true_pose) && samePose(t->odom_pose, u.odom_pose) &&
           sameStamps(t->stamps, u.stamps);
  }
  const auto& p = std::get<bioloc::carmen::ParamMessage>(a);
  const auto& q = std::get<bioloc::carmen::ParamMessage>(b);
  return p.name == q.name && p.value == q.value && sameStamps(p.stamps, q.stamps);
}

// Reads every message, skipping malformed lines as the reader's contract allows. An error
// that does not advance the line number (a damaged .gz) ends the read.
std::vector<Message> readAll(const std::filesystem::path& path, std::size_t& errors) {
  bioloc::carmen::LogReader reader(path);
  std::vector<Message> messages;
  std::optional<std::size_t> last_error_line;
  for (;;) {
    try {
      std::optional<Message> m = reader.next();
      if (!m) break;
      checkMessage(*m);
      messages.push_back(std::move(*m));
    } catch (const bioloc::InputError& e) {
      ++errors;
      BIOLOC_FUZZ_CHECK(e.source() == path.string());
      if (last_error_line == reader.lineNumber()) break;
      last_error_line = reader.lineNumber();
    }
  }
  return messages;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = bioloc::fuzz::scratch();
  const auto input = dir.write("input.log", bioloc::fuzz::asText(data, size));
  std::size_t errors = 0;
  const std::vector<Message> messages = readAll(input, errors);
  if (messages.empty()) return 0;

  const auto output = dir.file("roundtrip.log");
  {
    bioloc::carmen::LogWriter writer(output);
    for (const Message& m : messages) writer.write(m);  // throws (aborts) if it disagrees
    writer.close();
  }
  std::size_t reread_errors = 0;
  const std::vector<Message> again = readAll(output, reread_errors);
  BIOLOC_FUZZ_CHECK(reread_errors == 0);
  BIOLOC_FUZZ_CHECK(again.size() == messages.size());
  for (std::size_t i = 0; i < messages.size(); ++i) {
    BIOLOC_FUZZ_CHECK(sameMessage(again[i], messages[i]));
  }
  return 0;
}
