#pragma once

// Internal: write-to-temp-then-rename output, plain or gzip.

#include <filesystem>
#include <string>
#include <string_view>

namespace bioloc::detail {

/// @brief Writes `<target>.tmp` and renames it to target on commit(), so readers never
/// see a half-written file. A target ending in ".gz" is gzip-compressed.
///
/// Errors throw std::runtime_error naming the file. Without commit() the destructor
/// removes the temp file.
class AtomicFile {
 public:
  /// @brief Creates the temp file.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// @brief Appends text (buffered).
  void write(std::string_view text);
  /// @brief Flushes, closes and renames the temp file to the target.
  void commit();
  /// @brief Whether commit() has run.
  [[nodiscard]] bool committed() const { return committed_; }
  /// @brief The final path.
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

 private:
  void flushBuffer();
  void closeHandle();
  void discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool gzip_ = false;
  void* handle_ = nullptr;  // FILE* or gzFile; opaque so zlib stays out of this header
  std::string buffer_;
  bool committed_ = false;
};

}  // namespace bioloc::detail
