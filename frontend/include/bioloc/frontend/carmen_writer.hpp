#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "bioloc/frontend/carmen_messages.hpp"

namespace bioloc::carmen {

/// @brief Writes a CARMEN log that LogReader (and other CARMEN readers) read back.
///
/// The output goes through io::OutputFile: a temp file renamed over path by close(), so an
/// interrupted run never leaves a partial log, and inputs, devices and FIFOs are refused; a path ending in ".gz" is gzip-compressed. Numbers are written in
/// the shortest form that reads back to the same double (or float, for ranges), so reading
/// a written message gives back the same values.
///
/// Invalid beams (NaN, infinite, below range_min, at or above range_max) are written as a
/// "no return" value, the CARMEN convention, which reads back as an invalid beam:
/// ROBOTLASER1 writes scan.range_max; FLASER/RLASER write the larger of scan.range_max and
/// the range_max a reader will assume for the line (the last written PARAM
/// robot_front_laser_max / robot_rear_laser_max, else 81.9 m). FLASER/RLASER lines carry no
/// range_max: write such a PARAM first if the scans' range_max is not 81.9 m. Nor do they
/// carry the beam layout, so their scans must have the FLASER layout (see LogReader);
/// other layouts need ROBOTLASER1. ROBOTLASER1's field_of_view is written as
/// angular_resolution * (num_readings - 1); scan.sensor_offset is not written (the reader
/// derives it from laser_pose and robot_pose).
///
/// write() throws std::invalid_argument for a message the reader would reject (non-finite
/// poses or stamps, empty or multi-token host or name, FLASER scans of another layout);
/// I/O failures throw OutputPathError or WriteError naming the file.
class LogWriter {
 public:
  /// @brief Starts the temp file; throws OutputPathError (a refused path) or WriteError.
  explicit LogWriter(const std::filesystem::path& path);
  /// @brief Without close(), removes the temp file: an interrupted run leaves nothing.
  ~LogWriter();
  LogWriter(LogWriter&&) noexcept;
  LogWriter& operator=(LogWriter&&) noexcept;
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// @brief Writes "# text", one comment line per line of text.
  void writeComment(const std::string& text);
  /// @brief Writes one message line.
  void write(const Message& message);
  /// @brief Flushes, closes and renames the temp file to the final path.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bioloc::carmen
