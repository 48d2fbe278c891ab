// readPcd: bioloc's own PCD reader (cloud_pcd_header.hpp has the parts), with no PCL.

#include <fstream>
#include <iterator>
#include <system_error>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "cloud_pcd_header.hpp"

namespace bioloc {
namespace {

// The whole file: PCD headers are short and bodies are decoded in one pass anyway.
std::string readWholeFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string(),
                     std::filesystem::exists(path, ec) ? "is not a regular file" : "no such file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string(), "read error");
  return bytes;
}

}  // namespace

Cloud3D readPcd(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string bytes = readWholeFile(path);
  const detail::PcdLayout layout = detail::parsePcdHeader(bytes, name);
  const std::string_view body = std::string_view(bytes).substr(layout.body_offset);
  switch (layout.data) {
    case detail::PcdData::kAscii:
      return detail::decodePcdAscii(layout, body, name);
    case detail::PcdData::kBinary:
      return detail::decodePcdBinary(layout, body, name);
    case detail::PcdData::kBinaryCompressed:
      return detail::decodePcdCompressed(layout, body, name);
  }
  throw InputError(name, "unknown DATA encoding");  // not reached: the header checks DATA
}

}  // namespace bioloc
