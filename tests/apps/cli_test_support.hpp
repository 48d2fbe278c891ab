#pragma once

// Runs the bioloc binary for end-to-end tests and captures what it prints; TempDir for its
// inputs and outputs (support/scratch_files.hpp).

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/scratch_files.hpp"

namespace bioloc::test {

/// @brief Exit code and combined stdout+stderr of one command.
struct CommandResult {
  int exit_code = -1;
  std::string output;
};

/// @brief Runs `bioloc <arguments>` through the shell; stderr is folded into the output.
inline CommandResult runBioloc(const std::string& arguments) {
  const std::string command = std::string(BIOLOC_CLI) + " " + arguments + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// @brief A bundled data path.
inline std::string dataPath(const std::string& relative) {
  return std::string(BIOLOC_DATA_DIR) + "/" + relative;
}

/// @brief A ScratchDir whose paths come as strings, to be spliced into command lines.
class TempDir : public ScratchDir {
 public:
  [[nodiscard]] std::string file(const std::string& name) const {
    return ScratchDir::file(name).string();
  }
};

}  // namespace bioloc::test
