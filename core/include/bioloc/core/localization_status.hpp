#pragma once

#include <optional>
#include <string_view>

namespace bioloc {

/// @brief What a localizer says about its own pose, the same four words for both methods
/// (docs/CONFIDENCE.md gives the rules).
enum class LocalizationStatus {
  Initializing,  ///< no belief yet, or a global start that has not settled on one pose
  Tracking,      ///< one hypothesis holds the belief and the scan fits the map there
  Ambiguous,     ///< several distinct poses hold a real share of the belief
  Lost,          ///< the scan no longer fits the map at the estimate, or the belief scattered
};

/// @brief "initializing", "tracking", "ambiguous" or "lost".
[[nodiscard]] std::string_view statusName(LocalizationStatus status);

/// @brief The status a name from statusName() stands for, or nothing for any other text.
[[nodiscard]] std::optional<LocalizationStatus> parseStatus(std::string_view name);

}  // namespace bioloc
