#include "command_files.hpp"

#include <algorithm>
#include <system_error>

#include "bioloc/core/error.hpp"
#include "bioloc/io/input_registry.hpp"
#include "bioloc/io/output_path.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace bioloc::cli {

namespace fs = std::filesystem;

void CommandFiles::input(const fs::path& path) {
  if (!path.empty()) io::noteInput(path);
}

void CommandFiles::map(const fs::path& path) {
  if (path.empty()) return;
  for (const fs::path& file : mapFiles(path)) io::noteInput(file);
}

void CommandFiles::caseDirectory(const fs::path& dir) {
  if (!dir.empty()) inputDirectory(dir);
}

void CommandFiles::inputDirectory(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) io::noteInput(it->path());
  }
}

void CommandFiles::output(const fs::path& path) {
  if (path.empty()) return;
  refuseTwice(io::checkOutputFile(path), path);
}

void CommandFiles::outputDirectory(const fs::path& path) {
  if (path.empty()) return;
  refuseTwice(io::checkOutputDirectoryPath(path), path);
}

void CommandFiles::refuseTwice(const fs::path& real, const fs::path& given) {
  const fs::path key = fs::absolute(real).lexically_normal();
  if (std::find(outputs_.begin(), outputs_.end(), key) != outputs_.end()) {
    throw OutputPathError(given.string(), "is given for two outputs of this command");
  }
  outputs_.push_back(key);
}

}  // namespace bioloc::cli
