#include "bioloc/io/input_registry.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

namespace bioloc::io {
namespace {

struct FileId {
  dev_t device;
  ino_t inode;
  bool operator==(const FileId&) const = default;
};

std::mutex& registryMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<FileId>& registry() {
  static std::vector<FileId> ids;
  return ids;
}

bool idOf(const std::filesystem::path& path, FileId& id) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return false;
  id = {info.st_dev, info.st_ino};
  return true;
}

}  // namespace

void noteInput(const std::filesystem::path& path) {
  FileId id{};
  if (path.empty() || !idOf(path, id)) return;
  const std::lock_guard lock(registryMutex());
  std::vector<FileId>& ids = registry();
  if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
}

bool isNotedInput(const std::filesystem::path& path) {
  FileId id{};
  if (path.empty() || !idOf(path, id)) return false;
  const std::lock_guard lock(registryMutex());
  const std::vector<FileId>& ids = registry();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

void forgetInputs() {
  const std::lock_guard lock(registryMutex());
  registry().clear();
}

}  // namespace bioloc::io
