#include "bioloc/frontend/sim/world_builders.hpp"

#include "bioloc/core/error.hpp"

namespace bioloc::sim {

std::vector<std::string> worldNames() { return {"maze", "office"}; }

World makeWorld(std::string_view name, std::uint64_t seed) {
  if (name == "maze") return makeMazeWorld(seed);
  if (name == "office") return makeOfficeWorld(seed);
  throw ConfigError("unknown world '" + std::string(name) + "' (expected maze or office)");
}

}  // namespace bioloc::sim
