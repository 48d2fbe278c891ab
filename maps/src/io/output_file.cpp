#include "bioloc/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/io/output_path.hpp"
#include "cleanup_slots.hpp"
#include "temp_names.hpp"

namespace bioloc::io {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

std::string errnoText(int error) { return error != 0 ? std::strerror(error) : "unknown error"; }

}  // namespace

struct OutputFile::Impl {
  fs::path real;        // the file to replace (a symlink's target)
  fs::path named_temp;  // set once the data has a name in the directory
  int fd = -1;
  int slot = -1;
  bool gzip = false;
  bool deflating = false;
  z_stream zs{};
  std::string buffer;

  void open(const fs::path& target);
  void compress(std::string_view bytes, int flush);
  void flush();
  void giveName();
  void discard() noexcept;
};

void OutputFile::Impl::open(const fs::path& target) {
  const fs::path dir = real.parent_path().empty() ? fs::path(".") : real.parent_path();
  detail::removeStaleTempSiblings(real);
  // An anonymous file leaves nothing behind whatever kills the process; the data gets a
  // name only at commit.
  fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
      named_temp = detail::tempSibling(real);
      slot = detail::registerCleanup(named_temp, detail::CleanupKind::kFile);
      fd = ::open(named_temp.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666);
      if (fd < 0) {
        detail::releaseCleanup(std::exchange(slot, -1));
        if (errno != EEXIST) break;
        named_temp.clear();
      }
    }
  }
  if (fd < 0) {
    const int error = errno;
    named_temp.clear();
    throw WriteError(detail::shownPath(target).string(),
                     "cannot create the file: " + errnoText(error));
  }
  struct stat old {};
  if (::stat(real.c_str(), &old) == 0) ::fchmod(fd, old.st_mode & 07777);
  gzip = real.extension() == ".gz";
  if (gzip) {
    // windowBits 15 + 16: a gzip stream, as gzip(1) and zlib's gzopen write it.
    if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
        Z_OK) {
      throw WriteError(detail::shownPath(target).string(), "cannot start gzip compression");
    }
    deflating = true;
  }
  buffer.reserve(kFlushBytes + kFlushBytes / 4);
}

void OutputFile::Impl::compress(std::string_view bytes, int flush_mode) {
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  char chunk[1 << 14];
  int status = Z_OK;
  do {
    zs.next_out = reinterpret_cast<Bytef*>(chunk);
    zs.avail_out = sizeof chunk;
    status = deflate(&zs, flush_mode);
    buffer.append(chunk, sizeof chunk - zs.avail_out);
  } while (zs.avail_out == 0 || (flush_mode == Z_FINISH && status != Z_STREAM_END));
}

void OutputFile::Impl::flush() {
  std::size_t done = 0;
  while (done < buffer.size()) {
    const ssize_t n = ::write(fd, buffer.data() + done, buffer.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      buffer.clear();
      throw WriteError(detail::shownPath(real).string(), "cannot write: " + errnoText(error));
    }
    done += static_cast<std::size_t>(n);
  }
  buffer.clear();
}

void OutputFile::Impl::giveName() {
  if (!named_temp.empty()) return;
  const std::string fd_path = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    named_temp = detail::tempSibling(real);
    slot = detail::registerCleanup(named_temp, detail::CleanupKind::kFile);
    if (::linkat(AT_FDCWD, fd_path.c_str(), AT_FDCWD, named_temp.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      return;
    }
    const int error = errno;
    detail::releaseCleanup(std::exchange(slot, -1));
    named_temp.clear();
    if (error != EEXIST) {
      throw WriteError(detail::shownPath(real).string(),
                       "cannot link the new file into its directory: " + errnoText(error));
    }
  }
  throw WriteError(detail::shownPath(real).string(), "cannot find a free temp name beside it");
}

void OutputFile::Impl::discard() noexcept {
  if (deflating) deflateEnd(&zs);
  deflating = false;
  if (fd >= 0) ::close(fd);
  fd = -1;
  if (!named_temp.empty()) ::unlink(named_temp.c_str());
  named_temp.clear();
  detail::releaseCleanup(std::exchange(slot, -1));
}

OutputFile::OutputFile(const fs::path& target) : target_(target), impl_(new Impl) {
  try {
    impl_->real = checkOutputFile(target);
    impl_->open(target);
  } catch (...) {
    impl_->discard();
    delete impl_;
    throw;
  }
}

OutputFile::~OutputFile() {
  impl_->discard();
  delete impl_;
}

void OutputFile::write(std::string_view bytes) {
  if (impl_->fd < 0) throw std::logic_error("OutputFile::write after commit or failure");
  if (impl_->gzip) {
    impl_->compress(bytes, Z_NO_FLUSH);
  } else {
    impl_->buffer.append(bytes);
  }
  if (impl_->buffer.size() >= kFlushBytes) impl_->flush();
}

void OutputFile::commit() {
  Impl& f = *impl_;
  if (f.fd < 0) throw std::logic_error("OutputFile::commit twice or after failure");
  try {
    if (f.gzip) {
      f.compress({}, Z_FINISH);
      deflateEnd(&f.zs);
      f.deflating = false;
    }
    f.flush();
    if (::fsync(f.fd) != 0)
      throw WriteError(detail::shownPath(f.real).string(), "cannot sync: " + errnoText(errno));
    // The path may have changed during a long run (a FIFO or an input put there since).
    f.real = checkOutputFile(target_);
    f.giveName();
    const int fd = std::exchange(f.fd, -1);
    if (::close(fd) != 0)
      throw WriteError(detail::shownPath(f.real).string(), "cannot close: " + errnoText(errno));
    if (::rename(f.named_temp.c_str(), f.real.c_str()) != 0) {
      throw WriteError(detail::shownPath(f.real).string(),
                       "cannot rename the new file into place: " + errnoText(errno));
    }
    f.named_temp.clear();
    detail::releaseCleanup(std::exchange(f.slot, -1));
    detail::syncDirectory(f.real.parent_path());
  } catch (...) {
    f.discard();
    throw;
  }
}

void writeFileAtomically(const fs::path& target, std::string_view bytes) {
  OutputFile file(target);
  file.write(bytes);
  file.commit();
}

}  // namespace bioloc::io
