#pragma once

// A command's files, declared before its work: inputs are noted so that no output can
// replace one, and every output path is checked (docs/ROBUSTNESS.md, "Outputs").

#include <filesystem>
#include <string>
#include <vector>

namespace bioloc::cli {

/// @brief Notes a command's inputs and checks its outputs up front. Each method ignores an
/// empty path (an option not given); checks throw OutputPathError naming the path.
class CommandFiles {
 public:
  /// @brief An input file.
  void input(const std::filesystem::path& path);
  /// @brief A map: the YAML and its image, or the OctoMap.
  void map(const std::filesystem::path& path);
  /// @brief Every file of a case directory (map, log, ground truth, meta, landmarks).
  void caseDirectory(const std::filesystem::path& dir);
  /// @brief Every file in a directory of inputs (a cloud sequence).
  void inputDirectory(const std::filesystem::path& dir);
  /// @brief An output file: checked now (checkOutputFile) and again when written.
  void output(const std::filesystem::path& path);
  /// @brief An output directory: checked now (checkOutputDirectoryPath).
  void outputDirectory(const std::filesystem::path& path);

 private:
  void refuseTwice(const std::filesystem::path& real, const std::filesystem::path& given);

  std::vector<std::filesystem::path> outputs_;
};

}  // namespace bioloc::cli
