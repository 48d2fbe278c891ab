#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/frontend/case_directory.hpp"

namespace bioloc {

/// @brief The key of meta.json that says when a symmetric world's one asymmetric cue is in
/// view: `"cue_visible": [[t_start, t_end], ...]`, stamps in s on the log's clock.
inline constexpr const char* kCueVisibleKey = "cue_visible";

/// @brief meta.json's "cue_visible" (kept in CaseMeta::extra), validated: each interval two
/// finite numbers with t_start <= t_end, the intervals in time order and disjoint (one may
/// start where the previous ends). Nothing when the key is absent or null: a world without
/// such a cue.
/// @throws InputError naming `source` (the meta.json) for any other value.
std::optional<std::vector<TimeInterval>> cueVisibility(const CaseMeta& meta,
                                                       const std::string& source);

}  // namespace bioloc
