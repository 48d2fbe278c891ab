#pragma once

// Shared by the libFuzzer targets: a scratch file for readers that only take a path, and
// a check that aborts (so libFuzzer records the input) when a parser's promise is broken.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "support/owned_dir.hpp"

namespace bioloc::fuzz {

/// @brief Aborts with a message: libFuzzer saves the input as a crash.
[[noreturn]] inline void fail(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fuzz invariant broken: %s\n", file, line, what);
  std::abort();
}

/// @brief The fuzz input as text.
inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// @brief A per-process scratch directory, removed at exit, for readers that take a path.
///
/// One directory per process (the pid is in its name) so parallel fuzz jobs (-jobs=N) do
/// not overwrite each other's inputs.
class ScratchDir : public test::OwnedDir {
 public:
  ScratchDir()
      : OwnedDir(std::filesystem::temp_directory_path() /
                 ("bioloc-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path());
  }

  /// @brief Writes bytes to a file in the directory (replacing it) and returns its path.
  std::filesystem::path write(const std::string& name, std::string_view bytes) const {
    const std::filesystem::path target = file(name);
    std::ofstream out(target, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) fail("cannot write the scratch file", __FILE__, __LINE__);
    return target;
  }
};

/// @brief The process's scratch directory (created on first use).
inline const ScratchDir& scratch() {
  static const ScratchDir dir;
  return dir;
}

/// @brief Whether |a - b| <= abs_tol + rel_tol * max(|a|, |b|).
inline bool near(double a, double b, double abs_tol, double rel_tol) {
  return std::abs(a - b) <= abs_tol + rel_tol * std::max(std::abs(a), std::abs(b));
}

}  // namespace bioloc::fuzz

/// @brief Aborts the fuzz run when cond is false.
#define BIOLOC_FUZZ_CHECK(cond) \
  ((cond) ? static_cast<void>(0) : ::bioloc::fuzz::fail(#cond, __FILE__, __LINE__))
