#include "bioloc/frontend/cloud_scan_log.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "bioloc/core/error.hpp"
#include "line_source.hpp"
#include "text_fields.hpp"

namespace bioloc {
namespace {

template <std::size_t N>
std::array<double, N> parseNumbers(const std::vector<std::string_view>& fields, std::size_t first,
                                   const detail::LineSource& source) {
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) {
    const std::string_view field = fields[first + i];
    const auto value = detail::parseDouble(field);
    if (!value) {
      throw InputError(source.name(), source.lineNumber(),
                       "not a number: " + detail::quoteField(field));
    }
    if (!std::isfinite(*value)) {
      throw InputError(source.name(), source.lineNumber(),
                       "not a finite number: " + detail::quoteField(field));
    }
    values[i] = *value;
  }
  return values;
}

}  // namespace

std::vector<ScanLogEntry> readScanLog(const std::filesystem::path& path) {
  detail::LineSource source(path);
  std::vector<ScanLogEntry> scans;
  std::string line;
  std::vector<std::string_view> fields;
  std::size_t points = 0;
  while (source.next(line)) {
    const std::string_view text = detail::trimFields(line);
    if (text.empty() || text.front() == '#') continue;
    detail::splitFields(text, fields);
    if (fields[0] == "NODE") {
      if (fields.size() != 7) {
        throw InputError(source.name(), source.lineNumber(),
                         "a NODE line has 7 fields (NODE x y z roll pitch yaw), this one " +
                             std::to_string(fields.size()));
      }
      const auto v = parseNumbers<6>(fields, 1, source);
      scans.push_back({PoseRPY{v[0], v[1], v[2], v[3], v[4], v[5]}, {}});
      continue;
    }
    if (fields.size() != 3) {
      throw InputError(source.name(), source.lineNumber(),
                       "expected a point 'x y z' or 'NODE x y z roll pitch yaw', got " +
                           std::to_string(fields.size()) + " fields");
    }
    const auto v = parseNumbers<3>(fields, 0, source);
    // Points are stored as float: a finite double beyond its range would become infinite.
    for (std::size_t i = 0; i < 3; ++i) {
      if (std::abs(v[i]) > std::numeric_limits<float>::max()) {
        throw InputError(source.name(), source.lineNumber(),
                         "coordinate out of the range of a float (points are stored as float): " +
                             detail::quoteField(fields[i]));
      }
    }
    if (scans.empty()) scans.emplace_back();  // a plain point file: one scan at the origin
    scans.back().points.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]),
                                     static_cast<float>(v[2]));
    ++points;
  }
  if (points == 0) throw InputError(source.name(), "holds no point");
  return scans;
}

}  // namespace bioloc
