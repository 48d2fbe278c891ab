#pragma once

// Helpers of the output-module tests: directory listings and a forked child.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>
#include <string>

#include "bioloc/io/input_registry.hpp"
#include "support/scratch_files.hpp"

namespace bioloc::test {

/// @brief A test with a scratch directory; the inputs it notes are forgotten after it.
class OutputModuleTest : public ::testing::Test {
 protected:
  void TearDown() override { io::forgetInputs(); }
  ScratchDir dir;
};

/// @brief The names in a directory (hidden ones too), sorted.
inline std::set<std::string> entriesOf(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.insert(e.path().filename().string());
  }
  return names;
}

/// @brief How a forked child ended: its exit code, or 128 + the signal that killed it.
inline int inChild(const std::function<int()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    int code = 99;
    try {
      code = body();
    } catch (...) {
      code = 98;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace bioloc::test
