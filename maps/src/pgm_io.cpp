#include "bioloc/maps/pgm_io.hpp"

#include <cstddef>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/map_size_limit.hpp"

namespace bioloc {
namespace {

bool isPgmSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Walks the text part of a PGM (header, and the raster of P2) keeping the 1-based line.
class PgmCursor {
 public:
  PgmCursor(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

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
    return pos_ != start;
  }

  /// Reads a decimal unsigned integer that ends at whitespace, a comment or the end of input.
  std::uint32_t readUnsigned(const char* what) {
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
    if (pos_ == start || (!atEnd() && !isPgmSpace(bytes_[pos_]) && bytes_[pos_] != '#')) {
      pos_ = start;
      fail(std::string("expected ") + what + ", found '" + token() + "'");
    }
    return static_cast<std::uint32_t>(value);
  }

  /// Consumes exactly one whitespace character (a comment counts as its line end, as in
  /// libnetpbm), as the netpbm format requires between maxval and a binary raster.
  bool consumeSingleSpace() {
    if (atEnd()) {
      return false;
    }
    if (bytes_[pos_] == '#') {
      while (!atEnd() && bytes_[pos_] != '\n') {
        ++pos_;
      }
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
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

void readRasterBinary(std::string_view bytes, std::size_t start, const std::string& source,
                      PgmImage& image) {
  const std::size_t count = image.samples.size();
  const std::size_t bytes_per_sample = image.maxval > 255 ? 2 : 1;
  const std::size_t needed = count * bytes_per_sample;
  const std::size_t available = bytes.size() - start;
  std::ostringstream size_text;
  size_text << image.width << "x" << image.height << " (" << needed << " bytes of pixel data)";
  if (available < needed) {
    throw InputError(source, "truncated PGM: the header says " + size_text.str() + " but only " +
                                 std::to_string(available) + " bytes follow");
  }
  if (available > needed) {
    throw InputError(source, "PGM has " + std::to_string(available - needed) +
                                 " bytes after the pixel data the header announces, " +
                                 size_text.str() + "; multi-image files are not supported");
  }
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
  PgmCursor cursor(bytes, source);
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    cursor.fail("not a PGM image (the file must start with the magic number P5 or P2)");
  }
  const bool binary = bytes[1] == '5';
  // The magic holds no newline, so a cursor over the bytes after it still counts lines exactly.
  PgmCursor header(bytes.substr(2), source);
  auto field = [&](const char* what) {
    if (!header.skipSpaceAndComments() && !header.atEnd()) {
      header.fail(std::string("expected whitespace before ") + what);
    }
    return header.readUnsigned(what);
  };
  PgmImage image;
  const std::uint32_t width = field("the image width");
  if (width == 0) {
    header.fail("image width is 0; it must be positive");
  }
  const std::uint32_t height = field("the image height");
  if (height == 0) {
    header.fail("image height is 0; it must be positive");
  }
  const std::uint32_t maxval = field("maxval");
  if (maxval == 0 || maxval > 65535) {
    header.fail("maxval " + std::to_string(maxval) + " is outside 1..65535");
  }
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.maxval = static_cast<int>(maxval);
  const std::uint64_t count = static_cast<std::uint64_t>(width) * height;
  // Every sample needs at least one byte of input: reject impossible sizes before allocating.
  if (count > bytes.size()) {
    throw InputError(source, "truncated PGM: the header says " + std::to_string(width) + "x" +
                                 std::to_string(height) + " but the file holds only " +
                                 std::to_string(bytes.size()) + " bytes");
  }
  checkMapSize(width, height, source);
  image.samples.assign(static_cast<std::size_t>(count), 0);
  if (binary) {
    if (!header.consumeSingleSpace()) {
      if (header.atEnd()) {
        throw InputError(source, "truncated PGM: no pixel data after the header");
      }
      header.fail("expected one whitespace character between maxval and the pixel data");
    }
    readRasterBinary(bytes, 2 + header.position(), source, image);
  } else {
    readRasterAscii(header, image);
  }
  return image;
}

PgmImage readPgm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string(), "cannot open PGM image");
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw InputError(path.string(), "error while reading PGM image");
  }
  return parsePgm(bytes, path.string());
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
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw InputError(source, "cannot open for writing");
  }
  out << "P5\n" << image.width << ' ' << image.height << '\n' << image.maxval << '\n';
  out.write(raster.data(), static_cast<std::streamsize>(raster.size()));
  out.close();
  if (!out) {
    throw InputError(source, "error while writing PGM image");
  }
}

}  // namespace bioloc
