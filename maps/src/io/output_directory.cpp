#include "bioloc/io/output_directory.hpp"

#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/io/input_registry.hpp"
#include "bioloc/io/output_path.hpp"
#include "cleanup_slots.hpp"
#include "temp_names.hpp"

namespace bioloc::io {
namespace {

namespace fs = std::filesystem;

std::string errnoText(int error) { return error != 0 ? std::strerror(error) : "unknown error"; }

// Blocks SIGINT/SIGTERM/SIGHUP for a scope: while the user's own entries are being moved
// into the staging directory, a handler that removed the staging directory would take
// them with it.
class SignalBlock {
 public:
  SignalBlock() {
    sigset_t set;
    sigemptyset(&set);
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalBlock() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t old_{};
};

bool isDirectory(const fs::path& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

}  // namespace

bool DirectoryLayout::owns(const std::string& name) const {
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
    return ::fnmatch(p.c_str(), name.c_str(), FNM_PERIOD) == 0;
  });
}

OutputDirectory::OutputDirectory(const fs::path& target, DirectoryLayout layout)
    : target_(target), layout_(std::move(layout)) {
  real_ = checkOutputDirectoryPath(target);
  if (isDirectory(real_)) {
    std::error_code ec;
    for (fs::directory_iterator it(real_, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (layout_.owns(name) && isNotedInput(it->path())) {
        throw OutputPathError(
            target.string(), "would replace " + it->path().string() + ", an input of this command");
      }
    }
  }
  std::error_code ec;
  const fs::path parent = real_.has_parent_path() ? real_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw WriteError(parent.string(), "cannot create the directory: " + ec.message());
  detail::removeStaleTempSiblings(real_);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path candidate = detail::tempSibling(real_);
    cleanup_slot_ = detail::registerCleanup(candidate, detail::CleanupKind::kDirectory);
    if (::mkdir(candidate.c_str(), 0777) == 0) {
      staging_ = candidate;
      break;
    }
    const int error = errno;
    detail::releaseCleanup(std::exchange(cleanup_slot_, -1));
    if (error != EEXIST) {
      throw WriteError(target.string(),
                       "cannot create a staging directory beside it: " + errnoText(error));
    }
  }
  if (staging_.empty()) throw WriteError(target.string(), "cannot find a free staging name");
  detail::rememberStaging(staging_, target_);
  struct stat old {};
  if (::stat(real_.c_str(), &old) == 0) ::chmod(staging_.c_str(), old.st_mode & 07777);
}

OutputDirectory::~OutputDirectory() {
  detail::forgetStaging(staging_);
  if (!committed_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  detail::releaseCleanup(cleanup_slot_);
}

fs::path OutputDirectory::file(const std::string& name) const {
  if (!layout_.owns(name)) {
    throw std::logic_error("OutputDirectory: '" + name + "' is not part of this output's layout");
  }
  return staging_ / name;
}

void OutputDirectory::carryOverForeignEntries() {
  if (!isDirectory(real_)) return;
  std::error_code ec;
  for (fs::directory_iterator it(real_, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& from = it->path();
    const std::string name = from.filename().string();
    if (layout_.owns(name)) continue;  // an old output of this kind: dropped
    const fs::path to = staging_ / name;
    // Hard links keep the user's files byte for byte (same inode); a directory moves.
    const int status = isDirectory(from)
                           ? ::rename(from.c_str(), to.c_str())
                           : ::linkat(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), 0);
    if (status != 0) {
      throw WriteError(target_.string(), "cannot carry " + from.string() +
                                             " over into the new output: " + errnoText(errno));
    }
  }
  if (ec) throw WriteError(target_.string(), "cannot list the directory: " + ec.message());
}

void OutputDirectory::swapIntoPlace() {
  if (!isDirectory(real_)) {
    if (::rename(staging_.c_str(), real_.c_str()) != 0) {
      throw WriteError(target_.string(),
                       "cannot rename the new output into place: " + errnoText(errno));
    }
    return;
  }
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, real_.c_str(), RENAME_EXCHANGE) == 0) {
    return;  // staging_ now names the old directory
  }
  if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) {
    throw WriteError(target_.string(),
                     "cannot exchange the new output with the old one: " + errnoText(errno));
  }
  // No atomic exchange on this file system: move the old directory aside, then the new one
  // in. A reader may briefly find no directory, but never a mix of old and new files.
  const fs::path aside = detail::tempSibling(real_);
  if (::rename(real_.c_str(), aside.c_str()) != 0 ||
      ::rename(staging_.c_str(), real_.c_str()) != 0) {
    throw WriteError(target_.string(), "cannot replace the old output: " + errnoText(errno));
  }
  staging_ = aside;
}

void OutputDirectory::commit() {
  if (committed_) throw std::logic_error("OutputDirectory::commit twice");
  detail::forgetStaging(staging_);  // every file is written; staging_ may be renamed below
  std::error_code ec;
  for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec)) {
    if (!layout_.owns(it->path().filename().string())) {
      throw std::logic_error("OutputDirectory: wrote '" + it->path().filename().string() +
                             "', which is not part of its layout");
    }
  }
  {
    const SignalBlock block;
    const bool existed = isDirectory(real_);
    try {
      carryOverForeignEntries();
      swapIntoPlace();
    } catch (...) {
      // Put back what was moved; hard links need nothing.
      for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec)) {
        if (isDirectory(it->path()) && !layout_.owns(it->path().filename().string())) {
          ::rename(it->path().c_str(), (real_ / it->path().filename()).c_str());
        }
      }
      throw;
    }
    committed_ = true;
    if (existed) {
      fs::remove_all(staging_, ec);  // the old output, now under the staging name
    }
    detail::releaseCleanup(std::exchange(cleanup_slot_, -1));
  }
  detail::syncDirectory(real_.has_parent_path() ? real_.parent_path() : fs::path("."));
}

void refuseNonEmptyDirectory(const fs::path& dir, bool replace, const std::string& replace_flag) {
  std::error_code ec;
  if (replace || !fs::is_directory(dir, ec) || fs::is_empty(dir, ec)) return;
  throw OutputPathError(dir.string(), "exists and is not empty (" + replace_flag +
                                          " replaces bioloc's own files in it)");
}

}  // namespace bioloc::io
