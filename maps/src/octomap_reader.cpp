#include "bioloc/maps/octomap_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <streambuf>
#include <system_error>
#include <vector>

#include "bioloc/core/error.hpp"
#include "octomap_payload_check.hpp"
#include "octomap_tree_dispatch.hpp"

namespace bioloc {
namespace {

constexpr std::string_view kBinaryMagic = "# Octomap OcTree binary file";
constexpr std::string_view kFullMagic = "# Octomap OcTree file";

// A read-only stream over bytes already in memory (no copy).
class ViewStreamBuf : public std::streambuf {
 public:
  explicit ViewStreamBuf(std::string_view bytes) {
    char* begin = const_cast<char*>(bytes.data());
    setg(begin, begin, begin + bytes.size());
  }
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

template <typename T>
std::optional<T> parseNumber(std::string_view text) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

struct ParsedHeader {
  OctomapFileHeader header;
  std::size_t data_offset = 0;  // first byte after the `data` line
  std::size_t id_line = 0;      // 0 when there was no id line
};

// The header as OctoMap writes it: the magic line, then `#` comments and `key value` lines,
// ended by `data`. Stricter than OctoMap's own reader, which skips unknown keywords.
ParsedHeader parseHeader(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) throw InputError(source, "empty file: not an OctoMap file");
  ParsedHeader parsed;
  std::optional<std::size_t> size;
  std::optional<double> res;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  for (;;) {
    if (pos >= bytes.size()) {
      throw InputError(source, line_number,
                       "the header ends without a 'data' line (truncated file?)");
    }
    const std::size_t newline = bytes.find('\n', pos);
    const std::size_t line_end = newline == std::string_view::npos ? bytes.size() : newline;
    std::string_view line = bytes.substr(pos, line_end - pos);
    pos = newline == std::string_view::npos ? bytes.size() : newline + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

    if (line_number == 1) {
      if (line == kBinaryMagic) {
        parsed.header.binary = true;
      } else if (line != kFullMagic) {
        throw InputError(source, 1,
                         "not an OctoMap file: the first line must be '" +
                             std::string(kBinaryMagic) + "' (.bt) or '" + std::string(kFullMagic) +
                             "' (.ot)");
      }
      continue;
    }
    const std::vector<std::string_view> t = tokens(line);
    if (t.empty() || t[0].front() == '#') continue;
    const std::string key(t[0]);
    if (key == "data") {
      if (t.size() != 1) throw InputError(source, line_number, "'data' takes no value");
      parsed.data_offset = pos;
      break;
    }
    if (key != "id" && key != "size" && key != "res") {
      throw InputError(source, line_number,
                       "unknown header keyword '" + key + "' (expected id, size, res or data)");
    }
    if (t.size() != 2) throw InputError(source, line_number, "'" + key + "' takes one value");
    const std::string value(t[1]);
    if (key == "id") {
      if (parsed.id_line != 0) throw InputError(source, line_number, "duplicate 'id'");
      parsed.header.tree_type = value;
      parsed.id_line = line_number;
    } else if (key == "size") {
      if (size) throw InputError(source, line_number, "duplicate 'size'");
      size = parseNumber<std::size_t>(t[1]);
      if (!size) {
        throw InputError(source, line_number, "size '" + value + "' is not a node count");
      }
    } else {
      if (res) throw InputError(source, line_number, "duplicate 'res'");
      res = parseNumber<double>(t[1]);
      if (!res || !std::isfinite(*res) || *res <= 0.0) {
        throw InputError(source, line_number,
                         "res '" + value + "' is not a positive resolution in metres");
      }
    }
  }
  if (!size) throw InputError(source, "the header has no 'size' line");
  if (!res) throw InputError(source, "the header has no 'res' line");
  parsed.header.nodes = *size;
  parsed.header.resolution = *res;
  if (parsed.id_line == 0) {
    if (!parsed.header.binary) throw InputError(source, "the header has no 'id' line");
    parsed.header.tree_type = "OcTree";  // binary files from before the id line existed
  }
  if (parsed.header.tree_type != "OcTree" && parsed.header.tree_type != "ColorOcTree") {
    throw InputError(
        source, parsed.id_line,
        "unsupported tree type '" + parsed.header.tree_type + "' (expected OcTree or ColorOcTree)");
  }
  return parsed;
}

template <typename Tree>
OctomapTree buildTree(const ParsedHeader& parsed, std::string_view payload,
                      const std::string& source) {
  auto tree = std::make_unique<Tree>(parsed.header.resolution);
  if (parsed.header.nodes > 0) {
    ViewStreamBuf buffer(payload);
    std::istream in(&buffer);
    if (parsed.header.binary) {
      tree->readBinaryData(in);
    } else {
      tree->readData(in);
    }
    // The payload check guarantees both; a failure here would be a bug, not bad input.
    if (!in || tree->size() != parsed.header.nodes) {
      throw InputError(source, "OctoMap could not decode the tree data");
    }
  }
  return OctomapTree(tree.release());
}

}  // namespace

OctomapTree parseOctomap(std::string_view bytes, const std::string& source,
                         OctomapFileHeader* header) {
  const ParsedHeader parsed = parseHeader(bytes, source);
  const bool color = parsed.header.tree_type == "ColorOcTree";
  const std::string_view payload = bytes.substr(parsed.data_offset);
  using detail::OctomapPayload;
  const OctomapPayload encoding = parsed.header.binary ? OctomapPayload::Binary
                                  : color              ? OctomapPayload::FullColor
                                                       : OctomapPayload::FullOcTree;
  detail::checkOctomapPayload(payload, encoding, parsed.header.nodes, source, parsed.data_offset);
  if (header != nullptr) *header = parsed.header;
  return color ? buildTree<octomap::ColorOcTree>(parsed, payload, source)
               : buildTree<octomap::OcTree>(parsed, payload, source);
}

OctomapTree readOctomap(const std::filesystem::path& path, OctomapFileHeader* header) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string(), "is a directory, not an OctoMap file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string(), "read error");
  return parseOctomap(bytes, path.string(), header);
}

}  // namespace bioloc
