#pragma once

// Shared by the suites that read and write files (frontend formats, robustness): a scratch
// directory and byte-exact file helpers.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "support/owned_dir.hpp"

namespace bioloc::test {

/// @brief A new directory under the system temp dir with a random name, so that suites run
/// in parallel (ctest -j) never share one.
inline std::filesystem::path freshTempDir() {
  std::random_device seed;
  const auto base = std::filesystem::temp_directory_path();
  for (;;) {
    auto path = base / ("bioloc-test-" + std::to_string(seed()));
    if (std::filesystem::create_directory(path)) return path;
  }
}

/// @brief A fresh directory under the system temp dir, removed with everything in it.
class ScratchDir : public OwnedDir {
 public:
  ScratchDir() : OwnedDir(freshTempDir()) {}
};

/// @brief Writes bytes to a file as they are (no newline translation).
inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

/// @brief The bytes of a file.
inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace bioloc::test
