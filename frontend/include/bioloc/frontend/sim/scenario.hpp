#pragma once

#include <string>
#include <string_view>

namespace bioloc::sim {

/// @brief What a simulated case tests.
enum class Scenario {
  Tracking,  ///< the true initial pose is given (with a sigma)
  Global,    ///< no initial pose: global localization
  Kidnap,    ///< as Tracking, plus two teleports that odometry does not see
};

/// @brief "tracking", "global" or "kidnap" (the names meta.json uses).
std::string_view scenarioName(Scenario scenario);

/// @brief The scenario called `name`; throws ConfigError for another name.
Scenario parseScenario(std::string_view name);

}  // namespace bioloc::sim
