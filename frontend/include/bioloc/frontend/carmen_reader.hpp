#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bioloc/frontend/carmen_messages.hpp"

namespace bioloc::carmen {

/// @brief What a LogReader has seen so far.
struct ReaderStats {
  std::size_t lines = 0;     ///< physical lines read (including comments and empty lines)
  std::size_t odom = 0;      ///< ODOM messages returned
  std::size_t laser = 0;     ///< FLASER, RLASER and ROBOTLASER1 messages returned
  std::size_t truepos = 0;   ///< TRUEPOS messages returned
  std::size_t param = 0;     ///< PARAM messages returned
  std::size_t comments = 0;  ///< lines starting with '#'
  /// Lines of other message types (NEFF, SYNC, RAWLASER1, ...) skipped, by type.
  std::map<std::string, std::size_t> skipped;
  /// NaN, infinite or negative ranges, kept as NaN (invalid) beams.
  std::size_t invalid_ranges = 0;
  /// Messages whose ipc timestamp is lower than the previous message's (a warning only).
  std::size_t backwards_stamps = 0;
};

/// @brief Streams the messages of a CARMEN log, plain text or gzip (read transparently).
///
/// Lines may be arbitrarily long (up to 64 MiB); the file is never loaded whole. Every
/// malformed line throws InputError "file:line: what". After such an error the reader
/// stays usable and continues with the next line.
///
/// Beam layout: FLASER/RLASER scans start at -pi/2 and cover pi, with pi/n per beam for
/// even n and pi/(n-1) for odd n (180 or 181 beams: 1°, 360 or 361 beams: 0.5°), as
/// gmapping's CARMEN reader has it. Their range_max is the value of the last preceding
/// `PARAM robot_front_laser_max` (FLASER) or `PARAM robot_rear_laser_max` (RLASER), else
/// 81.9 m (a SICK LMS reports "no return" as 81.9 m or more). ROBOTLASER1 scans take
/// start_angle, angular_resolution and maximum_range from the line. range_min is 0.
/// range_max is rounded down to the nearest float, so that a range logged as exactly the
/// maximum (a float) still counts as "no return".
///
/// PARAM lines of the older 5-field form `PARAM name value host timestamp` (found in some
/// Radish logs) are accepted; both stamps are then that timestamp.
class LogReader {
 public:
  /// @brief Opens a log; throws InputError if it is missing or unreadable.
  explicit LogReader(const std::filesystem::path& path);
  ~LogReader();
  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  /// @brief The next message, or nullopt at the end of the file; throws InputError
  /// "file:line: ..." on a malformed line, "file: corrupt or truncated compressed data
  /// after line N: ..." on a damaged .gz.
  std::optional<Message> next();
  /// @brief Counts of what has been read so far.
  [[nodiscard]] const ReaderStats& stats() const;
  /// @brief 1-based number of the last line read (0 before the first).
  [[nodiscard]] std::size_t lineNumber() const;
  /// @brief The file being read.
  [[nodiscard]] const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bioloc::carmen
