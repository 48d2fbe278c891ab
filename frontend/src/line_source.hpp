#pragma once

// Internal: streaming line-by-line reading of a plain or gzip-compressed text file.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace bioloc::detail {

/// @brief Reads lines of any length (up to kMaxLineBytes) without loading the whole file;
/// gzip input (a file starting with the gzip magic) is decompressed on the fly, other files
/// are read unchanged. Concatenated gzip members (`cat a.gz b.gz`) read as one text, as
/// gzip(1) reads them; anything else after the last member is an error, not ignored.
class LineSource {
 public:
  /// A longer line is taken for a corrupt or binary file rather than buffered without end.
  static constexpr std::size_t kMaxLineBytes = std::size_t{64} << 20;

  /// @brief Opens the file; throws InputError naming it if it is missing or unreadable.
  explicit LineSource(const std::filesystem::path& path);
  ~LineSource();
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  /// @brief Reads the next line without its "\n" or "\r\n"; false at the end of the file.
  /// Throws InputError on a read or decompression error, or on data after the gzip stream.
  bool next(std::string& line);
  /// @brief 1-based number of the last line returned.
  [[nodiscard]] std::size_t lineNumber() const { return line_number_; }
  /// @brief The file name used in error messages.
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  bool fill();

  struct Input;  // the open file and, for gzip, the inflate state (zlib stays out of here)

  std::string name_;
  std::unique_ptr<Input> input_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool eof_ = false;
  std::size_t line_number_ = 0;
};

}  // namespace bioloc::detail
