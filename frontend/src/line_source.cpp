#include "line_source.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc::detail {

namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 18;
constexpr unsigned char kGzipMagic0 = 0x1f;
constexpr unsigned char kGzipMagic1 = 0x8b;
constexpr int kGzipWindowBits = 15 + 16;  // deflate's largest window, gzip wrapper only

}  // namespace

// The raw file, and for a gzip file the inflate state over its members. zlib's gzread
// would do the same but silently ignores whatever follows the last member.
struct LineSource::Input {
  explicit Input(std::string source) : name(std::move(source)) {}
  ~Input() {
    if (inflating) inflateEnd(&stream);
    if (file != nullptr) std::fclose(file);
  }
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;

  std::string name;
  std::FILE* file = nullptr;
  bool gzip = false;
  bool file_eof = false;
  bool inflating = false;       // inflateInit2 done (inflateEnd owed)
  bool member_pending = false;  // inside a gzip member: its end has not been seen yet
  z_stream stream{};
  std::vector<unsigned char> raw = std::vector<unsigned char>(kChunkBytes);
  std::size_t raw_begin = 0;  // unconsumed raw bytes are raw[raw_begin, raw_end)
  std::size_t raw_end = 0;

  [[noreturn]] void fail(const std::string& what, std::size_t after_line) const {
    // Reading is chunked, so the damage lies somewhere after the last line returned.
    throw InputError(name, "corrupt or truncated compressed data after line " +
                               std::to_string(after_line) + ": " + what);
  }

  // Appends file bytes after the unconsumed ones; returns how many came (0 at the end).
  std::size_t readRaw() {
    if (file_eof) return 0;
    if (raw_begin > 0) {
      std::copy(raw.begin() + static_cast<std::ptrdiff_t>(raw_begin),
                raw.begin() + static_cast<std::ptrdiff_t>(raw_end), raw.begin());
      raw_end -= raw_begin;
      raw_begin = 0;
    }
    errno = 0;
    const std::size_t n = std::fread(raw.data() + raw_end, 1, raw.size() - raw_end, file);
    if (n == 0 && std::ferror(file)) {
      throw InputError(name, std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) file_eof = true;
    raw_end += n;
    return n;
  }

  [[nodiscard]] std::size_t rawAvailable() const { return raw_end - raw_begin; }

  // At least `count` unconsumed raw bytes, unless the file ends first.
  void haveRaw(std::size_t count) {
    while (rawAvailable() < count && readRaw() > 0) {
    }
  }

  void open() {
    errno = 0;
    file = std::fopen(name.c_str(), "rb");
    if (file == nullptr) {
      throw InputError(name, std::string("cannot open: ") +
                                 (errno != 0 ? std::strerror(errno) : "unknown error"));
    }
    haveRaw(2);
    gzip =
        rawAvailable() >= 2 && raw[raw_begin] == kGzipMagic0 && raw[raw_begin + 1] == kGzipMagic1;
    if (gzip) startInflating();
  }

  void startInflating() {
    if (inflateInit2(&stream, kGzipWindowBits) != Z_OK) {
      throw InputError(name, "cannot decompress: out of memory");
    }
    inflating = true;
    member_pending = true;
  }

  // After a member's end: another member (the gzip magic) or the end of the file.
  void nextMemberOrEnd(std::size_t after_line) {
    haveRaw(2);
    if (rawAvailable() == 0) return;  // the end: every member was complete
    if (rawAvailable() < 2 || raw[raw_begin] != kGzipMagic0 || raw[raw_begin + 1] != kGzipMagic1) {
      throw InputError(name, "data after the end of the gzip stream (after line " +
                                 std::to_string(after_line) +
                                 "): the file is damaged or has something appended");
    }
    inflateReset(&stream);
    member_pending = true;
  }

  // Up to `capacity` bytes of text into `out`; 0 at the end of the file.
  std::size_t read(char* out, std::size_t capacity, std::size_t after_line) {
    return gzip ? inflateInto(out, capacity, after_line) : copyInto(out, capacity);
  }

  std::size_t copyInto(char* out, std::size_t capacity) {
    if (rawAvailable() == 0) readRaw();
    const std::size_t n = std::min(capacity, rawAvailable());
    std::copy_n(raw.begin() + static_cast<std::ptrdiff_t>(raw_begin), n, out);
    raw_begin += n;
    return n;
  }

  std::size_t inflateInto(char* out, std::size_t capacity, std::size_t after_line) {
    std::size_t produced = 0;
    while (produced == 0 && member_pending) {
      if (rawAvailable() == 0 && readRaw() == 0) fail("unexpected end of file", after_line);
      stream.next_in = raw.data() + raw_begin;
      stream.avail_in = static_cast<uInt>(rawAvailable());
      stream.next_out = reinterpret_cast<Bytef*>(out);
      stream.avail_out = static_cast<uInt>(capacity);
      const int status = inflate(&stream, Z_NO_FLUSH);
      raw_begin = raw_end - stream.avail_in;
      produced = capacity - stream.avail_out;
      if (status == Z_STREAM_END) {
        member_pending = false;
        nextMemberOrEnd(after_line);
      } else if (status != Z_OK && status != Z_BUF_ERROR) {
        fail(stream.msg != nullptr ? stream.msg : "invalid compressed data", after_line);
      }
    }
    return produced;
  }
};

LineSource::LineSource(const std::filesystem::path& path) : name_(path.string()) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(name_, "no such file");
  if (std::filesystem::is_directory(status)) throw InputError(name_, "is a directory, not a file");
  input_ = std::make_unique<Input>(name_);
  input_->open();
  buffer_.resize(kChunkBytes);
}

LineSource::~LineSource() = default;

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
  const std::size_t n = input_->read(buffer_.data() + end_, kChunkBytes, line_number_);
  if (n == 0) {
    eof_ = true;
    return false;
  }
  end_ += n;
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
