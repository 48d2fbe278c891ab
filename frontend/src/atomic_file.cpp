#include "atomic_file.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace bioloc::detail {

namespace {

constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

std::runtime_error ioError(const std::filesystem::path& path, const std::string& what) {
  return std::runtime_error(path.string() + ": " + what);
}

std::string errnoText() { return errno != 0 ? std::strerror(errno) : "unknown error"; }

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)),
      temp_(target_.string() + ".tmp"),
      gzip_(target_.extension() == ".gz") {
  errno = 0;
  handle_ = gzip_ ? static_cast<void*>(gzopen(temp_.c_str(), "wb"))
                  : static_cast<void*>(std::fopen(temp_.c_str(), "wb"));
  if (handle_ == nullptr) throw ioError(temp_, "cannot create: " + errnoText());
  buffer_.reserve(kFlushBytes + kFlushBytes / 4);
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::write(std::string_view text) {
  if (committed_ || handle_ == nullptr) throw std::logic_error("write after commit");
  buffer_.append(text);
  if (buffer_.size() >= kFlushBytes) flushBuffer();
}

void AtomicFile::flushBuffer() {
  if (buffer_.empty()) return;
  errno = 0;
  bool ok = false;
  if (gzip_) {
    ok = gzwrite(static_cast<gzFile>(handle_), buffer_.data(),
                 static_cast<unsigned>(buffer_.size())) == static_cast<int>(buffer_.size());
  } else {
    ok = std::fwrite(buffer_.data(), 1, buffer_.size(), static_cast<std::FILE*>(handle_)) ==
         buffer_.size();
  }
  buffer_.clear();
  if (!ok) throw ioError(temp_, "cannot write: " + errnoText());
}

void AtomicFile::closeHandle() {
  void* handle = std::exchange(handle_, nullptr);
  if (handle == nullptr) return;
  errno = 0;
  const bool ok = gzip_ ? gzclose_w(static_cast<gzFile>(handle)) == Z_OK
                        : std::fclose(static_cast<std::FILE*>(handle)) == 0;
  if (!ok) throw ioError(temp_, "cannot close: " + errnoText());
}

void AtomicFile::commit() {
  if (committed_) return;
  flushBuffer();
  closeHandle();
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw ioError(target_, "cannot rename the temp file into place: " + ec.message());
  committed_ = true;
}

void AtomicFile::discard() noexcept {
  if (handle_ != nullptr) {
    if (gzip_) {
      gzclose_w(static_cast<gzFile>(handle_));
    } else {
      std::fclose(static_cast<std::FILE*>(handle_));
    }
    handle_ = nullptr;
  }
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

}  // namespace bioloc::detail
