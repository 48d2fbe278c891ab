#include "bioloc/frontend/sim/scenario.hpp"

#include "bioloc/core/error.hpp"

namespace bioloc::sim {

std::string_view scenarioName(Scenario scenario) {
  switch (scenario) {
    case Scenario::Tracking:
      return "tracking";
    case Scenario::Global:
      return "global";
    case Scenario::Kidnap:
      return "kidnap";
  }
  return "tracking";
}

Scenario parseScenario(std::string_view name) {
  for (const Scenario s : {Scenario::Tracking, Scenario::Global, Scenario::Kidnap}) {
    if (name == scenarioName(s)) return s;
  }
  throw ConfigError("unknown scenario '" + std::string(name) +
                    "' (expected tracking, global or kidnap)");
}

}  // namespace bioloc::sim
