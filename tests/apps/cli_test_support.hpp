#pragma once

// Runs the bioloc binary for end-to-end tests and captures what it prints.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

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

/// @brief The bytes of a file.
inline std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// @brief A fresh directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::random_device seed;
    for (;;) {
      path_ = std::filesystem::temp_directory_path() / ("bioloc-cli-" + std::to_string(seed()));
      if (std::filesystem::create_directory(path_)) break;
    }
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace bioloc::test
