#pragma once

// A multi-file output (a map, a case, a comparison) that appears as a whole or not at all.

#include <filesystem>
#include <string>
#include <vector>

namespace bioloc::io {

/// @brief The entries of an output directory that belong to one kind of output: exact
/// names and shell patterns (fnmatch). Everything else in the directory is the user's.
struct DirectoryLayout {
  std::vector<std::string> names;     ///< e.g. "map.yaml"
  std::vector<std::string> patterns;  ///< e.g. "*-run*.tum"

  /// @brief Whether `name` belongs to this kind of output.
  [[nodiscard]] bool owns(const std::string& name) const;
};

/// @brief Builds a directory output in a fresh hidden sibling of the target
/// (`.NAME.bioloc-PID-N`), then puts it in place in one step on commit().
///
/// On commit, the entries of an existing target that the layout does not own (the user's
/// own files) are carried over by hard link, and directories by rename; the entries it
/// owns but this run did not write (stale runs, old landmarks) are dropped. The new
/// directory then takes the old one's place with an atomic exchange (renameat2
/// RENAME_EXCHANGE), so a reader sees the old set of files or the new one, never a mix.
/// A staging directory left by a killed process is removed the next time.
class OutputDirectory {
 public:
  /// @brief Checks the target (checkOutputDirectoryPath), refuses when an owned entry
  /// of it is a noted input, and creates the staging directory.
  OutputDirectory(const std::filesystem::path& target, DirectoryLayout layout);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// @brief Where to write the entry `name` before commit(); it must be owned.
  [[nodiscard]] std::filesystem::path file(const std::string& name) const;
  /// @brief The staging directory.
  [[nodiscard]] const std::filesystem::path& staging() const { return staging_; }
  /// @brief The directory as given.
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }
  /// @brief Puts the new directory in place. Throws WriteError on failure, leaving the
  /// old directory as it was.
  void commit();

 private:
  void carryOverForeignEntries();
  void swapIntoPlace();

  std::filesystem::path target_;
  std::filesystem::path real_;
  std::filesystem::path staging_;
  DirectoryLayout layout_;
  int cleanup_slot_ = -1;
  bool committed_ = false;
};

/// @brief Throws OutputPathError when `dir` exists and holds any entry, unless `replace`:
/// the guard of commands that only write into a new or empty directory unless forced.
void refuseNonEmptyDirectory(const std::filesystem::path& dir, bool replace,
                             const std::string& replace_flag);

}  // namespace bioloc::io
