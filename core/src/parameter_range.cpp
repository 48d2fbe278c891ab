#include "bioloc/core/parameter_range.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace bioloc {

bool ParameterRange::contains(double value) const {
  if (!std::isfinite(value)) return false;
  const bool above_min = min_open ? value > min : value >= min;
  const bool below_max = max_open ? value < max : value <= max;
  return above_min && below_max;
}

std::string ParameterRange::text() const {
  return std::string(min_open ? "(" : "[") + formatParameterValue(min) + ", " +
         formatParameterValue(max) + (max_open ? ")" : "]");
}

std::string formatParameterValue(double value) {
  char buf[64];
  // Counts in full ("10000000", not "1e+07"), as docs/PARAMETERS.md writes them.
  if (std::isfinite(value) && std::abs(value) < 1e15 && std::floor(value) == value) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (!std::isfinite(value) || std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

void requireInRange(std::string_view key, double value, const ParameterRange& range,
                    std::string_view unit) {
  if (range.contains(value)) return;
  std::string what = std::string(key) + " = " + formatParameterValue(value) +
                     " is outside its valid range " + range.text();
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on " " + std::string.
  if (!unit.empty()) what.append(" ").append(unit);
  throw ParameterError(std::string(key), what);
}

void ParameterSection::operator()(std::string_view key, double value, const ParameterRange& range,
                                  std::string_view unit) const {
  std::string full(name);
  full.append(".").append(key);
  requireInRange(full, value, range, unit);
}

}  // namespace bioloc
