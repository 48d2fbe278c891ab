// DATA ascii bodies of PCD files: one line of numbers per point.

#include <algorithm>
#include <numeric>

#include "bioloc/core/error.hpp"
#include "cloud_pcd_header.hpp"
#include "text_fields.hpp"

namespace bioloc::detail {
namespace {

// The number of values on a line: each field has COUNT of them.
std::size_t valuesPerLine(const PcdLayout& layout) {
  return std::accumulate(layout.counts.begin(), layout.counts.end(), std::size_t{0},
                         [](std::size_t sum, int c) { return sum + static_cast<std::size_t>(c); });
}

// The positions of x, y and z among a line's values.
std::array<std::size_t, 3> axisColumns(const PcdLayout& layout) {
  std::array<std::size_t, 3> columns{};
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < layout.axes[a]; ++i) {
      columns[a] += static_cast<std::size_t>(layout.counts[i]);
    }
  }
  return columns;
}

// A coordinate's text as a float. It is parsed as a float directly, rounded once, so that the
// shortest text of a float (as writers emit it) reads back exactly; a number beyond float's
// range reads as infinite, like a double coordinate of a binary file.
float coordinate(std::string_view text) {
  if (const auto f = parseFloat(text)) return *f;
  return narrowToFloat(parseDouble(text).value_or(0.0));
}

class AsciiBodyDecoder {
 public:
  AsciiBodyDecoder(const PcdLayout& layout, std::string_view body, const std::string& name)
      : layout_(layout),
        body_(body),
        name_(name),
        line_(layout.header_lines),
        values_per_line_(valuesPerLine(layout)),
        columns_(axisColumns(layout)) {}

  Cloud3D run() {
    // A point's line takes at least two bytes per value, so the body bounds the reservation
    // (the header's point count alone is not trusted with an allocation).
    cloud_.reserve(std::min(layout_.points, (body_.size() + 1) / (2 * values_per_line_)));
    while (pos_ < body_.size()) {
      const std::string_view text = trimFields(nextLine());
      if (!text.empty()) readPoint(text);
    }
    if (cloud_.size() != layout_.points) {
      fail("holds " + std::to_string(cloud_.size()) + " points, the header promises " +
           std::to_string(layout_.points) + " (truncated file?)");
    }
    return std::move(cloud_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(name_, line_, what); }

  // The next line without its "\n" (a "\r" before it is a separator that trimFields drops).
  std::string_view nextLine() {
    const std::size_t newline = body_.find('\n', pos_);
    const std::size_t end = newline == std::string_view::npos ? body_.size() : newline;
    const std::string_view line = body_.substr(pos_, end - pos_);
    pos_ = newline == std::string_view::npos ? body_.size() : newline + 1;
    ++line_;
    return line;
  }

  void readPoint(std::string_view text) {
    if (cloud_.size() == layout_.points) {
      fail("more points than the header's " + std::to_string(layout_.points));
    }
    splitFields(text, values_);
    if (values_.size() != values_per_line_) {
      fail("has " + std::to_string(values_.size()) + " values, the fields need " +
           std::to_string(values_per_line_));
    }
    // Every value must be a number, not only the coordinates: anything else means a file
    // other than the header describes.
    for (const std::string_view v : values_) {
      if (!parseDouble(v)) fail("not a number: " + quoteField(v));
    }
    cloud_.emplace_back(coordinate(values_[columns_[0]]), coordinate(values_[columns_[1]]),
                        coordinate(values_[columns_[2]]));
  }

  const PcdLayout& layout_;
  std::string_view body_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_;
  std::size_t values_per_line_;
  std::array<std::size_t, 3> columns_;
  std::vector<std::string_view> values_;
  Cloud3D cloud_;
};

}  // namespace

Cloud3D decodePcdAscii(const PcdLayout& layout, std::string_view body, const std::string& source) {
  return AsciiBodyDecoder(layout, body, source).run();
}

}  // namespace bioloc::detail
