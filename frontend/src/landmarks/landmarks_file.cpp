#include "bioloc/frontend/landmarks/landmarks_file.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "bioloc/io/output_file.hpp"
#include "../line_source.hpp"
#include "../text_fields.hpp"
#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

constexpr std::string_view kMagic = "bioloc-landmarks";
constexpr long long kVersion = 1;

// Reads the records after the header, keeping what a check needs to name earlier lines.
class LandmarksParser {
 public:
  explicit LandmarksParser(detail::LineSource& source) : source_(source) {}

  void header(const std::vector<std::string_view>& fields) {
    if (fields.empty() || fields[0] != kMagic) {
      fail("not a bioloc landmarks file: the first line must be 'bioloc-landmarks 1'");
    }
    if (fields.size() != 2) fail("the header must be 'bioloc-landmarks <version>'");
    const auto version = detail::parseInteger(fields[1]);
    if (!version || *version != kVersion) {
      fail("unsupported landmarks format version " + detail::quoteField(fields[1]) +
           " (this reader knows version 1)");
    }
  }

  void record(const std::vector<std::string_view>& fields) {
    if (fields[0] == "cells") {
      cellsLine(fields);
    } else if (fields[0] == "cell") {
      cellLine(fields);
    } else if (fields[0] == "c") {
      cornerLine(fields);
    } else {
      fail("unknown record " + detail::quoteField(fields[0]) + " (expected cells, cell or c)");
    }
  }

  std::vector<StoredViewCell> finish() {
    if (declared_line_ == 0) fail("no 'cells <count>' line");
    if (!cells_.empty() && missing_corners_ > 0) {
      fail("truncated: cell " + std::to_string(cells_.back().id) + " (line " +
           std::to_string(cell_line_) + ") has " +
           std::to_string(cells_.back().landmark.corners.size()) + " of its " +
           std::to_string(cells_.back().landmark.corners.size() + missing_corners_) + " corners");
    }
    if (cells_.size() != declared_) {
      throw InputError(source_.name(), declared_line_,
                       "declares " + std::to_string(declared_) + " cells, the file holds " +
                           std::to_string(cells_.size()));
    }
    return std::move(cells_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_.name(), source_.lineNumber(), what);
  }

  void expectFields(const std::vector<std::string_view>& fields, std::size_t count,
                    const char* layout) const {
    if (fields.size() != count) {
      fail("'" + std::string(fields[0]) + "' has " + std::to_string(fields.size() - 1) +
           " values, expected " + std::to_string(count - 1) + " (" + layout + ")");
    }
  }

  std::size_t count(std::string_view field, const char* what, std::size_t limit) const {
    const auto value = detail::parseInteger(field);
    if (!value || *value < 0) {
      fail(std::string(what) + " is not a non-negative integer: " + detail::quoteField(field));
    }
    if (static_cast<unsigned long long>(*value) > limit) {
      fail(std::string(what) + " " + detail::quoteField(field) + " exceeds the limit of " +
           std::to_string(limit));
    }
    return static_cast<std::size_t>(*value);
  }

  double finiteDouble(std::string_view field, const char* what) const {
    const auto value = detail::parseDouble(field);
    if (!value) fail(std::string(what) + " is not a number: " + detail::quoteField(field));
    if (!std::isfinite(*value)) {
      fail(std::string(what) + " is not finite: " + detail::quoteField(field));
    }
    return *value;
  }

  float finiteFloat(std::string_view field, const char* what) const {
    const auto value = detail::parseFloat(field);
    if (!value) {
      fail(std::string(what) + " is not a number in float range: " + detail::quoteField(field));
    }
    if (!std::isfinite(*value)) {
      fail(std::string(what) + " is not finite: " + detail::quoteField(field));
    }
    return *value;
  }

  void requireCellComplete() const {
    if (cells_.empty() || missing_corners_ == 0) return;
    fail("cell " + std::to_string(cells_.back().id) + " (line " + std::to_string(cell_line_) +
         ") still lacks " + std::to_string(missing_corners_) + " of its corners");
  }

  void cellsLine(const std::vector<std::string_view>& fields) {
    expectFields(fields, 2, "cells <count>");
    if (declared_line_ != 0) {
      fail("a second 'cells' line (the first is line " + std::to_string(declared_line_) + ")");
    }
    declared_ = count(fields[1], "the cell count", static_cast<std::size_t>(-1));
    declared_line_ = source_.lineNumber();
  }

  void cellLine(const std::vector<std::string_view>& fields) {
    expectFields(fields, 6, "cell <id> <x> <y> <theta> <corners>");
    if (declared_line_ == 0) fail("a cell before the 'cells <count>' line");
    requireCellComplete();
    if (cells_.size() == declared_) {
      fail("more cells than the " + std::to_string(declared_) + " declared on line " +
           std::to_string(declared_line_));
    }
    StoredViewCell cell;
    cell.id = count(fields[1], "the id", static_cast<std::size_t>(-1));
    cell.pose.x = finiteDouble(fields[2], "x");
    cell.pose.y = finiteDouble(fields[3], "y");
    cell.pose.theta = normalizeAngle(finiteDouble(fields[4], "theta"));
    missing_corners_ = count(fields[5], "the corner count", kMaxStoredCorners);
    const auto [first, inserted] = id_lines_.emplace(cell.id, source_.lineNumber());
    if (!inserted) {
      fail("duplicate id " + std::to_string(cell.id) + " (first on line " +
           std::to_string(first->second) + ")");
    }
    cell.landmark.corners.reserve(missing_corners_);
    cells_.push_back(std::move(cell));
    cell_line_ = source_.lineNumber();
  }

  void cornerLine(const std::vector<std::string_view>& fields) {
    expectFields(fields, 3, "c <x> <y>");
    if (cells_.empty()) fail("a corner line before any cell");
    if (missing_corners_ == 0) {
      fail("a corner line beyond the " + std::to_string(cells_.back().landmark.corners.size()) +
           " declared by cell " + std::to_string(cells_.back().id) + " (line " +
           std::to_string(cell_line_) + ")");
    }
    const float x = finiteFloat(fields[1], "corner x");
    const float y = finiteFloat(fields[2], "corner y");
    cells_.back().landmark.corners.emplace_back(x, y);
    --missing_corners_;
  }

  detail::LineSource& source_;
  std::vector<StoredViewCell> cells_;
  std::unordered_map<std::size_t, std::size_t> id_lines_;  // id -> line it was defined on
  std::size_t declared_ = 0;
  std::size_t declared_line_ = 0;  // 0: no 'cells' line yet
  std::size_t cell_line_ = 0;
  std::size_t missing_corners_ = 0;  // corners the last cell still expects
};

void checkWritable(const std::vector<StoredViewCell>& cells) {
  std::unordered_map<std::size_t, std::size_t> seen;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const StoredViewCell& cell = cells[i];
    const std::string where =
        "writeLandmarksFile: cell " + std::to_string(i) + " (id " + std::to_string(cell.id) + ")";
    if (!seen.emplace(cell.id, i).second) {
      throw std::invalid_argument(where + " repeats the id of cell " +
                                  std::to_string(seen[cell.id]));
    }
    if (!std::isfinite(cell.pose.x) || !std::isfinite(cell.pose.y) ||
        !std::isfinite(cell.pose.theta)) {
      throw std::invalid_argument(where + " has a non-finite pose");
    }
    if (cell.landmark.corners.size() > kMaxStoredCorners) {
      throw std::invalid_argument(where + " has more than " + std::to_string(kMaxStoredCorners) +
                                  " corners");
    }
    for (const Eigen::Vector2f& c : cell.landmark.corners) {
      if (!c.allFinite()) throw std::invalid_argument(where + " has a non-finite corner");
    }
  }
}

}  // namespace

std::vector<StoredViewCell> readLandmarksFile(const std::filesystem::path& path) {
  detail::LineSource source(path);
  LandmarksParser parser(source);
  std::string line;
  std::vector<std::string_view> fields;
  if (!source.next(line)) {
    throw InputError(source.name(), "empty file: expected the header 'bioloc-landmarks 1'");
  }
  detail::splitFields(line, fields);
  parser.header(fields);
  while (source.next(line)) {
    const std::string_view text = detail::trimFields(line);
    if (text.empty() || text.front() == '#') continue;
    detail::splitFields(text, fields);
    parser.record(fields);
  }
  return parser.finish();
}

void writeLandmarksFile(const std::filesystem::path& path, const std::vector<StoredViewCell>& cells,
                        const std::string& comment) {
  checkWritable(cells);
  io::OutputFile file(path);
  std::string text = std::string(kMagic) + " " + std::to_string(kVersion) + "\n";
  std::size_t begin = 0;
  while (!comment.empty() && begin <= comment.size()) {
    const std::size_t end = std::min(comment.find('\n', begin), comment.size());
    text += "# " + comment.substr(begin, end - begin) + "\n";
    begin = end + 1;
  }
  text += "cells " + std::to_string(cells.size()) + "\n";
  file.write(text);
  for (const StoredViewCell& cell : cells) {
    text = "cell " + std::to_string(cell.id) + " " + detail::formatShortest(cell.pose.x) + " " +
           detail::formatShortest(cell.pose.y) + " " +
           detail::formatShortest(normalizeAngle(cell.pose.theta)) + " " +
           std::to_string(cell.landmark.corners.size()) + "\n";
    for (const Eigen::Vector2f& c : cell.landmark.corners) {
      text += "c " + detail::formatShortest(c.x()) + " " + detail::formatShortest(c.y()) + "\n";
    }
    file.write(text);
  }
  file.commit();
}

}  // namespace bioloc
