#include "line_source.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "bioloc/core/error.hpp"

namespace bioloc::detail {

namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 18;

gzFile asGz(void* file) { return static_cast<gzFile>(file); }

}  // namespace

LineSource::LineSource(const std::filesystem::path& path) : name_(path.string()) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(name_, "no such file");
  if (std::filesystem::is_directory(status)) throw InputError(name_, "is a directory, not a file");
  errno = 0;
  file_ = gzopen(name_.c_str(), "rb");
  if (file_ == nullptr) {
    throw InputError(name_, std::string("cannot open: ") +
                                (errno != 0 ? std::strerror(errno) : "out of memory"));
  }
  gzbuffer(asGz(file_), static_cast<unsigned>(kChunkBytes));
  buffer_.resize(kChunkBytes);
}

LineSource::~LineSource() {
  if (file_ != nullptr) gzclose_r(asGz(file_));
}

bool LineSource::fill() {
  if (eof_) return false;
  // Keep the unconsumed tail (a partial line) at the front of the buffer.
  if (begin_ > 0) {
    std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(begin_),
              buffer_.begin() + static_cast<std::ptrdiff_t>(end_), buffer_.begin());
    end_ -= begin_;
    begin_ = 0;
  }
  if (buffer_.size() - end_ < kChunkBytes) buffer_.resize(end_ + kChunkBytes);
  const int n = gzread(asGz(file_), buffer_.data() + end_, static_cast<unsigned>(kChunkBytes));
  int error = Z_OK;
  const char* message = gzerror(asGz(file_), &error);
  // zlib reports a truncated stream as Z_BUF_ERROR after returning the data it had.
  if (n < 0 || (error != Z_OK && (n == 0 || error != Z_BUF_ERROR))) {
    std::string what = error == Z_ERRNO ? std::strerror(errno) : message;
    // zlib prefixes its message with the path, which InputError adds anyway.
    if (what.rfind(name_ + ": ", 0) == 0) what.erase(0, name_.size() + 2);
    // Reading is chunked, so the damage lies somewhere after the last line returned.
    throw InputError(name_, "corrupt or truncated compressed data after line " +
                                std::to_string(line_number_) + ": " + what);
  }
  if (n == 0) {
    eof_ = true;
    return false;
  }
  end_ += static_cast<std::size_t>(n);
  return true;
}

bool LineSource::next(std::string& line) {
  std::size_t scanned = begin_;
  for (;;) {
    const auto first = buffer_.begin() + static_cast<std::ptrdiff_t>(scanned);
    const auto last = buffer_.begin() + static_cast<std::ptrdiff_t>(end_);
    const auto newline = std::find(first, last, '\n');
    if (newline != last) {
      const auto stop = static_cast<std::size_t>(newline - buffer_.begin());
      std::size_t length = stop - begin_;
      if (length > 0 && buffer_[begin_ + length - 1] == '\r') --length;
      line.assign(buffer_.data() + begin_, length);
      begin_ = stop + 1;
      ++line_number_;
      return true;
    }
    scanned = end_;
    if (end_ - begin_ > kMaxLineBytes) {
      throw InputError(name_, line_number_ + 1, "line longer than 64 MiB (not a text log?)");
    }
    const std::size_t offset = begin_;
    if (!fill()) break;
    scanned -= offset;  // fill() moved the partial line to the front
  }
  if (end_ == begin_) return false;
  // The last line has no newline.
  std::size_t length = end_ - begin_;
  if (buffer_[begin_ + length - 1] == '\r') --length;
  line.assign(buffer_.data() + begin_, length);
  begin_ = end_;
  ++line_number_;
  return true;
}

}  // namespace bioloc::detail
