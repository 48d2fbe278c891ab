#include "temp_names.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <mutex>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace bioloc::io::detail {
namespace {

namespace fs = std::filesystem;

std::string prefixFor(const fs::path& target) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string prefix(1, '.');
  prefix.append(target.filename().string());
  prefix.append(".bioloc-");
  return prefix;
}

std::mutex& stagingMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::pair<fs::path, fs::path>>& stagingTargets() {
  static std::vector<std::pair<fs::path, fs::path>> pairs;
  return pairs;
}

bool processRuns(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

fs::path tempSibling(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  const fs::path parent = target.parent_path();
  std::string name = prefixFor(target);
  name.append(std::to_string(::getpid())).append("-").append(std::to_string(counter.fetch_add(1)));
  return parent.empty() ? fs::path(name) : parent / name;
}

void removeStaleTempSiblings(const fs::path& target) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = prefixFor(target);
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string_view rest = std::string_view(name).substr(prefix.size());
    long pid = 0;
    const auto [next, err] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
    if (err != std::errc() || next == rest.data() || *next != '-') continue;
    if (processRuns(pid)) continue;
    std::error_code remove_ec;
    fs::remove_all(it->path(), remove_ec);
  }
}

void rememberStaging(const fs::path& staging, const fs::path& target) {
  const std::lock_guard lock(stagingMutex());
  stagingTargets().emplace_back(staging, target);
}

void forgetStaging(const fs::path& staging) {
  const std::lock_guard lock(stagingMutex());
  auto& pairs = stagingTargets();
  pairs.erase(
      std::remove_if(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == staging; }),
      pairs.end());
}

fs::path shownPath(const fs::path& path) {
  const std::lock_guard lock(stagingMutex());
  for (const auto& [staging, target] : stagingTargets()) {
    if (path.parent_path() == staging) return target / path.filename();
  }
  return path;
}

void syncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // best effort: some file systems refuse fsync on a directory (EINVAL)
  ::close(fd);
}

}  // namespace bioloc::io::detail
