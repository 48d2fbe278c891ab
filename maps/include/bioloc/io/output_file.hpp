#pragma once

// One output file, written so that a reader or a crash sees the old file or the new one.

#include <filesystem>
#include <string>
#include <string_view>

namespace bioloc::io {

/// @brief Writes one file atomically. The data goes to an anonymous temp file in the
/// target's directory (O_TMPFILE, or a unique `.NAME.bioloc-PID-N` file where the file
/// system has none), is checked on every write, fsync'ed, and renamed over the target on
/// commit(). A target ending in ".gz" is gzip-compressed.
///
/// The path is checked first (checkOutputFile): an input, a device, a FIFO or a
/// directory is never replaced. Without commit() the destructor removes the temp file;
/// so does SIGINT/SIGTERM once installSignalCleanup() has run. Errors throw
/// OutputPathError (the path is refused) or WriteError (writing failed), naming the file.
class OutputFile {
 public:
  /// @brief Checks the path and creates the temp file.
  explicit OutputFile(const std::filesystem::path& target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// @brief Appends bytes (buffered; a full buffer is written and checked).
  void write(std::string_view bytes);
  /// @brief Writes what is buffered, fsyncs, closes and renames the file into place.
  void commit();
  /// @brief The path as given.
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

 private:
  struct Impl;
  std::filesystem::path target_;
  Impl* impl_;
};

/// @brief Writes `bytes` to `target` through an OutputFile and commits it.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace bioloc::io
