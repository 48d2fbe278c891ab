#include "bioloc/frontend/sim/world_builders.hpp"

#include "bioloc/core/error.hpp"

namespace bioloc::sim {

std::vector<std::string> worldNames() { return {"maze", "office", "hall", "campus"}; }

World makeWorld(std::string_view name, std::uint64_t seed, std::optional<double> free_area) {
  if (name == "campus") return makeCampusWorld(seed, free_area.value_or(kDefaultCampusArea));
  if (free_area) {
    throw ConfigError("a free area is only for the campus world, not '" + std::string(name) + "'");
  }
  if (name == "maze") return makeMazeWorld(seed);
  if (name == "office") return makeOfficeWorld(seed);
  if (name == "hall") return makeHallWorld(seed);
  throw ConfigError("unknown world '" + std::string(name) +
                    "' (expected maze, office, hall or campus)");
}

}  // namespace bioloc::sim
