#pragma once

// Progress on stderr: one line rewritten in place on a terminal; on a pipe or a file, a
// new line every few seconds, so logs of long runs stay readable.

#include <unistd.h>

#include <chrono>
#include <cstdarg>
#include <cstdio>

namespace bioloc::cli {

/// @brief Prints progress to stderr, in place on a terminal, else every `period` seconds.
class ProgressLine {
 public:
  explicit ProgressLine(double period_seconds = 5.0)
      : terminal_(::isatty(STDERR_FILENO) == 1), period_(period_seconds) {}

  /// @brief Shows a printf-formatted status (no newline in `format`).
  __attribute__((format(printf, 2, 3))) void show(const char* format, ...) {
    const auto now = std::chrono::steady_clock::now();
    if (!terminal_ && shown_ && std::chrono::duration<double>(now - last_).count() < period_) {
      return;
    }
    std::va_list args;
    va_start(args, format);
    std::fputs(terminal_ ? "\r" : "", stderr);
    std::vfprintf(stderr, format, args);
    std::fputs(terminal_ ? "   " : "\n", stderr);
    va_end(args);
    std::fflush(stderr);
    last_ = now;
    shown_ = true;
    pending_newline_ = terminal_;
  }

  /// @brief Ends the in-place line (a terminal), so the next output starts on its own line.
  void finish() {
    if (pending_newline_) std::fputc('\n', stderr);
    pending_newline_ = false;
  }

  /// @brief Ends the current line and starts a new one whose first show() always prints
  /// (the next run of a comparison).
  void restart() {
    finish();
    shown_ = false;
  }

  ~ProgressLine() { finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

 private:
  bool terminal_;
  double period_;
  bool shown_ = false;
  bool pending_newline_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace bioloc::cli
