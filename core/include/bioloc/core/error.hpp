#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace bioloc {

/// @brief Bad input data: a file that cannot be read, parsed or trusted.
///
/// The message always names the source and, where it has one, the line, in the
/// compiler style `file:line: what is wrong`, so the CLI can print it as one line.
class InputError : public std::runtime_error {
 public:
  /// @brief An error at a line of a file (line 0 means "the file as a whole").
  InputError(const std::string& source, std::size_t line, const std::string& what)
      : std::runtime_error(format(source, line, what)), source_(source), line_(line) {}

  /// @brief An error about a file as a whole.
  InputError(const std::string& source, const std::string& what) : InputError(source, 0, what) {}

  /// @brief The file (or other source) the error is about.
  [[nodiscard]] const std::string& source() const { return source_; }
  /// @brief 1-based line number, or 0 when the error is not about one line.
  [[nodiscard]] std::size_t line() const { return line_; }

 private:
  static std::string format(const std::string& source, std::size_t line, const std::string& what) {
    return line == 0 ? source + ": " + what : source + ":" + std::to_string(line) + ": " + what;
  }

  std::string source_;
  std::size_t line_;
};

/// @brief A parameter or argument outside its valid range (a usage error, not a data error).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief An output path bioloc refuses to write: an input of the same command, a device,
/// a FIFO, a directory, or a place that does not exist or cannot be written. A usage error,
/// raised before any heavy work where the command can know it.
class OutputPathError : public std::runtime_error {
 public:
  /// @brief The message names the path: `path: why it is refused`.
  OutputPathError(const std::string& path, const std::string& why)
      : std::runtime_error(path + ": " + why) {}
};

/// @brief Writing an output failed while it was being written (disk full, I/O error,
/// file size limit). The old file, if any, is left as it was.
class WriteError : public std::runtime_error {
 public:
  /// @brief The message names the path: `path: what failed`.
  WriteError(const std::string& path, const std::string& what)
      : std::runtime_error(path + ": " + what) {}
};

/// @brief A request beyond one of bioloc's resource limits (map cells, active cells,
/// particles), refused before the memory is taken.
class ResourceLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace bioloc
