#pragma once

// A run's per-pose estimates as the rows of the status and hypotheses files
// (docs/CONFIDENCE.md), in the order the TUM file has its poses.

#include <cstddef>
#include <vector>

#include "bioloc/core/status_record.hpp"
#include "bioloc/core/trajectory.hpp"
#include "bioloc/frontend/localization_run.hpp"

namespace bioloc {

/// @brief Pose indices in stamp order, the order sortByStamp gives the trajectory (equal
/// stamps keep theirs), so status rows line up with the TUM file's poses.
[[nodiscard]] std::vector<std::size_t> stampOrder(const Trajectory& trajectory);

/// @brief One status row per pose of `run` (run with keep_estimates), in stamp order.
/// @throws std::invalid_argument when the run kept no estimates.
[[nodiscard]] std::vector<StatusRecord> statusRecords(const LocalizationRunResult& run);

/// @brief Each pose's listed hypotheses (rank 1, 2, ...), in stamp order.
/// @throws std::invalid_argument when the run kept no estimates.
[[nodiscard]] std::vector<HypothesisRecord> hypothesisRecords(const LocalizationRunResult& run);

}  // namespace bioloc
