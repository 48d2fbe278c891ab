#pragma once

#include <cstdlib>
#include <filesystem>

namespace bench {

/// @brief The bundled data: $BIOLOC_DATA_DIR, else data/ beside the bench sources (CMake
/// compiles them by absolute path, so __FILE__ locates the checkout).
inline std::filesystem::path dataDirectory() {
  if (const char* env = std::getenv("BIOLOC_DATA_DIR")) return env;
  return std::filesystem::path(__FILE__).parent_path().parent_path() / "data";
}

}  // namespace bench
