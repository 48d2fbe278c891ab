#include "cloud_pcd_header.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>

#include "bioloc/core/error.hpp"
#include "text_fields.hpp"

namespace bioloc::detail {
namespace {

// More points than this in one cloud is taken for a corrupt header, not a scan.
constexpr std::size_t kMaxPoints = std::size_t{1} << 28;

class PcdChecker {
 public:
  PcdChecker(std::string bytes, std::string name)
      : bytes_(std::move(bytes)), name_(std::move(name)) {}

  PcdLayout run() {
    readHeader();
    if (layout_.data == "ascii") {
      checkAscii();
    } else if (layout_.data == "binary") {
      if (remaining() < layout_.points * layout_.point_bytes) {
        fail(0, "binary data holds " + std::to_string(remaining()) +
                    " bytes, the header promises " +
                    std::to_string(layout_.points * layout_.point_bytes) + " (truncated file?)");
      }
      decodeBinaryXyz();
    } else {
      checkCompressed();
    }
    return layout_;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError(name_, line, what);
  }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - pos_; }

  // The next line (without "\n" / "\r\n"), or nullopt at the end of the file.
  std::optional<std::string_view> nextLine() {
    if (pos_ >= bytes_.size()) return std::nullopt;
    const std::size_t newline = bytes_.find('\n', pos_);
    const std::size_t end = newline == std::string::npos ? bytes_.size() : newline;
    std::string_view line(bytes_.data() + pos_, end - pos_);
    pos_ = newline == std::string::npos ? bytes_.size() : newline + 1;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }

  std::size_t count(std::string_view text, const char* key, bool allow_zero) const {
    const auto v = parseInteger(text);
    if (!v || *v < (allow_zero ? 0 : 1) || static_cast<std::size_t>(*v) > kMaxPoints) {
      fail(line_, std::string(key) + " is not a valid count: " + quoteField(text));
    }
    return static_cast<std::size_t>(*v);
  }

  void readHeader() {
    std::vector<std::string_view> t;
    std::optional<std::size_t> width, height, points;
    bool have_size = false, have_type = false, have_count = false;
    for (;;) {
      const auto line = nextLine();
      if (!line) fail(line_, "the header ends without a DATA line (not a PCD file?)");
      // The header is ASCII text by the format's definition; PCL's own header parser
      // misreads binary bytes there (a fuzzer found a crash inside pcl::PCDReader::read).
      for (const char c : *line) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte != '\t' && (byte < 0x20 || byte > 0x7e)) {
          fail(line_, "the header holds a non-text byte (not a PCD file?)");
        }
      }
      const std::string_view text = trimFields(*line);
      if (text.empty() || text.front() == '#') continue;
      splitFields(text, t);
      const std::string key(t[0]);
      const std::size_t n = t.size() - 1;
      if (key == "VERSION") continue;
      if (key == "FIELDS" || key == "COLUMNS") {
        if (n == 0) fail(line_, "FIELDS lists no field");
        for (std::size_t i = 1; i <= n; ++i) layout_.fields.emplace_back(t[i]);
      } else if (key == "SIZE") {
        have_size = true;
        for (std::size_t i = 1; i <= n; ++i) {
          const auto v = parseInteger(t[i]);
          if (!v || (*v != 1 && *v != 2 && *v != 4 && *v != 8)) {
            fail(line_, "SIZE must be 1, 2, 4 or 8 bytes: " + quoteField(t[i]));
          }
          layout_.sizes.push_back(static_cast<int>(*v));
        }
      } else if (key == "TYPE") {
        have_type = true;
        for (std::size_t i = 1; i <= n; ++i) {
          if (t[i] != "F" && t[i] != "I" && t[i] != "U") {
            fail(line_, "TYPE must be F, I or U: " + quoteField(t[i]));
          }
          layout_.types.push_back(t[i][0]);
        }
      } else if (key == "COUNT") {
        have_count = true;
        for (std::size_t i = 1; i <= n; ++i) {
          layout_.counts.push_back(static_cast<int>(count(t[i], "COUNT", false)));
        }
      } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
        if (n != 1) fail(line_, key + " takes one value");
        const std::size_t v = count(t[1], key.c_str(), key != "HEIGHT");
        (key == "WIDTH" ? width : key == "HEIGHT" ? height : points) = v;
      } else if (key == "VIEWPOINT") {
        if (n != 7) fail(line_, "VIEWPOINT takes 7 numbers (tx ty tz qw qx qy qz)");
      } else if (key == "DATA") {
        if (n != 1 || (t[1] != "ascii" && t[1] != "binary" && t[1] != "binary_compressed")) {
          fail(line_, "DATA must be ascii, binary or binary_compressed");
        }
        layout_.data = std::string(t[1]);
        break;
      } else {
        fail(line_, "unknown PCD header line " + quoteField(t[0]));
      }
    }
    const std::size_t header_line = line_;
    const std::size_t f = layout_.fields.size();
    if (f == 0) fail(header_line, "the header has no FIELDS line");
    if (!have_count) layout_.counts.assign(f, 1);
    if (!have_size || !have_type) fail(header_line, "the header lacks SIZE or TYPE");
    if (layout_.sizes.size() != f || layout_.types.size() != f || layout_.counts.size() != f) {
      fail(header_line, "FIELDS, SIZE, TYPE and COUNT list different numbers of entries");
    }
    for (std::size_t i = 0; i < f; ++i) {
      if (layout_.types[i] == 'F' && layout_.sizes[i] != 4 && layout_.sizes[i] != 8) {
        fail(header_line, "field '" + layout_.fields[i] + "' is a float of " +
                              std::to_string(layout_.sizes[i]) + " bytes");
      }
      layout_.point_bytes += static_cast<std::size_t>(layout_.sizes[i] * layout_.counts[i]);
    }
    for (const char* axis : {"x", "y", "z"}) {
      const auto it = std::find(layout_.fields.begin(), layout_.fields.end(), axis);
      if (it == layout_.fields.end())
        fail(0, std::string("the PCD file has no '") + axis + "' field");
      if (layout_.counts[static_cast<std::size_t>(it - layout_.fields.begin())] != 1) {
        fail(0, std::string("field '") + axis + "' has COUNT above 1");
      }
    }
    if (!width) fail(header_line, "the header has no WIDTH line");
    const std::size_t h = height.value_or(1);
    if (h == 0) fail(header_line, "HEIGHT is 0");
    if (*width > kMaxPoints / h) fail(header_line, "WIDTH * HEIGHT is implausibly large");
    layout_.points = *width * h;
    if (points && *points != layout_.points) {
      fail(header_line, "POINTS " + std::to_string(*points) + " differs from WIDTH * HEIGHT " +
                            std::to_string(layout_.points));
    }
  }

  void checkAscii() {
    std::size_t total = 0;
    for (const int c : layout_.counts) total += static_cast<std::size_t>(c);
    std::vector<std::string_view> t;
    std::size_t rows = 0;
    while (const auto line = nextLine()) {
      const std::string_view text = trimFields(*line);
      if (text.empty()) continue;
      if (rows == layout_.points)
        fail(line_, "more points than the header's " + std::to_string(layout_.points));
      splitFields(text, t);
      if (t.size() != total) {
        fail(line_, "has " + std::to_string(t.size()) + " values, the fields need " +
                        std::to_string(total));
      }
      for (const std::string_view v : t) {
        if (!parseDouble(v)) fail(line_, "not a number: " + quoteField(v));
      }
      ++rows;
    }
    if (rows != layout_.points) {
      fail(line_, "holds " + std::to_string(rows) + " points, the header promises " +
                      std::to_string(layout_.points) + " (truncated file?)");
    }
  }

  // Points are packed records of point_bytes, fields in FIELDS order (PCD v0.7).
  void decodeBinaryXyz() {
    std::size_t offset[3] = {0, 0, 0};
    int size[3] = {0, 0, 0};
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      std::size_t at = 0;
      for (std::size_t i = 0; i < layout_.fields.size(); ++i) {
        if (layout_.fields[i] == axes[a]) {
          if (layout_.types[i] != 'F')
            fail(0, std::string("field '") + axes[a] + "' is not a float");
          offset[a] = at;
          size[a] = layout_.sizes[i];
          break;
        }
        at += static_cast<std::size_t>(layout_.sizes[i] * layout_.counts[i]);
      }
    }
    layout_.binary_xyz.resize(3 * layout_.points);
    for (std::size_t p = 0; p < layout_.points; ++p) {
      const char* record = bytes_.data() + pos_ + p * layout_.point_bytes;
      for (int a = 0; a < 3; ++a) {
        float value = 0.0F;
        if (size[a] == 4) {
          std::memcpy(&value, record + offset[a], sizeof value);
        } else {
          double wide = 0.0;
          std::memcpy(&wide, record + offset[a], sizeof wide);
          // A finite double beyond float range has no float (the cast would be undefined):
          // it reads as infinite, a non-finite point that the projection skips and counts.
          constexpr float kInf = std::numeric_limits<float>::infinity();
          if (std::abs(wide) > std::numeric_limits<float>::max()) {
            value = std::signbit(wide) ? -kInf : kInf;
          } else {
            value = static_cast<float>(wide);
          }
        }
        layout_.binary_xyz[3 * p + static_cast<std::size_t>(a)] = value;
      }
    }
  }

  void checkCompressed() {
    if (layout_.points == 0) return;
    std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
    if (remaining() < sizeof(sizes)) fail(0, "binary_compressed data is truncated");
    std::memcpy(sizes, bytes_.data() + pos_, sizeof(sizes));
    if (sizes[1] != layout_.points * layout_.point_bytes) {
      fail(0, "binary_compressed data unpacks to " + std::to_string(sizes[1]) +
                  " bytes, the header promises " +
                  std::to_string(layout_.points * layout_.point_bytes));
    }
    if (sizes[0] == 0 || remaining() - sizeof(sizes) < sizes[0]) {
      fail(0, "binary_compressed data is truncated");
    }
  }

  std::string bytes_;
  std::string name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  PcdLayout layout_;
};

}  // namespace

PcdLayout checkPcdFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string(),
                     std::filesystem::exists(path, ec) ? "is not a regular file" : "no such file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string(), "read error");
  return PcdChecker(std::move(bytes), path.string()).run();
}

}  // namespace bioloc::detail
