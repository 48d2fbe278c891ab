#include "bioloc/frontend/cue_visibility.hpp"

#include <cmath>

#include "bioloc/core/error.hpp"

namespace bioloc {

std::optional<std::vector<TimeInterval>> cueVisibility(const CaseMeta& meta,
                                                       const std::string& source) {
  const auto entry = meta.extra.find(kCueVisibleKey);
  if (entry == meta.extra.end() || entry->is_null()) return std::nullopt;
  const auto fail = [&](const std::string& what) {
    throw InputError(source, std::string("\"") + kCueVisibleKey + "\" " + what);
  };
  const std::string shape = "must be a list of [t_start, t_end] pairs of finite numbers (s)";
  if (!entry->is_array()) fail(shape);
  std::vector<TimeInterval> intervals;
  for (const nlohmann::json& pair : *entry) {
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number() || !pair[1].is_number()) {
      fail(shape + ", not " + pair.dump());
    }
    const TimeInterval interval{pair[0].get<double>(), pair[1].get<double>()};
    if (!std::isfinite(interval.begin) || !std::isfinite(interval.end)) fail(shape);
    if (interval.begin > interval.end) fail("interval " + pair.dump() + " ends before it starts");
    if (!intervals.empty() && interval.begin < intervals.back().end) {
      fail("interval " + pair.dump() +
           " starts before the previous one ends: the intervals must be in time order and "
           "disjoint");
    }
    intervals.push_back(interval);
  }
  return intervals;
}

}  // namespace bioloc
