#include "bioloc/maps/pgm_io.hpp"

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <limits>
#include <new>
#include <optional>

#include "bioloc/core/error.hpp"
#include "bioloc/io/output_file.hpp"
#include "bioloc/maps/map_size_limit.hpp"

namespace bioloc {
namespace {

bool isPgmSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Thrown by a cursor over the first bytes of a file when the header runs past them.
struct HeaderNeedsMoreBytes {};

/// Walks the text part of a PGM (header, and the raster of P2) keeping the 1-based line.
/// Over a prefix of a file (more_follows), reaching its end means "read more", not an error.
class PgmCursor {
 public:
  PgmCursor(std::string_view bytes, const std::string& source, bool more_follows = false)
      : bytes_(bytes), source_(source), more_follows_(more_follows) {}

  [[nodiscard]] bool atEnd() const { return pos_ >= bytes_.size(); }
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] std::size_t position() const { return pos_; }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(source_, line_, what); }

  /// Skips whitespace and '#' comments; returns whether anything was skipped.
  bool skipSpaceAndComments() {
    const std::size_t start = pos_;
    while (!atEnd()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (!atEnd() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') {
          ++pos_;
        }
      } else if (isPgmSpace(c)) {
        advance();
      } else {
        break;
      }
    }
    needMoreIfAtEnd();
    return pos_ != start;
  }

  /// Reads a decimal unsigned integer that ends at whitespace, a comment or the end of input.
  std::uint32_t readUnsigned(const char* what) {
    needMoreIfAtEnd();
    if (atEnd()) {
      fail(std::string("unexpected end of file, expected ") + what);
    }
    const std::size_t start = pos_;
    std::uint64_t value = 0;
    while (!atEnd() && isDigit(bytes_[pos_])) {
      value = value * 10 + static_cast<std::uint64_t>(bytes_[pos_] - '0');
      if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) {
        fail(std::string(what) + " is too large");
      }
      ++pos_;
    }
    needMoreIfAtEnd();  // the number may go on in the bytes not read yet
    if (pos_ == start || (!atEnd() && !isPgmSpace(bytes_[pos_]) && bytes_[pos_] != '#')) {
      pos_ = start;
      fail(std::string("expected ") + what + ", found '" + token() + "'");
    }
    return static_cast<std::uint32_t>(value);
  }

  /// Consumes exactly one whitespace character (a comment counts as its line end, as in
  /// libnetpbm), as the netpbm format requires between maxval and a binary raster.
  bool consumeSingleSpace() {
    needMoreIfAtEnd();
    if (atEnd()) {
      return false;
    }
    if (bytes_[pos_] == '#') {
      while (!atEnd() && bytes_[pos_] != '\n') {
        ++pos_;
      }
      needMoreIfAtEnd();
      if (atEnd()) {
        return false;
      }
    } else if (!isPgmSpace(bytes_[pos_])) {
      return false;
    }
    advance();
    return true;
  }

 private:
  void needMoreIfAtEnd() const {
    if (more_follows_ && atEnd()) throw HeaderNeedsMoreBytes{};
  }

  void advance() {
    if (bytes_[pos_] == '\n') {
      ++line_;
    }
    ++pos_;
  }

  /// The non-space run at the cursor, shortened for error messages.
  [[nodiscard]] std::string token() const {
    std::size_t end = pos_;
    while (end < bytes_.size() && !isPgmSpace(bytes_[end]) && end - pos_ < 20) {
      ++end;
    }
    return std::string(bytes_.substr(pos_, end - pos_));
  }

  std::string_view bytes_;
  const std::string& source_;
  bool more_follows_ = false;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

/// What a PGM header says. raster_offset is where the samples start, from the file's
/// first byte (P5: after the single whitespace; P2: right after maxval).
struct PgmHeader {
  bool binary = true;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t maxval = 0;
  std::size_t raster_offset = 0;

  [[nodiscard]] std::uint64_t sampleCount() const { return std::uint64_t{width} * height; }
  [[nodiscard]] std::uint64_t binaryRasterBytes() const {
    return sampleCount() * (maxval > 255 ? 2u : 1u);
  }
  [[nodiscard]] std::string sizeText() const {
    return std::to_string(width) + "x" + std::to_string(height);
  }
};

/// Reads the magic and the header fields (not the whitespace after maxval) from `header`,
/// a cursor over the bytes after the 2-byte magic.
PgmHeader readHeaderFields(std::string_view bytes, PgmCursor& header, const std::string& source,
                           bool more_follows) {
  if (bytes.size() < 2 && more_follows) throw HeaderNeedsMoreBytes{};
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    PgmCursor(bytes, source)
        .fail("not a PGM image (the file must start with the magic number P5 or P2)");
  }
  auto field = [&](const char* what) {
    if (!header.skipSpaceAndComments() && !header.atEnd()) {
      header.fail(std::string("expected whitespace before ") + what);
    }
    return header.readUnsigned(what);
  };
  PgmHeader h;
  h.binary = bytes[1] == '5';
  h.width = field("the image width");
  if (h.width == 0) {
    header.fail("image width is 0; it must be positive");
  }
  h.height = field("the image height");
  if (h.height == 0) {
    header.fail("image height is 0; it must be positive");
  }
  h.maxval = field("maxval");
  if (h.maxval == 0 || h.maxval > 65535) {
    header.fail("maxval " + std::to_string(h.maxval) + " is outside 1..65535");
  }
  return h;
}

/// The header's size against the limit and against `file_bytes`, the whole file's length:
/// every sample needs at least one byte. Before anything is allocated.
void checkHeaderSize(const PgmHeader& h, std::uint64_t file_bytes, const std::string& source) {
  if (h.sampleCount() > file_bytes) {
    throw InputError(source, "truncated PGM: the header says " + h.sizeText() +
                                 " but the file holds only " + std::to_string(file_bytes) +
                                 " bytes");
  }
  checkMapSize(h.width, h.height, source);
}

/// The single whitespace between maxval and a binary raster; sets raster_offset.
void consumeRasterSeparator(PgmHeader& h, PgmCursor& header, const std::string& source) {
  if (h.binary && !header.consumeSingleSpace()) {
    if (header.atEnd()) {
      throw InputError(source, "truncated PGM: no pixel data after the header");
    }
    header.fail("expected one whitespace character between maxval and the pixel data");
  }
  h.raster_offset = 2 + header.position();
}

/// A binary raster must be exactly as long as the header says.
void checkBinaryRasterLength(const PgmHeader& h, std::uint64_t available,
                             const std::string& source) {
  const std::uint64_t needed = h.binaryRasterBytes();
  const std::string size_text =
      h.sizeText() + " (" + std::to_string(needed) + " bytes of pixel data)";
  if (available < needed) {
    throw InputError(source, "truncated PGM: the header says " + size_text + " but only " +
                                 std::to_string(available) + " bytes follow");
  }
  if (available > needed) {
    throw InputError(source, "PGM has " + std::to_string(available - needed) +
                                 " bytes after the pixel data the header announces, " + size_text +
                                 "; multi-image files are not supported");
  }
}

void readRasterBinary(std::string_view bytes, std::size_t start, const std::string& source,
                      PgmImage& image) {
  const std::size_t count = image.samples.size();
  const std::size_t bytes_per_sample = image.maxval > 255 ? 2 : 1;
  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data() + start);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint16_t value =
        bytes_per_sample == 2
            ? static_cast<std::uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1])  // big-endian
            : static_cast<std::uint16_t>(raw[i]);
    if (value > image.maxval) {
      const auto w = static_cast<std::size_t>(image.width);
      throw InputError(source, "sample value " + std::to_string(value) + " at column " +
                                   std::to_string(i % w) + ", row " + std::to_string(i / w) +
                                   " exceeds maxval " + std::to_string(image.maxval));
    }
    image.samples[i] = value;
  }
}

void readRasterAscii(PgmCursor& cursor, PgmImage& image) {
  const std::size_t count = image.samples.size();
  for (std::size_t i = 0; i < count; ++i) {
    cursor.skipSpaceAndComments();
    if (cursor.atEnd()) {
      cursor.fail("truncated PGM: the header says " + std::to_string(image.width) + "x" +
                  std::to_string(image.height) + " (" + std::to_string(count) +
                  " samples) but only " + std::to_string(i) + " follow");
    }
    const std::uint32_t value = cursor.readUnsigned("a sample value");
    if (value > static_cast<std::uint32_t>(image.maxval)) {
      cursor.fail("sample value " + std::to_string(value) + " exceeds maxval " +
                  std::to_string(image.maxval));
    }
    image.samples[i] = static_cast<std::uint16_t>(value);
  }
  cursor.skipSpaceAndComments();
  if (!cursor.atEnd()) {
    cursor.fail("more samples than the header's " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + "; multi-image files are not supported");
  }
}

}  // namespace

std::uint8_t PgmImage::at8(int x, int y) const {
  const std::uint32_t v = at(x, y);
  if (maxval == 255) {
    return static_cast<std::uint8_t>(v);
  }
  const auto m = static_cast<std::uint32_t>(maxval);
  return static_cast<std::uint8_t>((v * 255u + m / 2u) / m);
}

PgmImage parsePgm(std::string_view bytes, const std::string& source) {
  // The magic holds no newline, so a cursor over the bytes after it still counts lines exactly.
  PgmCursor header(bytes.size() < 2 ? std::string_view() : bytes.substr(2), source);
  PgmHeader h = readHeaderFields(bytes, header, source, false);
  checkHeaderSize(h, bytes.size(), source);
  consumeRasterSeparator(h, header, source);
  if (h.binary) checkBinaryRasterLength(h, bytes.size() - h.raster_offset, source);
  PgmImage image;
  image.width = static_cast<int>(h.width);
  image.height = static_cast<int>(h.height);
  image.maxval = static_cast<int>(h.maxval);
  image.samples.assign(static_cast<std::size_t>(h.sampleCount()), 0);
  if (h.binary) {
    readRasterBinary(bytes, h.raster_offset, source, image);
  } else {
    readRasterAscii(header, image);
  }
  return image;
}

namespace {

constexpr std::size_t kFirstHeaderRead = 4096;

/// Reads up to `count` more bytes of `in` onto `bytes`; returns how many came.
std::size_t readMore(std::ifstream& in, std::string& bytes, std::size_t count,
                     const std::string& source) {
  const std::size_t old_size = bytes.size();
  bytes.resize(old_size + count);
  in.read(bytes.data() + old_size, static_cast<std::streamsize>(count));
  if (in.bad()) throw InputError(source, "error while reading PGM image");
  const auto got = static_cast<std::size_t>(in.gcount());
  bytes.resize(old_size + got);
  return got;
}

/// The header of a PGM file read from its first bytes only (more while a comment or a
/// field runs past them), checked against the file's length and the map size limit: a
/// header promising 40000 x 40000 fails here, before 1.6 GB are read. `prefix` keeps the
/// bytes read; `file_bytes` shrinks to them if the file turns out shorter.
PgmHeader readCheckedHeader(std::ifstream& in, std::uint64_t& file_bytes, std::string& prefix,
                            const std::string& source) {
  std::size_t want = kFirstHeaderRead;
  for (;;) {
    const auto missing =
        static_cast<std::size_t>(std::min<std::uint64_t>(want, file_bytes) - prefix.size());
    if (readMore(in, prefix, missing, source) < missing) file_bytes = prefix.size();
    const bool more_follows = prefix.size() < file_bytes;
    try {
      const std::string_view bytes(prefix);
      PgmCursor header(bytes.size() < 2 ? std::string_view() : bytes.substr(2), source,
                       more_follows);
      PgmHeader h = readHeaderFields(bytes, header, source, more_follows);
      checkHeaderSize(h, file_bytes, source);
      consumeRasterSeparator(h, header, source);
      if (h.binary) checkBinaryRasterLength(h, file_bytes - h.raster_offset, source);
      return h;
    } catch (const HeaderNeedsMoreBytes&) {
      want *= 2;
    }
  }
}

/// The file's length in bytes, or nullopt when it has none (a pipe).
std::optional<std::uint64_t> streamLength(std::ifstream& in) {
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  in.seekg(0, std::ios::beg);
  if (end < 0 || !in) {
    in.clear();
    in.seekg(0, std::ios::beg);
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(end);
}

/// The whole file: its header checked first when its length is known.
std::string readCheckedBytes(std::ifstream& in, const std::string& source) {
  std::string bytes;
  if (std::optional<std::uint64_t> length = streamLength(in)) {
    readCheckedHeader(in, *length, bytes, source);
    readMore(in, bytes, static_cast<std::size_t>(*length - bytes.size()), source);
  }
  // Whatever is left: all of a pipe, or bytes appended to the file while it was read
  // (which parsePgm then rejects as trailing data).
  bytes.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(source, "error while reading PGM image");
  return bytes;
}

}  // namespace

PgmImage readPgm(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(source, "cannot open PGM image");
  }
  try {
    return parsePgm(readCheckedBytes(in, source), source);
  } catch (const std::bad_alloc&) {
    // Within the map size limit but beyond this machine's memory (or ulimit -v).
    throw ResourceLimitError(source + ": out of memory while reading the PGM image");
  }
}

void writePgm(const PgmImage& image, const std::filesystem::path& path) {
  const std::string source = path.string();
  if (image.width <= 0 || image.height <= 0) {
    throw InputError(source, "cannot write an empty PGM image");
  }
  if (image.maxval < 1 || image.maxval > 65535) {
    throw InputError(source, "cannot write a PGM with maxval " + std::to_string(image.maxval));
  }
  const std::size_t count =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.samples.size() != count) {
    throw InputError(source, "PGM image holds " + std::to_string(image.samples.size()) +
                                 " samples, expected " + std::to_string(count));
  }
  const bool wide = image.maxval > 255;
  std::string raster;
  raster.reserve(count * (wide ? 2 : 1));
  for (const std::uint16_t v : image.samples) {
    if (v > image.maxval) {
      throw InputError(source, "PGM sample " + std::to_string(v) + " exceeds maxval " +
                                   std::to_string(image.maxval));
    }
    if (wide) {
      raster.push_back(static_cast<char>(v >> 8));
    }
    raster.push_back(static_cast<char>(v & 0xFF));
  }
  std::string header = "P5\n" + std::to_string(image.width) + ' ' + std::to_string(image.height) +
                       '\n' + std::to_string(image.maxval) + '\n';
  io::writeFileAtomically(path, header + raster);
}

}  // namespace bioloc
