#include "cloud_pcd_header.hpp"

#include <algorithm>
#include <optional>

#include "bioloc/core/error.hpp"
#include "text_fields.hpp"

namespace bioloc::detail {
namespace {

// More points than this in one cloud is taken for a corrupt header, not a scan.
constexpr std::size_t kMaxPoints = std::size_t{1} << 28;
// A body of more bytes than this is too: it also keeps points * point_bytes from overflowing.
constexpr std::size_t kMaxBodyBytes = std::size_t{1} << 40;

class PcdHeaderParser {
 public:
  PcdHeaderParser(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  PcdLayout run() {
    readHeaderLines();
    checkConsistency();
    layout_.body_offset = pos_;
    layout_.header_lines = line_;
    return layout_;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError(name_, line, what);
  }

  // The next line (without "\n" / "\r\n"), or nullopt at the end of the file.
  std::optional<std::string_view> nextLine() {
    if (pos_ >= bytes_.size()) return std::nullopt;
    const std::size_t newline = bytes_.find('\n', pos_);
    const std::size_t end = newline == std::string_view::npos ? bytes_.size() : newline;
    std::string_view line = bytes_.substr(pos_, end - pos_);
    pos_ = newline == std::string_view::npos ? bytes_.size() : newline + 1;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }

  // The header is ASCII text by the format's definition: binary bytes there mean a file that
  // is not a PCD (PCL's own header parser crashed on such a file, found by fuzzing).
  void requireText(std::string_view line) const {
    for (const char c : line) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte != '\t' && (byte < 0x20 || byte > 0x7e)) {
        fail(line_, "the header holds a non-text byte (not a PCD file?)");
      }
    }
  }

  std::size_t count(std::string_view text, const char* key, bool allow_zero) const {
    const auto v = parseInteger(text);
    if (!v || *v < (allow_zero ? 0 : 1) || static_cast<std::size_t>(*v) > kMaxPoints) {
      fail(line_, std::string(key) + " is not a valid count: " + quoteField(text));
    }
    return static_cast<std::size_t>(*v);
  }

  void readSizes(const std::vector<std::string_view>& t) {
    have_size_ = true;
    for (std::size_t i = 1; i < t.size(); ++i) {
      const auto v = parseInteger(t[i]);
      if (!v || (*v != 1 && *v != 2 && *v != 4 && *v != 8)) {
        fail(line_, "SIZE must be 1, 2, 4 or 8 bytes: " + quoteField(t[i]));
      }
      layout_.sizes.push_back(static_cast<int>(*v));
    }
  }

  void readTypes(const std::vector<std::string_view>& t) {
    have_type_ = true;
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (t[i] != "F" && t[i] != "I" && t[i] != "U") {
        fail(line_, "TYPE must be F, I or U: " + quoteField(t[i]));
      }
      layout_.types.push_back(t[i][0]);
    }
  }

  void readCounts(const std::vector<std::string_view>& t) {
    have_count_ = true;
    for (std::size_t i = 1; i < t.size(); ++i) {
      layout_.counts.push_back(static_cast<int>(count(t[i], "COUNT", false)));
    }
  }

  void readData(const std::vector<std::string_view>& t) {
    if (t.size() == 2 && t[1] == "ascii") {
      layout_.data = PcdData::kAscii;
    } else if (t.size() == 2 && t[1] == "binary") {
      layout_.data = PcdData::kBinary;
    } else if (t.size() == 2 && t[1] == "binary_compressed") {
      layout_.data = PcdData::kBinaryCompressed;
    } else {
      fail(line_, "DATA must be ascii, binary or binary_compressed");
    }
  }

  // Reads lines up to and including DATA, the header's last line.
  void readHeaderLines() {
    std::vector<std::string_view> t;
    for (;;) {
      const auto line = nextLine();
      if (!line) fail(line_, "the header ends without a DATA line (not a PCD file?)");
      requireText(*line);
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
        readSizes(t);
      } else if (key == "TYPE") {
        readTypes(t);
      } else if (key == "COUNT") {
        readCounts(t);
      } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
        if (n != 1) fail(line_, key + " takes one value");
        const std::size_t v = count(t[1], key.c_str(), key != "HEIGHT");
        (key == "WIDTH" ? width_ : key == "HEIGHT" ? height_ : points_) = v;
      } else if (key == "VIEWPOINT") {
        if (n != 7) fail(line_, "VIEWPOINT takes 7 numbers (tx ty tz qw qx qy qz)");
      } else if (key == "DATA") {
        readData(t);
        return;
      } else {
        fail(line_, "unknown PCD header line " + quoteField(t[0]));
      }
    }
  }

  void checkFieldLists() {
    const std::size_t f = layout_.fields.size();
    if (f == 0) fail(line_, "the header has no FIELDS line");
    if (!have_count_) layout_.counts.assign(f, 1);
    if (!have_size_ || !have_type_) fail(line_, "the header lacks SIZE or TYPE");
    if (layout_.sizes.size() != f || layout_.types.size() != f || layout_.counts.size() != f) {
      fail(line_, "FIELDS, SIZE, TYPE and COUNT list different numbers of entries");
    }
    for (std::size_t i = 0; i < f; ++i) {
      if (layout_.types[i] == 'F' && layout_.sizes[i] != 4 && layout_.sizes[i] != 8) {
        fail(line_, "field '" + layout_.fields[i] + "' is a float of " +
                        std::to_string(layout_.sizes[i]) + " bytes");
      }
      layout_.point_bytes +=
          static_cast<std::size_t>(layout_.sizes[i]) * static_cast<std::size_t>(layout_.counts[i]);
    }
  }

  // The first field of each name is the one read (as PCL does).
  void findAxes() {
    const char* names[3] = {"x", "y", "z"};
    for (std::size_t a = 0; a < 3; ++a) {
      const auto it = std::find(layout_.fields.begin(), layout_.fields.end(), names[a]);
      if (it == layout_.fields.end()) {
        fail(0, std::string("the PCD file has no '") + names[a] + "' field");
      }
      layout_.axes[a] = static_cast<std::size_t>(it - layout_.fields.begin());
      if (layout_.counts[layout_.axes[a]] != 1) {
        fail(0, std::string("field '") + names[a] + "' has COUNT above 1");
      }
    }
  }

  void checkPointCount() {
    if (!width_) fail(line_, "the header has no WIDTH line");
    const std::size_t h = height_.value_or(1);
    if (h == 0) fail(line_, "HEIGHT is 0");
    if (*width_ > kMaxPoints / h) fail(line_, "WIDTH * HEIGHT is implausibly large");
    layout_.points = *width_ * h;
    if (points_ && *points_ != layout_.points) {
      fail(line_, "POINTS " + std::to_string(*points_) + " differs from WIDTH * HEIGHT " +
                      std::to_string(layout_.points));
    }
    if (layout_.point_bytes > kMaxBodyBytes / std::max<std::size_t>(layout_.points, 1)) {
      fail(line_, "points * bytes per point is implausibly large");
    }
  }

  // Problems found after the DATA line are reported at it.
  void checkConsistency() {
    checkFieldLists();
    findAxes();
    checkPointCount();
  }

  std::string_view bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::optional<std::size_t> width_, height_, points_;
  bool have_size_ = false, have_type_ = false, have_count_ = false;
  PcdLayout layout_;
};

}  // namespace

PcdLayout parsePcdHeader(std::string_view bytes, const std::string& source) {
  return PcdHeaderParser(bytes, source).run();
}

}  // namespace bioloc::detail
