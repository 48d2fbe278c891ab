#include "bioloc/io/output_path.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "bioloc/core/error.hpp"
#include "bioloc/io/input_registry.hpp"

namespace bioloc::io {
namespace {

namespace fs = std::filesystem;

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The path a symlink at `target` leads to; `target` when it is not a symlink.
fs::path followSymlink(const fs::path& target) {
  struct stat link {};
  if (::lstat(target.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return target;
  std::error_code ec;
  const fs::path real = fs::canonical(target, ec);
  if (ec) {
    throw OutputPathError(target.string(), "is a symbolic link to a file that cannot be reached (" +
                                               ec.message() + "); refusing to replace the link");
  }
  return real;
}

void checkWritableDirectory(const fs::path& dir, const fs::path& target) {
  struct stat info {};
  const std::string shown = dir.string();
  if (::stat(dir.c_str(), &info) != 0) {
    throw OutputPathError(target.string(), "its directory " + shown + " does not exist");
  }
  if (!S_ISDIR(info.st_mode)) {
    throw OutputPathError(target.string(), shown + " is not a directory");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw OutputPathError(target.string(),
                          "cannot write in directory " + shown + ": " + std::strerror(errno));
  }
}

fs::path directoryOf(const fs::path& file) {
  const fs::path parent = file.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

fs::path checkOutputFile(const fs::path& target) {
  if (target.empty()) throw OutputPathError("(empty path)", "an output needs a file name");
  const std::string text = target.string();
  if (text.back() == '/' || target.filename() == "." || target.filename() == "..") {
    throw OutputPathError(text, "is a directory path; give a file name");
  }
  const fs::path real = followSymlink(target);
  struct stat info {};
  if (::stat(real.c_str(), &info) == 0) {
    if (!S_ISREG(info.st_mode)) {
      throw OutputPathError(
          text, std::string("is ") + kindOf(info.st_mode) + "; bioloc only writes regular files");
    }
    if (isNotedInput(real)) {
      throw OutputPathError(text, "is an input of this command; refusing to overwrite it");
    }
  }
  checkWritableDirectory(directoryOf(real), target);
  return real;
}

fs::path checkOutputDirectoryPath(const fs::path& target) {
  if (target.empty()) throw OutputPathError("(empty path)", "an output needs a directory name");
  const fs::path real = followSymlink(target.has_filename() ? target : target.parent_path());
  struct stat info {};
  if (::stat(real.c_str(), &info) == 0) {
    if (!S_ISDIR(info.st_mode)) {
      throw OutputPathError(target.string(),
                            std::string("is ") + kindOf(info.st_mode) + ", not a directory");
    }
    if (isNotedInput(real)) {
      throw OutputPathError(target.string(), "is an input of this command");
    }
  }
  // The staging directory is created beside the target, so the parent must be writable;
  // missing parents are created at commit, below the nearest one that exists.
  fs::path ancestor = directoryOf(fs::absolute(real).lexically_normal());
  while (::stat(ancestor.c_str(), &info) != 0 && ancestor.has_parent_path() &&
         ancestor != ancestor.parent_path()) {
    ancestor = ancestor.parent_path();
  }
  checkWritableDirectory(ancestor, target);
  return real;
}

}  // namespace bioloc::io
