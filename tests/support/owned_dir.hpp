#pragma once

// A directory that a test or fuzz target owns: removed with everything in it at the end.
// Free of GoogleTest, so the libFuzzer targets use it too.

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

namespace bioloc::test {

/// @brief Owns an existing directory and removes it, with its contents, on destruction.
class OwnedDir {
 public:
  /// @brief Takes ownership of `path`, which the caller has created.
  explicit OwnedDir(std::filesystem::path path) : path_(std::move(path)) {}
  ~OwnedDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  OwnedDir(const OwnedDir&) = delete;
  OwnedDir& operator=(const OwnedDir&) = delete;

  /// @brief A path inside the directory.
  [[nodiscard]] std::filesystem::path file(const std::string& name) const { return path_ / name; }
  /// @brief The directory itself.
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace bioloc::test
