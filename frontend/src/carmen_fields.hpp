#pragma once

// Internal: reading the fields of one CARMEN line in order, with errors that name the
// file, the line and the field.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/carmen_messages.hpp"

namespace bioloc::carmen::detail {

/// @brief Limit on num_readings / num_remissions: a larger count is a corrupt line.
inline constexpr long long kMaxReadings = 100000;

/// @brief Limit on |x| and |y| of a pose, metres (25 times around the Earth): beyond it a
/// pose is corrupt, and differences of poses (odometry steps, sensor offsets) could
/// overflow to inf/NaN. Within it every difference of two poses is finite.
inline constexpr double kMaxPoseCoordinate = 1e9;

/// @brief A cursor over the fields of a line; field 1 is the message type.
class FieldCursor {
 public:
  /// @brief fields[0] is the message type; the cursor starts at fields[1].
  FieldCursor(std::span<const std::string_view> fields, const std::string& source,
              std::size_t line);

  /// @brief Throws InputError "source:line: <type>: what".
  [[noreturn]] void fail(const std::string& what) const;
  /// @brief Fails unless the line has exactly `expected` fields (type included).
  void expectFieldCount(std::size_t expected, const std::string& why) const;
  /// @brief Fails unless the line has at least `needed` fields (type included).
  void expectAtLeast(std::size_t needed, const std::string& why) const;

  /// @brief The next field as a finite number.
  double finite(const char* name);
  /// @brief The next field as a range in metres: NaN, infinite or negative values come
  /// back as NaN with invalid set.
  float range(bool& invalid);
  /// @brief The next field as a finite number, as a float (remission values).
  float finiteFloat(const char* name);
  /// @brief The next field as an int.
  int integer(const char* name);
  /// @brief The next field as a count in [0, kMaxReadings].
  std::size_t count(const char* name);
  /// @brief The next field as-is.
  std::string_view word();
  /// @brief The next field as a position coordinate: finite and within kMaxPoseCoordinate.
  double coordinate(const char* name);
  /// @brief The next three fields as a pose (x y theta), all finite, x and y within
  /// kMaxPoseCoordinate; name prefixes the field names in errors ("laser" -> laser_x), "" for
  /// none.
  Pose2D pose(const char* name);
  /// @brief The next three fields as `ipc_timestamp ipc_hostname logger_timestamp`.
  MessageStamps stamps();

  /// @brief 0-based index of the next field.
  [[nodiscard]] std::size_t position() const { return next_; }
  /// @brief Number of fields, type included.
  [[nodiscard]] std::size_t size() const { return fields_.size(); }
  /// @brief The field at a 0-based index.
  [[nodiscard]] std::string_view at(std::size_t index) const { return fields_[index]; }

 private:
  std::string_view take(const char* name);

  std::span<const std::string_view> fields_;
  const std::string& source_;
  std::size_t line_;
  std::size_t next_ = 1;
};

}  // namespace bioloc::carmen::detail
