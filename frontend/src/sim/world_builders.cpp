#include "bioloc/frontend/sim/world_builders.hpp"

#include "bioloc/core/error.hpp"

namespace bioloc::sim {

std::vector<std::string> worldNames() { return {"maze", "office", "hall"}; }

World makeWorld(std::string_view name, std::uint64_t seed) {
  if (name == "maze") return makeMazeWorld(seed);
  if (name == "office") return makeOfficeWorld(seed);
  if (name == "hall") return makeHallWorld(seed);
  throw ConfigError("unknown world '" + std::string(name) + "' (expected maze, office or hall)");
}

}  // namespace bioloc::sim
